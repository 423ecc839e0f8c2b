import type { Capability } from '../ids.ts';
import type { KnowledgeBase, Robot } from '../kb/knowledgeBase.ts';
import type { PropertyValue } from '../kb/values.ts';
import type { NodeVisit, PlannedAction } from '../task/simulate.ts';
import { workerLocation, type PlannerConfig } from './config.ts';
import { DEFAULT_ACTION_SECONDS, DEFAULT_SECONDS_PER_METRE } from './feasibility.ts';

/** What the planner knows of one robot while it searches. */
export interface FleetRobot {
  readonly robot: Robot;
  readonly id: string;
  readonly location: string | undefined;
  readonly mobile: boolean;
  readonly secondsPerMetre: number;
  readonly durations: Readonly<Record<string, number>>;
  /** Seconds of work already queued on it (thesis: time until its current tasks are done). */
  readonly queuedS: number;
  /** Static part of the robot cost: skills, uniqueness, usage (thesis §6.3.2). */
  readonly staticCost: number;
}

export interface CostBreakdown {
  readonly robot: string;
  readonly runtimeS: number;
  readonly robotCost: number;
  /** runtime × robot cost */
  readonly cost: number;
}

/**
 * Robot cost values, computed once per fleet: 1 + skillCount·(skills / most skills) +
 * uniqueness·(Σ 1/holders of each skill, normalised) + usage·(share of demand its skills cover).
 */
export function buildFleet(kb: KnowledgeBase, config: PlannerConfig, queuedS: ReadonlyMap<string, number> = new Map(), robots: Iterable<Robot> = kb.getRobots()): FleetRobot[] {
  const list = [...robots];
  const holders = new Map<Capability, number>();
  for (const r of list) for (const c of r.skillset.keys()) holders.set(c, (holders.get(c) ?? 0) + 1);
  const maxSkills = Math.max(1, ...list.map((r) => r.skillset.size));
  const rarity = (r: Robot) => [...r.skillset.keys()].reduce((s, c) => s + 1 / holders.get(c)!, 0);
  const maxRarity = Math.max(1e-9, ...list.map(rarity));
  const totalUsage = Object.values(config.usage).reduce((a, b) => a + b, 0);
  const usageShare = (r: Robot) => (totalUsage > 0 ? [...r.skillset.keys()].reduce((s, c) => s + (config.usage[c] ?? 0), 0) / totalUsage : 0);
  return list
    .map((robot) => {
      const durations = numericRecord(kb.getProperty(robot.id, 'durations'));
      const staticCost = 1 + config.weights.skillCount * (robot.skillset.size / maxSkills) + config.weights.uniqueness * (rarity(robot) / maxRarity) + config.weights.usage * usageShare(robot);
      return {
        robot,
        id: robot.id,
        location: kb.locationOf(robot.id),
        mobile: robot.skillset.has('move' as Capability),
        secondsPerMetre: durations['move_per_m'] ?? DEFAULT_SECONDS_PER_METRE,
        durations,
        queuedS: queuedS.get(robot.id) ?? 0,
        staticCost,
      };
    })
    .sort((a, b) => (a.id < b.id ? -1 : a.id > b.id ? 1 : 0));
}

/** Seconds of one non-move action by a robot, from its own estimates. */
export function actionSeconds(r: FleetRobot, skill: string): number {
  return r.durations[skill] ?? DEFAULT_ACTION_SECONDS;
}

/**
 * Lower bound of what a segment adds to a robot's runtime, wherever the robot comes from: its
 * actions' durations with the command overhead, plus the travel between the segment's own known
 * locations (the way from A to B is driven whoever drives it; only the way to the first action
 * depends on where the robot was before).
 */
export function segmentWorkLowerBound(kb: KnowledgeBase, r: FleetRobot, actions: readonly PlannedAction[], overheadS: number, location: (term: string) => string | undefined = (t) => (t.startsWith('$') ? undefined : t)): number {
  let s = 0;
  let pos: string | undefined;
  for (const a of actions) {
    const at = location(a.location);
    if ((a.skill === 'move' || r.mobile) && at !== undefined && pos !== undefined && at !== pos) {
      const d = kb.distance(pos, at);
      if (Number.isFinite(d)) s += d * r.secondsPerMetre;
    }
    s += overheadS + (a.skill === 'move' ? 0 : actionSeconds(r, a.skill));
    if (at !== undefined) pos = at;
    else if (a.skill === 'move') pos = undefined;
  }
  return s;
}

interface RobotProgress {
  readonly pos: string | undefined;
  readonly runtime: number;
  /** Location of the robot's first action (for the location term), once known. */
  readonly first: string | undefined;
  readonly started: boolean;
}

/**
 * The cost of an assignment (thesis §6.3.2), built up one robot segment at a time: per robot,
 * the runtime (queued work, travel, and its actions in order, each with the command overhead) times
 * its robot cost (static part plus a small location term for the way to its first action), summed
 * over the robots used. `push` and `pop` let branch-and-bound extend and undo in O(segment).
 * An open location (resolve gives undefined) adds no travel, so partial costs stay lower bounds:
 * every term only grows as segments are added or locations become known.
 */
export class CostAccumulator {
  readonly #progress = new Map<string, RobotProgress>();
  readonly #undo: { id: string; prev: RobotProgress | undefined; total: number }[] = [];
  #total = 0;

  constructor(
    private readonly kb: KnowledgeBase,
    private readonly config: PlannerConfig,
    private readonly maxDistance: number,
  ) {}

  total(): number {
    return this.#total;
  }

  push(r: FleetRobot, actions: readonly PlannedAction[], location: (term: string) => string | undefined): void {
    const prev = this.#progress.get(r.id);
    let pos = prev ? prev.pos : r.location;
    let runtime = prev ? prev.runtime : r.queuedS;
    let first = prev?.first;
    let started = prev?.started ?? false;
    for (const a of actions) {
      const at = location(a.location);
      if (!started) {
        first = at;
        started = true;
      }
      if ((a.skill === 'move' || r.mobile) && at !== undefined && pos !== undefined && at !== pos) {
        const d = this.kb.distance(pos, at);
        if (Number.isFinite(d)) runtime += d * r.secondsPerMetre;
      }
      runtime += this.config.actionOverheadS + (a.skill === 'move' ? 0 : actionSeconds(r, a.skill));
      if (at !== undefined) pos = at;
      else if (a.skill === 'move') pos = undefined;
    }
    const next: RobotProgress = { pos, runtime, first, started };
    this.#undo.push({ id: r.id, prev, total: this.#total });
    this.#progress.set(r.id, next);
    this.#total += this.#contribution(r, next) - (prev ? this.#contribution(r, prev) : 0);
  }

  pop(): void {
    const u = this.#undo.pop();
    if (!u) return;
    if (u.prev) this.#progress.set(u.id, u.prev);
    else this.#progress.delete(u.id);
    this.#total = u.total;
  }

  breakdown(robots: ReadonlyMap<string, FleetRobot>): { total: number; perRobot: CostBreakdown[] } {
    const perRobot: CostBreakdown[] = [];
    let total = 0;
    for (const [id, p] of this.#progress) {
      const r = robots.get(id)!;
      const robotCost = this.#robotCost(r, p);
      const cost = p.runtime * robotCost;
      perRobot.push({ robot: id, runtimeS: p.runtime, robotCost, cost });
      total += cost;
    }
    return { total, perRobot };
  }

  #robotCost(r: FleetRobot, p: RobotProgress): number {
    const d = p.first !== undefined && r.location !== undefined && this.maxDistance > 0 ? this.kb.distance(r.location, p.first) : 0;
    const term = Number.isFinite(d) ? Math.min(1, d / (this.maxDistance || 1)) : 1;
    return r.staticCost + this.config.weights.location * term;
  }

  #contribution(r: FleetRobot, p: RobotProgress): number {
    return p.runtime * this.#robotCost(r, p);
  }
}

/** One step of the worker's on a path, with what it costs (the worker as a participant of the plan). */
export interface WorkerStepCost {
  readonly key: string;
  readonly task: string;
  readonly node: string;
  /** Their time: the step's own duration plus the walk there and back. */
  readonly seconds: number;
  readonly walkS: number;
  /** seconds × the worker's weight */
  readonly cost: number;
}

/**
 * What a path asks of the worker: each worker step's time — its `duration` (else the planner's
 * `worker.stepS`) and, when it happens elsewhere, the walk from where the worker stands there and
 * back — times the worker's weight. It depends on the path only, not on the robots, so it is the
 * same for every assignment of a variant and adds to the bound as it adds to the cost. An open
 * location adds no walk (a lower bound, as for robots).
 */
export function workerCost(kb: KnowledgeBase, config: PlannerConfig, visits: readonly NodeVisit[]): { readonly total: number; readonly steps: readonly WorkerStepCost[] } {
  let total = 0;
  let steps: WorkerStepCost[] | undefined;
  let home: string | undefined | null = null;
  for (const v of visits) {
    const w = v.workerStep;
    if (!w) continue;
    if (home === null) home = workerLocation(config, kb);
    const d = home !== undefined && w.location !== undefined && !w.location.startsWith('$') ? kb.distance(home, w.location) : 0;
    const walkS = Number.isFinite(d) ? 2 * d * config.worker.secondsPerMetre : 0;
    const seconds = (w.durationS ?? config.worker.stepS) + walkS;
    const cost = seconds * config.worker.weight;
    (steps ??= []).push({ key: v.key, task: v.task, node: v.node, seconds, walkS, cost });
    total += cost;
  }
  return { total, steps: steps ?? NO_STEPS };
}

const NO_STEPS: readonly WorkerStepCost[] = [];

/** The exact cost of a complete assignment, computed afresh (the one both search methods use). */
export function assignmentCost(
  kb: KnowledgeBase,
  config: PlannerConfig,
  segments: readonly (readonly PlannedAction[])[],
  robots: readonly (FleetRobot | undefined)[],
  location: (term: string) => string | undefined,
  maxDistance: number,
): { total: number; perRobot: CostBreakdown[] } {
  const acc = new CostAccumulator(kb, config, maxDistance);
  const used = new Map<string, FleetRobot>();
  segments.forEach((actions, i) => {
    const r = robots[i];
    if (!r) return;
    used.set(r.id, r);
    acc.push(r, actions, location);
  });
  return acc.breakdown(used);
}

export function maxFloorDistance(kb: KnowledgeBase): number {
  const locs = [...kb.getLocations()];
  let max = 0;
  for (const a of locs) for (const b of locs) {
    const d = kb.distance(a.id, b.id);
    if (Number.isFinite(d) && d > max) max = d;
  }
  return max;
}

function numericRecord(v: PropertyValue | undefined): Record<string, number> {
  const out: Record<string, number> = {};
  if (v !== null && typeof v === 'object' && !Array.isArray(v)) for (const [k, x] of Object.entries(v)) if (typeof x === 'number') out[k] = x;
  return out;
}
