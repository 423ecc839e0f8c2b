// Random scenarios for the planner's property tests: robots of kinds (robots of one kind share
// concept, skills, payload and durations), a task of parts in sequence, selectors or parallel
// branches over four locations, and boxes to act on.
import { kbOf, libraryOf } from '../task/testing.ts';
import { assessFromModel, type FeasibilityOracle } from './feasibility.ts';

export const LOCATIONS = ['L0', 'L1', 'L2', 'L3'];
export const SKILLS = ['move', 'grab', 'store', 'press'] as const;
const SKILL_CONCEPT: Record<string, string> = {
  move: 'MoveSkill',
  grab: 'GrabSkill',
  store: 'StoreSkill',
  press: 'PressSkill',
};

export type Kind = { skills: string[]; locations: string[]; payload: number; grab: number; perMetre: number };
export type RandomRobot = { kind: number; at: string; queued: number };

export type RandomNode = { skill: string; at: string };
export type RandomPart = { kind: 'seq'; nodes: RandomNode[] } | { kind: 'sel' | 'par'; branches: RandomNode[][] };

/** Robots of kinds: robots of one kind share concept, skills, payload and durations. */
export function scenario(kinds: Kind[], robots: RandomRobot[], parts: RandomPart[], weight: number) {
  const used = [...new Set(robots.map((r) => r.kind % kinds.length))];
  const concepts = [
    'Box: { parents: [Object, GraspableEntity, StorableEntity, PressableEntity] }',
    ...used.map(
      (k) =>
        `Kind${k}: { parents: [Robot, ${kinds[k]!.skills.map((s) => SKILL_CONCEPT[s]).join(', ')}], properties: { payload_kg: ${kinds[k]!.payload}, durations: { grab: ${kinds[k]!.grab}, move_per_m: ${kinds[k]!.perMetre} } } }`,
    ),
  ].join('\n');
  const locations = LOCATIONS.map((l, i) => `${l}: { position: [${i * 3}, ${(i % 2) * 4}] }`).join('\n');
  const instances = LOCATIONS.map(
    (l) => `box_${l}: { concepts: [Box], properties: { location: ${l}, weight_kg: ${weight} } }`,
  ).join('\n');
  const robotsYaml = robots
    .map((r, i) => {
      const kind = kinds[r.kind % kinds.length]!;
      return `r${i}: { concepts: [Kind${r.kind % kinds.length}], location: ${kind.locations.includes(r.at) ? r.at : kind.locations[0]}, locations: [${kind.locations.join(', ')}] }`;
    })
    .join('\n');
  const kb = kbOf({ concepts, locations, instances, robots: robotsYaml });
  const nodes: string[] = ['  start: { type: entry, next: p0 }'];
  let n = 0;
  const robotNode = (id: string, node: RandomNode, next: string) =>
    node.skill === 'move'
      ? `  ${id}: { type: robot, skill: move, location: ${node.at}, next: ${next} }`
      : `  ${id}: { type: robot, skill: ${node.skill}, location: ${node.at}, inputs: { object: '"box_${node.at}"' }, next: ${next} }`;
  const chain = (list: RandomNode[], next: string): string => {
    const ids = list.map(() => `n${n++}`);
    list.forEach((node, i) => {
      nodes.push(robotNode(ids[i]!, node, ids[i + 1] ?? next));
    });
    return ids[0]!;
  };
  parts.forEach((part, i) => {
    const after = i + 1 < parts.length ? `t${i}` : 'done';
    if (i + 1 < parts.length) nodes.push(`  t${i}: { type: turnover, next: p${i + 1} }`);
    if (part.kind === 'seq') {
      nodes.push(`  p${i}: { type: log, message: part, next: ${chain(part.nodes, after)} }`);
    } else {
      const heads = part.branches.map((b) => chain(b, after));
      nodes.push(
        `  p${i}: { type: ${part.kind === 'sel' ? 'selector' : 'parallel'}, branches: [${heads.join(', ')}], next: ${after} }`,
      );
    }
  });
  nodes.push('  done: { type: end }');
  const library = libraryOf(kb, { random_task: `id: random_task\nnodes:\n${nodes.join('\n')}\n` });
  const queued = new Map(robots.map((r, i) => [`r${i}`, r.queued] as const).filter(([, q]) => q > 0));
  return { kb, library, queued };
}

/** The model's answers, but only by waiting: the search must ask everything up front and compare answers itself. */
export function asyncOnly(kb: Parameters<typeof assessFromModel>[0]): FeasibilityOracle {
  return { name: 'async', assess: async (q) => assessFromModel(kb, q) };
}
