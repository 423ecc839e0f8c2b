import { describe, expect, it } from 'vitest';
import type { PlanWire, RunEvent } from '../api/studio.ts';
import { historyFrom, mergeEvents, nodeStates, planProgress, snapshot } from './runState.ts';

const ids = ['start', 'to_station', 'hand_to_inspector', 'inspect', 'done'];
const plan = {
  steps: [
    { key: 'to_station:one_go', robot: 'MobiPick', startS: 0, endS: 2 },
    { key: 'to_station:one_grab', robot: 'MobiPick', startS: 2, endS: 24 },
    { key: 'inspect', robot: 'Kuka', startS: 72, endS: 99 },
  ],
} as unknown as PlanWire;

/** A run of inspect_object as the executor reports it (CONTRACT-runs.md), numbered and timed. */
function events(): RunEvent[] {
  const raw: Omit<RunEvent, 'seq' | 'at'>[] = [
    { type: 'task_created', task: 'r1', call: { task: 'inspect_object', args: { object: 'EdelGold B-' } } },
    { type: 'task_planned', task: 'r1', plan },
    { type: 'task_state', task: 'r1', state: 'running' },
    { type: 'node_state', task: 'r1', node: 'start', state: 'entered' },
    { type: 'node_state', task: 'r1', node: 'start', state: 'left' },
    { type: 'node_state', task: 'r1', node: 'to_station', state: 'entered' },
    { type: 'node_state', task: 'r1', node: 'to_station', state: 'left' },
    {
      type: 'action_sent',
      task: 'r1',
      step: 'to_station:one_go',
      robot: 'MobiPick',
      skill: 'move',
      location: 'Storage',
    },
    { type: 'node_state', task: 'r1', node: 'to_station:one_go', state: 'entered' },
    {
      type: 'action_state',
      task: 'r1',
      step: 'to_station:one_go',
      robot: 'MobiPick',
      status: 'finished',
      outcome: 'success',
    },
    { type: 'node_state', task: 'r1', node: 'to_station:one_go', state: 'left' },
    {
      type: 'action_sent',
      task: 'r1',
      step: 'to_station:one_grab',
      robot: 'MobiPick',
      skill: 'grab',
      location: 'Storage',
    },
    { type: 'node_state', task: 'r1', node: 'to_station:one_grab', state: 'entered' },
    {
      type: 'action_state',
      task: 'r1',
      step: 'to_station:one_grab',
      robot: 'MobiPick',
      status: 'failed',
      outcome: 'error',
      detail: 'gripper jammed',
    },
    {
      type: 'transfer_of_control',
      task: 'r1',
      step: 'to_station:one_grab',
      reason: 'MobiPick reported error',
      options: ['retry', 'skip', 'abort'],
    },
    { type: 'task_state', task: 'r1', state: 'blocked' },
    { type: 'task_state', task: 'r1', state: 'running' },
    {
      type: 'action_state',
      task: 'r1',
      step: 'to_station:one_grab',
      robot: 'MobiPick',
      status: 'finished',
      outcome: 'success',
    },
    { type: 'node_state', task: 'r1', node: 'to_station:one_grab', state: 'left' },
    {
      type: 'kb_change',
      task: 'r1',
      change: {
        type: 'property_set',
        instance: 'EdelGold B-',
        property: 'location',
        before: 'Storage',
        after: 'MobiPick',
      },
    },
    { type: 'speech', task: 'r1', node: 'hand_to_inspector', text: { en: 'Handing over', de: 'Übergabe' } },
  ];
  return raw.map(
    (e, i) => ({ ...e, seq: 100 + i, at: new Date(Date.UTC(2026, 0, 1, 8, 0, i * 2)).toISOString() }) as RunEvent,
  );
}

describe('a run folded into what the canvas shows', () => {
  it('lights up nodes as they are entered and a call node while its subtask still has steps to do', () => {
    const all = events();
    const upTo = (type: string, node: string, state?: string) =>
      all.slice(
        0,
        all.findIndex(
          (e) =>
            e.type === type &&
            (e['node'] ?? e['step']) === node &&
            (state === undefined || e['state'] === state || e['status'] === state),
        ) + 1,
      );
    let s = nodeStates(snapshot(upTo('node_state', 'start', 'entered')), ids);
    expect(s.get('start')?.state).toBe('running');
    expect(s.has('to_station')).toBe(false);
    // The call node itself is left at once, but the subtask's actions are still to come.
    s = nodeStates(snapshot(upTo('node_state', 'to_station', 'left')), ids);
    expect(s.get('start')?.state).toBe('done');
    expect(s.get('to_station')?.state).toBe('running');
    // Between two of its actions (one finished, the next not sent yet) it is still running.
    s = nodeStates(snapshot(upTo('node_state', 'to_station:one_go', 'left')), ids);
    expect(s.get('to_station')).toMatchObject({ state: 'running', inner: 'to_station:one_go' });
  });

  it('shows a failure on the node where it happened with its choices, and clears them when the task goes on', () => {
    const all = events();
    const blockedAt = all.findIndex((e) => e.type === 'task_state' && e['state'] === 'blocked') + 1;
    const blocked = snapshot(all.slice(0, blockedAt));
    expect(blocked.state).toBe('blocked');
    expect(blocked.blocked).toEqual({
      step: 'to_station:one_grab',
      reason: 'MobiPick reported error',
      options: ['retry', 'skip', 'abort'],
    });
    expect(nodeStates(blocked, ids).get('to_station')?.state).toBe('blocked');
    const after = snapshot(all);
    expect(after.blocked).toBeNull();
    expect(after.steps.get('to_station:one_grab')).toBe('finished');
    expect(after.kbChanges).toHaveLength(1);
    expect(snapshot(all, 'de').speech.at(-1)).toMatchObject({ node: 'hand_to_inspector', text: 'Übergabe' });
  });

  it('merges history and live events by seq: none lost, none twice, in order', () => {
    const all = events();
    const history = all.slice(0, 12);
    // The socket delivered some of the history again and the newer ones out of order.
    const live = [all[15]!, all[10]!, all[12]!, all[11]!, all[14]!, all[13]!];
    const merged = mergeEvents(mergeEvents([], history), live);
    expect(merged.map((e) => e.seq)).toEqual(all.slice(0, 16).map((e) => e.seq));
  });

  it('puts the schedule\u2019s "now" on the plan\u2019s timeline: through the running step\u2019s bar, never past its end', () => {
    const all = events();
    const grabSent = all.findIndex((e) => e.type === 'action_sent' && e['step'] === 'to_station:one_grab');
    const at = (i: number) => Date.parse(all[i]!.at!);
    expect(planProgress(all.slice(0, 7), plan, at(6))).toBeUndefined();
    // One step done (planned end 2 s), the next sent 4 s ago: 2 + 4 s into its 22 s bar.
    expect(planProgress(all.slice(0, grabSent + 2), plan, at(grabSent + 2))).toBe(6);
    expect(planProgress(all.slice(0, grabSent + 1), plan, at(grabSent) + 60_000)).toBe(24);
  });
});

describe('reading a run’s stored history', () => {
  const ev = (seq: number) => ({ type: 'speech', task: 'r1', text: `#${seq}`, seq });
  it('pages from its own cursor, which live events that came first do not move', async () => {
    const stored = [1, 2, 3, 4, 5].map(ev);
    const asked: number[] = [];
    const page = async (after: number) => {
      asked.push(after);
      return { events: stored.filter((e) => e.seq > after).slice(0, 2) };
    };
    let known: RunEvent[] = [ev(5)]; // the live stream brought the latest one before the history was read
    const cursor = await historyFrom(page, 0, (more) => {
      known = mergeEvents(known, more);
    });
    expect(known.map((e) => e.seq)).toEqual([1, 2, 3, 4, 5]);
    expect(asked).toEqual([0, 2, 4, 5]);
    expect(cursor).toBe(5);
    // Asked again later (after a reconnect): from where the history ended.
    asked.length = 0;
    expect(await historyFrom(page, cursor, () => {})).toBe(5);
    expect(asked).toEqual([5]);
  });
});
