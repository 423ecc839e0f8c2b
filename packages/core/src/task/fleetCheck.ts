import type { KnowledgeBase, Robot } from '../kb/knowledgeBase.ts';
import { robotRequirementDomains } from '../matching.ts';
import { aggregate, simpleRequirement } from '../requirements.ts';
import { entryOf, kindOf, transitionsOf } from './kinds/index.ts';
import type { FieldPath, NodeAction } from './kinds/types.ts';
import type { NodeId, TaskDefinition, TaskNode } from './model.ts';
import { robotActionSpec } from './robotActions.ts';

type Report = (node: string, code: string, message: string, field?: FieldPath, severity?: 'error' | 'warning') => void;

/** A robot action as the check sees it: where it is written, and what it asks for. */
interface Act {
  /** `spray`, or `carry:unload_fixed` for a node of a called task. */
  readonly where: string;
  readonly action: NodeAction;
}

/** What a task shows of its segments to a caller: the robot actions it starts and ends with. */
interface Exposure {
  /** Reachable from the entry with no turnover: they continue the caller's segment. */
  readonly first: readonly Act[];
  /** From which an end is reachable with no turnover: the caller's next robot actions continue them. */
  readonly last: readonly Act[];
  /** Some way from entry to end has no turnover: the caller's segment runs through the call. */
  readonly through: boolean;
}

/** Called tasks are looked into this deep (recursion and long call chains stay cheap). */
const MAX_CALL_DEPTH = 4;

/**
 * Checks a task's robot nodes against the fleet of the KB before anything runs (thesis §4.5.2):
 * each robot node needs a robot with its skill at its location, and robot nodes that follow each
 * other with no turnover between them are one robot's work, so some single robot must be able to
 * do both — also across subtask calls, whose robot nodes continue the caller's segment up to their
 * first turnover. Location variables stand for any location a robot can use (consistently: `$A`
 * twice is one place; a subtask's own variables are its own unless the call passes a fixed
 * `location("…")`). A parallel's other branches are segments of their own. These are warnings:
 * they are about today's fleet, and robots join and leave at run time; a KB without robots (a
 * fleet that joins at run time) is not checked.
 */
export function checkAgainstFleet(
  task: TaskDefinition,
  kb: KnowledgeBase,
  lookup: (id: string) => TaskDefinition | undefined,
  report: Report,
): void {
  const robots = [...kb.getRobots()];
  if (robots.length === 0) return;
  const usable = (a: NodeAction | undefined): a is NodeAction =>
    // Unknown skills, locations and robot concepts are reported by the node's own validation.
    !!a &&
    !!robotActionSpec(a.skill) &&
    (a.location.startsWith('$') || !!kb.getLocation(a.location)) &&
    !a.robots?.some((c) => kb.tbox.resolve(c) === undefined);
  const able = (robot: Robot, list: readonly NodeAction[]): boolean =>
    list.every((a) => !a.robots || a.robots.some((c) => kb.isA(robot.id, c))) &&
    robotRequirementDomains(robot.skillset, aggregate(list.map((a) => simpleRequirement(a.skill, [a.location])))) !==
      null;
  // Long tasks repeat the same few actions: answers are kept per action and per pair.
  const sig = (a: NodeAction) => `${a.skill}\u0000${a.location}\u0000${a.robots?.join(',') ?? ''}`;
  const capableOf = new Map<string, Robot[]>();
  const capable = (a: NodeAction): Robot[] => {
    const k = sig(a);
    let who = capableOf.get(k);
    if (!who) {
      who = robots.filter((r) => able(r, [a]));
      capableOf.set(k, who);
    }
    return who;
  };
  const pairs = new Map<string, boolean>();
  const together = (a: NodeAction, b: NodeAction): boolean => {
    const k = `${sig(a)}\u0001${sig(b)}`;
    let ok = pairs.get(k);
    if (ok === undefined) {
      ok = robots.some((r) => able(r, [a, b]));
      pairs.set(k, ok);
    }
    return ok;
  };

  const byId = new Map(task.nodes.map((n) => [n.id as string, n]));
  const exposures = new Map<string, Exposure>();
  const exposureOf = (call: TaskNode, depth: number, prefix: string): Exposure | undefined => {
    const sub = kindOf(call).subtask?.(call);
    const callee = sub && lookup(sub.task);
    if (!sub || !callee || depth >= MAX_CALL_DEPTH) return undefined;
    const key = `${prefix}${call.id}`;
    if (!exposures.has(key)) exposures.set(key, expose(callee, sub.args, `${key}:`, depth + 1));
    return exposures.get(key);
  };
  /** The robot actions a called task starts and ends with, its locations seen from the caller. */
  const expose = (
    callee: TaskDefinition,
    args: Readonly<Record<string, string>>,
    prefix: string,
    depth: number,
  ): Exposure => {
    const nodes = new Map(callee.nodes.map((n) => [n.id as string, n]));
    const place = (term: string): string => {
      if (!term.startsWith('$')) return term;
      const fixed = /^location\("([^"]+)"\)$/.exec((args[term.slice(1)] ?? '').trim())?.[1];
      return fixed !== undefined && kb.getLocation(fixed) ? fixed : `$${prefix}${term.slice(1)}`;
    };
    const own = (n: TaskNode): Act | undefined => {
      const a = kindOf(n).action?.(n);
      return usable(a) ? { where: `${prefix}${n.id}`, action: { ...a, location: place(a.location) } } : undefined;
    };
    const entry = entryOf(callee);
    const first: Act[] = [];
    let through = false;
    if (entry) {
      walk(entry.id, nodes, (n) => {
        const a = own(n);
        if (a) first.push(a);
        const inner = exposureOf(n, depth, prefix);
        if (inner) first.push(...inner.first);
        if (kindOf(n).terminates === 'end') through = true;
        return !kindOf(n).subtask?.(n) || (inner?.through ?? false);
      });
    }
    const last: Act[] = [];
    for (const n of callee.nodes) {
      const a = own(n);
      const inner = kindOf(n).subtask?.(n) ? exposureOf(n, depth, prefix) : undefined;
      if (!a && !inner) continue;
      let ends = false;
      walkAfter(n, nodes, (m) => {
        if (kindOf(m).terminates === 'end') ends = true;
        return !kindOf(m).subtask?.(m) || (exposureOf(m, depth, prefix)?.through ?? false);
      });
      if (!ends) continue;
      if (a) last.push(a);
      if (inner) last.push(...inner.last);
    }
    return { first, last, through };
  };

  // Each robot node on its own.
  for (const n of task.nodes) {
    const a = kindOf(n).action?.(n);
    if (!usable(a) || capable(a).length) continue;
    report(
      n.id,
      'no_capable_robot',
      `no robot${a.robots ? ` that is a ${a.robots.join(' or ')}` : ''} can ${describe(a)}; ${offers(kb, robots, a)}`,
      a.robots ? ['robots'] : ['location'],
      'warning',
    );
  }
  // Pairs in one segment: from each robot node (or the end of each call) to what follows it.
  const reported = new Set<string>();
  for (const n of task.nodes) {
    const a = kindOf(n).action?.(n);
    const befores: readonly Act[] = usable(a) ? [{ where: n.id, action: a }] : (exposureOf(n, 0, '')?.last ?? []);
    const sources = befores.filter((b) => capable(b.action).length);
    if (!sources.length) continue;
    walkAfter(n, byId, (m) => {
      const own = kindOf(m).action?.(m);
      const inner = exposureOf(m, 0, '');
      const afters: readonly Act[] = usable(own) ? [{ where: m.id, action: own }] : (inner?.first ?? []);
      const at = (x: Act) => (x.where === m.id ? '' : ` (node '${x.where}')`);
      for (const after of afters) {
        if (!capable(after.action).length) continue;
        // One warning per robot action, naming every earlier one it cannot share a robot with.
        const clash = sources.filter(
          (b) =>
            b.where !== after.where &&
            !reported.has(`${b.where}\u0000${after.where}`) &&
            !together(b.action, after.action),
        );
        if (!clash.length) continue;
        for (const b of clash) reported.add(`${b.where}\u0000${after.where}`);
        const who = new Map<string, Set<string>>();
        for (const x of [...clash, after])
          for (const r of capable(x.action))
            who.set(describe(x.action), (who.get(describe(x.action)) ?? new Set()).add(r.id));
        report(
          m.id,
          'no_robot_for_segment',
          `no single robot can ${clash.map((b) => `${describe(b.action)}${at(b)}`).join(', ')} and ${describe(after.action)}${at(after)}, and no turnover lies between them; put a turnover node between them so that another robot takes over (${[...who].map(([what, ids]) => `${what}: ${[...ids].join(', ')}`).join('; ')})`,
          [],
          'warning',
        );
      }
      return !kindOf(m).subtask?.(m) || (inner?.through ?? false);
    });
  }
}

/**
 * Visits the nodes after `from` in the same segment: never past a turnover, only into a
 * parallel's first branch, and past a node only when `onward` says so (a call whose task hands
 * over on every way).
 */
function walkAfter(from: TaskNode, byId: ReadonlyMap<string, TaskNode>, onward: (n: TaskNode) => boolean): void {
  const next = successors(from);
  if (next) for (const t of next) walk(t, byId, onward);
}

function walk(
  start: NodeId,
  byId: ReadonlyMap<string, TaskNode>,
  onward: (n: TaskNode) => boolean,
  seen = new Set<string>(),
): void {
  const stack: NodeId[] = [start];
  while (stack.length) {
    const id = stack.pop()!;
    if (seen.has(id)) continue;
    seen.add(id);
    const n = byId.get(id);
    if (!n) continue;
    if (kindOf(n).segment === 'hands-over') continue;
    if (!onward(n)) continue;
    stack.push(...(successors(n) ?? []));
  }
}

/** Where the segment goes on after a node: a parallel's first branch only, or every transition. */
function successors(n: TaskNode): NodeId[] | undefined {
  const kind = kindOf(n);
  if (kind.segment === 'hands-over') return undefined;
  const next = transitionsOf(n);
  return kind.segment === 'forks'
    ? next.filter((t) => t.handle === 'branch:0').map((t) => t.target)
    : next.map((t) => t.target);
}

function describe(a: NodeAction): string {
  return `${a.skill} at ${a.location}`;
}

/** Where the fleet offers the skill, for the message. */
function offers(kb: KnowledgeBase, robots: readonly Robot[], a: NodeAction): string {
  const having = robots.filter((r) => r.skillset.has(a.skill as never));
  if (!having.length) return `no robot of the fleet has the skill ${a.skill}`;
  return `${a.skill} is offered by ${having
    .map((r) => {
      const concept = a.robots && !a.robots.some((c) => kb.isA(r.id, c)) ? `, not a ${a.robots.join(' or ')}` : '';
      return `${r.id} (at ${[...r.skillset.get(a.skill as never)!.locations].join(', ')}${concept})`;
    })
    .join(', ')}`;
}
