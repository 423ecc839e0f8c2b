// Branch-and-bound must return exactly what exhaustive enumeration returns — optimum, ties and
// runners-up — on random fleets and tasks (property-based).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { kbOf, libraryOf } from '../task/testing.ts';
import { DEFAULT_PLANNER_CONFIG } from './config.ts';
import { modelOracle } from './feasibility.ts';
import { planTask } from './plan.ts';

const LOCATIONS = ['L0', 'L1', 'L2', 'L3'];
const SKILLS = ['move', 'grab', 'store', 'press'] as const;
const SKILL_CONCEPT: Record<string, string> = { move: 'MoveSkill', grab: 'GrabSkill', store: 'StoreSkill', press: 'PressSkill' };

const robotArb = fc.record({
  skills: fc.subarray([...SKILLS], { minLength: 1 }),
  locations: fc.subarray(LOCATIONS, { minLength: 1 }),
  at: fc.constantFrom(...LOCATIONS),
  payload: fc.constantFrom(0.5, 2, 10),
  grab: fc.integer({ min: 1, max: 30 }),
  perMetre: fc.constantFrom(0.5, 1, 2),
});

const nodeArb = fc.oneof(
  fc.record({ skill: fc.constant('move'), at: fc.constantFrom(...LOCATIONS, '$X', '$Y') }),
  fc.record({ skill: fc.constantFrom('grab', 'store', 'press'), at: fc.constantFrom(...LOCATIONS) }),
);
const partArb = fc.oneof(
  fc.record({ kind: fc.constant('seq' as const), nodes: fc.array(nodeArb, { minLength: 1, maxLength: 2 }) }),
  fc.record({ kind: fc.constant('sel' as const), branches: fc.array(fc.array(nodeArb, { minLength: 1, maxLength: 2 }), { minLength: 2, maxLength: 3 }) }),
);

type RandomRobot = { skills: string[]; locations: string[]; at: string; payload: number; grab: number; perMetre: number };
type RandomNode = { skill: string; at: string };
type RandomPart = { kind: 'seq'; nodes: RandomNode[] } | { kind: 'sel'; branches: RandomNode[][] };

function scenario(robots: RandomRobot[], parts: RandomPart[], weight: number) {
  const concepts = [
    'Box: { parents: [Object, GraspableEntity, StorableEntity, PressableEntity] }',
    ...robots.map((r, i) => `Bot${i}: { parents: [Robot, ${r.skills.map((k: string) => SKILL_CONCEPT[k]).join(', ')}] }`),
  ].join('\n');
  const locations = LOCATIONS.map((l, i) => `${l}: { position: [${i * 3}, ${(i % 2) * 4}] }`).join('\n');
  const instances = LOCATIONS.map((l) => `box_${l}: { concepts: [Box], properties: { location: ${l}, weight_kg: ${weight} } }`).join('\n');
  const robotsYaml = robots
    .map((r, i) => `r${i}: { concepts: [Bot${i}], location: ${r.locations.includes(r.at) ? r.at : r.locations[0]}, locations: [${r.locations.join(', ')}], properties: { payload_kg: ${r.payload}, durations: { grab: ${r.grab}, move_per_m: ${r.perMetre} } } }`)
    .join('\n');
  const kb = kbOf({ concepts, locations, instances, robots: robotsYaml });
  const nodes: string[] = ['  start: { type: entry, next: p0 }'];
  let n = 0;
  const robotNode = (id: string, node: { skill: string; at: string }, next: string) =>
    node.skill === 'move'
      ? `  ${id}: { type: robot, skill: move, location: ${node.at}, next: ${next} }`
      : `  ${id}: { type: robot, skill: ${node.skill}, location: ${node.at}, inputs: { object: '"box_${node.at}"' }, next: ${next} }`;
  const chain = (list: { skill: string; at: string }[], next: string): string => {
    const ids = list.map(() => `n${n++}`);
    list.forEach((node, i) => nodes.push(robotNode(ids[i]!, node, ids[i + 1] ?? next)));
    return ids[0]!;
  };
  parts.forEach((part, i) => {
    const after = i + 1 < parts.length ? `t${i}` : 'done';
    if (i + 1 < parts.length) nodes.push(`  t${i}: { type: turnover, next: p${i + 1} }`);
    if (part.kind === 'seq') {
      const first = chain(part.nodes, after);
      nodes.push(`  p${i}: { type: log, message: part, next: ${first} }`);
    } else {
      const heads = part.branches.map((b) => chain(b, after));
      nodes.push(`  p${i}: { type: selector, branches: [${heads.join(', ')}], next: ${after} }`);
    }
  });
  nodes.push('  done: { type: end }');
  const library = libraryOf(kb, { random_task: `id: random_task\nnodes:\n${nodes.join('\n')}\n` });
  return { kb, library };
}

describe('branch-and-bound equals exhaustive search', () => {
  it('on random fleets and tasks: same optimum (cost, variant, robots, bindings)', async () => {
    let planned = 0;
    let withRunnersUp = 0;
    await fc.assert(
      fc.asyncProperty(
        fc.array(robotArb, { minLength: 1, maxLength: 5 }),
        fc.array(partArb, { minLength: 1, maxLength: 3 }),
        fc.constantFrom(0.2, 1, 5),
        async (robots, parts, weight) => {
          const { kb, library } = scenario(robots, parts as RandomPart[], weight);
          const ctx = { kb, library, oracle: modelOracle(kb), config: { ...DEFAULT_PLANNER_CONFIG, runnersUp: 3 } };
          const call = { task: 'random_task', args: {} };
          const bb = await planTask(ctx, call, 'branch-and-bound');
          const ex = await planTask(ctx, call, 'exhaustive');
          expect(bb.ok).toBe(ex.ok);
          if (!bb.ok || !ex.ok) {
            if (!bb.ok && !ex.ok) expect(bb.issue.code).toBe(ex.issue.code);
            return;
          }
          const summary = (p: typeof bb.plan) => ({ cost: p.cost.total, variant: p.variant.index, robots: p.segments.map((s) => s.robot), bindings: p.bindings });
          expect(summary(bb.plan)).toEqual(summary(ex.plan));
          // Runners-up are real alternatives: ranked, never cheaper than the plan, and the
          // exhaustive ones are the true best alternatives, so none of B&B's can beat them.
          for (const p of [bb.plan, ex.plan]) {
            const costs = [p.cost.total, ...p.runnersUp.map((r) => r.cost)];
            expect([...costs].sort((a, b) => a - b)).toEqual(costs);
          }
          bb.plan.runnersUp.forEach((r, i) => {
            if (ex.plan.runnersUp[i]) expect(r.cost).toBeGreaterThanOrEqual(ex.plan.runnersUp[i]!.cost);
          });
          planned++;
          if (bb.plan.runnersUp.length) withRunnersUp++;
          // And it does not explore more complete candidates than the reference.
          expect(bb.plan.stats.candidatesEvaluated).toBeLessThanOrEqual(ex.plan.stats.candidatesEvaluated);
        },
      ),
      { numRuns: 150, seed: 20261213 },
    );
    // The property must be about real plans, not mostly about tasks nobody can do.
    expect(planned).toBeGreaterThan(50);
    expect(withRunnersUp).toBeGreaterThan(25);
  });
});
