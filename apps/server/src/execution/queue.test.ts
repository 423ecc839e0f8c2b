// Work queued on robots by other runs: what a busy robot still has to do before it is free.
import { describe, expect, it } from 'vitest';
import type { Plan } from '@skillflow/core';
import type { StepRecord, TaskRun } from './run.ts';
import { queuedWork } from './queue.ts';

function run(
  id: string,
  state: TaskRun['state'],
  steps: [key: string, robot: string, seconds: number, status: StepRecord['status'], sentAt?: number][],
): TaskRun {
  let t = 0;
  const planned = steps.map(([key, robot, seconds]) => {
    const startS = t;
    t += seconds;
    return { key, robot, startS, endS: t };
  });
  return {
    id,
    call: { task: 'bring_object', args: {} },
    state,
    startedBy: { kind: 'api' },
    createdAt: '2026-01-01T00:00:00.000Z',
    plan: { steps: planned } as unknown as Plan,
    steps: steps.map(([key, robot, , status, sentAt]) => ({
      key,
      robot,
      skill: 'grab',
      location: 'Storage',
      inputs: {},
      dependsOn: [],
      status,
      ...(sentAt !== undefined ? { sentAt } : {}),
    })),
    events: [],
  };
}

describe('queuedWork', () => {
  it('sums the planned seconds of each robot’s unfinished steps, and what is left of one in flight', () => {
    const now = 1_000_000;
    const runs = [
      run('a', 'running', [
        ['s1', 'MobiPick', 20, 'finished'],
        ['s2', 'MobiPick', 30, 'sent', now - 10_000],
        ['s3', 'MobiPick', 12, 'waiting'],
        ['s4', 'Kuka', 27, 'waiting'],
      ]),
      run('b', 'blocked', [['t1', 'Kuka', 5, 'waiting']]),
    ];
    expect(Object.fromEntries(queuedWork(runs, now))).toEqual({ MobiPick: 20 + 12, Kuka: 27 + 5 });
  });

  it('leaves out the run being planned, runs that hold no robots, and steps in flight past their time', () => {
    const now = 1_000_000;
    const runs = [
      run('self', 'running', [['s', 'YuMi', 45, 'waiting']]),
      run('done', 'done', [['s', 'Kuka', 27, 'waiting']]),
      run('failed', 'failed', [['s', 'Kuka', 27, 'waiting']]),
      run('late', 'running', [['s', 'Sawyer', 14, 'sent', now - 60_000]]),
    ];
    expect(Object.fromEntries(queuedWork(runs, now, 'self'))).toEqual({});
  });
});
