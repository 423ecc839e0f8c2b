import type { KnowledgeBase } from '../kb/knowledgeBase.ts';
import { isLocationVariable, type LocationVariable } from '../ids.ts';
import { collectionMatches, robotRequirementDomains, type LocationDomains } from '../matching.ts';
import type { ExecutionVariant, PlannedAction } from '../task/simulate.ts';
import type { PlannerConfig } from './config.ts';
import { assignmentCost, maxFloorDistance, segmentWorkLowerBound, type CostBreakdown, type FleetRobot } from './cost.ts';
import type { ActionAssessment, FeasibilityOracle } from './feasibility.ts';

/** A complete, checked way to do the task: a variant, a robot per robot segment, and locations for the open variables. */
export interface Candidate {
  readonly variant: ExecutionVariant;
  /** `assignment[i]` is the robot for segment i (Definition 9: a robot may serve several). */
  readonly assignment: readonly string[];
  readonly binding: ReadonlyMap<LocationVariable, string>;
  readonly cost: number;
  readonly perRobot: readonly CostBreakdown[];
}

export interface InfeasibleCandidate {
  readonly variant: number;
  readonly assignment: readonly string[];
  readonly binding: ReadonlyMap<LocationVariable, string>;
  /** Its cost, or a lower bound of it when the refusal came before all segments were assigned. */
  readonly cost: number;
  /** One line per refused action: "Mavic2: store EdelGold B- at Workplace: … too heavy". */
  readonly reasons: readonly string[];
}

export interface SearchStats {
  variants: number;
  variantsPruned: number;
  /** Partial assignments (search nodes) expanded and cut off by the bound. */
  nodesExplored: number;
  nodesPruned: number;
  /** Complete candidates whose cost was computed. */
  candidatesEvaluated: number;
  infeasible: number;
  feasibilityQueries: number;
  /** Robots left out of a variant because they offer none of its skills (summed over variants). */
  robotsDropped: number;
  truncated: boolean;
}

export interface SearchResult {
  /** Best first; the first is the plan, the others are the ranked runners-up. */
  readonly ranked: readonly Candidate[];
  /** Candidates that would have been good enough but a robot said no. */
  readonly infeasible: readonly InfeasibleCandidate[];
  readonly stats: SearchStats;
}

export type SearchMethod = 'branch-and-bound' | 'exhaustive';

export interface SearchInput {
  readonly kb: KnowledgeBase;
  readonly variants: Iterable<ExecutionVariant>;
  readonly fleet: readonly FleetRobot[];
  readonly oracle: FeasibilityOracle;
  readonly config: PlannerConfig;
}

/**
 * Exact search for the cheapest feasible assignment (thesis §6.3). Branch-and-bound assigns robots
 * to segments depth first, in robot-id order, and cuts a subtree when its lower bound — the exact
 * cost of the segments assigned so far plus, for each remaining segment, the cheapest robot's bare
 * work without travel or queue — cannot beat the K-th best feasible candidate found. Since every
 * term of the cost only grows as segments are added, the bound is admissible and the result equals
 * exhaustive enumeration, ties included (both order candidates by cost, then variant, robots and
 * binding; the depth-first order visits them in that order, so a tie never beats a found one).
 * Robot services are asked about feasibility only for candidates that would enter the top K.
 */
export async function searchAssignments(input: SearchInput, method: SearchMethod = 'branch-and-bound'): Promise<SearchResult> {
  const { kb, fleet, oracle, config } = input;
  const keep = config.runnersUp + 1;
  const maxDistance = maxFloorDistance(kb);
  const stats: SearchStats = { variants: 0, variantsPruned: 0, nodesExplored: 0, nodesPruned: 0, candidatesEvaluated: 0, infeasible: 0, feasibilityQueries: 0, robotsDropped: 0, truncated: false };
  const ranked: Candidate[] = [];
  const infeasible: InfeasibleCandidate[] = [];
  const answers = new Map<string, Promise<ActionAssessment>>();
  const kth = () => (ranked.length >= keep ? ranked[keep - 1]!.cost : Infinity);
  const byId = new Map(fleet.map((r) => [r.id, r]));

  const ask = (robot: string, a: PlannedAction, location: string): Promise<ActionAssessment> => {
    const key = JSON.stringify([robot, a.skill, location, a.inputs]);
    let p = answers.get(key);
    if (!p) {
      stats.feasibilityQueries++;
      p = oracle.assess({ robot, skill: a.skill, location, inputs: a.inputs });
      answers.set(key, p);
    }
    return p;
  };

  const refusals = async (robot: string, actions: readonly PlannedAction[], resolve: (t: string) => string | undefined): Promise<string[]> => {
    const out: string[] = [];
    for (const a of actions) {
      const location = resolve(a.location);
      if (location === undefined) continue;
      const answer = await ask(robot, a, location);
      if (!answer.feasible) out.push(`${robot}: ${a.skill}${typeof a.inputs['object'] === 'string' ? ` ${a.inputs['object']}` : ''} at ${location}: ${answer.reason ?? 'refused'}`);
    }
    return [...new Set(out)];
  };

  /** Cost, then (only if it could enter the top K) feasibility; records the outcome. */
  const consider = async (variant: ExecutionVariant, assignment: readonly string[], binding: ReadonlyMap<LocationVariable, string>): Promise<void> => {
    stats.candidatesEvaluated++;
    const segs = variant.segments.map((s) => s.actions);
    const resolve = (t: string) => (isLocationVariable(t) ? binding.get(t) : t);
    const { total, perRobot } = assignmentCost(kb, config, segs, assignment.map((id) => byId.get(id)), resolve, maxDistance);
    const candidate: Candidate = { variant, assignment, binding, cost: total, perRobot };
    if (ranked.length >= keep && compare(candidate, ranked[keep - 1]!) >= 0) return;
    const reasons: string[] = [];
    for (const s of variant.segments) {
      for (const a of s.actions) {
        const robot = assignment[s.index]!;
        const location = resolve(a.location)!;
        const answer = await ask(robot, a, location);
        if (!answer.feasible) reasons.push(`${robot}: ${a.skill}${typeof a.inputs['object'] === 'string' ? ` ${a.inputs['object']}` : ''} at ${location}: ${answer.reason ?? 'refused'}`);
      }
    }
    if (reasons.length) {
      stats.infeasible++;
      if (infeasible.length < config.maxInfeasibleListed) infeasible.push({ variant: variant.index, assignment, binding, cost: total, reasons: [...new Set(reasons)] });
      return;
    }
    insertSorted(ranked, candidate);
    if (ranked.length > keep) ranked.length = keep;
  };

  for (const variant of input.variants) {
    if (stats.variants >= config.maxVariants) {
      stats.truncated = true;
      break;
    }
    stats.variants++;
    const tr = variant.requirement;
    const needed = new Set(tr.flatMap((rr) => rr.map((sr) => sr.capability)));
    const useful = fleet.filter((r) => [...r.robot.skillset.keys()].some((c) => needed.has(c)));
    stats.robotsDropped += fleet.length - useful.length;
    const excluded = variant.constraints.excluded;

    if (method === 'exhaustive') {
      const collection = useful.map((r) => ({ robot: r.robot.id, skillset: r.robot.skillset }));
      for (const match of collectionMatches(collection, tr)) {
        stats.nodesExplored++;
        for (const binding of bindings(match.domains, excluded)) await consider(variant, match.assignment, binding);
      }
      continue;
    }

    // Per segment, the cheapest possible bare work of any robot that could do it at all.
    const segs = variant.segments.map((s) => s.actions);
    const minRest: number[] = new Array(tr.length + 1).fill(0);
    for (let j = tr.length - 1; j >= 0; j--) {
      let best = Infinity;
      for (const r of useful) if (robotRequirementDomains(r.robot.skillset, tr[j]!) !== null) best = Math.min(best, r.staticCost * segmentWorkLowerBound(r, segs[j]!, config.actionOverheadS));
      minRest[j] = minRest[j + 1]! + best;
    }
    if (!Number.isFinite(minRest[0]!) || minRest[0]! - 1e-9 >= kth()) {
      stats.variantsPruned++;
      continue;
    }
    const assignment: string[] = [];
    const robotsSoFar: FleetRobot[] = [];
    const dfs = async (j: number, domains: LocationDomains): Promise<void> => {
      if (j === tr.length) {
        for (const binding of bindings(domains, excluded)) await consider(variant, [...assignment], binding);
        return;
      }
      for (const r of useful) {
        const next = robotRequirementDomains(r.robot.skillset, tr[j]!, new Map(), domains);
        if (next === null || emptiedByExclusion(next, excluded)) continue;
        stats.nodesExplored++;
        robotsSoFar[j] = r;
        const resolve = (t: string) => (isLocationVariable(t) ? singleton(next, t) : t);
        const partial = assignmentCost(kb, config, segs.slice(0, j + 1), robotsSoFar.slice(0, j + 1), resolve, maxDistance).total;
        if (partial + minRest[j + 1]! - 1e-9 >= kth()) {
          stats.nodesPruned++;
          continue;
        }
        // A robot that refuses one of the segment's concrete actions refuses every completion.
        const refused = await refusals(r.id, segs[j]!, resolve);
        if (refused.length) {
          stats.infeasible++;
          if (infeasible.length < config.maxInfeasibleListed) {
            const binding = new Map([...next].filter(([, d]) => d.size === 1).map(([v, d]) => [v, [...d][0]!] as const));
            infeasible.push({ variant: variant.index, assignment: [...assignment.slice(0, j), r.id], binding, cost: partial + minRest[j + 1]!, reasons: refused });
          }
          continue;
        }
        assignment[j] = r.id;
        await dfs(j + 1, next);
      }
      assignment.length = j;
      robotsSoFar.length = j;
    };
    await dfs(0, new Map());
  }
  return { ranked, infeasible, stats };
}

/** Candidate order: cost, then variant, then robots, then binding — deterministic ties. */
export function compare(a: Candidate, b: Candidate): number {
  if (a.cost !== b.cost) return a.cost < b.cost ? -1 : 1;
  if (a.variant.index !== b.variant.index) return a.variant.index - b.variant.index;
  for (let i = 0; i < Math.min(a.assignment.length, b.assignment.length); i++) {
    if (a.assignment[i] !== b.assignment[i]) return a.assignment[i]! < b.assignment[i]! ? -1 : 1;
  }
  if (a.assignment.length !== b.assignment.length) return a.assignment.length - b.assignment.length;
  const ka = bindingKey(a.binding);
  const kb = bindingKey(b.binding);
  return ka < kb ? -1 : ka > kb ? 1 : 0;
}

function bindingKey(b: ReadonlyMap<string, string>): string {
  return [...b].sort(([x], [y]) => (x < y ? -1 : 1)).map(([k, v]) => `${k}=${v}`).join(';');
}

/**
 * Keeps the list sorted and free of look-alikes: of two candidates that use the same robots with
 * the same binding (different variants that end up as the same plan for the planner's purposes),
 * only the better stays, so runners-up are real alternatives.
 */
function insertSorted(list: Candidate[], c: Candidate): void {
  const sig = signature(c);
  const twin = list.findIndex((x) => signature(x) === sig);
  if (twin >= 0) {
    if (compare(c, list[twin]!) >= 0) return;
    list.splice(twin, 1);
  }
  let i = list.length;
  while (i > 0 && compare(c, list[i - 1]!) < 0) i--;
  list.splice(i, 0, c);
}

function signature(c: Candidate): string {
  return `${[...new Set(c.assignment)].sort().join(',')}|${bindingKey(c.binding)}`;
}

/** Every choice of one location per open variable, in sorted order, respecting exclusions. */
function* bindings(domains: LocationDomains, excluded: ReadonlyMap<LocationVariable, ReadonlySet<string>>): Generator<Map<LocationVariable, string>> {
  const vars = [...domains.keys()].sort();
  const choices = vars.map((v) => [...domains.get(v)!].filter((l) => !excluded.get(v)?.has(l)).sort());
  if (choices.some((c) => c.length === 0)) return;
  const idx = new Array(vars.length).fill(0);
  for (;;) {
    yield new Map(vars.map((v, i) => [v, choices[i]![idx[i]]!] as const));
    let k = vars.length - 1;
    while (k >= 0 && ++idx[k] === choices[k]!.length) idx[k--] = 0;
    if (k < 0) return;
  }
}

function emptiedByExclusion(domains: LocationDomains, excluded: ReadonlyMap<LocationVariable, ReadonlySet<string>>): boolean {
  for (const [v, d] of domains) {
    const ex = excluded.get(v);
    if (ex && [...d].every((l) => ex.has(l))) return true;
  }
  return false;
}

/** A variable whose domain has narrowed to one location is as good as bound (for travel). */
function singleton(domains: LocationDomains, v: string): string | undefined {
  const d = domains.get(v as LocationVariable);
  return d && d.size === 1 ? [...d][0] : undefined;
}
