// The Mosquitto ACL interpreter of the embedded broker, on the shipped config/mosquitto/acl: the
// same decisions as acl.test.ts checks on a real Mosquitto, plus the stricter subscription rule.
import { describe, expect, it } from 'vitest';
import { Acl, topicMatches } from './acl.ts';

const shipped = (() => {
  const r = Acl.load();
  if (!r.ok) throw new Error(JSON.stringify(r.issues));
  return r.value;
})();

describe('the shipped ACL, interpreted', () => {
  it('lets a robot write only its own status topics', () => {
    for (const leaf of ['state', 'connection', 'factsheet', 'visualization']) {
      expect(shipped.allows('AMR-0001', 'c1', 'write', `uagv/v2/KIT/AMR-0001/${leaf}`)).toBe(true);
      expect(shipped.allows('AMR-0001', 'c1', 'write', `uagv/v2/KIT/AMR-0002/${leaf}`)).toBe(false);
    }
    for (const leaf of ['order', 'instantActions'])
      expect(shipped.allows('AMR-0001', 'c1', 'write', `uagv/v2/KIT/AMR-0001/${leaf}`)).toBe(false);
    expect(shipped.allows('AMR-0001', 'c1', 'write', 'skillflow/v1/tasks/r1/resolve')).toBe(false);
  });

  it('delivers to a robot only its own commands', () => {
    expect(shipped.allows('AMR-0001', 'c1', 'read', 'uagv/v2/KIT/AMR-0001/order')).toBe(true);
    expect(shipped.allows('AMR-0001', 'c1', 'read', 'uagv/v2/KIT/AMR-0001/instantActions')).toBe(true);
    expect(shipped.allows('AMR-0001', 'c1', 'read', 'uagv/v2/KIT/AMR-0002/order')).toBe(false);
    expect(shipped.allows('AMR-0001', 'c1', 'read', 'uagv/v2/KIT/AMR-0002/state')).toBe(false);
    expect(shipped.allows('AMR-0001', 'c1', 'read', 'skillflow/v1/tasks/r1/blocked')).toBe(false);
  });

  it('gives the fleet manager the robot and task topics, and anonymous clients nothing', () => {
    expect(shipped.allows('skillflow', 'm', 'write', 'uagv/v2/KIT/AMR-0001/order')).toBe(true);
    expect(shipped.allows('skillflow', 'm', 'read', 'uagv/v2/KIT/AMR-0001/state')).toBe(true);
    expect(shipped.allows('skillflow', 'm', 'write', 'skillflow/v1/tasks/r1/blocked')).toBe(true);
    expect(shipped.allows(null, 'anon', 'read', 'uagv/v2/KIT/AMR-0001/state')).toBe(false);
    expect(shipped.allows(null, 'anon', 'write', 'uagv/v2/KIT/AMR-0001/state')).toBe(false);
  });

  it('answers each client for itself when asked again, even when names run into each other', () => {
    // "AMR-0001" with client id "1c" and "AMR-00011" with client id "c": one string if glued together.
    const acl = Acl.parse('pattern write uagv/v2/+/%u/state\npattern read uagv/v2/+/%c/order\n');
    if (!acl.ok) throw new Error(JSON.stringify(acl.issues));
    for (let round = 0; round < 2; round++) {
      expect(acl.value.allows('AMR-0001', '1c', 'write', 'uagv/v2/KIT/AMR-0001/state')).toBe(true);
      expect(acl.value.allows('AMR-00011', 'c', 'write', 'uagv/v2/KIT/AMR-0001/state')).toBe(false);
      expect(acl.value.allows('AMR-0001', '1c', 'read', 'uagv/v2/KIT/AMR-0001/state')).toBe(false);
      expect(acl.value.allows(null, 'AMR-0001', 'write', 'uagv/v2/KIT/AMR-0001/state')).toBe(false);
      expect(acl.value.allows('', 'AMR-0001', 'read', 'uagv/v2/KIT/AMR-0001/order')).toBe(true);
      expect(acl.value.allows('AMR-0001', 'other', 'read', 'uagv/v2/KIT/AMR-0001/order')).toBe(false);
    }
    // Many topics (each client chooses its own): the answers stay right after the memory starts afresh.
    for (let i = 0; i < 25_000; i++) acl.value.allows('AMR-0001', '1c', 'write', `uagv/v2/KIT/x${i}/state`);
    expect(acl.value.allows('AMR-0001', '1c', 'write', 'uagv/v2/KIT/AMR-0001/state')).toBe(true);
    expect(acl.value.allows('AMR-0002', '1c', 'write', 'uagv/v2/KIT/AMR-0001/state')).toBe(false);
  });

  it('refuses subscriptions wider than what may be read', () => {
    expect(shipped.coversSubscription('AMR-0001', 'c1', 'uagv/v2/+/AMR-0001/order')).toBe(true);
    expect(shipped.coversSubscription('AMR-0001', 'c1', 'uagv/v2/KIT/AMR-0001/order')).toBe(true);
    for (const f of [
      'uagv/v2/+/+/order',
      'uagv/v2/KIT/AMR-0001/#',
      'uagv/v2/KIT/AMR-0001/+',
      '#',
      'uagv/v2/KIT/AMR-0002/order',
    ])
      expect(shipped.coversSubscription('AMR-0001', 'c1', f), f).toBe(false);
    expect(shipped.coversSubscription('skillflow', 'm', 'uagv/v2/+/+/state')).toBe(true);
    expect(shipped.coversSubscription('skillflow', 'm', '#')).toBe(false);
  });

  it('never widens a pattern with a user name that holds wildcards or separators', () => {
    for (const name of ['+', '#', 'a/b'])
      expect(shipped.allows(name, 'c', 'write', `uagv/v2/KIT/${name}/state`)).toBe(false);
  });

  it('extends with a supervisor block; deny wins over a grant', () => {
    const r = shipped.extend(
      'user control-room\ntopic read skillflow/v1/tasks/+/blocked\ntopic write skillflow/v1/tasks/+/resolve\n',
    );
    if (!r.ok) throw new Error('extend');
    expect(r.value.allows('control-room', 'c', 'write', 'skillflow/v1/tasks/r1/resolve')).toBe(true);
    expect(r.value.allows('control-room', 'c', 'write', 'uagv/v2/KIT/AMR-0001/order')).toBe(false);
    const denied = Acl.parse('user u\ntopic readwrite a/#\ntopic deny a/secret\n');
    if (!denied.ok) throw new Error('parse');
    expect(denied.value.allows('u', 'c', 'read', 'a/open')).toBe(true);
    expect(denied.value.allows('u', 'c', 'read', 'a/secret')).toBe(false);
    expect(denied.value.coversSubscription('u', 'c', 'a/#')).toBe(false);
  });

  it('says which line is wrong', () => {
    const r = Acl.parse('user x\ntopic readwrite a\nallow everything\n', 'my.acl');
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.issues[0]).toMatchObject({ code: 'acl_syntax', file: 'my.acl', line: 3 });
  });

  it('matches topics as MQTT does', () => {
    expect(topicMatches('a/+/c', 'a/b/c')).toBe(true);
    expect(topicMatches('a/#', 'a')).toBe(true);
    expect(topicMatches('a/+', 'a/b/c')).toBe(false);
    expect(topicMatches('#', '$SYS/x')).toBe(false);
  });
});
