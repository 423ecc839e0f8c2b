// The worker as a participant of the plan: a step of theirs costs their time × a weight, so a
// robot that can do the step is chosen unless the worker is cheaper, and the plan says why.
import { describe, expect, it } from 'vitest';
import { kbOf, libraryOf } from '../task/testing.ts';
import { DEFAULT_PLANNER_CONFIG, plannerConfigSchema, type PlannerConfig } from './config.ts';
import { workerCost } from './cost.ts';
import { modelOracle } from './feasibility.ts';
import { planTask } from './plan.ts';
import { initializeTask } from '../task/initialize.ts';
import { simulateAll } from '../task/simulate.ts';

const kb = kbOf({
  concepts: `
Courier: { parents: [Robot, MoveSkill, GrabSkill, PlaceSkill] }
Part: { parents: [Object, GraspableEntity, PlaceableEntity] }
`,
  locations: `
Workplace: { position: [0, 0] }
Storage: { position: [10, 0] }
`,
  instances: `
wheel: { concepts: [Part], name: { en: front wheel, de: Vorderrad }, properties: { location: Storage } }
`,
  robots: `
courier: { concepts: [Courier], location: Workplace, locations: ['*'], properties: { durations: { grab: 5, place: 5, move_per_m: 1.0 } } }
`,
});

const library = libraryOf(kb, {
  fetch: `
id: fetch
nodes:
  start: { type: entry, callable: true, parameters: { part: { type: object, concepts: [Part] } }, sentences: { en: ['fetch {part}'] }, next: who }
  who: { type: selector, branches: [go, ask], next: done }
  go: { type: robot, skill: move, location: Storage, next: pick }
  pick: { type: robot, skill: grab, location: Storage, inputs: { object: part }, next: back }
  back: { type: robot, skill: move, location: Workplace, next: put }
  put: { type: robot, skill: place, location: Workplace, inputs: { object: part }, next: done }
  ask: { type: interaction, say: "Please fetch the {part}.", expects: done, duration: 40, location: Storage, next: done }
  done: { type: end }
`,
  only_worker: `
id: only_worker
nodes:
  start: { type: entry, callable: true, parameters: { part: { type: object, concepts: [Part] } }, sentences: { en: ['hold {part}'] }, next: hold }
  hold: { type: interaction, say: "Please hold the {part}.", expects: done, next: go }
  go: { type: robot, skill: move, location: Storage, next: done }
  done: { type: end }
`,
});

const config = (worker: Partial<PlannerConfig['worker']>): PlannerConfig =>
  plannerConfigSchema.parse({ worker: { ...worker } });
const plan = (task: string, c: PlannerConfig, method: 'branch-and-bound' | 'exhaustive' = 'branch-and-bound') =>
  planTask({ kb, library, oracle: modelOracle(kb), config: c }, { task, args: { part: 'wheel' } }, method);

describe('the worker in the planner', () => {
  it('costs a worker step as their time (duration plus the walk there and back) × weight', () => {
    const init = initializeTask(library, kb, { task: 'fetch', args: { part: 'wheel' } });
    if (!init.ok) throw new Error('init');
    const asking = simulateAll(library, kb, init.value).variants[1]!;
    // 40 s + 2 × 10 m × 0.8 s/m from the workplace (the default location: the scenario has one).
    expect(workerCost(kb, DEFAULT_PLANNER_CONFIG, asking.visits)).toEqual({
      total: 560,
      steps: [{ key: 'ask', task: 'fetch', node: 'ask', seconds: 56, walkS: 16, cost: 560 }],
    });
    // Where the worker stands is the scenario's: elsewhere, the walk is longer.
    const atStorage = workerCost(kb, config({ location: 'Storage' }), asking.visits);
    expect(atStorage.steps[0]!.walkS).toBe(0);
  });

  it('prefers the robot that can do the step, and says what asking the worker would have cost', async () => {
    const r = await plan('fetch', DEFAULT_PLANNER_CONFIG);
    if (!r.ok) throw new Error(r.issue.message);
    expect(r.plan.variant.choices).toEqual(['branch 1 of who']);
    expect(r.plan.steps.map((s) => s.robot)).toEqual(['courier', 'courier', 'courier', 'courier']);
    expect(r.plan.worker).toMatchObject({ location: 'Workplace', weight: 10, steps: [], cost: 0 });
    // The search prices the best way that asks the worker too (a runner-up), so the note says what the plan would cost.
    const asking = r.plan.runnersUp.find((c) => c.variant !== r.plan.variant.index)!;
    expect(asking.cost).toBe(560);
    expect(r.plan.worker.note).toBe(
      `A robot does it: asking the worker instead, 'Please fetch the front wheel.' (56 s of their time × weight 10 = 560), makes the plan cost 560, ${Math.round((560 - r.plan.cost.total) * 10) / 10} more.`,
    );
  });

  it('asks the worker when their time weighs less than the robot’s, and says by how much', async () => {
    const r = await plan('fetch', config({ weight: 1 }));
    if (!r.ok) throw new Error(r.issue.message);
    expect(r.plan.variant.choices).toEqual(['branch 2 of who']);
    expect(r.plan.steps).toEqual([]);
    expect(r.plan.cost.total).toBe(56);
    expect(r.plan.worker.steps).toMatchObject([
      {
        key: 'ask',
        text: { en: 'Please fetch the front wheel.' },
        seconds: 56,
        walkS: 16,
        cost: 56,
        startS: 0,
        endS: 56,
      },
    ]);
    const robotWay = r.plan.runnersUp[0]!;
    expect(robotWay.why).toBe(`costs ${(robotWay.cost - 56).toFixed(1)} more (courier instead of asking the worker)`);
    expect(r.plan.worker.note).toBe(
      `The worker is asked: 'Please fetch the front wheel.' (56 s of their time × weight 1 = 56); the best way without them (courier) costs ${Math.round(robotWay.cost * 10) / 10}, ${Math.round((robotWay.cost - 56) * 10) / 10} more.`,
    );
  });

  it('a step only the worker can do is planned with them, timed before the robot that waits for it', async () => {
    const r = await plan('only_worker', DEFAULT_PLANNER_CONFIG);
    if (!r.ok) throw new Error(r.issue.message);
    expect(r.plan.worker.steps).toMatchObject([{ key: 'hold', seconds: 60, startS: 0, endS: 60 }]);
    expect(r.plan.steps[0]).toMatchObject({ key: 'go', dependsOn: ['hold'] });
    expect(r.plan.steps[0]!.startS).toBe(60);
    expect(r.plan.estimatedDurationS).toBe(r.plan.steps[0]!.endS);
    expect(r.plan.worker.note).toBe(
      "The worker is asked: 'Please hold the front wheel.' (60 s of their time × weight 10 = 600); the task has no way without them.",
    );
  });

  it('branch-and-bound stays exact with the worker in the cost: the same plan as exhaustive search, whatever the weight', async () => {
    for (const weight of [0, 0.5, 1, 2, 2.78, 3, 5, 10, 100]) {
      const c = config({ weight });
      const [bb, ex] = await Promise.all([plan('fetch', c), plan('fetch', c, 'exhaustive')]);
      if (!bb.ok || !ex.ok) throw new Error('no plan');
      expect(bb.plan.cost.total, `weight ${weight}`).toBe(ex.plan.cost.total);
      expect(bb.plan.variant, `weight ${weight}`).toEqual(ex.plan.variant);
    }
  });
});
