import type { KnowledgeBase } from '../kb/knowledgeBase.ts';
import { isLocationVariable, type LocationId, type LocationVariable } from '../ids.ts';
import { robotRequirementDomains, type LocationDomains } from '../matching.ts';
import type { ExecutionVariant, PlannedAction } from '../task/simulate.ts';
import type { PlannerConfig } from './config.ts';
import { assignmentCost, CostAccumulator, maxFloorDistance, segmentWorkLowerBound, type CostBreakdown, type FleetRobot } from './cost.ts';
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
  /** Variants no robot collection of the fleet can satisfy (or whose every way is refused). */
  variantsUnsatisfiable: number;
  /** Partial assignments (search nodes) expanded and cut off by the bound. */
  nodesExplored: number;
  nodesPruned: number;
  /** Complete candidates whose cost was computed. */
  candidatesEvaluated: number;
  infeasible: number;
  feasibilityQueries: number;
  /** Robots left out of a variant because they offer none of its skills (summed over variants). */
  robotsDropped: number;
  /** Complete robot assignments over all variants (Π of capable robots per segment): what exhaustive search must visit. */
  searchSpace: number;
  truncated: boolean;
}

export interface SearchResult {
  /**
   * Best first; the first is the plan (exact), the others are ranked runners-up: distinct robot
   * sets or bindings, the best the search evaluated (all of them for exhaustive search).
   */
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
 * to segments depth first, cheapest-looking robot first, and cuts a subtree when its lower bound —
 * the cost of the segments assigned so far plus, for each remaining segment, the cheapest robot's
 * bare work without travel or queue — is above the K-th best feasible candidate found. Every term
 * of the cost only grows as segments are added, so the bound is admissible, and the cut is strict,
 * so the result equals exhaustive enumeration, ties included (both keep the K best under one total
 * order: cost, then variant, robots and binding).
 * Robot services are asked about feasibility only for candidates that would enter the top K.
 */
export async function searchAssignments(input: SearchInput, method: SearchMethod = 'branch-and-bound'): Promise<SearchResult> {
  const { kb, fleet, oracle, config } = input;
  const keep = config.runnersUp + 1;
  const maxDistance = maxFloorDistance(kb);
  const stats: SearchStats = { variants: 0, variantsPruned: 0, variantsUnsatisfiable: 0, nodesExplored: 0, nodesPruned: 0, candidatesEvaluated: 0, infeasible: 0, feasibilityQueries: 0, robotsDropped: 0, searchSpace: 0, truncated: false };
  const ranked: Candidate[] = [];
  const infeasible: InfeasibleCandidate[] = [];
  const answers = new Map<string, Promise<ActionAssessment>>();
  const known = new Map<string, ActionAssessment>();
  // The bound prunes against the best feasible candidate only: that keeps the optimum exact and
  // the search small. Runners-up are the best distinct candidates the search met on its way —
  // exhaustive search meets them all, branch-and-bound the ones worth a look.
  const kth = () => (ranked.length ? ranked[0]!.cost : Infinity);
  const byId = new Map(fleet.map((r) => [r.id, r]));

  const inputKeys = new WeakMap<PlannedAction, string>();
  const keyOf = (robot: string, a: PlannedAction, location: string) => {
    let k = inputKeys.get(a);
    if (k === undefined) inputKeys.set(a, (k = `${a.skill}\u0000${JSON.stringify(a.inputs)}\u0000${a.robots?.join(',') ?? ''}`));
    return `${robot}\u0000${location}\u0000${k}`;
  };
  /** Each (robot, action, place) is asked once; answers are kept for the rest of the search. */
  const ask = async (robot: string, a: PlannedAction, location: string): Promise<ActionAssessment> => {
    const key = keyOf(robot, a, location);
    const done = known.get(key);
    if (done) return done;
    let p = answers.get(key);
    if (!p) {
      stats.feasibilityQueries++;
      p = oracle.assess({ robot, skill: a.skill, location, inputs: a.inputs, ...(a.robots ? { robots: a.robots } : {}) });
      answers.set(key, p);
    }
    const answer = await p;
    known.set(key, answer);
    return answer;
  };

  const refusals = async (robot: string, actions: readonly PlannedAction[], resolve: (t: string) => string | undefined): Promise<string[]> => {
    const out: string[] = [];
    for (const a of actions) {
      const location = resolve(a.location);
      if (location === undefined) continue;
      const answer = known.get(keyOf(robot, a, location)) ?? (await ask(robot, a, location));
      if (!answer.feasible) out.push(`${robot}: ${a.skill}${typeof a.inputs['object'] === 'string' ? ` ${a.inputs['object']}` : ''} at ${location}: ${answer.reason ?? 'refused'}`);
    }
    return [...new Set(out)];
  };

  const refusalsKnown = (robot: string, actions: readonly PlannedAction[], resolve: (t: string) => string | undefined): string[] | undefined => {
    let out: string[] | undefined;
    for (const a of actions) {
      const location = resolve(a.location);
      if (location === undefined) continue;
      const answer = known.get(keyOf(robot, a, location));
      if (!answer) return undefined;
      if (!answer.feasible) (out ??= []).push(`${robot}: ${a.skill}${typeof a.inputs['object'] === 'string' ? ` ${a.inputs['object']}` : ''} at ${location}: ${answer.reason ?? 'refused'}`);
    }
    return out ? [...new Set(out)] : [];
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
    if (stats.truncated) break;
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

    const segs = variant.segments.map((s) => s.actions);
    const bounded = method === 'branch-and-bound';
    // Narrow the open variables before searching (arc consistency): a variable can only take a
    // location that, for every segment using it, some robot can serve. `$location_G` of the glue
    // task becomes YuMi's cell before any robot is tried, so travel to it counts from the start.
    const start = propagate(useful, tr, excluded);
    if (!start) {
      stats.variantsUnsatisfiable++;
      continue;
    }
    const known = (t: string) => (isLocationVariable(t) ? singleton(start, t) : t);
    // Per segment, the robots that can do it at all: the skills at the places (Definition 6) and no
    // refusal of an action at a known place. Both methods enumerate the same; exhaustive search
    // stops there, branch-and-bound also cuts by the bound. Robots that look cheapest for a segment
    // come first, so good incumbents come early; the cut is strict (only subtrees that must cost
    // more go), so the visiting order cannot change the result.
    const order: FleetRobot[][] = [];
    const minWork: number[] = [];
    for (let j = 0; j < segs.length; j++) {
      const capable: { r: FleetRobot; guess: number }[] = [];
      for (const r of useful) {
        if (robotRequirementDomains(r.robot.skillset, tr[j]!, new Map(), start) === null) continue;
        const refused = await refusals(r.id, segs[j]!, known);
        if (refused.length) {
          stats.infeasible++;
          if (infeasible.length < config.maxInfeasibleListed) infeasible.push({ variant: variant.index, assignment: [...new Array(j).fill('·'), r.id], binding: new Map(), cost: NaN, reasons: refused });
          continue;
        }
        capable.push({ r, guess: r.staticCost * segmentWorkLowerBound(kb, r, segs[j]!, config.actionOverheadS, known) });
      }
      capable.sort((a, b) => a.guess - b.guess || (a.r.id < b.r.id ? -1 : 1));
      order.push(capable.map((x) => x.r));
      minWork.push(capable.length ? capable[0]!.guess : Infinity);
    }
    stats.searchSpace += order.reduce((p, list) => p * list.length, 1);
    // The cheapest bare work any capable robot needs for the segments from j on.
    const minRest: number[] = new Array(tr.length + 1).fill(0);
    for (let k = tr.length - 1; k >= 0; k--) minRest[k] = minRest[k + 1]! + minWork[k]!;
    if (!Number.isFinite(minRest[0]!)) {
      stats.variantsUnsatisfiable++;
      continue;
    }
    if (bounded && minRest[0]! - 1e-9 > kth()) {
      stats.variantsPruned++;
      continue;
    }
    const assignment: string[] = [];
    const partial = new CostAccumulator(kb, config, maxDistance);
    const dfs = async (j: number, domains: LocationDomains): Promise<void> => {
      if (j === tr.length) {
        for (const binding of bindings(domains, excluded)) await consider(variant, [...assignment], binding);
        return;
      }
      for (const r of order[j]!) {
        if (stats.nodesExplored >= config.maxNodes) {
          stats.truncated = true;
          return;
        }
        const next = robotRequirementDomains(r.robot.skillset, tr[j]!, new Map(), domains);
        if (next === null || emptiedByExclusion(next, excluded)) continue;
        stats.nodesExplored++;
        const resolve = (t: string) => (isLocationVariable(t) ? singleton(next, t) : t);
        partial.push(r, segs[j]!, resolve);
        const bound = partial.total() + minRest[j + 1]!;
        if (bounded && bound - 1e-9 > kth()) {
          stats.nodesPruned++;
          partial.pop();
          continue;
        }
        // A robot that refuses one of the segment's concrete actions refuses every completion.
        // Answers are usually known already; only a new question costs an await.
        const refused = refusalsKnown(r.id, segs[j]!, resolve) ?? (await refusals(r.id, segs[j]!, resolve));
        if (refused.length) {
          stats.infeasible++;
          if (infeasible.length < config.maxInfeasibleListed) {
            const binding = new Map([...next].filter(([, d]) => d.size === 1).map(([v, d]) => [v, [...d][0]!] as const));
            infeasible.push({ variant: variant.index, assignment: [...assignment.slice(0, j), r.id], binding, cost: bound, reasons: refused });
          }
          partial.pop();
          continue;
        }
        assignment[j] = r.id;
        await dfs(j + 1, next);
        partial.pop();
      }
      assignment.length = j;
    };
    await dfs(0, start);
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

/** Domains of the open variables after arc consistency over the segments; null if one empties. */
function propagate(robots: readonly FleetRobot[], tr: ExecutionVariant['requirement'], excluded: ReadonlyMap<LocationVariable, ReadonlySet<string>>): LocationDomains | null {
  let domains = new Map<LocationVariable, ReadonlySet<LocationId>>();
  for (let round = 0; round < 4; round++) {
    let changed = false;
    for (const rr of tr) {
      const union = new Map<LocationVariable, Set<LocationId>>();
      let anyRobot = false;
      for (const r of robots) {
        const d = robotRequirementDomains(r.robot.skillset, rr, new Map(), domains);
        if (d === null) continue;
        anyRobot = true;
        for (const sr of rr) for (const t of sr.locations) {
          if (!isLocationVariable(t)) continue;
          const set = union.get(t) ?? new Set<LocationId>();
          for (const l of d.get(t) ?? []) set.add(l);
          union.set(t, set);
        }
      }
      if (!anyRobot) return null;
      for (const [v, set] of union) {
        const ex = excluded.get(v);
        const next = new Set([...set].filter((l) => !ex?.has(l)));
        const prev = domains.get(v);
        if (next.size === 0) return null;
        if (!prev || prev.size !== next.size) {
          domains = new Map(domains).set(v, next);
          changed = true;
        }
      }
    }
    if (!changed) break;
  }
  return domains;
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
