import { isLocationVariable, type LocationId, type LocationVariable } from '../ids.ts';
import type { KnowledgeBase } from '../kb/knowledgeBase.ts';
import type { PropertyValue } from '../kb/values.ts';
import { robotRequirementDomains } from '../matching.ts';
import { formatRobotRequirement } from '../requirements.ts';
import type { ArgumentIssue } from '../task/argumentIssue.ts';
import { initializeTask, type TaskCall } from '../task/initialize.ts';
import type { TaskLibrary } from '../task/library.ts';
import {
  simulateVariants,
  type ExecutionVariant,
  type SimulationOptions,
  type SimulationProblem,
} from '../task/simulate.ts';
import { AnswerBook } from './answers.ts';
import { DEFAULT_PLANNER_CONFIG, workerLocation, type PlannerConfig } from './config.ts';
import {
  actionSeconds,
  assignmentCost,
  buildFleet,
  workerCost,
  type ActionTimes,
  type CostBreakdown,
  type FleetRobot,
} from './cost.ts';
import type { FeasibilityOracle } from './feasibility.ts';
import { floorOf } from './floor.ts';
import {
  asksTheWorker,
  orderOf,
  searchAssignments,
  type Candidate,
  type InfeasibleCandidate,
  type SearchMethod,
  type SearchStats,
} from './search.ts';
import { SearchMemo } from './searchMemo.ts';
import { SimulationCache } from './cache.ts';
import { explainUnmatched, type UnmatchedRequirement } from './unmatched.ts';

/** One robot action of the plan, with its robot and estimated times (seconds from now). */
export interface PlanStep {
  readonly key: string;
  readonly task: string;
  readonly node: string;
  readonly skill: string;
  readonly robot: string;
  readonly location: string;
  readonly inputs: Readonly<Record<string, PropertyValue>>;
  readonly dependsOn: readonly string[];
  readonly segment: number;
  readonly parallelGroup?: string;
  readonly startS: number;
  readonly endS: number;
  readonly retry?: number;
  readonly timeout?: number;
}

/** A step the plan asks of the worker (an interaction node that waits for them), with its time and cost. */
export interface PlanWorkerStep {
  readonly key: string;
  readonly task: string;
  readonly node: string;
  /** What the worker is asked, per language. */
  readonly text: Readonly<Record<string, string>>;
  /** Their time: the step itself plus the walk there and back. */
  readonly seconds: number;
  readonly walkS: number;
  readonly cost: number;
  readonly dependsOn: readonly string[];
  readonly startS: number;
  readonly endS: number;
}

/** The worker as a participant of the plan: where they stand, what the plan asks of them, and why. */
export interface PlanWorker {
  readonly location: string | null;
  /** What a second of their time costs (planner.yaml `worker.weight`). */
  readonly weight: number;
  readonly steps: readonly PlanWorkerStep[];
  readonly seconds: number;
  readonly cost: number;
  /** Why the worker is asked, or why a robot does it instead, when the task has ways with and without them. */
  readonly note?: string;
}

/**
 * A mobile robot driving to where its next action is, as its own entry (a Gantt chart draws it as
 * its own bar). It happens at the start of the step it is for: that step's `startS`…`endS` spans
 * the drive, then the action.
 */
export interface PlanTravel {
  readonly robot: string;
  readonly from: string;
  readonly to: string;
  readonly distanceM: number;
  readonly startS: number;
  readonly endS: number;
  /** Key of the step the robot drives for. */
  readonly beforeStep: string;
}

export interface RunnerUp {
  readonly rank: number;
  readonly cost: number;
  readonly variant: number;
  readonly assignment: readonly string[];
  readonly bindings: Readonly<Record<string, string>>;
  /** Why it lost: how much more it costs. */
  readonly why: string;
}

/** The planner's answer (thesis §6.3, §7.4): who does what, where, when, and why this way. */
export interface Plan {
  readonly task: string;
  readonly args: TaskCall['args'];
  readonly variant: {
    readonly index: number;
    readonly choices: readonly string[];
    readonly assumptions: readonly string[];
  };
  /** Open location variables and the location the assignment gave them (`$location_B` → YuMiCell). */
  readonly bindings: Readonly<Record<string, string>>;
  readonly segments: readonly {
    readonly index: number;
    readonly robot: string;
    readonly requirement: string;
    readonly parallelGroup?: string;
  }[];
  /**
   * The execution graph: the robot actions in order with their dependencies — selectors, turnovers
   * and the other control nodes are gone (§7.4), parallel branches share a `parallelGroup`.
   */
  readonly steps: readonly PlanStep[];
  /** Robots' runtime × robot cost, plus the worker's time × weight (`worker.cost`). */
  /** Every drive of a mobile robot to the place of its next step, in step order. */
  readonly travel: readonly PlanTravel[];
  readonly cost: { readonly total: number; readonly perRobot: readonly CostBreakdown[] };
  readonly worker: PlanWorker;
  readonly estimatedDurationS: number;
  readonly runnersUp: readonly RunnerUp[];
  readonly infeasible: readonly {
    readonly variant: number;
    readonly assignment: readonly string[];
    readonly bindings: Readonly<Record<string, string>>;
    readonly cost: number;
    readonly reasons: readonly string[];
  }[];
  readonly messages: readonly { readonly node: string; readonly text: string }[];
  /** KB writes of computation nodes, applied during execution after the actions they follow. */
  readonly writes: ExecutionVariant['writes'];
  /** Every node of the chosen path in order, each after the actions it waits for (execution reports them live). */
  readonly visits: ExecutionVariant['visits'];
  readonly stats: SearchStats & { readonly method: SearchMethod; readonly simulationProblems: number };
  /**
   * What the plan rests on, so that a plan tried and the plan run can be told apart: which oracle
   * answered the feasibility questions (`model`: the scenario data; `fleet`: the robot services
   * online, over MQTT) and which robots it could choose from, with the work already queued on them.
   */
  readonly basis: {
    readonly oracle: string;
    readonly robots: readonly string[];
    readonly queuedS: Readonly<Record<string, number>>;
  };
}

/** Why no plan could be made, in words for the worker and codes for programs. */
export type PlanIssue =
  | { readonly code: 'invalid_arguments'; readonly message: string; readonly arguments: readonly ArgumentIssue[] }
  | { readonly code: 'simulation_failed'; readonly message: string; readonly problems: readonly SimulationProblem[] }
  | {
      readonly code: 'no_capable_robots';
      readonly message: string;
      readonly stats: SearchStats;
      readonly unmatched?: UnmatchedRequirement;
    }
  | {
      readonly code: 'all_infeasible';
      readonly message: string;
      readonly infeasible: Plan['infeasible'];
      readonly stats: SearchStats;
    };

export interface PlanningContext {
  readonly kb: KnowledgeBase;
  readonly library: TaskLibrary;
  readonly oracle: FeasibilityOracle;
  readonly config?: PlannerConfig;
  /** Seconds of work already queued per robot. */
  readonly queued?: ReadonlyMap<string, number>;
  /** Robots that may be used (e.g. only those connected); default all of the KB. */
  readonly robots?: readonly string[];
  readonly simulation?: SimulationOptions;
  /** What the search keeps across plans (skill analysis of variants); default one shared memo. */
  readonly memo?: SearchMemo;
  /** Simulations kept across plans (exact: see SimulationCache); default one shared cache. */
  readonly cache?: SimulationCache;
  /** Called as each phase ends (`simulated`, then the search's phases), for whoever times them (the core reads no clock). */
  readonly trace?: (phase: string) => void;
}

const SHARED_MEMO = new SearchMemo();
const SHARED_CACHE = new SimulationCache();

/**
 * The whole life cycle up to a plan (thesis Fig. 65): initialize, generate, unfold and simulate,
 * requirements per variant, matching, feasibility, cost, binding of open locations — the
 * cheapest feasible candidate becomes the plan.
 */
export async function planTask(
  ctx: PlanningContext,
  call: TaskCall,
  method: SearchMethod = 'branch-and-bound',
): Promise<{ ok: true; plan: Plan } | { ok: false; issue: PlanIssue }> {
  const config = ctx.config ?? DEFAULT_PLANNER_CONFIG;
  const sim = (ctx.cache ?? SHARED_CACHE).simulate(ctx.library, ctx.kb, call, config.maxVariants, ctx.simulation);
  ctx.trace?.('simulated');
  if (!sim.ok) {
    return {
      ok: false,
      issue: { code: 'invalid_arguments', message: sim.issues.map((i) => i.message).join('; '), arguments: sim.issues },
    };
  }
  const problems = sim.problems;
  const fleet = fleetOf(ctx, config);
  // The robots' answers, a robot node's `robots` honoured whoever answers (AnswerBook).
  const answers = new AnswerBook(ctx.oracle, ctx.kb);
  const result = await searchAssignments(
    {
      kb: ctx.kb,
      variants: sim.variants,
      fleet,
      oracle: ctx.oracle,
      config,
      answers,
      memo: ctx.memo ?? SHARED_MEMO,
      ...(ctx.trace ? { trace: ctx.trace } : {}),
    },
    method,
  );
  if (sim.truncated) result.stats.truncated = true;
  if (result.stats.variants === 0) {
    const first = problems[0];
    return {
      ok: false,
      issue: { code: 'simulation_failed', message: first ? first.message : 'the task has no way to an end', problems },
    };
  }
  const best = result.ranked[0];
  if (!best) {
    if (result.infeasible.length) {
      return {
        ok: false,
        issue: {
          code: 'all_infeasible',
          message: `every way that the robots could take was refused: ${result.infeasible[0]!.reasons[0]}`,
          infeasible: result.infeasible.map(listedInfeasible),
          stats: result.stats,
        },
      };
    }
    // The first variants' segments say which requirement no robot meets.
    const seen = sim.variants.slice(0, 50).map((v) => ({ index: v.index, segments: v.segments }));
    const unmatched = explainUnmatched(
      seen,
      fleet.map((r) => ({ id: r.id, skillset: r.robot.skillset })),
    );
    return {
      ok: false,
      issue: {
        code: 'no_capable_robots',
        message: `no robot or group of robots has the skills at the places this task needs${unmatched ? `: ${unmatched.message}` : ''}`,
        stats: result.stats,
        ...(unmatched ? { unmatched } : {}),
      },
    };
  }
  // The cheapest way that asks the worker (its worker part alone is a lower bound of its cost), so
  // that a plan without them can say what asking them would have cost, even if the search cut it.
  const ways: WorkerWays = {};
  for (const v of sim.variants) {
    if (asksTheWorker(v)) {
      const w = workerCost(ctx.kb, config, v.visits).total;
      if (!ways.asking || w < ways.asking.cost) ways.asking = { variant: v, cost: w };
    } else ways.without = true;
  }
  return {
    ok: true,
    plan: assemblePlan(
      ctx,
      config,
      call,
      best,
      result.ranked.slice(1),
      result.infeasible,
      { ...result.stats, method, simulationProblems: problems.length },
      fleet,
      ways,
    ),
  };
}

/** What planning saw of the ways with and without the worker. */
interface WorkerWays {
  asking?: { readonly variant: ExecutionVariant; readonly cost: number };
  without?: boolean;
}

export function fleetOf(ctx: PlanningContext, config: PlannerConfig): FleetRobot[] {
  const robots = [...ctx.kb.getRobots()].filter((r) => !ctx.robots || ctx.robots.includes(r.id));
  return buildFleet(ctx.kb, config, ctx.queued, robots);
}

function record(b: ReadonlyMap<string, string>): Record<string, string> {
  return Object.fromEntries([...b].sort(([x], [y]) => (x < y ? -1 : 1)));
}

function assemblePlan(
  ctx: PlanningContext,
  config: PlannerConfig,
  call: TaskCall,
  best: Candidate,
  others: readonly Candidate[],
  infeasible: readonly InfeasibleCandidate[],
  stats: Plan['stats'],
  fleet: readonly FleetRobot[],
  ways: WorkerWays = {},
): Plan {
  const v = best.variant;
  const resolve = (t: string) => (isLocationVariable(t) ? best.binding.get(t)! : t);
  // The timetable the cost was computed from (list scheduling: an action starts when what it
  // waits for is done and its robot is free), so the plan's times and its cost agree. The worker
  // is one more participant: their steps one after the other, each after what it waits for; an
  // action that waits for a worker step moves later by as much, and its robot's later actions too.
  const index = new Map<
    string,
    {
      readonly i: number;
      readonly s: ExecutionVariant['segments'][number];
      readonly a: ExecutionVariant['segments'][number]['actions'][number];
    }
  >();
  let n = 0;
  for (const s of v.segments) for (const a of s.actions) index.set(a.key, { i: n++, s, a });
  const asked = workerCost(ctx.kb, config, v.visits);
  const askedByKey = new Map(asked.steps.map((w) => [w.key, w]));
  const end = new Map<string, number>();
  const robotFree = new Map<string, number>();
  const times = new Map<string, { readonly start: number; readonly end: number }>();
  const workerSteps: PlanWorkerStep[] = [];
  let workerFree = 0;
  const timeAction = (key: string) => {
    const x = index.get(key);
    if (!x || times.has(key)) return;
    const robot = best.assignment[x.s.index]!;
    const planned = best.start[x.i]!;
    const start = Math.max(planned, robotFree.get(robot) ?? 0, ...x.a.dependsOn.map((d) => end.get(d) ?? 0));
    const finish = start + (best.end[x.i]! - planned);
    times.set(key, { start, end: finish });
    end.set(key, finish);
    robotFree.set(robot, finish);
  };
  for (const visit of v.visits) {
    const ws = askedByKey.get(visit.key);
    if (!ws) {
      timeAction(visit.key);
      continue;
    }
    const start = Math.max(workerFree, ...visit.after.map((d) => end.get(d) ?? 0));
    end.set(ws.key, start + ws.seconds);
    workerFree = start + ws.seconds;
    workerSteps.push({
      key: ws.key,
      task: ws.task,
      node: ws.node,
      text: visit.workerStep!.text,
      seconds: round(ws.seconds),
      walkS: round(ws.walkS),
      cost: round(ws.cost),
      dependsOn: visit.after,
      startS: round(start),
      endS: round(start + ws.seconds),
    });
  }
  for (const key of index.keys()) timeAction(key);
  // Listed segment by segment, as robot requirements are.
  const steps: PlanStep[] = [...index.values()].map(({ s, a }) => ({
    key: a.key,
    task: a.task,
    node: a.node,
    skill: a.skill,
    robot: best.assignment[s.index]!,
    location: resolve(a.location),
    inputs: a.inputs,
    dependsOn: a.dependsOn,
    segment: s.index,
    ...(s.parallelGroup ? { parallelGroup: s.parallelGroup } : {}),
    startS: round(times.get(a.key)!.start),
    endS: round(times.get(a.key)!.end),
    ...(a.retry !== undefined ? { retry: a.retry } : {}),
    ...(a.timeout !== undefined ? { timeout: a.timeout } : {}),
  }));
  // Drives as their own entries: a mobile robot that is elsewhere drives first, at the start of
  // its step, as the cost model walks it (walkSegment).
  const byId = new Map(fleet.map((r) => [r.id, r]));
  const at = new Map<string, string | undefined>();
  const drives: PlanTravel[] = [];
  for (const step of steps) {
    const r = byId.get(step.robot)!;
    const from = at.has(r.id) ? at.get(r.id) : r.location;
    at.set(r.id, step.location);
    if (!r.mobile || from === undefined || from === step.location) continue;
    const metres = ctx.kb.distance(from, step.location);
    if (!Number.isFinite(metres) || metres <= 0) continue;
    drives.push({
      robot: r.id,
      from,
      to: step.location,
      distanceM: round(metres),
      startS: step.startS,
      endS: round(Math.min(step.endS, step.startS + metres * r.secondsPerMetre)),
      beforeStep: step.key,
    });
  }
  const bindings = { ...record(best.binding), ...record(v.constraints.bound) };
  const home = workerLocation(config, ctx.kb);
  const askedOf = askedOfWith(ctx.kb, config);
  const note = workerNote(best, others, ways, askedOf);
  return {
    task: call.task,
    args: call.args,
    variant: { index: v.index, choices: v.choices.map((c) => c.label), assumptions: v.assumptions },
    bindings,
    segments: v.segments.map((s) => ({
      index: s.index,
      robot: best.assignment[s.index]!,
      requirement: formatRobotRequirement(s.requirement),
      ...(s.parallelGroup ? { parallelGroup: s.parallelGroup } : {}),
    })),
    steps,
    cost: {
      total: round(best.cost),
      perRobot: best.perRobot.map((p) => ({
        ...p,
        runtimeS: round(p.runtimeS),
        waitingS: round(p.waitingS),
        robotCost: round(p.robotCost),
        cost: round(p.cost),
      })),
    },
    travel: drives,
    worker: {
      location: home ?? null,
      weight: config.worker.weight,
      steps: workerSteps,
      seconds: round(asked.steps.reduce((t, w) => t + w.seconds, 0)),
      cost: round(asked.total),
      ...(note ? { note } : {}),
    },
    estimatedDurationS: round(Math.max(0, ...steps.map((s) => s.endS), ...workerSteps.map((w) => w.endS))),
    runnersUp: others.map((c, i) => ({
      rank: i + 2,
      cost: round(c.cost),
      variant: c.variant.index,
      assignment: c.assignment,
      bindings: record(c.binding),
      why: `costs ${(c.cost - best.cost).toFixed(1)} more (${describeDifference(best, c, askedOf)})`,
    })),
    infeasible: infeasible.map(listedInfeasible),
    messages: v.messages.map((m) => ({ node: m.node, text: m.text })),
    writes: v.writes,
    visits: v.visits,
    stats,
    basis: {
      oracle: ctx.oracle.name ?? 'custom',
      robots: fleet.map((r) => r.id),
      queuedS: Object.fromEntries(fleet.filter((r) => r.queuedS > 0).map((r) => [r.id, round(r.queuedS)])),
    },
  };
}

/** A refused candidate as plans and issues list it: bindings as a plain record, so it survives JSON. */
function listedInfeasible(c: InfeasibleCandidate): Plan['infeasible'][number] {
  return {
    variant: c.variant,
    assignment: c.assignment,
    bindings: record(c.binding),
    cost: round(c.cost),
    reasons: c.reasons,
  };
}

function describeDifference(best: Candidate, other: Candidate, askedOf: AskedOf): string {
  const robots = (c: Candidate) => [...new Set(c.assignment)].sort().join(', ');
  const a = robots(best);
  const b = robots(other);
  const asks = (c: Candidate) => c.variant.visits.some((x) => x.workerStep);
  if (asks(other) && !asks(best))
    return `asks the worker: ${askedOf(other.variant)}${a !== b ? `, and uses ${b || 'no robot'} instead of ${a}` : ''}`;
  if (asks(best) && !asks(other)) return `${b || 'no robot'} instead of asking the worker`;
  if (a !== b) return a ? `uses ${b || 'no robot'} instead of ${a}` : `uses ${b}`;
  if (best.variant.index !== other.variant.index)
    return `another way: ${other.variant.choices.map((c) => c.label).join(', ') || `variant ${other.variant.index}`}`;
  return `binds ${
    record(other.binding)
      ? Object.entries(record(other.binding))
          .map(([k, v]) => `${k} = ${v}`)
          .join(', ')
      : ''
  }`;
}

function fmt(n: number): string {
  return String(Math.round(n * 10) / 10);
}

/** The worker steps of a way in words, with their time and cost: "'Please fetch the front wheel.' (56 s of their time × weight 10 = 560)". */
type AskedOf = (v: ExecutionVariant) => string;

function askedOfWith(kb: KnowledgeBase, config: PlannerConfig): AskedOf {
  return (v) => {
    const w = workerCost(kb, config, v.visits);
    const seconds = w.steps.reduce((t, x) => t + x.seconds, 0);
    return `${askedTexts(v)} (${fmt(seconds)} s of their time × weight ${fmt(config.worker.weight)} = ${fmt(w.total)})`;
  };
}

/**
 * Why the worker is asked, or why a robot does it instead (DESIGN: the worker is a participant of
 * the plan, and the plan explains the choice either way). Only when the task has both kinds of way.
 */
function workerNote(
  best: Candidate,
  others: readonly Candidate[],
  ways: WorkerWays,
  askedOf: AskedOf,
): string | undefined {
  const asks = (c: Candidate) => c.variant.visits.some((x) => x.workerStep);
  if (asks(best)) {
    const head = `The worker is asked: ${askedOf(best.variant)}`;
    if (!ways.without) return `${head}; the task has no way without them.`;
    const robots = others.find((c) => !asks(c));
    if (robots)
      return `${head}; the best way without them (${[...new Set(robots.assignment)].sort().join(', ') || 'no robot'}) costs ${fmt(robots.cost)}, ${fmt(robots.cost - best.cost)} more.`;
    return `${head}; every way without them costs more, or no robot can do it.`;
  }
  if (!ways.asking) return undefined;
  const rival = others.find(asks);
  if (rival)
    return `A robot does it: asking the worker instead, ${askedOf(rival.variant)}, makes the plan cost ${fmt(rival.cost)}, ${fmt(rival.cost - best.cost)} more.`;
  return `A robot does it: asking the worker instead, ${askedOf(ways.asking.variant)}, costs more than this whole plan (${fmt(best.cost)}).`;
}

function askedTexts(v: ExecutionVariant): string {
  return v.visits
    .flatMap((x) =>
      x.workerStep ? [`'${x.workerStep.text['en'] ?? Object.values(x.workerStep.text)[0] ?? x.node}'`] : [],
    )
    .join(', ');
}

function round(n: number): number {
  return Math.round(n * 1000) / 1000;
}

// ── External planner (§6.3.3) ──────────────────────────────────────────────────────────────────

/**
 * What an external planner (PDDL, MILP, a person) receives as JSON: the execution variants with
 * their task requirements, the fleet with skillsets, costs and queues, and the weights. Documented
 * in `docs/planner-interface.md`.
 */
export interface PlanningProblem {
  readonly version: 1;
  readonly task: string;
  readonly args: TaskCall['args'];
  readonly variants: readonly {
    readonly index: number;
    readonly segments: readonly {
      readonly index: number;
      readonly requirement: readonly { readonly capability: string; readonly locations: readonly string[] }[];
      readonly actions: readonly {
        readonly key: string;
        readonly skill: string;
        readonly location: string;
        readonly inputs: Readonly<Record<string, PropertyValue>>;
        readonly dependsOn: readonly string[];
        readonly robots?: readonly string[];
      }[];
    }[];
    readonly excluded: Readonly<Record<string, readonly string[]>>;
  }[];
  readonly fleet: readonly {
    readonly id: string;
    readonly location: string | null;
    readonly mobile: boolean;
    readonly skills: Readonly<Record<string, readonly string[]>>;
    readonly robotCost: number;
    readonly queuedS: number;
    readonly durations: Readonly<Record<string, number>>;
    readonly secondsPerMetre: number;
  }[];
  readonly locations: readonly { readonly id: string; readonly position: readonly [number, number] | null }[];
  readonly weights: PlannerConfig['weights'];
}

/** An external planner's answer: which variant, a robot per segment, a location per open variable. */
export interface PlanningAnswer {
  readonly variant: number;
  readonly assignment: readonly string[];
  readonly bindings: Readonly<Record<string, string>>;
}

/** The replaceable planning step: any function from problem to answer, e.g. a subprocess. */
export type ExternalPlanner = (problem: PlanningProblem) => Promise<PlanningAnswer>;

/** Builds the JSON problem of a task call (enumerating up to `maxVariants` variants). */
export function planningProblem(
  ctx: PlanningContext,
  call: TaskCall,
): { ok: true; problem: PlanningProblem; variants: ExecutionVariant[] } | { ok: false; issue: PlanIssue } {
  const config = ctx.config ?? DEFAULT_PLANNER_CONFIG;
  const init = initializeTask(ctx.library, ctx.kb, call);
  if (!init.ok)
    return {
      ok: false,
      issue: {
        code: 'invalid_arguments',
        message: init.issues.map((i) => i.message).join('; '),
        arguments: init.issues,
      },
    };
  const variants: ExecutionVariant[] = [];
  const problems: SimulationProblem[] = [];
  for (const o of simulateVariants(ctx.library, ctx.kb, init.value, ctx.simulation)) {
    if (o.kind === 'variant') variants.push(o.variant);
    else problems.push(o.problem);
    if (variants.length >= config.maxVariants) break;
  }
  if (!variants.length)
    return {
      ok: false,
      issue: { code: 'simulation_failed', message: problems[0]?.message ?? 'no way to an end', problems },
    };
  const fleet = fleetOf(ctx, config);
  return {
    ok: true,
    variants,
    problem: {
      version: 1,
      task: call.task,
      args: call.args,
      variants: variants.map((v) => ({
        index: v.index,
        segments: v.segments.map((s) => ({
          index: s.index,
          requirement: s.requirement.map((sr) => ({ capability: sr.capability, locations: [...sr.locations] })),
          actions: s.actions.map((a) => ({
            key: a.key,
            skill: a.skill,
            location: a.location,
            inputs: a.inputs,
            dependsOn: a.dependsOn,
            ...(a.robots ? { robots: a.robots } : {}),
          })),
        })),
        excluded: Object.fromEntries([...v.constraints.excluded].map(([k, s]) => [k, [...s]])),
      })),
      fleet: fleet.map((r) => ({
        id: r.id,
        location: r.location ?? null,
        mobile: r.mobile,
        skills: Object.fromEntries([...r.robot.skillset.values()].map((s) => [s.capability, [...s.locations]])),
        robotCost: r.staticCost,
        queuedS: r.queuedS,
        durations: r.durations,
        secondsPerMetre: r.secondsPerMetre,
      })),
      locations: [...ctx.kb.getLocations()].map((l) => ({ id: l.id, position: l.position ?? null })),
      weights: config.weights,
    },
  };
}

/**
 * Plans with an external planner: its answer is checked like our own candidates — each robot's
 * skillset must satisfy its robot requirements under the binding (Definitions 6, 9), every action
 * must be feasible — before it becomes a plan. A wrong answer is an issue, never a plan.
 */
export async function planWithExternal(
  ctx: PlanningContext,
  call: TaskCall,
  planner: ExternalPlanner,
): Promise<
  { ok: true; plan: Plan } | { ok: false; issue: PlanIssue | { code: 'invalid_planner_answer'; message: string } }
> {
  const config = ctx.config ?? DEFAULT_PLANNER_CONFIG;
  const built = planningProblem(ctx, call);
  if (!built.ok) return built;
  let answer: PlanningAnswer;
  try {
    answer = await planner(built.problem);
  } catch (e) {
    return {
      ok: false,
      issue: { code: 'invalid_planner_answer', message: `the external planner failed: ${(e as Error).message}` },
    };
  }
  const bad = (message: string) => ({
    ok: false as const,
    issue: { code: 'invalid_planner_answer' as const, message },
  });
  const variant = built.variants.find((v) => v.index === answer?.variant);
  if (!variant) return bad(`answer names variant ${JSON.stringify(answer?.variant)}, which the problem does not have`);
  if (!Array.isArray(answer.assignment) || answer.assignment.length !== variant.segments.length)
    return bad(
      `variant ${variant.index} has ${variant.segments.length} segments, the answer assigns ${Array.isArray(answer.assignment) ? answer.assignment.length : 'none'}`,
    );
  const fleet = fleetOf(ctx, config);
  const byId = new Map(fleet.map((r) => [r.id, r]));
  const binding = new Map<LocationVariable, string>(
    Object.entries(answer.bindings ?? {}) as [LocationVariable, string][],
  );
  const answers = new AnswerBook(ctx.oracle, ctx.kb);
  for (const s of variant.segments) {
    const robot = byId.get(answer.assignment[s.index]!);
    if (!robot) return bad(`segment ${s.index}: unknown robot '${answer.assignment[s.index]}'`);
    if (
      robotRequirementDomains(
        robot.robot.skillset,
        s.requirement,
        binding as unknown as ReadonlyMap<LocationVariable, LocationId>,
      ) === null
    )
      return bad(
        `segment ${s.index}: ${robot.id} does not satisfy ${formatRobotRequirement(s.requirement)} with ${JSON.stringify(answer.bindings)}`,
      );
    for (const a of s.actions) {
      if (isLocationVariable(a.location) && !binding.has(a.location))
        return bad(`the answer leaves ${a.location} unbound`);
      const location = isLocationVariable(a.location) ? binding.get(a.location)! : a.location;
      if (isLocationVariable(a.location) && variant.constraints.excluded.get(a.location)?.has(location as LocationId))
        return bad(`${a.location} = ${location} contradicts the variant's assumption`);
    }
  }
  const resolve = (t: string) => (isLocationVariable(t) ? binding.get(t)! : t);
  const robots = answer.assignment.map((id) => byId.get(id)!);
  await answers.prefetch(
    variant.segments.flatMap((s) =>
      s.actions.map((a) => ({ robot: robots[s.index]!.id, action: a, location: resolve(a.location) })),
    ),
  );
  for (const s of variant.segments) {
    for (const a of s.actions) {
      const ok = answers.get(robots[s.index]!.id, a, resolve(a.location));
      if (!ok?.feasible)
        return bad(`${robots[s.index]!.id} cannot ${a.skill} at ${resolve(a.location)}: ${ok?.reason ?? 'no answer'}`);
    }
  }
  const times: ActionTimes = {
    seconds: (r, a, at) =>
      typeof at === 'string' ? (answers.get(r.id, a, at)?.durationS ?? actionSeconds(r, a.skill)) : 0,
  };
  const c = assignmentCost(
    variant.segments.map((s) => s.actions),
    orderOf(variant),
    robots,
    resolve,
    times,
    floorOf(ctx.kb),
    config,
  );
  const worker = workerCost(ctx.kb, config, variant.visits).total;
  const candidate: Candidate = {
    variant,
    assignment: answer.assignment,
    binding,
    cost: c.total + worker,
    perRobot: c.perRobot,
    worker,
    start: c.start,
    end: c.end,
  };
  const stats = {
    variants: built.variants.length,
    variantsPruned: 0,
    variantsUnsatisfiable: 0,
    nodesExplored: 0,
    nodesPruned: 0,
    symmetricSkipped: 0,
    candidatesEvaluated: 1,
    runnersUpPriced: 0,
    infeasible: 0,
    feasibilityQueries: answers.asked,
    robotsDropped: 0,
    searchSpace: 0,
    truncated: false,
  };
  return {
    ok: true,
    plan: assemblePlan(
      ctx,
      config,
      call,
      candidate,
      [],
      [],
      { ...stats, method: 'branch-and-bound', simulationProblems: 0 },
      fleet,
    ),
  };
}
