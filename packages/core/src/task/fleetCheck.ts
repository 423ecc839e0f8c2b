import type { KnowledgeBase, Robot } from '../kb/knowledgeBase.ts';
import { robotRequirementDomains } from '../matching.ts';
import { aggregate, simpleRequirement } from '../requirements.ts';
import { kindOf, transitionsOf } from './kinds/index.ts';
import { robotActionSpec } from './robotActions.ts';
import type { FieldPath, NodeAction } from './kinds/types.ts';
import type { NodeId, TaskDefinition, TaskNode } from './model.ts';

type Report = (node: string, code: string, message: string, field?: FieldPath, severity?: 'error' | 'warning') => void;

/**
 * Checks a task's robot nodes against the fleet of the KB before anything runs (thesis §4.5.2):
 * each robot node needs a robot with its skill at its location, and robot nodes that follow each
 * other with no turnover between them are one robot's work, so some single robot must be able
 * to do both. Location variables stand for any location a robot can use (consistently: `$A`
 * twice is one place). Only what is certain is reported: the robot nodes of a subtask call and
 * of a parallel's other branches belong to segments of their own. These are warnings: they are
 * about today's fleet, and robots join and leave at run time; a KB without robots (a fleet that
 * joins at run time) is not checked.
 */
export function checkAgainstFleet(task: TaskDefinition, kb: KnowledgeBase, report: Report): void {
  const robots = [...kb.getRobots()];
  if (robots.length === 0) return;
  const byId = new Map(task.nodes.map((n) => [n.id as string, n]));
  const actions = new Map<string, NodeAction>();
  for (const n of task.nodes) {
    const a = kindOf(n).action?.(n);
    // Unknown skills, locations and robot concepts are reported by the node's own validation.
    if (!a || !robotActionSpec(a.skill) || !(a.location.startsWith('$') || kb.getLocation(a.location))) continue;
    if (a.robots?.some((c) => kb.tbox.resolve(c) === undefined)) continue;
    actions.set(n.id, a);
  }
  const able = (robot: Robot, list: readonly NodeAction[]): boolean =>
    list.every((a) => !a.robots || a.robots.some((c) => kb.isA(robot.id, c))) &&
    robotRequirementDomains(robot.skillset, aggregate(list.map((a) => simpleRequirement(a.skill, [a.location])))) !== null;
  const capable = new Map<string, Robot[]>();
  for (const [id, a] of actions) {
    const who = robots.filter((r) => able(r, [a]));
    capable.set(id, who);
    if (who.length === 0) {
      report(id, 'no_capable_robot', `no robot${a.robots ? ` that is a ${a.robots.join(' or ')}` : ''} can ${describe(a)}; ${offers(kb, robots, a)}`, a.robots ? ['robots'] : ['location'], 'warning');
    }
  }
  // For each robot node, the robot nodes after it in the same segment.
  for (const [from, a] of actions) {
    if (!capable.get(from)!.length) continue;
    for (const to of sameSegmentAfter(from, byId)) {
      const b = actions.get(to);
      if (!b || to === from || !capable.get(to)!.length) continue;
      if (robots.some((r) => able(r, [a, b]))) continue;
      report(
        to,
        'no_robot_for_segment',
        `no single robot can ${describe(a)} (node '${from}') and ${describe(b)}, and no turnover lies between them; put a turnover node between them so that another robot takes over (${describe(a)}: ${names(capable.get(from)!)}; ${describe(b)}: ${names(capable.get(to)!)})`,
        [],
        'warning',
      );
    }
  }
}

/** Robot nodes reachable from `from` with no turnover, subtask call or parallel fork in between. */
function sameSegmentAfter(from: string, byId: ReadonlyMap<string, TaskNode>): Set<string> {
  const out = new Set<string>();
  const seen = new Set<string>();
  const stack: NodeId[] = transitionsOf(byId.get(from)!).map((t) => t.target);
  while (stack.length) {
    const id = stack.pop()!;
    if (seen.has(id)) continue;
    seen.add(id);
    const n = byId.get(id);
    if (!n) continue;
    const kind = kindOf(n);
    if (kind.action?.(n)) out.add(id);
    if (kind.segment === 'hands-over' || kind.calls?.(n).length) continue;
    const next = transitionsOf(n);
    // A parallel: its first branch goes on with this robot (and so does its join, after that branch).
    stack.push(...(kind.segment === 'forks' ? next.filter((t) => t.handle === 'branch:0').map((t) => t.target) : next.map((t) => t.target)));
  }
  return out;
}

function describe(a: NodeAction): string {
  return `${a.skill} at ${a.location}`;
}

function names(robots: readonly Robot[]): string {
  return robots.map((r) => r.id).join(', ');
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
