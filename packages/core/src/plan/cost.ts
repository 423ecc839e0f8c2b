import type { Capability } from '../ids.ts';
import type { KnowledgeBase, Robot } from '../kb/knowledgeBase.ts';
import type { PropertyValue } from '../kb/values.ts';
import type { PlannedAction } from '../task/simulate.ts';
import type { PlannerConfig } from './config.ts';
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

/** Lower bound of a segment's work for a robot: its action durations without any travel. */
export function segmentWorkLowerBound(r: FleetRobot, actions: readonly PlannedAction[], overheadS: number): number {
  let s = 0;
  for (const a of actions) s += overheadS + (a.skill === 'move' ? 0 : actionSeconds(r, a.skill));
  return s;
}

/**
 * The cost of an assignment (thesis §6.3.2): per robot, the runtime (queued work, travel and its
 * actions in order) times its robot cost (static part plus a small location term for the way to
 * its first action); summed over the robots used. `location(term)` resolves bound variables;
 * an unresolved (open) location adds no travel, which keeps partial costs a lower bound.
 */
export function assignmentCost(
  kb: KnowledgeBase,
  config: PlannerConfig,
  segments: readonly (readonly PlannedAction[])[],
  robots: readonly (FleetRobot | undefined)[],
  location: (term: string) => string | undefined,
  maxDistance: number,
): { total: number; perRobot: CostBreakdown[] } {
  const state = new Map<string, { r: FleetRobot; pos: string | undefined; runtime: number; first: string | undefined; firstKnown: boolean }>();
  segments.forEach((actions, i) => {
    const r = robots[i];
    if (!r) return;
    let st = state.get(r.id);
    if (!st) {
      st = { r, pos: r.location, runtime: r.queuedS, first: undefined, firstKnown: false };
      state.set(r.id, st);
    }
    for (const a of actions) {
      const at = location(a.location);
      if (!st.firstKnown) {
        st.first = at;
        st.firstKnown = true;
      }
      if (a.skill === 'move' || (r.mobile && at !== undefined && st.pos !== undefined && at !== st.pos)) {
        if (at !== undefined && st.pos !== undefined) {
          const d = kb.distance(st.pos, at);
          if (Number.isFinite(d)) st.runtime += d * r.secondsPerMetre;
        }
      }
      st.runtime += config.actionOverheadS + (a.skill === 'move' ? 0 : actionSeconds(r, a.skill));
      if (at !== undefined) st.pos = at;
      else if (a.skill === 'move') st.pos = undefined;
    }
  });
  const perRobot: CostBreakdown[] = [];
  let total = 0;
  for (const st of state.values()) {
    const travel = st.first !== undefined && st.r.location !== undefined && maxDistance > 0 ? Math.min(1, kb.distance(st.r.location, st.first) / maxDistance) : 0;
    const robotCost = st.r.staticCost + config.weights.location * (Number.isFinite(travel) ? travel : 1);
    const cost = st.runtime * robotCost;
    perRobot.push({ robot: st.r.id, runtimeS: st.runtime, robotCost, cost });
    total += cost;
  }
  return { total, perRobot };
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
