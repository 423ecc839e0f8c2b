import { isLocationVariable, type LocationId, type LocationVariable } from '../ids.ts';
import type { KnowledgeBase } from '../kb/knowledgeBase.ts';
import type { PropertyValue } from '../kb/values.ts';
import { robotRequirementDomains } from '../matching.ts';
import { formatRobotRequirement } from '../requirements.ts';
import { initializeTask, type ArgumentIssue, type TaskCall } from '../task/initialize.ts';
import type { TaskLibrary } from '../task/library.ts';
import { simulateVariants, type ExecutionVariant, type SimulationOptions, type SimulationProblem } from '../task/simulate.ts';
import { DEFAULT_PLANNER_CONFIG, type PlannerConfig } from './config.ts';
import { actionSeconds, assignmentCost, buildFleet, maxFloorDistance, type CostBreakdown, type FleetRobot } from './cost.ts';
import { honourRobotConcepts, type FeasibilityOracle } from './feasibility.ts';
import { explainUnmatched, type UnmatchedRequirement } from './unmatched.ts';
import { searchAssignments, type Candidate, type InfeasibleCandidate, type SearchMethod, type SearchStats } from './search.ts';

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
  readonly variant: { readonly index: number; readonly choices: readonly string[]; readonly assumptions: readonly string[] };
  /** Open location variables and the location the assignment gave them (`$location_B` → YuMiCell). */
  readonly bindings: Readonly<Record<string, string>>;
  readonly segments: readonly { readonly index: number; readonly robot: string; readonly requirement: string; readonly parallelGroup?: string }[];
  /**
   * The execution graph: the robot actions in order with their dependencies — selectors, turnovers
   * and the other control nodes are gone (§7.4), parallel branches share a `parallelGroup`.
   */
  readonly steps: readonly PlanStep[];
  readonly cost: { readonly total: number; readonly perRobot: readonly CostBreakdown[] };
  readonly estimatedDurationS: number;
  readonly runnersUp: readonly RunnerUp[];
  readonly infeasible: readonly { readonly variant: number; readonly assignment: readonly string[]; readonly bindings: Readonly<Record<string, string>>; readonly cost: number; readonly reasons: readonly string[] }[];
  readonly messages: readonly { readonly node: string; readonly text: string }[];
  /** KB writes of computation nodes, applied during execution after the actions they follow. */
  readonly writes: ExecutionVariant['writes'];
  readonly stats: SearchStats & { readonly method: SearchMethod; readonly simulationProblems: number };
}

/** Why no plan could be made, in words for the worker and codes for programs. */
export type PlanIssue =
  | { readonly code: 'invalid_arguments'; readonly message: string; readonly arguments: readonly ArgumentIssue[] }
  | { readonly code: 'simulation_failed'; readonly message: string; readonly problems: readonly SimulationProblem[] }
  | { readonly code: 'no_capable_robots'; readonly message: string; readonly stats: SearchStats; readonly unmatched?: UnmatchedRequirement }
  | { readonly code: 'all_infeasible'; readonly message: string; readonly infeasible: readonly InfeasibleCandidate[]; readonly stats: SearchStats };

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
}

/**
 * The whole life cycle up to a plan (thesis Fig. 65): initialize, generate, unfold and simulate,
 * requirements per variant, matching, feasibility, cost, binding of open locations — the
 * cheapest feasible candidate becomes the plan.
 */
export async function planTask(ctx: PlanningContext, call: TaskCall, method: SearchMethod = 'branch-and-bound'): Promise<{ ok: true; plan: Plan } | { ok: false; issue: PlanIssue }> {
  const config = ctx.config ?? DEFAULT_PLANNER_CONFIG;
  const init = initializeTask(ctx.library, ctx.kb, call);
  if (!init.ok) {
    return { ok: false, issue: { code: 'invalid_arguments', message: init.issues.map((i) => i.message).join('; '), arguments: init.issues } };
  }
  const problems: SimulationProblem[] = [];
  // The first variants' segments, to say which requirement no robot meets if none does.
  const seen: { index: number; segments: ExecutionVariant['segments'] }[] = [];
  function* variants(): Generator<ExecutionVariant> {
    for (const o of simulateVariants(ctx.library, ctx.kb, init.ok ? init.value : (undefined as never), ctx.simulation)) {
      if (o.kind === 'variant') {
        if (seen.length < 50) seen.push({ index: o.variant.index, segments: o.variant.segments });
        yield o.variant;
      } else problems.push(o.problem);
    }
  }
  const fleet = fleetOf(ctx, config);
  const result = await searchAssignments({ kb: ctx.kb, variants: variants(), fleet, oracle: honourRobotConcepts(ctx.kb, ctx.oracle), config }, method);
  if (result.stats.variants === 0) {
    const first = problems[0];
    return { ok: false, issue: { code: 'simulation_failed', message: first ? first.message : 'the task has no way to an end', problems } };
  }
  const best = result.ranked[0];
  if (!best) {
    if (result.infeasible.length) {
      return { ok: false, issue: { code: 'all_infeasible', message: `every way that the robots could take was refused: ${result.infeasible[0]!.reasons[0]}`, infeasible: result.infeasible, stats: result.stats } };
    }
    const unmatched = explainUnmatched(seen, fleet.map((r) => ({ id: r.id, skillset: r.robot.skillset })));
    return { ok: false, issue: { code: 'no_capable_robots', message: `no robot or group of robots has the skills at the places this task needs${unmatched ? `: ${unmatched.message}` : ''}`, stats: result.stats, ...(unmatched ? { unmatched } : {}) } };
  }
  return { ok: true, plan: assemblePlan(ctx, config, call, best, result.ranked.slice(1), result.infeasible, { ...result.stats, method, simulationProblems: problems.length }, fleet) };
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
): Plan {
  const v = best.variant;
  const resolve = (t: string) => (isLocationVariable(t) ? best.binding.get(t)! : t);
  const byId = new Map(fleet.map((r) => [r.id, r]));
  // List scheduling: an action starts when its dependencies are done and its robot is free
  // (a robot runs one action at a time), plus travel for a mobile robot that is elsewhere.
  const end = new Map<string, number>();
  const free = new Map<string, number>();
  const pos = new Map<string, string | undefined>();
  const steps: PlanStep[] = [];
  for (const s of v.segments) {
    for (const a of s.actions) {
      const robot = best.assignment[s.index]!;
      const r = byId.get(robot)!;
      const location = resolve(a.location);
      const ready = Math.max(0, ...a.dependsOn.map((d) => end.get(d) ?? 0));
      const start = Math.max(ready, free.get(robot) ?? r.queuedS);
      const from = pos.has(robot) ? pos.get(robot) : r.location;
      const travel = from !== undefined && (a.skill === 'move' || r.mobile) && from !== location ? ctx.kb.distance(from, location) * r.secondsPerMetre : 0;
      const duration = (Number.isFinite(travel) ? travel : 0) + config.actionOverheadS + (a.skill === 'move' ? 0 : actionSeconds(r, a.skill));
      const finish = start + duration;
      end.set(a.key, finish);
      free.set(robot, finish);
      pos.set(robot, location);
      steps.push({
        key: a.key,
        task: a.task,
        node: a.node,
        skill: a.skill,
        robot,
        location,
        inputs: a.inputs,
        dependsOn: a.dependsOn,
        segment: s.index,
        ...(s.parallelGroup ? { parallelGroup: s.parallelGroup } : {}),
        startS: round(start),
        endS: round(finish),
        ...(a.retry !== undefined ? { retry: a.retry } : {}),
        ...(a.timeout !== undefined ? { timeout: a.timeout } : {}),
      });
    }
  }
  const bindings = { ...record(best.binding), ...record(v.constraints.bound) };
  return {
    task: call.task,
    args: call.args,
    variant: { index: v.index, choices: v.choices.map((c) => c.label), assumptions: v.assumptions },
    bindings,
    segments: v.segments.map((s) => ({ index: s.index, robot: best.assignment[s.index]!, requirement: formatRobotRequirement(s.requirement), ...(s.parallelGroup ? { parallelGroup: s.parallelGroup } : {}) })),
    steps,
    cost: { total: round(best.cost), perRobot: best.perRobot.map((p) => ({ ...p, runtimeS: round(p.runtimeS), robotCost: round(p.robotCost), cost: round(p.cost) })) },
    estimatedDurationS: round(Math.max(0, ...steps.map((s) => s.endS))),
    runnersUp: others.map((c, i) => ({
      rank: i + 2,
      cost: round(c.cost),
      variant: c.variant.index,
      assignment: c.assignment,
      bindings: record(c.binding),
      why: `costs ${(c.cost - best.cost).toFixed(1)} more (${describeDifference(best, c)})`,
    })),
    infeasible: infeasible.map((c) => ({ variant: c.variant, assignment: c.assignment, bindings: record(c.binding), cost: round(c.cost), reasons: c.reasons })),
    messages: v.messages.map((m) => ({ node: m.node, text: m.text })),
    writes: v.writes,
    stats,
  };
}

function describeDifference(best: Candidate, other: Candidate): string {
  const robots = (c: Candidate) => [...new Set(c.assignment)].sort().join(', ');
  const a = robots(best);
  const b = robots(other);
  if (a !== b) return `uses ${b} instead of ${a}`;
  if (best.variant.index !== other.variant.index) return `another way: ${other.variant.choices.map((c) => c.label).join(', ') || 'variant ' + other.variant.index}`;
  return `binds ${record(other.binding) ? Object.entries(record(other.binding)).map(([k, v]) => `${k} = ${v}`).join(', ') : ''}`;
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
      readonly actions: readonly { readonly key: string; readonly skill: string; readonly location: string; readonly inputs: Readonly<Record<string, PropertyValue>>; readonly dependsOn: readonly string[]; readonly robots?: readonly string[] }[];
    }[];
    readonly excluded: Readonly<Record<string, readonly string[]>>;
  }[];
  readonly fleet: readonly { readonly id: string; readonly location: string | null; readonly mobile: boolean; readonly skills: Readonly<Record<string, readonly string[]>>; readonly robotCost: number; readonly queuedS: number; readonly durations: Readonly<Record<string, number>>; readonly secondsPerMetre: number }[];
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
export function planningProblem(ctx: PlanningContext, call: TaskCall): { ok: true; problem: PlanningProblem; variants: ExecutionVariant[] } | { ok: false; issue: PlanIssue } {
  const config = ctx.config ?? DEFAULT_PLANNER_CONFIG;
  const init = initializeTask(ctx.library, ctx.kb, call);
  if (!init.ok) return { ok: false, issue: { code: 'invalid_arguments', message: init.issues.map((i) => i.message).join('; '), arguments: init.issues } };
  const variants: ExecutionVariant[] = [];
  const problems: SimulationProblem[] = [];
  for (const o of simulateVariants(ctx.library, ctx.kb, init.value, ctx.simulation)) {
    if (o.kind === 'variant') variants.push(o.variant);
    else problems.push(o.problem);
    if (variants.length >= config.maxVariants) break;
  }
  if (!variants.length) return { ok: false, issue: { code: 'simulation_failed', message: problems[0]?.message ?? 'no way to an end', problems } };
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
          actions: s.actions.map((a) => ({ key: a.key, skill: a.skill, location: a.location, inputs: a.inputs, dependsOn: a.dependsOn, ...(a.robots ? { robots: a.robots } : {}) })),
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
export async function planWithExternal(ctx: PlanningContext, call: TaskCall, planner: ExternalPlanner): Promise<{ ok: true; plan: Plan } | { ok: false; issue: PlanIssue | { code: 'invalid_planner_answer'; message: string } }> {
  const config = ctx.config ?? DEFAULT_PLANNER_CONFIG;
  const built = planningProblem(ctx, call);
  if (!built.ok) return built;
  let answer: PlanningAnswer;
  try {
    answer = await planner(built.problem);
  } catch (e) {
    return { ok: false, issue: { code: 'invalid_planner_answer', message: `the external planner failed: ${(e as Error).message}` } };
  }
  const bad = (message: string) => ({ ok: false as const, issue: { code: 'invalid_planner_answer' as const, message } });
  const variant = built.variants.find((v) => v.index === answer?.variant);
  if (!variant) return bad(`answer names variant ${JSON.stringify(answer?.variant)}, which the problem does not have`);
  if (!Array.isArray(answer.assignment) || answer.assignment.length !== variant.segments.length) return bad(`variant ${variant.index} has ${variant.segments.length} segments, the answer assigns ${Array.isArray(answer.assignment) ? answer.assignment.length : 'none'}`);
  const fleet = fleetOf(ctx, config);
  const byId = new Map(fleet.map((r) => [r.id, r]));
  const binding = new Map<LocationVariable, string>(Object.entries(answer.bindings ?? {}) as [LocationVariable, string][]);
  for (const s of variant.segments) {
    const robot = byId.get(answer.assignment[s.index]!);
    if (!robot) return bad(`segment ${s.index}: unknown robot '${answer.assignment[s.index]}'`);
    if (robotRequirementDomains(robot.robot.skillset, s.requirement, binding as unknown as ReadonlyMap<LocationVariable, LocationId>) === null) return bad(`segment ${s.index}: ${robot.id} does not satisfy ${formatRobotRequirement(s.requirement)} with ${JSON.stringify(answer.bindings)}`);
    for (const a of s.actions) {
      if (isLocationVariable(a.location) && !binding.has(a.location)) return bad(`the answer leaves ${a.location} unbound`);
      const location = isLocationVariable(a.location) ? binding.get(a.location)! : a.location;
      if (isLocationVariable(a.location) && variant.constraints.excluded.get(a.location)?.has(location as LocationId)) return bad(`${a.location} = ${location} contradicts the variant's assumption`);
      const ok = await honourRobotConcepts(ctx.kb, ctx.oracle).assess({ robot: robot.id, skill: a.skill, location, inputs: a.inputs, ...(a.robots ? { robots: a.robots } : {}) });
      if (!ok.feasible) return bad(`${robot.id} cannot ${a.skill} at ${location}: ${ok.reason}`);
    }
  }
  const resolve = (t: string) => (isLocationVariable(t) ? binding.get(t) : t);
  const { total, perRobot } = assignmentCost(ctx.kb, config, variant.segments.map((s) => s.actions), answer.assignment.map((id) => byId.get(id)), resolve, maxFloorDistance(ctx.kb));
  const candidate: Candidate = { variant, assignment: answer.assignment, binding, cost: total, perRobot };
  const stats = { variants: built.variants.length, variantsPruned: 0, variantsUnsatisfiable: 0, nodesExplored: 0, nodesPruned: 0, candidatesEvaluated: 1, infeasible: 0, feasibilityQueries: 0, robotsDropped: 0, searchSpace: 0, truncated: false };
  return { ok: true, plan: assemblePlan(ctx, config, call, candidate, [], [], { ...stats, method: 'branch-and-bound', simulationProblems: 0 }, fleet) };
}
