import type { Capability } from '../ids.ts';
import type { KnowledgeBase, Robot } from '../kb/knowledgeBase.ts';
import type { PropertyValue } from '../kb/values.ts';
import type { NodeVisit, PlannedAction } from '../task/simulate.ts';
import { workerLocation, type PlannerConfig } from './config.ts';
import { DEFAULT_ACTION_SECONDS, DEFAULT_SECONDS_PER_METRE } from './feasibility.ts';
import type { Floor, Place } from './floor.ts';
import { timetable, type ExecutionOrder } from './schedule.ts';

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
  /** The concepts of its instance (a robot node's `robots` allows robots by concept). */
  readonly concepts: readonly string[];
}

export interface CostBreakdown {
  readonly robot: string;
  /** Queued work, then from its first action to its last: busy, and waiting while bound to the task. */
  readonly runtimeS: number;
  /** Of the runtime, the seconds it waits between its actions for other robots. */
  readonly waitingS: number;
  readonly robotCost: number;
  /** runtime × robot cost */
  readonly cost: number;
}

/**
 * Robot cost values, computed once per fleet: 1 + skillCount·(skills / most skills) +
 * uniqueness·(Σ 1/holders of each skill, normalised) + usage·(share of demand its skills cover).
 */
export function buildFleet(
  kb: KnowledgeBase,
  config: PlannerConfig,
  queuedS: ReadonlyMap<string, number> = new Map(),
  robots: Iterable<Robot> = kb.getRobots(),
): FleetRobot[] {
  const list = [...robots];
  const holders = new Map<Capability, number>();
  for (const r of list) for (const c of r.skillset.keys()) holders.set(c, (holders.get(c) ?? 0) + 1);
  const maxSkills = Math.max(1, ...list.map((r) => r.skillset.size));
  const rarity = (r: Robot) => [...r.skillset.keys()].reduce((s, c) => s + 1 / holders.get(c)!, 0);
  const maxRarity = Math.max(1e-9, ...list.map(rarity));
  const totalUsage = Object.values(config.usage).reduce((a, b) => a + b, 0);
  const usageShare = (r: Robot) =>
    totalUsage > 0 ? [...r.skillset.keys()].reduce((s, c) => s + (config.usage[c] ?? 0), 0) / totalUsage : 0;
  return list
    .map((robot) => {
      const durations = numericRecord(kb.getProperty(robot.id, 'durations'));
      const staticCost =
        1 +
        config.weights.skillCount * (robot.skillset.size / maxSkills) +
        config.weights.uniqueness * (rarity(robot) / maxRarity) +
        config.weights.usage * usageShare(robot);
      return {
        robot,
        id: robot.id,
        location: kb.locationOf(robot.id),
        mobile: robot.skillset.has('move' as Capability),
        secondsPerMetre: durations['move_per_m'] ?? DEFAULT_SECONDS_PER_METRE,
        durations,
        queuedS: queuedS.get(robot.id) ?? 0,
        staticCost,
        concepts: kb.getInstance(robot.id)?.concepts ?? [],
      };
    })
    .sort((a, b) => (a.id < b.id ? -1 : a.id > b.id ? 1 : 0));
}

/** Seconds of one non-move action by a robot, from its model's estimates. */
export function actionSeconds(r: FleetRobot, skill: string): number {
  return r.durations[skill] ?? DEFAULT_ACTION_SECONDS;
}

/**
 * How long a robot takes for one non-move action at a place: the robot's own answer to the
 * feasibility query where it gave one, its model's estimate otherwise. For a set of places, the
 * fewest seconds over them (bounds); for an unknown place, a lower bound.
 */
export interface ActionTimes {
  /** `index`: the action's place in its segment. */
  seconds(r: FleetRobot, a: PlannedAction, at: Place, index: number): number;
}

/** Durations from the robots' models only (an external planner's view, tests). */
export const MODEL_TIMES: ActionTimes = { seconds: (r, a) => actionSeconds(r, a.skill) };

export interface Walk {
  readonly seconds: number;
  /** Where the robot is after the segment. */
  readonly end: Place;
}

/**
 * The one loop that prices a robot segment (thesis §6.3.2): every action costs the command
 * overhead plus its duration, and a mobile robot first drives from where it is to the action's
 * place. Both the exact cost (locations bound) and every bound of the search (open places as the
 * sets they may still take, the start unknown) come from here, so a bound can never drift from
 * the cost it bounds: with fewer known places each term is a minimum over more, never larger.
 * @param each called with every action's index and seconds (the schedule's durations)
 */
export function walkSegment(
  r: FleetRobot,
  actions: readonly PlannedAction[],
  from: Place,
  place: (term: string) => Place,
  times: ActionTimes,
  floor: Floor,
  overheadS: number,
  each?: (index: number, seconds: number) => void,
): Walk {
  let total = 0;
  let pos = from;
  for (let i = 0; i < actions.length; i++) {
    const a = actions[i]!;
    const at = place(a.location);
    let s = overheadS;
    if (r.mobile) s += floor.fewestMetres(pos, at) * r.secondsPerMetre;
    if (a.skill !== 'move') s += times.seconds(r, a, at, i);
    if (each) each(i, s);
    total += s;
    pos = at;
  }
  return { seconds: total, end: pos };
}

/**
 * A lower bound of an assignment's cost, built up one robot segment at a time, for
 * branch-and-bound. Per robot used: its static robot cost × (queued work + the seconds of its
 * actions so far, from {@link walkSegment} with the places known at that depth + the waits it
 * cannot avoid: between two of its actions that follow each other, at least the longest chain of
 * other actions that the later one waits for). The exact runtime spans every interval counted
 * here — the actions' own and the gaps between them are disjoint — and durations only grow as
 * places narrow and segments are assigned, so the bound never overestimates; the location term
 * of the robot cost only adds. `push` and `pop` extend and undo in O(actions of the variant).
 */
export class CostBound {
  readonly #pos: Place[];
  readonly #busy: Float64Array;
  readonly #gaps: Float64Array;
  readonly #uses: Int32Array;
  /** Per robot, the execution positions of its actions so far. */
  readonly #mine: number[][];
  /** Per action (index in segment order), its seconds once assigned, 0 before. */
  readonly #seconds: Float64Array;
  readonly #offsets: readonly number[];
  /** Execution position of each action, and the action at each position. */
  readonly #position: Int32Array;
  readonly #scratch: Float64Array;
  /** A robot's positions in execution order, for #forcedGaps (no allocation per push). */
  readonly #sorted: Int32Array;
  /** What each push changed, by depth; the records are reused (a search pushes thousands of times). */
  readonly #undo: { robot: number; segment: number; pos: Place; busy: number; gaps: number; total: number }[] = [];
  #depth = 0;
  /** Where the segment being pushed starts in segment order, for #record. */
  #base = 0;
  readonly #record = (k: number, s: number): void => {
    this.#seconds[this.#base + k] = s;
  };
  #total = 0;

  constructor(
    private readonly robots: readonly FleetRobot[],
    private readonly segments: readonly (readonly PlannedAction[])[],
    private readonly order: ExecutionOrder,
    private readonly times: ActionTimes,
    private readonly floor: Floor,
    private readonly overheadS: number,
  ) {
    this.#pos = robots.map((r) => r.location);
    this.#busy = new Float64Array(robots.length);
    this.#gaps = new Float64Array(robots.length);
    this.#uses = new Int32Array(robots.length);
    this.#mine = robots.map(() => []);
    const { offsets, position } = layoutOf(segments, order);
    const n = position.length;
    this.#offsets = offsets;
    this.#position = position;
    // One allocation for the per-action numbers (a bound is made per variant searched).
    const numbers = new Float64Array(2 * n);
    this.#seconds = numbers.subarray(0, n);
    this.#scratch = numbers.subarray(n);
    this.#sorted = new Int32Array(n);
  }

  total(): number {
    return this.#total;
  }

  /** How many segments robot `i` serves so far. */
  uses(i: number): number {
    return this.#uses[i]!;
  }

  /** Robot `i` takes segment `j`, whose places are as `place` says at this depth (durations from `times`, default the bound's). */
  push(i: number, j: number, place: (term: string) => Place, times: ActionTimes = this.times): void {
    const r = this.robots[i]!;
    const u = this.#undo[this.#depth];
    if (u) {
      u.robot = i;
      u.segment = j;
      u.pos = this.#pos[i];
      u.busy = this.#busy[i]!;
      u.gaps = this.#gaps[i]!;
      u.total = this.#total;
    } else
      this.#undo.push({
        robot: i,
        segment: j,
        pos: this.#pos[i],
        busy: this.#busy[i]!,
        gaps: this.#gaps[i]!,
        total: this.#total,
      });
    this.#depth++;
    const base = this.#offsets[j]!;
    this.#base = base;
    const walk = walkSegment(
      r,
      this.segments[j]!,
      this.#pos[i],
      place,
      times,
      this.floor,
      this.overheadS,
      this.#record,
    );
    const mine = this.#mine[i]!;
    for (let k = 0; k < this.segments[j]!.length; k++) mine.push(this.#position[base + k]!);
    // What the robot contributed before this segment: nothing if unused, else queue, work and gaps.
    const before = this.#uses[i] === 0 ? 0 : r.queuedS + this.#busy[i]! + this.#gaps[i]!;
    this.#busy[i] = this.#busy[i]! + walk.seconds;
    this.#gaps[i] = mine.length > this.segments[j]!.length ? this.#forcedGaps(mine) : 0;
    this.#pos[i] = walk.end;
    this.#uses[i] = this.#uses[i]! + 1;
    this.#total += (r.queuedS + this.#busy[i]! + this.#gaps[i]! - before) * r.staticCost;
  }

  pop(): void {
    if (this.#depth === 0) return;
    const u = this.#undo[--this.#depth]!;
    const n = this.segments[u.segment]!.length;
    this.#mine[u.robot]!.length -= n;
    this.#seconds.fill(0, this.#offsets[u.segment]!, this.#offsets[u.segment]! + n);
    this.#pos[u.robot] = u.pos;
    this.#busy[u.robot] = u.busy;
    this.#gaps[u.robot] = u.gaps;
    this.#uses[u.robot] = this.#uses[u.robot]! - 1;
    this.#total = u.total;
  }

  /**
   * The least a robot waits between its actions: for each two of them that follow each other in
   * execution, the longest chain of actions between them that the later one waits for (seconds
   * known so far; actions nobody has yet count 0).
   */
  #forcedGaps(positions: readonly number[]): number {
    // Sorted by insertion: a robot has a handful of actions, and each segment's come in order.
    const sorted = this.#sorted;
    const m = positions.length;
    for (let k = 0; k < m; k++) {
      const x = positions[k]!;
      let q = k;
      while (q > 0 && sorted[q - 1]! > x) {
        sorted[q] = sorted[q - 1]!;
        q--;
      }
      sorted[q] = x;
    }
    const { order, waitsFor } = this.order;
    const reach = this.#scratch;
    let gaps = 0;
    for (let k = 1; k < m; k++) {
      const from = sorted[k - 1]!;
      const to = sorted[k]!;
      if (to === from + 1) continue;
      const a = order[from]!;
      // reach[p]: how long after `a` ends the action at position p can end at the earliest.
      for (let p = from + 1; p < to; p++) {
        const z = order[p]!;
        let best = -Infinity;
        for (const d of waitsFor[z]!) {
          const via =
            d === a ? 0 : this.#position[d]! > from && this.#position[d]! < to ? reach[this.#position[d]!]! : -Infinity;
          if (via > best) best = via;
        }
        reach[p] = best === -Infinity ? -Infinity : best + this.#seconds[z]!;
      }
      let gap = 0;
      for (const d of waitsFor[order[to]!]!) {
        const pd = this.#position[d]!;
        if (pd > from && pd < to && reach[pd]! > gap) gap = reach[pd]!;
      }
      gaps += gap;
    }
    return gaps;
  }
}

const layouts = new WeakMap<
  readonly (readonly PlannedAction[])[],
  { readonly offsets: readonly number[]; readonly position: Int32Array }
>();
/**
 * Where each segment's actions start in segment order, and each action's execution position: the
 * variant's alone, so kept per variant's segment list (the search makes a bound per variant, and
 * the runners-up one per exchanged robot).
 */
function layoutOf(
  segments: readonly (readonly PlannedAction[])[],
  order: ExecutionOrder,
): { readonly offsets: readonly number[]; readonly position: Int32Array } {
  let l = layouts.get(segments);
  if (!l) {
    let n = 0;
    const offsets = segments.map((s) => {
      const o = n;
      n += s.length;
      return o;
    });
    const position = new Int32Array(n);
    order.order.forEach((action, p) => {
      position[action] = p;
    });
    l = { offsets, position };
    layouts.set(segments, l);
  }
  return l;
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
export function workerCost(
  kb: KnowledgeBase,
  config: PlannerConfig,
  visits: readonly NodeVisit[],
): { readonly total: number; readonly steps: readonly WorkerStepCost[] } {
  let total = 0;
  let steps: WorkerStepCost[] | undefined;
  let home: string | undefined | null = null;
  for (const v of visits) {
    const w = v.workerStep;
    if (!w) continue;
    if (home === null) home = workerLocation(config, kb);
    const d =
      home !== undefined && w.location !== undefined && !w.location.startsWith('$') ? kb.distance(home, w.location) : 0;
    const walkS = Number.isFinite(d) ? 2 * d * config.worker.secondsPerMetre : 0;
    const seconds = (w.durationS ?? config.worker.stepS) + walkS;
    const cost = seconds * config.worker.weight;
    steps ??= [];
    steps.push({ key: v.key, task: v.task, node: v.node, seconds, walkS, cost });
    total += cost;
  }
  return { total, steps: steps ?? NO_STEPS };
}

const NO_STEPS: readonly WorkerStepCost[] = [];

/** The exact cost of a complete assignment and the timetable it implies. */
export interface AssignmentCost {
  readonly total: number;
  /** In the order the robots first appear in the segments. */
  readonly perRobot: readonly CostBreakdown[];
  /** Per action of the variant (segment order): start and end, seconds from now. */
  readonly start: Float64Array;
  readonly end: Float64Array;
}

/**
 * The cost of an assignment (thesis §6.3.2): per robot its runtime — the work queued on it, then
 * from its first action of this task to its last: its actions with travel and command overhead
 * ({@link walkSegment}, segment by segment) and the time it waits in between for other robots
 * while it is bound to the task — times its robot cost (static part plus a small location term
 * for the way to its first action), summed over the robots used. Waiting comes from the same list
 * schedule the executor follows ({@link timetable}).
 * @param segments the variant's segments' actions; their concatenation is the action order of `order`
 * @param robots the robot of each segment
 * @param location the bound location of every action's term
 */
export function assignmentCost(
  segments: readonly (readonly PlannedAction[])[],
  order: ExecutionOrder,
  robots: readonly FleetRobot[],
  location: (term: string) => string,
  times: ActionTimes,
  floor: Floor,
  config: PlannerConfig,
): AssignmentCost {
  const used: FleetRobot[] = [];
  const local = new Map<string, number>();
  const offsets: number[] = [];
  let n = 0;
  for (let j = 0; j < segments.length; j++) {
    offsets.push(n);
    n += segments[j]!.length;
    if (!local.has(robots[j]!.id)) {
      local.set(robots[j]!.id, used.length);
      used.push(robots[j]!);
    }
  }
  const seconds = new Float64Array(n);
  const robotOf = new Int32Array(n);
  const pos: Place[] = used.map((r) => r.location);
  const first: (string | undefined)[] = used.map(() => undefined);
  for (let j = 0; j < segments.length; j++) {
    const r = robots[j]!;
    const k = local.get(r.id)!;
    const actions = segments[j]!;
    const base = offsets[j]!;
    if (first[k] === undefined && actions.length) first[k] = location(actions[0]!.location);
    pos[k] = walkSegment(r, actions, pos[k], location, times, floor, config.actionOverheadS, (i, s) => {
      seconds[base + i] = s;
      robotOf[base + i] = k;
    }).end;
  }
  const { start, end } = timetable(
    order,
    robotOf,
    seconds,
    used.map((r) => r.queuedS),
  );
  const firstStart = new Float64Array(used.length).fill(Infinity);
  const lastEnd = new Float64Array(used.length);
  const busy = new Float64Array(used.length);
  for (let i = 0; i < n; i++) {
    const k = robotOf[i]!;
    if (start[i]! < firstStart[k]!) firstStart[k] = start[i]!;
    if (end[i]! > lastEnd[k]!) lastEnd[k] = end[i]!;
    busy[k] = busy[k]! + seconds[i]!;
  }
  const perRobot: CostBreakdown[] = [];
  let total = 0;
  used.forEach((r, k) => {
    const span = firstStart[k] === Infinity ? 0 : lastEnd[k]! - firstStart[k]!;
    const runtimeS = r.queuedS + span;
    const robotCost =
      r.staticCost +
      config.weights.location *
        (r.location !== undefined && first[k] !== undefined ? floor.remoteness(r.location, first[k]!) : 0);
    const cost = runtimeS * robotCost;
    perRobot.push({ robot: r.id, runtimeS, waitingS: Math.max(0, span - busy[k]!), robotCost, cost });
    total += cost;
  });
  return { total, perRobot, start, end };
}

function numericRecord(v: PropertyValue | undefined): Record<string, number> {
  const out: Record<string, number> = {};
  if (v !== null && typeof v === 'object' && !Array.isArray(v))
    for (const [k, x] of Object.entries(v)) if (typeof x === 'number') out[k] = x;
  return out;
}
