// Branch-and-bound must return exactly what exhaustive enumeration returns — optimum and ties —
// on random fleets and tasks (property-based): robots of their own kind or several of one kind
// (interchangeable, which branch-and-bound tries in one order only), work already queued on them,
// parallel branches (waits), open locations, and an oracle that cannot answer at once (asked up
// front, its answers compared to find interchangeable robots).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { DEFAULT_PLANNER_CONFIG } from './config.ts';
import { modelOracle } from './feasibility.ts';
import { planTask, type Plan, type PlanningContext } from './plan.ts';
import { asyncOnly, LOCATIONS, scenario, SKILLS, type RandomPart } from './testScenarios.ts';

const kindArb = fc.record({
  skills: fc.subarray([...SKILLS], { minLength: 1 }),
  locations: fc.subarray(LOCATIONS, { minLength: 1 }),
  payload: fc.constantFrom(0.5, 2, 10),
  grab: fc.integer({ min: 1, max: 30 }),
  perMetre: fc.constantFrom(0.5, 1, 2),
});
const nodeArb = fc.oneof(
  fc.record({ skill: fc.constant('move'), at: fc.constantFrom(...LOCATIONS, '$X', '$Y') }),
  fc.record({ skill: fc.constantFrom('grab', 'store', 'press'), at: fc.constantFrom(...LOCATIONS) }),
);
const chainArb = fc.array(nodeArb, { minLength: 1, maxLength: 2 });
const partArb = fc.oneof(
  { weight: 3, arbitrary: fc.record({ kind: fc.constant('seq' as const), nodes: chainArb }) },
  {
    weight: 3,
    arbitrary: fc.record({
      kind: fc.constant('sel' as const),
      branches: fc.array(chainArb, { minLength: 2, maxLength: 3 }),
    }),
  },
  {
    weight: 1,
    arbitrary: fc.record({
      kind: fc.constant('par' as const),
      branches: fc.array(chainArb, { minLength: 2, maxLength: 2 }),
    }),
  },
);
const summary = (p: Plan) => ({
  cost: p.cost.total,
  variant: p.variant.index,
  robots: p.segments.map((s) => s.robot),
  bindings: p.bindings,
});

async function same(ctx: PlanningContext, totals: { planned: number; withRunnersUp: number; symmetric: number }) {
  const call = { task: 'random_task', args: {} };
  const bb = await planTask(ctx, call, 'branch-and-bound');
  const ex = await planTask(ctx, call, 'exhaustive');
  expect(bb.ok).toBe(ex.ok);
  if (!bb.ok || !ex.ok) {
    if (!bb.ok && !ex.ok) expect(bb.issue.code).toBe(ex.issue.code);
    return;
  }
  expect(summary(bb.plan)).toEqual(summary(ex.plan));
  // Runners-up are real alternatives: ranked, never cheaper than the plan, and the exhaustive
  // ones are the true best alternatives, so none of branch-and-bound's can beat them.
  for (const p of [bb.plan, ex.plan]) {
    const costs = [p.cost.total, ...p.runnersUp.map((r) => r.cost)];
    expect([...costs].sort((a, b) => a - b)).toEqual(costs);
  }
  bb.plan.runnersUp.forEach((r, i) => {
    if (ex.plan.runnersUp[i]) expect(r.cost).toBeGreaterThanOrEqual(ex.plan.runnersUp[i]!.cost);
  });
  // It does not explore more complete candidates than the reference.
  expect(bb.plan.stats.candidatesEvaluated).toBeLessThanOrEqual(ex.plan.stats.candidatesEvaluated);
  totals.planned++;
  if (bb.plan.runnersUp.length) totals.withRunnersUp++;
  totals.symmetric += bb.plan.stats.symmetricSkipped;
}

describe('branch-and-bound equals exhaustive search', () => {
  it('on random fleets of distinct robots and tasks: same optimum (cost, variant, robots, bindings)', async () => {
    const totals = { planned: 0, withRunnersUp: 0, symmetric: 0 };
    await fc.assert(
      fc.asyncProperty(
        fc.array(fc.tuple(kindArb, fc.constantFrom(...LOCATIONS)), { minLength: 1, maxLength: 5 }),
        fc.array(partArb, { minLength: 1, maxLength: 3 }),
        fc.constantFrom(0.2, 1, 5),
        async (fleet, parts, weight) => {
          const { kb, library } = scenario(
            fleet.map(([k]) => k),
            fleet.map(([, at], i) => ({ kind: i, at, queued: 0 })),
            parts as RandomPart[],
            weight,
          );
          await same(
            { kb, library, oracle: modelOracle(kb), config: { ...DEFAULT_PLANNER_CONFIG, runnersUp: 3 } },
            totals,
          );
        },
      ),
      { numRuns: 150, seed: 20261213 },
    );
    // The property must be about real plans, not mostly about tasks nobody can do.
    expect(totals.planned).toBeGreaterThan(50);
    expect(totals.withRunnersUp).toBeGreaterThan(25);
  });

  it('on larger random fleets with interchangeable robots and queued work, asked up front or as it goes', async () => {
    const totals = { planned: 0, withRunnersUp: 0, symmetric: 0 };
    await fc.assert(
      fc.asyncProperty(
        fc.array(kindArb, { minLength: 2, maxLength: 4 }),
        fc.array(
          fc.record({ kind: fc.nat(3), at: fc.constantFrom(...LOCATIONS), queued: fc.constantFrom(0, 0, 0, 15, 40) }),
          { minLength: 3, maxLength: 8 },
        ),
        fc.array(partArb, { minLength: 1, maxLength: 4 }),
        fc.constantFrom(0.2, 1, 5),
        fc.boolean(),
        async (kinds, robots, parts, weight, upFront) => {
          const { kb, library, queued } = scenario(kinds, robots, parts as RandomPart[], weight);
          const oracle = upFront ? asyncOnly(kb) : modelOracle(kb);
          await same({ kb, library, oracle, queued, config: { ...DEFAULT_PLANNER_CONFIG, runnersUp: 3 } }, totals);
        },
      ),
      { numRuns: 300, seed: 20261215 },
    );
    expect(totals.planned).toBeGreaterThan(80);
    // Interchangeable robots were met, and only one order of them was tried.
    expect(totals.symmetric).toBeGreaterThan(0);
    // The exhaustive reference is what takes the time here.
  }, 180_000);

  it('on tasks ending in parallel branches and transports, with robots alone for their skill (the bounds of robots bound while waiting)', async () => {
    // What restFromHere and tailBound reason about: robots that serve several segments and wait
    // in between (one robot per skill makes that common), blocks of segments that interleave
    // (parallel branches at the end), queued work and the location term of the robot cost.
    const totals = { planned: 0, withRunnersUp: 0, symmetric: 0 };
    const parallelArb = fc.record({
      kind: fc.constant('par' as const),
      branches: fc.array(chainArb, { minLength: 2, maxLength: 3 }),
    });
    await fc.assert(
      fc.asyncProperty(
        fc.array(kindArb, { minLength: 2, maxLength: 4 }),
        fc.array(fc.record({ kind: fc.nat(3), at: fc.constantFrom(...LOCATIONS), queued: fc.constantFrom(0, 0, 10) }), {
          minLength: 2,
          maxLength: 5,
        }),
        fc.array(partArb, { minLength: 1, maxLength: 3 }),
        parallelArb,
        fc.constantFrom(0.2, 1, 5),
        fc.constantFrom(0, 0.1, 1),
        async (kinds, robots, parts, last, weight, location) => {
          const { kb, library, queued } = scenario(kinds, robots, [...parts, last] as RandomPart[], weight);
          const config = {
            ...DEFAULT_PLANNER_CONFIG,
            runnersUp: 3,
            weights: { ...DEFAULT_PLANNER_CONFIG.weights, location },
          };
          await same({ kb, library, oracle: modelOracle(kb), queued, config }, totals);
        },
      ),
      { numRuns: 600, seed: 20261217 },
    );
    expect(totals.planned).toBeGreaterThan(80);
    expect(totals.withRunnersUp).toBeGreaterThan(30);
  }, 180_000);
});
