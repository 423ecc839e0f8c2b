// The plan costs what it will cost (thesis §6.3.2): waiting while bound to the task counts, the
// robots' own estimates are the durations, queued work makes a busy robot dearer, and the plan
// says what it rests on. Caches are exact: a changed KB, robot or library changes the plan.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { isLocationVariable } from '../ids.ts';
import type { KnowledgeBase } from '../kb/knowledgeBase.ts';
import { robotRequirementDomains } from '../matching.ts';
import { initializeTask } from '../task/initialize.ts';
import { simulateAll } from '../task/simulate.ts';
import type { TaskLibrary } from '../task/library.ts';
import { loadTaskFile } from '../task/taskFile.ts';
import { kbOf, libraryOf } from '../task/testing.ts';
import { SimulationCache } from './cache.ts';
import { DEFAULT_PLANNER_CONFIG } from './config.ts';
import { assignmentCost, buildFleet, CostBound, MODEL_TIMES } from './cost.ts';
import { floorOf } from './floor.ts';
import { orderOf } from './search.ts';
import { scenario } from './testScenarios.ts';
import { assessFromModel, modelOracle, type FeasibilityOracle } from './feasibility.ts';
import { planTask, type Plan, type PlanningContext } from './plan.ts';
import { SearchMemo } from './searchMemo.ts';

const CONCEPTS = `
Box: { parents: [Object, GraspableEntity, StorableEntity, InspectableEntity] }
Carrier: { parents: [Robot, MoveSkill, GrabSkill, StoreSkill] }
Checker: { parents: [Robot, InspectSkill] }
`;
const LOCATIONS = `
A: { position: [0, 0] }
B: { position: [10, 0] }
C: { position: [0, 10] }
`;

/** The box goes from A to the checker at B, is checked, and comes back: the carrier serves both trips. */
const ROUND_TRIP = `id: round_trip
nodes:
  start: { type: entry, callable: true, next: go }
  go: { type: robot, skill: move, location: A, next: grab }
  grab: { type: robot, skill: grab, location: A, inputs: { object: '"box"' }, next: store }
  store: { type: robot, skill: store, location: A, inputs: { object: '"box"' }, next: drive }
  drive: { type: robot, skill: move, location: B, next: unload }
  unload: { type: robot, skill: grab, location: B, inputs: { object: '"box"' }, next: hand }
  hand: { type: turnover, next: check }
  check: { type: robot, skill: inspect, location: B, inputs: { object: '"box"' }, next: back }
  back: { type: turnover, next: load }
  load: { type: robot, skill: grab, location: B, inputs: { object: '"box"' }, next: stow }
  stow: { type: robot, skill: store, location: B, inputs: { object: '"box"' }, next: home }
  home: { type: robot, skill: move, location: A, next: drop }
  drop: { type: robot, skill: grab, location: A, inputs: { object: '"box"' }, next: done }
  done: { type: end }
`;

/** Fetch the box from wherever the KB says it is. */
const FETCH = `id: fetch
nodes:
  start: { type: entry, callable: true, next: where }
  where:
    type: computation
    steps:
      - set: at
        value: instance("box").location
    next: go
  go: { type: robot, skill: move, location: $at, next: grab }
  grab: { type: robot, skill: grab, location: $at, inputs: { object: '"box"' }, next: done }
  done: { type: end }
`;

function world(
  robots: string,
  box = 'box: { concepts: [Box], properties: { location: A, weight_kg: 1 } }',
): { kb: KnowledgeBase; library: TaskLibrary } {
  const kb = kbOf({ concepts: CONCEPTS, locations: LOCATIONS, instances: box, robots });
  return { kb, library: libraryOf(kb, { round_trip: ROUND_TRIP, fetch: FETCH }) };
}

const ONE_CARRIER = `
carrier: { concepts: [Carrier], location: A, locations: [A, B, C], properties: { payload_kg: 5, durations: { grab: 10, store: 5, move_per_m: 1 } } }
checker: { concepts: [Checker], location: B, locations: [B], properties: { durations: { inspect: 30 } } }
`;

async function plan(ctx: PlanningContext, task = 'round_trip'): Promise<Plan> {
  const p = await planTask({ config: DEFAULT_PLANNER_CONFIG, ...ctx }, { task, args: {} });
  if (!p.ok) throw new Error(JSON.stringify(p.issue));
  return p.plan;
}

describe('runtime counts the wait between a robot’s segments while it is bound to the task', () => {
  it('the carrier waits for the check and pays for it; the plan’s times show the wait', async () => {
    const { kb, library } = world(ONE_CARRIER);
    const p = await plan({ kb, library, oracle: modelOracle(kb) });
    const carrier = p.cost.perRobot.find((r) => r.robot === 'carrier')!;
    const check = p.steps.find((s) => s.skill === 'inspect')!;
    // The check takes 2 s command overhead + 30 s; the carrier waits exactly that long.
    expect(check.endS - check.startS).toBe(32);
    expect(carrier.waitingS).toBe(32);
    const own = p.steps.filter((s) => s.robot === 'carrier');
    const busy = own.reduce((t, s) => t + (s.endS - s.startS), 0);
    expect(carrier.runtimeS).toBeCloseTo(busy + 32, 6);
    expect(carrier.runtimeS).toBeCloseTo(own.at(-1)!.endS - own[0]!.startS, 6);
    expect(p.cost.total).toBeCloseTo(
      p.cost.perRobot.reduce((t, r) => t + r.runtimeS * r.robotCost, 0),
      2,
    );
  });

  it('a second carrier that need not wait wins once waiting costs more than its own travel', async () => {
    const robots = `${ONE_CARRIER}
helper: { concepts: [Carrier], location: B, locations: [A, B, C], properties: { payload_kg: 5, durations: { grab: 10, store: 5, move_per_m: 1 } } }
`;
    const { kb, library } = world(robots);
    const p = await plan({ kb, library, oracle: modelOracle(kb) });
    // The carrier brings the box; the helper, already at B, takes it back: nobody waits.
    const trips = p.segments.map((s) => s.robot);
    expect(trips[1]).toBe('checker');
    expect(new Set([trips[0], trips[2]]).size).toBe(2);
    expect(p.cost.perRobot.every((r) => r.waitingS === 0)).toBe(true);
  });
});

describe('the robots’ own estimates are the durations', () => {
  it('an answer with an estimate replaces the model’s duration; one without leaves it', async () => {
    const { kb, library } = world(ONE_CARRIER);
    const model = await plan({ kb, library, oracle: modelOracle(kb) });
    // The checker says the check takes 70 s here (the KB says 30); the carrier gives no estimates.
    const robotsSay: FeasibilityOracle = {
      name: 'fleet',
      assess: async (q) => {
        const a = assessFromModel(kb, q);
        if (q.robot === 'checker') return { ...a, durationS: 70 };
        const { durationS: _dropped, ...noEstimate } = a;
        return noEstimate;
      },
    };
    const said = await plan({ kb, library, oracle: robotsSay });
    const check = said.steps.find((s) => s.skill === 'inspect')!;
    expect(check.endS - check.startS).toBe(72);
    const grab = (p: Plan) => p.steps.find((s) => s.skill === 'grab' && s.robot === 'carrier')!;
    expect(grab(said).endS - grab(said).startS).toBe(grab(model).endS - grab(model).startS);
    expect(said.cost.total).toBeGreaterThan(model.cost.total);
    expect(said.basis.oracle).toBe('fleet');
    expect(model.basis.oracle).toBe('model');
  });
});

describe('queued work makes a busy robot dearer (thesis: time until its current tasks are done)', () => {
  const robots = `${ONE_CARRIER}
spare: { concepts: [Carrier], location: C, locations: [A, B, C], properties: { payload_kg: 5, durations: { grab: 10, store: 5, move_per_m: 1 } } }
`;
  it('idle, the carrier at A does both trips; with 10 minutes queued, the spare does', async () => {
    const { kb, library } = world(robots);
    const idle = await plan({ kb, library, oracle: modelOracle(kb) });
    expect(idle.segments[0]!.robot).toBe('carrier');
    const busy = await plan({ kb, library, oracle: modelOracle(kb), queued: new Map([['carrier', 600]]) });
    expect(busy.segments[0]!.robot).toBe('spare');
    expect(busy.basis.queuedS).toEqual({ carrier: 600 });
    // A queued robot that is still the only choice starts after its queue and pays for it.
    const only = await plan({ kb, library, oracle: modelOracle(kb), queued: new Map([['checker', 100]]) });
    const check = only.steps.find((s) => s.skill === 'inspect')!;
    expect(check.startS).toBeGreaterThanOrEqual(100);
    expect(only.cost.perRobot.find((r) => r.robot === 'checker')!.runtimeS).toBe(100 + 32);
  });

  it('the plan names the robots it could choose from', async () => {
    const { kb, library } = world(robots);
    const p = await plan({ kb, library, oracle: modelOracle(kb), robots: ['checker', 'spare'] });
    expect(p.basis.robots).toEqual(['checker', 'spare']);
    expect(new Set(p.steps.map((s) => s.robot))).toEqual(new Set(['checker', 'spare']));
  });
});

describe('caches are exact', () => {
  const fresh = () => ({ cache: new SimulationCache(), memo: new SearchMemo() });

  it('the same call on an unchanged KB is simulated once and planned alike', async () => {
    const { kb, library } = world(ONE_CARRIER);
    const caches = fresh();
    const ctx = { kb, library, oracle: modelOracle(kb), ...caches };
    const a = await plan(ctx);
    const b = await plan(ctx);
    expect(caches.cache.misses).toBe(1);
    expect(caches.cache.hits).toBe(1);
    expect(b.steps).toEqual(a.steps);
    expect(b.cost).toEqual(a.cost);
  });

  it('a changed KB property the simulation reads changes the plan', async () => {
    const { kb, library } = world(ONE_CARRIER);
    const caches = fresh();
    const ctx = { kb, library, oracle: modelOracle(kb), ...caches };
    expect((await plan(ctx, 'fetch')).steps.map((s) => s.location)).toEqual(['A', 'A']);
    kb.setProperty('box', 'location', 'C');
    const after = await plan(ctx, 'fetch');
    expect(after.steps.map((s) => s.location)).toEqual(['C', 'C']);
    expect(after).toEqual(await plan({ kb, library, oracle: modelOracle(kb), ...fresh() }, 'fetch'));
    expect(caches.cache.misses).toBe(2);
    // Reads are kept per instance: another property of the box counts as a change (conservative);
    // an instance the simulation never looked at (the checker) does not.
    kb.setProperty('box', 'colour', 'red');
    await plan(ctx, 'fetch');
    expect(caches.cache.misses).toBe(3);
    kb.setProperty('checker', 'durations', { inspect: 31 });
    await plan(ctx, 'fetch');
    expect(caches.cache.misses).toBe(3);
  });

  it('a changed robot property (its durations, its payload) changes the plan without a new simulation', async () => {
    const robots = `${ONE_CARRIER}
spare: { concepts: [Carrier], location: C, locations: [A, B, C], properties: { payload_kg: 5, durations: { grab: 10, store: 5, move_per_m: 1 } } }
`;
    const { kb, library } = world(robots);
    const caches = fresh();
    const ctx = { kb, library, oracle: modelOracle(kb), ...caches };
    expect((await plan(ctx)).segments[0]!.robot).toBe('carrier');
    // The carrier became slow: the spare is cheaper now.
    kb.setProperty('carrier', 'durations', { grab: 200, store: 5, move_per_m: 1 });
    const slower = await plan(ctx);
    expect(slower.segments[0]!.robot).toBe('spare');
    expect(slower).toEqual(await plan({ kb, library, oracle: modelOracle(kb), ...fresh() }));
    // The spare can no longer lift the box: the carrier again, though slow.
    kb.setProperty('spare', 'payload_kg', 0.5);
    const weaker = await plan(ctx);
    expect(weaker.segments[0]!.robot).toBe('carrier');
    expect(weaker).toEqual(await plan({ kb, library, oracle: modelOracle(kb), ...fresh() }));
    // Robot properties are read by the planner, not by the simulation.
    expect(caches.cache.misses).toBe(1);
  });

  it('an edited task is simulated anew', async () => {
    const { kb, library } = world(ONE_CARRIER);
    const caches = fresh();
    const ctx = { kb, library, oracle: modelOracle(kb), ...caches };
    expect((await plan(ctx)).steps.some((s) => s.skill === 'inspect')).toBe(true);
    const edited = loadTaskFile({
      path: 'tasks/round_trip.yaml',
      text: ROUND_TRIP.replace('next: check }', 'next: load }'),
    });
    if (!edited.ok) throw new Error('edit');
    library.replace(edited.value);
    const after = await plan(ctx);
    expect(after.steps.some((s) => s.skill === 'inspect')).toBe(false);
    expect(caches.cache.misses).toBe(2);
  });
});

describe('the bound and the cost are one loop (walkSegment)', () => {
  it('on random complete assignments the bound after the last segment never exceeds the exact cost, and equals it without waiting or location term', () => {
    let compared = 0;
    fc.assert(
      fc.property(
        fc.array(
          fc.record({
            skills: fc.subarray(['move', 'grab', 'store', 'press'], { minLength: 1 }),
            locations: fc.subarray(['L0', 'L1', 'L2', 'L3'], { minLength: 1 }),
            payload: fc.constant(10),
            grab: fc.integer({ min: 1, max: 30 }),
            perMetre: fc.constantFrom(0.5, 1, 2),
          }),
          { minLength: 1, maxLength: 4 },
        ),
        fc.array(
          fc.record({ kind: fc.nat(3), at: fc.constantFrom('L0', 'L1', 'L2', 'L3'), queued: fc.constantFrom(0, 20) }),
          { minLength: 1, maxLength: 5 },
        ),
        fc.array(
          fc.oneof(
            fc.record({
              kind: fc.constant('seq' as const),
              nodes: fc.array(
                fc.record({
                  skill: fc.constantFrom('move', 'grab', 'press'),
                  at: fc.constantFrom('L0', 'L1', 'L2', 'L3'),
                }),
                { minLength: 1, maxLength: 3 },
              ),
            }),
            fc.record({
              kind: fc.constant('par' as const),
              branches: fc.array(
                fc.array(
                  fc.record({ skill: fc.constantFrom('move', 'press'), at: fc.constantFrom('L0', 'L1', 'L2', 'L3') }),
                  { minLength: 1, maxLength: 2 },
                ),
                { minLength: 2, maxLength: 2 },
              ),
            }),
          ),
          { minLength: 1, maxLength: 3 },
        ),
        fc.array(fc.nat(), { minLength: 8, maxLength: 8 }),
        (kinds, robots, parts, picks) => {
          // One robot can always do everything, so that most variants have a complete assignment.
          const allRounder = {
            skills: ['move', 'grab', 'store', 'press'],
            locations: ['L0', 'L1', 'L2', 'L3'],
            payload: 10,
            grab: 7,
            perMetre: 1,
          };
          const { kb, library, queued } = scenario(
            [...kinds, allRounder],
            [...robots, { kind: kinds.length, at: 'L2', queued: 0 }],
            parts as never,
            1,
          );
          const init = initializeTask(library, kb, { task: 'random_task', args: {} });
          if (!init.ok) return;
          const fleet = buildFleet(kb, DEFAULT_PLANNER_CONFIG, queued);
          const floor = floorOf(kb);
          for (const v of simulateAll(library, kb, init.value).variants) {
            // A robot with the skills for every segment, chosen by `picks`.
            const chosen = v.segments.map((s, j) => {
              const able = fleet.filter((r) => robotRequirementDomains(r.robot.skillset, s.requirement) !== null);
              return able.length ? able[picks[j % picks.length]! % able.length]! : undefined;
            });
            if (chosen.some((r) => !r) || v.constraints.excluded.size) continue;
            const binding = new Map<string, string>();
            for (const s of v.segments)
              for (const a of s.actions)
                if (isLocationVariable(a.location) && !binding.has(a.location))
                  binding.set(a.location, [...chosen[s.index]!.robot.skillset.get(a.skill as never)!.locations][0]!);
            const location = (t: string) => (isLocationVariable(t) ? binding.get(t)! : t);
            const segs = v.segments.map((s) => s.actions);
            const exact = assignmentCost(
              segs,
              orderOf(v),
              chosen as never,
              location,
              MODEL_TIMES,
              floor,
              DEFAULT_PLANNER_CONFIG,
            );
            const bound = new CostBound(
              fleet,
              segs,
              orderOf(v),
              MODEL_TIMES,
              floor,
              DEFAULT_PLANNER_CONFIG.actionOverheadS,
            );
            v.segments.forEach((_s, j) => {
              bound.push(fleet.indexOf(chosen[j]!), j, location);
            });
            expect(bound.total()).toBeLessThanOrEqual(exact.total + 1e-6);
            // Busy time and queue are counted alike by both: what is left is waiting and the location term.
            const floorOfExact = exact.perRobot.reduce(
              (t, r) => t + (r.runtimeS - r.waitingS) * fleet.find((f) => f.id === r.robot)!.staticCost,
              0,
            );
            expect(bound.total()).toBeGreaterThanOrEqual(floorOfExact - 1e-6);
            compared++;
          }
        },
      ),
      { numRuns: 200, seed: 20261216 },
    );
    expect(compared).toBeGreaterThan(100);
  });
});
