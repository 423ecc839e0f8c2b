import { describe, expect, it } from 'vitest';
import type { PlanWire, RunnerUpWire } from '../api/studio.ts';
import type { TaskDefinition } from '@skillflow/core';
import { ganttRows, nodeKeyLabel, runnerUpDifference, textIn, WORKER_ROW } from './planView.ts';

/** fetch_part of the worker-step fixture with weight 1, as `POST /api/plan` answers: the worker is asked, the courier is the runner-up. */
const asked = {
  variant: { index: 1, choices: [], assumptions: [] },
  bindings: {},
  steps: [],
  travel: [],
  cost: { total: 56, perRobot: [] },
  estimatedDurationS: 56,
  worker: {
    location: 'Workplace',
    weight: 1,
    steps: [
      {
        key: 'ask',
        task: 'fetch_part',
        node: 'ask',
        text: { en: 'Please fetch the front wheel from the storage.' },
        seconds: 56,
        walkS: 16,
        cost: 56,
        dependsOn: [],
        startS: 0,
        endS: 56,
      },
    ],
    seconds: 56,
    cost: 56,
  },
  runnersUp: [
    {
      rank: 2,
      cost: 155.8,
      extraCost: 99.8,
      variant: 0,
      assignment: ['courier'],
      bindings: {},
      why: 'costs 99.8 more (courier instead of asking the worker)',
    },
  ],
} as unknown as PlanWire;

/** inspect_object(EdelGold B-) on mrk40: MobiPick and Kuka; the runners-up bring in other robots or bind another cell. */
const robots = {
  variant: { index: 36, choices: [], assumptions: [] },
  bindings: { $location_B: 'KukaCell' },
  steps: [
    { key: 'to_station:one_grab', robot: 'MobiPick', startS: 0, endS: 20 },
    { key: 'inspect', robot: 'Kuka', startS: 20, endS: 40 },
  ],
  travel: [],
  cost: { total: 736.47, perRobot: [] },
  estimatedDurationS: 40,
  worker: { location: 'Workplace', weight: 10, steps: [], seconds: 0, cost: 0 },
  runnersUp: [],
} as unknown as PlanWire;

const runnerUp = (r: Partial<RunnerUpWire>): RunnerUpWire => ({
  rank: 2,
  cost: 750.369,
  variant: 36,
  assignment: [],
  bindings: {},
  why: '',
  ...r,
});

describe('the plan as the Try panel reads it', () => {
  it('gives the worker their own row in the schedule, after the robots, with what they are asked', () => {
    const { rows, endS } = ganttRows(asked);
    expect(rows.map((r) => r.robot)).toEqual([WORKER_ROW]);
    expect(rows[0]!.bars).toMatchObject([{ kind: 'worker', startS: 0, endS: 56, step: { key: 'ask' } }]);
    expect(endS).toBe(56);
    expect(ganttRows(robots).rows.map((r) => r.robot)).toEqual(['MobiPick', 'Kuka']);
  });

  it('says what a runner-up does differently from the plan\u2019s data: other robots, other places, another way, a robot for the worker', () => {
    expect(runnerUpDifference(asked, asked.runnersUp[0]!)).toMatchObject({
      extraCost: 99.8,
      uses: ['courier'],
      insteadOf: [],
      insteadOfWorker: true,
    });
    expect(
      runnerUpDifference(robots, runnerUp({ assignment: ['MobiPick', 'MiR_Toolbox', 'MobiPick', 'Kuka'] })),
    ).toMatchObject({ uses: ['MiR_Toolbox'], insteadOf: [], insteadOfWorker: false, otherWay: false });
    expect(
      runnerUpDifference(
        robots,
        runnerUp({ variant: 1, assignment: ['MobiPick', 'YuMi', 'MobiPick'], bindings: { $location_B: 'YuMiCell' } }),
      ),
    ).toMatchObject({
      uses: ['YuMi'],
      insteadOf: ['Kuka'],
      otherBindings: [{ variable: '$location_B', location: 'YuMiCell' }],
    });
    expect(
      runnerUpDifference(
        robots,
        runnerUp({ variant: 2, assignment: ['Kuka', 'MobiPick'], bindings: { $location_B: 'KukaCell' } }),
      ),
    ).toMatchObject({ uses: [], insteadOf: [], otherWay: true, otherBindings: [] });
    // Without extraCost (an older server) the difference is computed from the costs.
    expect(runnerUpDifference(robots, runnerUp({ cost: 746.47, assignment: ['Kuka', 'MobiPick'] })).extraCost).toBe(10);
  });

  it('says a text in the page\u2019s language, else in English, else in the language it has', () => {
    expect(textIn({ en: 'Please fetch it.', de: 'Bitte hol es.' }, 'de')).toBe('Bitte hol es.');
    expect(textIn({ en: 'Please fetch it.' }, 'de')).toBe('Please fetch it.');
    expect(textIn({ fr: 'Apporte-le.' }, 'de')).toBe('Apporte-le.');
    expect(textIn('as said', 'de')).toBe('as said');
  });

  it('names a node by its label, a node inside a subtask after its call, a second visit by its number', () => {
    const task = {
      id: 'inspect_object',
      nodes: [
        { id: 'to_station', type: 'call', label: 'bring the object to the station' },
        { id: 'inspect', type: 'robot' },
      ],
    } as unknown as TaskDefinition;
    expect(nodeKeyLabel('to_station', task)).toBe('bring the object to the station');
    expect(nodeKeyLabel('to_station:one_grab', task)).toBe('bring the object to the station › one_grab');
    expect(nodeKeyLabel('to_station/move_object:grab_a#2', task)).toBe('bring the object to the station › grab_a (2)');
    expect(nodeKeyLabel('inspect#2', task)).toBe('inspect (2)');
    expect(nodeKeyLabel('inspect', null)).toBe('inspect');
  });
});
