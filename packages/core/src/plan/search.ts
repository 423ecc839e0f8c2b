import type { KnowledgeBase } from '../kb/knowledgeBase.ts';
import { isLocationVariable, type LocationId, type LocationVariable } from '../ids.ts';
import type { LocationDomains } from '../matching.ts';
import type { ExecutionVariant, PlannedAction, RobotSegment } from '../task/simulate.ts';
import { AnswerBook, type AnswersThen, type Question } from './answers.ts';
import type { PlannerConfig } from './config.ts';
import {
  actionSeconds,
  assignmentCost,
  CostBound,
  walkSegment,
  workerCost,
  type ActionTimes,
  type CostBreakdown,
  type FleetRobot,
} from './cost.ts';
import type { FeasibilityOracle } from './feasibility.ts';
import { floorOf, type Floor, type Place } from './floor.ts';
import { executionOrder, type ExecutionOrder } from './schedule.ts';
import { SearchMemo, type FleetMemo, type SkillOption } from './searchMemo.ts';

/** A complete, checked way to do the task: a variant, a robot per robot segment, and locations for the open variables. */
export interface Candidate {
  readonly variant: ExecutionVariant;
  /** `assignment[i]` is the robot for segment i (Definition 9: a robot may serve several). */
  readonly assignment: readonly string[];
  readonly binding: ReadonlyMap<LocationVariable, string>;
  /** Robots' costs plus the worker's (`worker`). */
  readonly cost: number;
  readonly perRobot: readonly CostBreakdown[];
  /** What the path's worker steps cost (their time × the worker's weight); 0 when it asks nothing of the worker. */
  readonly worker: number;
  /** Start and end of each of the variant's actions (segment order), seconds from now. */
  readonly start: Float64Array;
  readonly end: Float64Array;
}

export interface InfeasibleCandidate {
  readonly variant: number;
  readonly assignment: readonly string[];
  readonly binding: ReadonlyMap<LocationVariable, string>;
  /** A lower bound of its cost when the refusal came before all segments were assigned (NaN: before any bound). */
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
  /** Choices not tried because an interchangeable robot was tried in their place (same skills, place, costs and answers). */
  symmetricSkipped: number;
  /** Complete candidates whose cost was computed. */
  candidatesEvaluated: number;
  /** Branch-and-bound only: the plan with one segment's robot exchanged, priced for the runners-up. */
  runnersUpPriced: number;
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
  /** The answers of this planning (shared with whoever prices the plan afterwards). */
  readonly answers?: AnswerBook;
  /** What the search learnt about variants and segments that does not change with the answers (kept across calls). */
  readonly memo?: SearchMemo;
  /** Called as each phase ends (`answered`, `prepared`, `searched`, `ranked`); see PlanningContext.trace. */
  readonly trace?: (phase: string) => void;
}

/** A robot that can serve a segment at all, with where it can and what it costs at least. */
interface Option {
  readonly i: number;
  /** Per open variable of the segment: the start domain ∩ where the robot has the skills. */
  readonly skill: LocationDomains;
  /** … ∩ where it also does every action of the segment on that variable (the robot's answers). */
  readonly allowed: LocationDomains;
  /** Seconds of the segment without the way to its first action (a lower bound under `allowed`). */
  readonly work: number;
  /** Metres from where the robot stands to the segment's first place (the nearest of them). */
  readonly fromHome: number;
  /** Per action, its seconds by place (answers) and the fewest over the allowed places. */
  readonly times: ActionTimes;
}

/** A segment as the search sees it: its robots (options), shared by all variants where it occurs alike. */
interface SegmentPlan {
  readonly options: readonly Option[];
  /** Refusals at its known places, by robot: those robots are no option. */
  readonly refused: readonly { readonly robot: string; readonly reasons: readonly string[] }[];
  readonly vars: readonly LocationVariable[];
  /** Places of its first and last actions under the start domains (for travel bounds). */
  readonly first: Place;
  readonly last: Place;
  /** Options sorted per context: by the least travel from an earlier segment, then by the robots bound while waiting. */
  readonly looks: Map<number, Map<string, { readonly order: readonly Option[]; readonly min: number }>>;
}

export interface VariantPlan {
  readonly variant: ExecutionVariant;
  /** Per segment, the open variables no later segment uses (decided there). */
  readonly closing: readonly (readonly LocationVariable[])[];
  readonly start: LocationDomains;
  readonly segments: readonly SegmentPlan[];
  /** Per segment, its options sorted cheapest-looking first, and the cheapest look. */
  readonly order: readonly (readonly Option[])[];
  /** The cheapest any robot can do segments j.. for (sum of per-segment lower bounds). */
  readonly minRest: Float64Array;
  readonly lowerBound: number;
}

const EPS = 1e-9;

/**
 * Exact search for the cheapest feasible assignment (thesis §6.3).
 *
 * Branch-and-bound first prices every variant from below — per segment, the cheapest robot's work
 * with the least travel any robot could need to reach it — and visits variants cheapest bound
 * first, so it stops at the first variant whose bound is above the best found. Within a variant it
 * assigns robots to segments depth first, cheapest-looking first, and cuts a subtree when the
 * bound of what is assigned plus the cheapest rest is above the best. Every term of the exact
 * cost only grows as segments are added, places become known and waits appear, so the bounds are
 * admissible, and the cuts are strict, so the result equals exhaustive enumeration, ties included
 * (both keep the K best under one total order: cost, then variant, robots and binding). Robots
 * that are interchangeable (same skills, place, durations, queue, cost and answers) are tried in
 * one order only — the first unused of them stands for all — which keeps the lexicographically
 * smallest of every set of equivalent assignments, the one the total order prefers.
 *
 * The robots' answers are in an {@link AnswerBook}: the model oracle answers as the search looks;
 * any other oracle is asked everything the search may look at first, in one batch. A robot that
 * refuses an action at a place removes the place from what the open variable may take, for that
 * robot. Durations in the robots' answers are the actions' durations.
 */
export async function searchAssignments(
  input: SearchInput,
  method: SearchMethod = 'branch-and-bound',
): Promise<SearchResult> {
  const { fleet, config } = input;
  const bounded = method === 'branch-and-bound';
  const keep = config.runnersUp + 1;
  const floor = floorOf(input.kb);
  const book = input.answers ?? new AnswerBook(input.oracle);
  const memo = (input.memo ?? new SearchMemo()).forFleet(fleet);
  const stats: SearchStats = {
    variants: 0,
    variantsPruned: 0,
    variantsUnsatisfiable: 0,
    nodesExplored: 0,
    nodesPruned: 0,
    symmetricSkipped: 0,
    candidatesEvaluated: 0,
    runnersUpPriced: 0,
    infeasible: 0,
    feasibilityQueries: 0,
    robotsDropped: 0,
    searchSpace: 0,
    truncated: false,
  };
  const ranked: Candidate[] = [];
  const infeasible: InfeasibleCandidate[] = [];
  const best = () => (ranked.length ? ranked[0]!.cost : Infinity);
  const variantList = Array.isArray(input.variants)
    ? (input.variants as readonly ExecutionVariant[])
    : [...input.variants];
  const times = answerTimes(book);
  const prepared = await preparedOnce(memo, variantList, fleetKey(fleet, config), book, () =>
    prepare(variantList, fleet, config, book, memo, floor, input.trace),
  );
  input.trace?.('prepared');
  const { plans, classes } = prepared;
  for (const k of ['variants', 'variantsUnsatisfiable', 'robotsDropped', 'searchSpace'] as const)
    stats[k] = prepared.stats[k];
  stats.truncated = prepared.stats.truncated;
  stats.infeasible = prepared.refusals.count;
  infeasible.push(...prepared.refusals.listed);
  stats.feasibilityQueries = book.asked;

  // The worker's part of a variant (their steps' time × weight) is the same for every assignment of
  // it: it adds to every bound of the variant exactly as to the cost, so the bounds stay admissible.
  const workerOf = new Map<VariantPlan, number>();
  for (const vp of plans)
    workerOf.set(vp, asksTheWorker(vp.variant) ? workerCost(input.kb, config, vp.variant.visits).total : 0);
  const boundOf = (vp: VariantPlan) => vp.lowerBound + workerOf.get(vp)!;

  // ── 4. the search: cheapest bound first; the first bound above the best ends it ──
  /**
   * Depth-first over the segments of one variant. Without `fixed`: the search for the optimum,
   * cut by the bound against the best and with symmetry broken (branch-and-bound) or neither
   * (exhaustive). With `fixed` (runners-up): `fixed[j] ≥ 0` allows only that robot for segment
   * j, and the bound cuts against the last of the K kept.
   */
  const searchVariant = (vp: VariantPlan, prune: boolean, fixed?: Int32Array): void => {
    const { variant } = vp;
    const excluded = variant.constraints.excluded;
    const segs = variant.segments;
    const n = segs.length;
    const worker = workerOf.get(vp)!;
    const limit = fixed ? () => (ranked.length >= keep ? ranked[keep - 1]!.cost : Infinity) : best;
    const chosen = new Int32Array(n);
    const picked: Option[] = new Array(n);
    // At a leaf every action's seconds come from the option chosen for its segment.
    const leafTimes: ActionTimes = { seconds: (r, a, at, k) => picked[a.segment]!.times.seconds(r, a, at, k) };
    const bound = new CostBound(fleet, actionsOf(variant), orderOf(variant), times, floor, config.actionOverheadS);
    const consider = (domains: LocationDomains) => {
      const robots = Array.from(chosen, (i) => fleet[i]!);
      for (const binding of bindings(domains, excluded)) {
        if (fixed) stats.runnersUpPriced++;
        else stats.candidatesEvaluated++;
        const location = (t: string) => (isLocationVariable(t) ? binding.get(t)! : t);
        const c = assignmentCost(actionsOf(variant), orderOf(variant), robots, location, leafTimes, floor, config);
        const candidate: Candidate = {
          variant,
          assignment: robots.map((r) => r.id),
          binding,
          cost: c.total + worker,
          perRobot: c.perRobot,
          worker,
          start: c.start,
          end: c.end,
        };
        if (ranked.length >= keep && compare(candidate, ranked[keep - 1]!) >= 0) continue;
        insertSorted(ranked, candidate);
        if (ranked.length > keep) ranked.length = keep;
      }
    };
    // Robot o takes segment j under `domains`; a variable used for the last time here is decided
    // here, one place at a time, so that the bound sees each place (an open `move to $Q` at the
    // end of a task is 40 candidates at the leaf otherwise).
    const take = (j: number, o: Option, domains: LocationDomains, open: number): void => {
      const closing = vp.closing[j]!;
      for (; open < closing.length; open++) {
        const v = closing[open]!;
        const d = domains.get(v)!;
        if (d.size <= 1) continue;
        const ex = excluded.get(v);
        for (const l of [...d].sort()) {
          if (ex?.has(l)) continue;
          take(j, o, new Map(domains).set(v, new Set([l])), open + 1);
          if (stats.truncated) return;
        }
        return;
      }
      if (stats.nodesExplored >= config.maxNodes) {
        stats.truncated = true;
        return;
      }
      if (!fixed) stats.nodesExplored++;
      bound.push(o.i, j, (t) => (isLocationVariable(t) ? placeIn(domains, t) : t), o.times);
      if ((prune || fixed) && bound.total() + vp.minRest[j + 1]! + worker - EPS > limit()) {
        if (!fixed) stats.nodesPruned++;
        bound.pop();
        return;
      }
      chosen[j] = o.i;
      picked[j] = o;
      dfs(j + 1, domains);
      bound.pop();
    };
    const dfs = (j: number, domains: LocationDomains): void => {
      if (j === n) {
        consider(domains);
        return;
      }
      const p = vp.segments[j]!;
      for (const o of vp.order[j]!) {
        if (fixed && fixed[j]! >= 0 && o.i !== fixed[j]) continue;
        if (stats.truncated) return;
        if (prune && bound.uses(o.i) === 0 && classes.blockedBy(o.i, bound)) {
          stats.symmetricSkipped++;
          continue;
        }
        const next = narrow(domains, o, p.vars);
        if (next === 'skills') continue;
        if (next === 'refused') {
          if (!fixed) {
            stats.infeasible++;
            // Described while the list has room (a search meets thousands).
            if (infeasible.length < config.maxInfeasibleListed)
              infeasible.push({
                variant: variant.index,
                assignment: [...Array.from(chosen.subarray(0, j), (i) => fleet[i]!.id), fleet[o.i]!.id],
                binding: singletons(domains),
                cost: bound.total() + vp.minRest[j]! + worker,
                reasons: refusalsAt(segs[j]!, fleet[o.i]!.id, domains, o, book),
              });
          }
          continue;
        }
        if (emptiedByExclusion(next, excluded)) continue;
        take(j, o, next, 0);
      }
    };
    dfs(0, vp.start);
  };
  const asksWorker = plans.some((vp) => workerOf.get(vp)! > 0);
  const visit = !bounded
    ? plans
    : asksWorker
      ? [...prepared.byBound].sort((a, b) => boundOf(a) - boundOf(b) || a.variant.index - b.variant.index)
      : prepared.byBound;
  for (let vi = 0; vi < visit.length && !stats.truncated; vi++) {
    const vp = visit[vi]!;
    if (bounded && boundOf(vp) - EPS > best()) {
      stats.variantsPruned += visit.length - vi;
      break;
    }
    searchVariant(vp, bounded);
  }
  input.trace?.('searched');
  // Runners-up: exhaustive search met them all; branch-and-bound prices the plan with one
  // segment's robot exchanged for each other robot that could serve it (what a planner asks:
  // "why not the MiR for the transport?"), besides the candidates it met on its way.
  const winner = ranked[0];
  if (bounded && winner && !stats.truncated) {
    const vp = plans.find((p) => p.variant === winner.variant)!;
    const ids = new Map(fleet.map((r, i) => [r.id, i] as const));
    const own = Int32Array.from(winner.assignment, (id) => ids.get(id)!);
    for (let j = 0; j < own.length; j++) {
      for (const o of vp.order[j]!) {
        if (o.i === own[j] || classes.twins(o.i, own[j]!)) continue;
        const fixed = Int32Array.from(own);
        fixed[j] = o.i;
        searchVariant(vp, false, fixed);
      }
    }
    // When the plan asks the worker, the planner wants to see the best way without them (and the
    // other way round): the cheapest variants of the other kind, in bound order, while a variant
    // could still enter the K kept.
    const asks = (v: VariantPlan) => workerOf.get(v)! > 0;
    const kept = () => (ranked.length >= keep ? ranked[keep - 1]!.cost : Infinity);
    if (asksWorker) {
      const otherKind = (c: Candidate) => c.variant.visits.some((x) => x.workerStep) !== asks(vp);
      const bestOther = () => ranked.find(otherKind)?.cost ?? Infinity;
      for (const other of visit) {
        if (asks(other) === asks(vp) || ranked.some((c) => c.variant === other.variant)) continue;
        if (boundOf(other) - EPS > Math.min(kept(), bestOther())) break;
        searchVariant(other, false, new Int32Array(other.segments.length).fill(-1));
      }
    }
  }
  input.trace?.('ranked');
  return { ranked, infeasible, stats };
}

/** Phases 1–3 of the search, the part that depends only on variants, fleet, config and the answers. */
interface Prepared {
  readonly plans: readonly VariantPlan[];
  /** The same, cheapest lower bound first (branch-and-bound's order). */
  readonly byBound: readonly VariantPlan[];
  readonly classes: Classes;
  readonly refusals: { readonly count: number; readonly listed: readonly InfeasibleCandidate[] };
  readonly stats: Pick<
    SearchStats,
    'variants' | 'variantsUnsatisfiable' | 'robotsDropped' | 'searchSpace' | 'truncated'
  >;
}

/**
 * The preparations of a fleet's memo, kept here and not in the memo: only the search knows what a
 * preparation is. Dropped with the memo (it is the key).
 */
const preparations = new WeakMap<
  FleetMemo,
  WeakMap<readonly ExecutionVariant[], { key: string; answers: AnswersThen; result: Prepared }>
>();

/**
 * The search's preparation of these variants (options, bounds, refusals), reused while the
 * fleet's costs, places, queues and durations and the config are as they were (`key`) and every
 * robot answers each question it rested on as it did; otherwise prepared anew.
 */
async function preparedOnce(
  memo: FleetMemo,
  variants: readonly ExecutionVariant[],
  key: string,
  book: AnswerBook,
  prepare: () => Promise<Prepared>,
): Promise<Prepared> {
  let byVariants = preparations.get(memo);
  if (!byVariants) {
    byVariants = new WeakMap();
    preparations.set(memo, byVariants);
  }
  const then = byVariants.get(variants);
  if (then && then.key === key && (await book.confirms(then.answers))) return then.result;
  const result = await prepare();
  byVariants.set(variants, { key, answers: book.snapshot(), result });
  return result;
}

async function prepare(
  input: readonly ExecutionVariant[],
  fleet: readonly FleetRobot[],
  config: PlannerConfig,
  book: AnswerBook,
  memo: FleetMemo,
  floor: Floor,
  trace?: (phase: string) => void,
): Promise<Prepared> {
  const stats = { variants: 0, variantsUnsatisfiable: 0, robotsDropped: 0, searchSpace: 0, truncated: false };
  const refusals = { count: 0, listed: [] as InfeasibleCandidate[] };
  const refuse = (entry: () => InfeasibleCandidate) => {
    refusals.count++;
    if (refusals.listed.length < config.maxInfeasibleListed) refusals.listed.push(entry());
  };
  // ── 1. variants, their start domains and the robots that have the skills (no answers needed) ──
  const variants: { variant: ExecutionVariant; start: LocationDomains; skill: readonly (readonly SkillOption[])[] }[] =
    [];
  for (const variant of input) {
    if (stats.variants >= config.maxVariants) {
      stats.truncated = true;
      break;
    }
    stats.variants++;
    stats.robotsDropped += fleet.length - memo.usefulCount(variant);
    const start = memo.startDomains(variant);
    if (!start) {
      stats.variantsUnsatisfiable++;
      continue;
    }
    variants.push({ variant, start, skill: memo.variantSkills(variant, start) });
  }

  // ── 2. the answers: asked up front from an oracle that cannot answer at once ──
  if (book.needsPrefetch) {
    // Equal segments ask equal questions: once per distinct segment.
    const questions: Question[] = [];
    const asked = new Set<string>();
    for (const v of variants) {
      const keys = memo.variantKeys(v.variant, v.start);
      v.variant.segments.forEach((s, j) => {
        if (asked.has(keys[j]!)) return;
        asked.add(keys[j]!);
        for (const o of v.skill[j]!)
          for (const a of s.actions)
            for (const location of placesOf(a.location, o.skill))
              questions.push({ robot: fleet[o.i]!.id, action: a, location });
      });
    }
    trace?.('asked');
    const answering = book.prefetch(questions);
    // The questions are on their way (one round trip over MQTT): meanwhile, what the bounds need
    // that no answer changes — each variant's execution order and chains, which nearly every
    // variant needs (boundWhileWaiting) — instead of after the answers are in.
    for (const v of variants) chainsOf(v.variant);
    await answering;
    trace?.('answered');
  }
  const times = answerTimes(book);
  const classes = interchangeable(fleet, book, variants);

  // ── 3. per variant: feasible options per segment, travel bounds, the variant's lower bound ──
  const segmentPlans = new Map<string, SegmentPlan>();
  const plans: VariantPlan[] = [];
  for (const v of variants) {
    const keys = memo.variantKeys(v.variant, v.start);
    const segments = v.variant.segments.map((s, j) => {
      const key = keys[j]!;
      let p = segmentPlans.get(key);
      if (!p) {
        p = segmentPlan(s, v.skill[j]!, v.start, fleet, book, times, floor, config);
        segmentPlans.set(key, p);
      }
      return p;
    });
    segments.forEach((p, j) => {
      for (const r of p.refused)
        refuse(() => ({
          variant: v.variant.index,
          assignment: [...new Array<string>(j).fill('·'), r.robot],
          binding: new Map(),
          cost: NaN,
          reasons: r.reasons,
        }));
    });
    // Robots that alone can serve two segments are bound to the task from the first to the last
    // of them: along a strict chain (nothing in between runs beside it), every other segment in
    // between costs, besides its own robot, the bound robot's time waiting for it.
    const waiting = boundWhileWaiting(v.variant, segments);
    const order: (readonly Option[])[] = [];
    const minWork: number[] = [];
    const fromEarlier = memo.fromEarlier(v.variant, () => travelFromEarlier(segments, floor));
    for (let j = 0; j < segments.length; j++) {
      const p = segments[j]!;
      // Variants that share the segment mostly share its context too: sorted once per context.
      const metres = fromEarlier[j]!;
      let byMetres = p.looks.get(metres);
      if (!byMetres) {
        byMetres = new Map();
        p.looks.set(metres, byMetres);
      }
      const key = waiting[j]?.join(',') ?? '';
      let look = byMetres.get(key);
      if (!look) {
        const looks = p.options.map((o) => {
          const r = fleet[o.i]!;
          const travel = r.mobile ? Math.min(o.fromHome, metres) : 0;
          const others = waiting[j]
            ? waiting[j]!.reduce((sum, w) => (w === o.i ? sum : sum + fleet[w]!.staticCost), 0)
            : 0;
          return { o, g: (r.staticCost + others) * (o.work + travel * r.secondsPerMetre) };
        });
        looks.sort((a, b) => a.g - b.g || a.o.i - b.o.i);
        look = { order: looks.map((x) => x.o), min: looks.length ? looks[0]!.g : Infinity };
        byMetres.set(key, look);
      }
      order.push(look.order);
      minWork.push(look.min);
    }
    stats.searchSpace += order.reduce((n, list) => n * list.length, 1);
    const minRest = new Float64Array(segments.length + 1);
    for (let k = segments.length - 1; k >= 0; k--) minRest[k] = minRest[k + 1]! + minWork[k]!;
    if (!Number.isFinite(minRest[0]!)) {
      stats.variantsUnsatisfiable++;
      continue;
    }
    const lastUse = new Map<LocationVariable, number>();
    segments.forEach((p, j) => {
      p.vars.forEach((x) => {
        lastUse.set(x, j);
      });
    });
    const closing = segments.map((p, j) => p.vars.filter((x) => lastUse.get(x) === j));
    plans.push({ variant: v.variant, start: v.start, segments, order, minRest, lowerBound: minRest[0]!, closing });
  }
  const byBound = [...plans].sort((a, b) => a.lowerBound - b.lowerBound || a.variant.index - b.variant.index);
  return { plans, byBound, classes, refusals, stats };
}

/**
 * Per segment, the least travel to its first action from where an earlier segment of the variant
 * ends (a robot may serve both): geometry of the variant alone.
 */
function travelFromEarlier(segments: readonly SegmentPlan[], floor: Floor): Float64Array {
  const out = new Float64Array(segments.length);
  for (let j = 0; j < segments.length; j++) {
    let m = Infinity;
    for (let k = 0; k < j; k++) m = Math.min(m, floor.fewestMetres(segments[k]!.last, segments[j]!.first));
    out[j] = m;
  }
  return out;
}

/** What the preparation depends on besides variants and answers: the fleet's costs, places, queues, durations, and the config. */
function fleetKey(fleet: readonly FleetRobot[], config: PlannerConfig): string {
  let k = JSON.stringify(config);
  for (const r of fleet)
    k += `\n${r.id}|${r.staticCost}|${r.location}|${r.queuedS}|${r.secondsPerMetre}|${JSON.stringify(r.durations)}`;
  return k;
}

/** Candidate order: cost, then variant, then robots, then binding — deterministic ties. */
export function compare(
  a: Pick<Candidate, 'cost' | 'variant' | 'assignment' | 'binding'>,
  b: Pick<Candidate, 'cost' | 'variant' | 'assignment' | 'binding'>,
): number {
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
  return [...b]
    .sort(([x], [y]) => (x < y ? -1 : 1))
    .map(([k, v]) => `${k}=${v}`)
    .join(';');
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
  // Asking the worker or not makes a different plan even with the same robots.
  const asks = c.variant.visits
    .filter((v) => v.workerStep)
    .map((v) => v.key)
    .join(',');
  return `${[...new Set(c.assignment)].sort().join(',')}|${bindingKey(c.binding)}|${asks}`;
}

const askers = new WeakMap<ExecutionVariant, boolean>();
/** Whether the variant's path has a worker step (kept per variant: every plan of the call asks it). */
export function asksTheWorker(v: ExecutionVariant): boolean {
  let a = askers.get(v);
  if (a === undefined) {
    a = v.visits.some((x) => x.workerStep);
    askers.set(v, a);
  }
  return a;
}

const segmentActions = new WeakMap<ExecutionVariant, readonly (readonly PlannedAction[])[]>();
function actionsOf(v: ExecutionVariant): readonly (readonly PlannedAction[])[] {
  let a = segmentActions.get(v);
  if (!a) {
    a = v.segments.map((s) => s.actions);
    segmentActions.set(v, a);
  }
  return a;
}

const orders = new WeakMap<ExecutionVariant, ExecutionOrder>();
/** The variant's execution order (assignment-independent, so computed once per variant). */
export function orderOf(v: ExecutionVariant): ExecutionOrder {
  let o = orders.get(v);
  if (!o) {
    // `actions` is the segments' actions in segment order (simulation flattens them once).
    o = executionOrder(v.actions);
    orders.set(v, o);
  }
  return o;
}

/** Every choice of one location per open variable, in sorted order, respecting exclusions. */
function* bindings(
  domains: LocationDomains,
  excluded: ReadonlyMap<LocationVariable, ReadonlySet<string>>,
): Generator<Map<LocationVariable, string>> {
  const vars = [...domains.keys()].sort();
  const choices = vars.map((v) => [...domains.get(v)!].filter((l) => !excluded.get(v)?.has(l)).sort());
  if (choices.some((c) => c.length === 0)) return;
  const idx = new Array<number>(vars.length).fill(0);
  for (;;) {
    yield new Map(vars.map((v, i) => [v, choices[i]![idx[i]!]!] as const));
    let k = vars.length - 1;
    while (k >= 0 && ++idx[k]! === choices[k]!.length) idx[k--] = 0;
    if (k < 0) return;
  }
}

/** The robot's option narrows the domains of the segment's variables: why not, if it empties one. */
function narrow(
  domains: LocationDomains,
  o: Option,
  vars: readonly LocationVariable[],
): LocationDomains | 'skills' | 'refused' {
  let out: Map<LocationVariable, ReadonlySet<LocationId>> | undefined;
  for (const v of vars) {
    const d = domains.get(v)!;
    const allowed = o.allowed.get(v)!;
    if (d === allowed) continue;
    if (!meets(d, allowed)) return meets(d, o.skill.get(v)!) ? 'refused' : 'skills';
    const next = intersect(d, allowed);
    if (next.size !== d.size) {
      out ??= new Map(domains);
      out.set(v, next);
    }
  }
  return out ?? domains;
}

function emptiedByExclusion(
  domains: LocationDomains,
  excluded: ReadonlyMap<LocationVariable, ReadonlySet<string>>,
): boolean {
  if (excluded.size === 0) return false;
  for (const [v, d] of domains) {
    const ex = excluded.get(v);
    if (ex && everyIn(d, ex)) return true;
  }
  return false;
}

function everyIn<T>(d: ReadonlySet<T>, ex: ReadonlySet<T>): boolean {
  for (const l of d) if (!ex.has(l)) return false;
  return true;
}

/** A variable's place: the location once its domain has narrowed to one, else the set it may take. */
function placeIn(domains: LocationDomains, v: string): Place {
  const d = domains.get(v as LocationVariable);
  if (!d) return undefined;
  return d.size === 1 ? d.values().next().value : d;
}

function singletons(domains: LocationDomains): Map<LocationVariable, string> {
  return new Map([...domains].filter(([, d]) => d.size === 1).map(([v, d]) => [v, [...d][0]!] as const));
}

function placesOf(term: string, domains: LocationDomains): Iterable<string> {
  return isLocationVariable(term) ? (domains.get(term) ?? []) : [term];
}

/** Whether two sets have an element in common. */
function meets<T>(a: ReadonlySet<T>, b: ReadonlySet<T>): boolean {
  if (a.size > b.size) [a, b] = [b, a];
  for (const x of a) if (b.has(x)) return true;
  return false;
}

function intersect<T>(a: ReadonlySet<T>, b: ReadonlySet<T>): ReadonlySet<T> {
  if (a.size > b.size) [a, b] = [b, a];
  let all = true;
  for (const x of a) if (!b.has(x)) all = false;
  if (all) return a;
  const out = new Set<T>();
  for (const x of a) if (b.has(x)) out.add(x);
  return out;
}

/** Durations from the answers (the robot's own estimate), the model's where a robot gave none. */
function answerTimes(book: AnswerBook): ActionTimes {
  const one = (r: FleetRobot, a: PlannedAction, at: string) =>
    book.get(r.id, a, at)?.durationS ?? actionSeconds(r, a.skill);
  return {
    seconds(r, a, at) {
      if (at === undefined) return 0;
      if (typeof at === 'string') return one(r, a, at);
      let min = Infinity;
      for (const l of at) min = Math.min(min, one(r, a, l));
      return min === Infinity ? 0 : min;
    },
  };
}

/**
 * What one segment offers: per robot with the skills, whether it refuses an action at a known
 * place (then it is no option), where it can do the actions on each open variable, and a lower
 * bound of its work there.
 */
function segmentPlan(
  s: RobotSegment,
  skill: readonly SkillOption[],
  start: LocationDomains,
  fleet: readonly FleetRobot[],
  book: AnswerBook,
  times: ActionTimes,
  floor: Floor,
  config: PlannerConfig,
): SegmentPlan {
  const vars = [...new Set(s.actions.map((a) => a.location).filter(isLocationVariable))];
  const options: Option[] = [];
  const refused: { robot: string; reasons: string[] }[] = [];
  for (const so of skill) {
    const r = fleet[so.i]!;
    const reasons: string[] = [];
    const allowed = new Map<LocationVariable, ReadonlySet<LocationId>>(start);
    for (const v of vars) allowed.set(v, so.skill.get(v)!);
    // Per action: seconds by place, and the fewest over the places it may still take.
    const byAction: { at: Map<string, number>; fewest: number }[] = [];
    for (const a of s.actions) {
      const at = new Map<string, number>();
      for (const l of placesOf(a.location, allowed)) {
        const answer = book.get(r.id, a, l);
        if (answer?.feasible) at.set(l, answer.durationS ?? actionSeconds(r, a.skill));
        else if (!isLocationVariable(a.location)) reasons.push(AnswerBook.reason(r.id, a, l, answer));
      }
      if (isLocationVariable(a.location)) {
        const d = allowed.get(a.location)!;
        const ok = new Set([...d].filter((l) => at.has(l)));
        if (ok.size !== d.size) allowed.set(a.location, ok as ReadonlySet<LocationId>);
      }
      let fewest = Infinity;
      for (const x of at.values()) fewest = Math.min(fewest, x);
      byAction.push({ at, fewest: fewest === Infinity ? 0 : fewest });
    }
    // Refused at a known place, or at every place an open variable may take: no option.
    for (const v of vars) {
      if (allowed.get(v)!.size > 0) continue;
      s.actions.forEach((a, k) => {
        if (a.location === v)
          for (const l of so.skill.get(v)!)
            if (!byAction[k]!.at.has(l)) reasons.push(AnswerBook.reason(r.id, a, l, book.get(r.id, a, l)));
      });
    }
    if (reasons.length) {
      refused.push({ robot: r.id, reasons: [...new Set(reasons)] });
      continue;
    }
    // A later action may have narrowed a variable an earlier one had more places for.
    for (let k = 0; k < s.actions.length; k++) {
      const a = s.actions[k]!;
      if (!isLocationVariable(a.location)) continue;
      const t = byAction[k]!;
      let fewest = Infinity;
      for (const l of allowed.get(a.location)!) fewest = Math.min(fewest, t.at.get(l) ?? Infinity);
      t.fewest = fewest === Infinity ? 0 : fewest;
    }
    // Content-equal segments of other variants share this plan: their actions are found by index.
    const own: ActionTimes = {
      seconds(robot, a, at, k) {
        const t = byAction[k]!;
        if (typeof at === 'string') return t.at.get(at) ?? times.seconds(robot, a, at, k);
        return t.fewest;
      },
    };
    const place = (term: string): Place => (isLocationVariable(term) ? placeIn(allowed, term) : term);
    const work = walkSegment(r, s.actions, undefined, place, own, floor, config.actionOverheadS).seconds;
    options.push({
      i: so.i,
      skill: so.skill,
      allowed,
      work,
      fromHome: floor.fewestMetres(r.location, s.actions.length ? place(s.actions[0]!.location) : undefined),
      times: own,
    });
  }
  const startPlace = (term: string): Place => (isLocationVariable(term) ? placeIn(start, term) : term);
  return {
    options,
    refused,
    vars,
    first: s.actions.length ? startPlace(s.actions[0]!.location) : undefined,
    last: s.actions.length ? startPlace(s.actions[s.actions.length - 1]!.location) : undefined,
    looks: new Map(),
  };
}

function refusalsAt(s: RobotSegment, robot: string, domains: LocationDomains, o: Option, book: AnswerBook): string[] {
  const out: string[] = [];
  for (const a of s.actions) {
    if (!isLocationVariable(a.location)) continue;
    for (const l of intersect(domains.get(a.location)!, o.skill.get(a.location)!)) {
      const answer = book.get(robot, a, l);
      if (!answer?.feasible) out.push(AnswerBook.reason(robot, a, l, answer));
    }
  }
  return [...new Set(out)];
}

/**
 * Per segment, the robots bound to the task while it runs without doing it: a robot that is the
 * only option of two segments serves both and is bound in between. Counted only where the
 * actions from its first to its last segment form one chain in execution order (each waits for
 * the one before), so that nothing runs beside them and the bound robot can do nothing else then.
 */
function boundWhileWaiting(v: ExecutionVariant, segments: readonly SegmentPlan[]): (number[] | undefined)[] {
  const out: (number[] | undefined)[] = [];
  let forced: Map<number, number[]> | undefined;
  let twice = false;
  for (let j = 0; j < segments.length; j++) {
    const p = segments[j]!;
    if (p.options.length !== 1) continue;
    forced ??= new Map();
    const js = forced.get(p.options[0]!.i);
    if (js) {
      js.push(j);
      twice = true;
    } else forced.set(p.options[0]!.i, [j]);
  }
  if (!forced || !twice) return out;
  const { chainFrom, span } = chainsOf(v);
  for (const [robot, js] of forced) {
    for (let x = 1; x < js.length; x++) {
      // Between two of its segments that follow each other: its last action of the one, its first of the other.
      const from = span[js[x - 1]!]!.hi;
      const to = span[js[x]!]!.lo;
      if (to <= from || chainFrom[to]! > from) continue;
      for (let k = 0; k < segments.length; k++)
        if (span[k]!.lo > from && span[k]!.hi < to) {
          out[k] ??= [];
          out[k]!.push(robot);
        }
    }
  }
  return out;
}

const chains = new WeakMap<
  ExecutionVariant,
  { chainFrom: readonly number[]; span: readonly { lo: number; hi: number }[] }
>();
/**
 * Where a variant's actions form chains in execution order (chainFrom[p]: the first position of
 * the chain that ends at position p), and each segment's first and last position.
 */
function chainsOf(v: ExecutionVariant): {
  chainFrom: readonly number[];
  span: readonly { lo: number; hi: number }[];
} {
  let c = chains.get(v);
  if (c) return c;
  const { order, waitsFor } = orderOf(v);
  // Plain arrays: a variant's few dozen actions, for hundreds of variants per plan (typed arrays
  // cost more to allocate than they save here).
  const position: number[] = new Array(order.length);
  order.forEach((a, p) => {
    position[a] = p;
  });
  const chainFrom: number[] = new Array(order.length).fill(0);
  for (let p = 1; p < order.length; p++)
    chainFrom[p] = waitsFor[order[p]!]!.includes(order[p - 1]!) ? chainFrom[p - 1]! : p;
  let n = 0;
  const span = v.segments.map((seg) => {
    let lo = Infinity;
    let hi = -Infinity;
    for (let a = 0; a < seg.actions.length; a++) {
      lo = Math.min(lo, position[n + a]!);
      hi = Math.max(hi, position[n + a]!);
    }
    n += seg.actions.length;
    return { lo, hi };
  });
  c = { chainFrom, span };
  chains.set(v, c);
  return c;
}

/** Classes of interchangeable robots: for each robot, the robots of its class with a smaller index. */
export interface Classes {
  /** Whether robot i (unused) must wait for a smaller, equally unused twin to be tried instead. */
  blockedBy(i: number, bound: CostBound): boolean;
  twins(a: number, b: number): boolean;
}

function interchangeable(
  fleet: readonly FleetRobot[],
  book: AnswerBook,
  variants: readonly {
    variant: ExecutionVariant;
    skill: readonly (readonly SkillOption[])[];
    start: LocationDomains;
  }[],
): Classes {
  const groups = new Map<string, number[]>();
  fleet.forEach((r, i) => {
    const skills = [...r.robot.skillset.values()]
      .map((s) => `${s.capability}:${[...s.locations].sort().join(',')}`)
      .sort()
      .join(';');
    // Concepts too: a robot node's `robots` tells robots apart by concept.
    const key = `${skills}|${r.location}|${r.mobile}|${r.secondsPerMetre}|${r.queuedS}|${r.staticCost}|${JSON.stringify(Object.entries(r.durations).sort())}|${[...r.concepts].sort().join(',')}`;
    const g = groups.get(key);
    if (g) g.push(i);
    else groups.set(key, [i]);
  });
  // Without the oracle's word, twins must have given the same answers to every question asked.
  const sameAnswers = (a: number, b: number): boolean => {
    if (!book.needsPrefetch) return false;
    for (const v of variants) {
      for (let j = 0; j < v.variant.segments.length; j++) {
        if (!v.skill[j]!.some((o) => o.i === a)) continue;
        const so = v.skill[j]!.find((o) => o.i === a)!;
        for (const act of v.variant.segments[j]!.actions) {
          for (const l of placesOf(act.location, so.skill)) {
            const x = book.get(fleet[a]!.id, act, l);
            const y = book.get(fleet[b]!.id, act, l);
            if (x?.feasible !== y?.feasible || x?.durationS !== y?.durationS) return false;
          }
        }
      }
    }
    return true;
  };
  const twins: (number[] | undefined)[] = new Array(fleet.length);
  const classOf = new Int32Array(fleet.length).fill(-1);
  for (const members of groups.values()) {
    // Split the group into classes of robots alike in their answers.
    const classes: number[][] = [];
    for (const i of members) {
      const c = classes.find((k) =>
        book.interchangeable ? book.interchangeable(fleet[k[0]!]!.id, fleet[i]!.id) : sameAnswers(k[0]!, i),
      );
      if (c) c.push(i);
      else classes.push([i]);
    }
    for (const c of classes) {
      for (const i of c) {
        if (c.length > 1) twins[i] = c.filter((k) => k < i);
        classOf[i] = c[0]!;
      }
    }
  }
  return {
    blockedBy(i, bound) {
      const smaller = twins[i];
      if (!smaller) return false;
      for (const k of smaller) if (bound.uses(k) === 0) return true;
      return false;
    },
    twins: (a, b) => classOf[a]! >= 0 && classOf[a] === classOf[b],
  };
}
