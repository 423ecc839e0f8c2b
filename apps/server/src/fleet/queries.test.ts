import { describe, expect, it } from 'vitest';
import { queryAction } from '../mqtt/vda5050.ts';
import { robotProfile } from './profile.ts';
import { answerQuery } from './queries.ts';
import { loadMrk40, params } from './testHelpers.ts';

const kb = loadMrk40();
const ask = (
  robot: string,
  actionType: string,
  p: Record<string, string>,
  extra: { nodeId?: string; kind?: 'canPerform' | 'estimateDuration' } = {},
) =>
  answerQuery(
    kb,
    robotProfile(kb, robot),
    queryAction(extra.kind ?? 'canPerform', {
      actionType,
      actionParameters: params(p),
      ...(extra.nodeId ? { nodeId: extra.nodeId } : {}),
    }),
    kb.locationOf(robot),
  );

describe('answerQuery', () => {
  it('gives durations from the robot’s own estimates', () => {
    expect(ask('MobiPick', 'grab', { object: 'EdelGold B-' })).toEqual({
      ok: true,
      result: { feasible: true, durationS: 20 },
    });
    expect(ask('Baxter', 'move', { to: 'Storage' }, { kind: 'estimateDuration' })).toEqual({
      ok: true,
      result: { feasible: true, durationS: Math.hypot(6, 6) * 1.25 },
    });
    expect(ask('Baxter', 'move', { to: 'Storage', from: 'Shipping' })).toEqual({
      ok: true,
      result: { feasible: true, durationS: Math.hypot(16, 10) * 1.25 },
    });
  });

  it('says no with a reason code and prose detail', () => {
    const no = (r: ReturnType<typeof ask>) => (r.ok && !r.result.feasible ? r.result.reason : r);
    expect(no(ask('Mavic2', 'grab', { object: 'EdelGold B-' }))).toBe('too_heavy');
    expect(no(ask('Baxter', 'grab', { object: 'Watch 0815' }, { nodeId: 'Workplace' }))).toBe('wrong_gripper');
    expect(no(ask('YuMi', 'glue', { object: 'Precise Clock A3' }))).toBe('not_manipulable');
    expect(no(ask('YuMi', 'glue', { object: 'Unobtainium' }))).toBe('unknown_object');
    expect(no(ask('YuMi', 'glue', { object: 'Crystalclear 45mm' }, { nodeId: 'Storage' }))).toBe('out_of_reach');
    expect(no(ask('YuMi', 'grab', { object: 'Crystalclear 45mm' }))).toBe('unknown_action');
    expect(no(ask('YuMi', 'glue', { thing: 'x' }))).toBe('invalid_parameters');
    expect(no(ask('Mavic2', 'move', { to: 'Shipping' }))).toBe('out_of_reach');
    expect(no(ask('Mavic2', 'move', { to: 'Storage', from: 'Shipping' }))).toBe('out_of_reach');
    expect(ask('Mavic2', 'grab', { object: 'EdelGold B-' })).toMatchObject({
      result: { detail: 'EdelGold B- weighs 0.35 kg, more than the 0.15 kg Mavic2 can carry' },
    });
  });

  it('fails only for a question it cannot read', () => {
    const profile = robotProfile(kb, 'YuMi');
    expect(
      answerQuery(kb, profile, { actionType: 'canPerform', actionId: 'q', blockingType: 'NONE' }, 'YuMiCell'),
    ).toEqual({ ok: false, message: 'parameter "actionType" is required' });
    const q = {
      actionType: 'canPerform',
      actionId: 'q',
      blockingType: 'NONE' as const,
      actionParameters: [
        { key: 'actionType', value: 'glue' },
        { key: 'actionParameters', value: [3] },
      ],
    };
    expect(answerQuery(kb, profile, q, 'YuMiCell')).toEqual({
      ok: false,
      message: 'actionParameters must be [{key, value}]',
    });
  });
});
