// Group commit: what one turn of the event loop records is one transaction on disk, and whoever
// waits to hear of it (or to send an order that depends on it) goes on only once another reader of
// the file can see it.
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import Database from 'better-sqlite3';
import { describe, expect, it } from 'vitest';
import type { TaskRun } from './run.ts';
import { runMessageText, type RunMessage } from './runMessages.ts';
import { ExecutionStore } from './store.ts';

const run = (state: TaskRun['state']): TaskRun => ({
  id: 'run-1',
  call: { task: 'bring_object', args: { object: 'Precise Clock A3' } },
  state,
  startedBy: { kind: 'api' },
  createdAt: '2026-01-01T00:00:00.000Z',
  steps: [],
  events: [],
});

function reader(path: string) {
  const db = new Database(path, { readonly: true });
  return {
    runs: () =>
      (db.prepare('SELECT json FROM runs').all() as { json: string }[]).map((r) => JSON.parse(r.json) as TaskRun),
    events: () => (db.prepare('SELECT COUNT(*) AS n FROM events').get() as { n: number }).n,
    close: () => db.close(),
  };
}

describe('ExecutionStore group commit', () => {
  it('events of one turn reach the disk together; a listener hears of them once another reader sees them', async () => {
    const path = join(mkdtempSync(join(tmpdir(), 'store-')), 'x.db');
    const store = new ExecutionStore(path);
    const other = reader(path);
    const r = run('planning');
    for (let i = 0; i < 5; i++)
      store.recordEvent(
        { type: 'task_state', task: r.id, state: 'planning', seq: i + 1, at: '2026-01-01T00:00:00.000Z' },
        r,
      );
    r.state = 'queued';
    store.recordEvent({ type: 'task_state', task: r.id, state: 'queued', seq: 6, at: '2026-01-01T00:00:00.000Z' }, r);
    // Not yet on disk: another reader of the file sees nothing.
    expect(other.runs()).toEqual([]);
    expect(other.events()).toBe(0);
    const heard = new Promise<{ runs: TaskRun[]; events: number }>((resolve) =>
      store.afterCommit(() => resolve({ runs: other.runs(), events: other.events() })),
    );
    // The end of the turn commits by itself.
    const seen = await heard;
    expect(seen.events).toBe(6);
    // The run as it stood at its last event.
    expect(seen.runs.map((x) => x.state)).toEqual(['queued']);
    other.close();
    store.close();
  });

  it('saveRun puts the run on disk before it returns (before an order goes out)', () => {
    const path = join(mkdtempSync(join(tmpdir(), 'store-')), 'x.db');
    const store = new ExecutionStore(path);
    const other = reader(path);
    store.recordEvent(
      { type: 'task_state', task: 'run-1', state: 'running', seq: 3, at: '2026-01-01T00:00:00.000Z' },
      run('running'),
    );
    store.saveRun(run('running'));
    expect(other.runs().map((x) => x.state)).toEqual(['running']);
    expect(other.events()).toBe(1);
    let told = false;
    store.afterCommit(() => (told = true));
    expect(told).toBe(true);
    other.close();
    store.close();
  });

  it('orders of one turn share one commit: each goes out only once another reader sees every run it holds', async () => {
    const path = join(mkdtempSync(join(tmpdir(), 'store-')), 'x.db');
    const store = new ExecutionStore(path);
    const other = reader(path);
    const sent: { id: string; onDisk: string[] }[] = [];
    for (const id of ['run-a', 'run-b', 'run-c']) {
      const r = { ...run('running'), id };
      store.saveRunThen(r, () => sent.push({ id, onDisk: other.runs().map((x) => x.id) }));
      // Changed after it was saved, before the commit: the commit writes it as it stands then.
      r.state = 'blocked';
    }
    expect(sent).toEqual([]);
    expect(other.runs()).toEqual([]);
    await new Promise<void>((resolve) => store.afterCommit(resolve));
    // In the order they were saved, each after all three were on disk: one commit, not three.
    expect(sent.map((s) => s.id)).toEqual(['run-a', 'run-b', 'run-c']);
    for (const s of sent) expect(s.onDisk.sort()).toEqual(['run-a', 'run-b', 'run-c']);
    expect(other.runs().map((x) => x.state)).toEqual(['blocked', 'blocked', 'blocked']);
    other.close();
    store.close();
  });

  it('close() commits what is pending; a new store on the file reads it', () => {
    const path = join(mkdtempSync(join(tmpdir(), 'store-')), 'x.db');
    const store = new ExecutionStore(path);
    store.recordEvent(
      { type: 'task_state', task: 'run-1', state: 'blocked', seq: 4, at: '2026-01-01T00:00:00.000Z' },
      run('blocked'),
    );
    store.appendKbChange({
      type: 'property_set',
      instance: 'Precise Clock A3' as never,
      property: 'location',
      before: 'Storage',
      after: 'Workplace',
    });
    store.close();
    const again = new ExecutionStore(path);
    expect(again.loadRuns().map((x) => x.state)).toEqual(['blocked']);
    expect(again.loadKbChanges()).toHaveLength(1);
    again.close();
  });

  it('keeps a run’s messages across a restart: the run’s reason and its events replay with their ids and codes', () => {
    const path = join(mkdtempSync(join(tmpdir(), 'store-')), 'x.db');
    const store = new ExecutionStore(path);
    const why: RunMessage = {
      key: 'robot_failed',
      params: { robot: 'Mavic2', skill: 'grab', object: 'Precise Clock A3', location: 'Storage', outcome: 'timeout' },
    };
    const blocked: TaskRun = { ...run('blocked'), reason: runMessageText(why), why };
    const at = '2026-01-01T00:00:00.000Z';
    store.recordEvent(
      { type: 'task_state', task: blocked.id, state: 'blocked', reason: runMessageText(why), why, seq: 1, at },
      blocked,
    );
    store.recordEvent(
      {
        type: 'speech',
        task: blocked.id,
        text: runMessageText({ key: 'decision_needed', params: { problem: why } }),
        message: { key: 'decision_needed', params: { problem: why } },
        seq: 2,
        at,
      },
      blocked,
    );
    store.close();
    const again = new ExecutionStore(path);
    expect(again.loadRuns()[0]).toMatchObject({
      reason: 'Mavic2 could not grab Precise Clock A3 at Storage: timeout',
      why,
    });
    const [state, speech] = again.eventsOf(blocked.id);
    expect(state).toMatchObject({ type: 'task_state', why });
    expect(speech).toMatchObject({
      text: 'Problem: Mavic2 could not grab Precise Clock A3 at Storage: timeout. The task waits for a decision.',
      message: { key: 'decision_needed', params: { problem: why } },
    });
    again.close();
  });
});
