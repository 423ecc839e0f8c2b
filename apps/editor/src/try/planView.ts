/**
 * A plan as the canvas and the Gantt chart show it, computed from the plan's JSON (pure, tested):
 * which robots work on each node of the open task, which open location variables the plan bound,
 * which robots refused there and why, and one row of bars per robot with driving as bars of its own.
 */
import type { TaskDefinition, TaskNode } from '@skillflow/core';
import type {
  PlanStepWire,
  PlanWire,
  PreflightPath,
  RefusalWire,
  RunnerUpWire,
  TravelWire,
  WorkerStepWire,
} from '../api/studio.ts';

/**
 * The node of the open task a qualified key belongs to: the key itself for a node of the task
 * (`inspect`, `inspect#2` on a second visit), the call node for anything inside a subtask
 * (`to_station:one_grab`, `bring/move_object:grab_a` → `to_station`, `bring`).
 */
export function topNodeOf(key: string): string {
  const cut = key.search(/[:/]/);
  const head = cut < 0 ? key : key.slice(0, cut);
  return head.replace(/#\d+$/, '');
}

/** Open location variables (`$location_B`) a node mentions anywhere in its fields. */
export function locationVariablesOf(node: TaskNode): string[] {
  const found = new Set<string>();
  const visit = (v: unknown): void => {
    if (typeof v === 'string') for (const m of v.matchAll(/\$[A-Za-z_][A-Za-z0-9_]*/g)) found.add(m[0]);
    else if (Array.isArray(v)) v.forEach(visit);
    else if (v && typeof v === 'object') for (const [k, x] of Object.entries(v)) if (k !== 'position') visit(x);
  };
  visit(node);
  return [...found];
}

export interface PlanNodeView {
  /** Robots doing the node's actions (a call node: all robots inside), in plan order; `WORKER_ROW` when it asks the worker. */
  readonly robots: readonly string[];
  /** Open variables of the node and the location the plan gave each. */
  readonly bindings: readonly { readonly variable: string; readonly location: string }[];
  readonly refusals: readonly RefusalWire[];
  /** The plan's steps under this node, in order. */
  readonly steps: readonly PlanStepWire[];
}

/** What the plan says about each node of `task` that it touches (nodes it does not touch are absent). */
export function planByNode(plan: PlanWire, task: TaskDefinition): Map<string, PlanNodeView> {
  const ids = new Set<string>(task.nodes.map((n) => n.id));
  const out = new Map<
    string,
    {
      robots: string[];
      bindings: { variable: string; location: string }[];
      refusals: RefusalWire[];
      steps: PlanStepWire[];
    }
  >();
  const entry = (id: string) => {
    let e = out.get(id);
    if (!e) {
      e = { robots: [], bindings: [], refusals: [], steps: [] };
      out.set(id, e);
    }
    return e;
  };
  for (const s of plan.steps) {
    const id = topNodeOf(s.key);
    if (!ids.has(id)) continue;
    const e = entry(id);
    e.steps.push(s);
    if (!e.robots.includes(s.robot)) e.robots.push(s.robot);
  }
  // The worker is a participant: the nodes that ask them carry them as the robots carry theirs.
  for (const w of plan.worker?.steps ?? []) {
    const id = topNodeOf(w.key);
    if (!ids.has(id)) continue;
    const e = entry(id);
    if (!e.robots.includes(WORKER_ROW)) e.robots.push(WORKER_ROW);
  }
  for (const r of plan.refusals ?? []) {
    const id = topNodeOf(r.key);
    if (!ids.has(id)) continue;
    const e = entry(id);
    // The same robot refusing the same thing in several candidate ways is one refusal to a person.
    if (!e.refusals.some((x) => x.robot === r.robot && x.reason === r.reason)) e.refusals.push(r);
  }
  for (const n of task.nodes) {
    const bound = locationVariablesOf(n).filter((v) => plan.bindings[v] !== undefined);
    if (bound.length) entry(n.id).bindings.push(...bound.map((v) => ({ variable: v, location: plan.bindings[v]! })));
  }
  return out;
}

/** Robots of the plan in the order they first appear (the legend's order). */
export function planRobots(plan: PlanWire): string[] {
  const seen: string[] = [];
  for (const s of plan.steps) if (!seen.includes(s.robot)) seen.push(s.robot);
  return seen;
}

export type GanttBar =
  | { readonly kind: 'action'; readonly step: PlanStepWire; readonly startS: number; readonly endS: number }
  | { readonly kind: 'travel'; readonly travel: TravelWire; readonly startS: number; readonly endS: number }
  | { readonly kind: 'worker'; readonly step: WorkerStepWire; readonly startS: number; readonly endS: number };

/** The Gantt row and canvas chip of the worker (no robot id can start with `@`). */
export const WORKER_ROW = '@worker';

/** The worker's colour in the chart and on the canvas: a slate no robot colour uses. */
export const WORKER_COLOUR = '#334155';

export interface GanttRow {
  /** The robot's id, or `WORKER_ROW` for the worker's own steps. */
  readonly robot: string;
  readonly bars: readonly GanttBar[];
  /** Seconds of work and of driving. */
  readonly busyS: number;
  readonly travelS: number;
}

/**
 * One row per robot, in legend order: each action a bar, each drive a bar of its own before the
 * action it leads to. A plan whose steps still include the drive in their time has the action's
 * bar start where the drive ends, so the two never overlap.
 */
export function ganttRows(plan: PlanWire): { rows: GanttRow[]; endS: number } {
  const travel = plan.travel ?? [];
  const rows = planRobots(plan).map((robot): GanttRow => {
    const bars: GanttBar[] = [];
    let busyS = 0;
    let travelS = 0;
    for (const t of travel.filter((x) => x.robot === robot && x.endS > x.startS)) {
      bars.push({ kind: 'travel', travel: t, startS: t.startS, endS: t.endS });
      travelS += t.endS - t.startS;
    }
    for (const s of plan.steps.filter((x) => x.robot === robot)) {
      const drive = travel.find((t) => t.beforeStep === s.key && t.robot === robot);
      const startS = drive ? Math.max(s.startS, Math.min(drive.endS, s.endS)) : s.startS;
      bars.push({ kind: 'action', step: s, startS, endS: s.endS });
      busyS += s.endS - startS;
    }
    bars.sort((a, b) => a.startS - b.startS || (a.kind === 'travel' ? -1 : 1));
    return { robot, bars, busyS, travelS };
  });
  // The worker is a participant of the plan: what it asks of them is a row of its own, last.
  const asked = plan.worker?.steps ?? [];
  if (asked.length) {
    const bars: GanttBar[] = asked.map((w) => ({ kind: 'worker', step: w, startS: w.startS, endS: w.endS }));
    rows.push({ robot: WORKER_ROW, bars, busyS: asked.reduce((n, w) => n + w.endS - w.startS, 0), travelS: 0 });
  }
  const endS = Math.max(plan.estimatedDurationS || 0, ...rows.flatMap((r) => r.bars.map((b) => b.endS)), 0);
  return { rows, endS };
}

/** Ticks for a time axis of `endS` seconds that fit `px` pixels (about one per 80 px, on round steps). */
export function timeTicks(endS: number, px: number): number[] {
  if (endS <= 0 || px <= 0) return [0];
  const want = Math.max(2, Math.floor(px / 80));
  const raw = endS / want;
  const steps = [1, 2, 5, 10, 15, 20, 30, 60, 120, 300, 600, 900, 1800, 3600];
  const step = steps.find((s) => s >= raw) ?? Math.ceil(raw / 3600) * 3600;
  const ticks: number[] = [];
  for (let t = 0; t <= endS + 1e-9; t += step) ticks.push(Math.round(t * 1000) / 1000);
  return ticks;
}

/** `95 s`, `2 min 31 s`, `1 h 4 min`: a duration as a planner reads it. */
export function formatSeconds(s: number): string {
  if (!Number.isFinite(s)) return '–';
  const r = Math.round(s);
  if (r < 60) return `${s < 10 && s !== r ? s.toFixed(1) : r} s`;
  if (r < 3600) return `${Math.floor(r / 60)} min${r % 60 ? ` ${r % 60} s` : ''}`;
  return `${Math.floor(r / 3600)} h${Math.floor((r % 3600) / 60) ? ` ${Math.floor((r % 3600) / 60)} min` : ''}`;
}

/** The nodes of the open task a pre-flight path visits (qualified keys → top-level ids), in order. */
export function pathNodes(path: PreflightPath, task: TaskDefinition): string[] {
  const ids = new Set<string>(task.nodes.map((n) => n.id));
  const out: string[] = [];
  for (const k of path.nodes) {
    const id = topNodeOf(k);
    if (ids.has(id) && !out.includes(id)) out.push(id);
  }
  return out;
}

/** What a text per language says in `lang`, else in English, else in any language it has. */
export function textIn(text: Readonly<Record<string, string>> | string | undefined, lang: string): string {
  if (text === undefined) return '';
  if (typeof text === 'string') return text;
  return text[lang] ?? text['en'] ?? Object.values(text)[0] ?? '';
}

/** What a runner-up does differently from the plan, as data a sentence in any language is made of. */
export interface RunnerUpDifference {
  readonly extraCost: number;
  /** Robots it uses and the plan does not, and the other way round (ids). */
  readonly uses: readonly string[];
  readonly insteadOf: readonly string[];
  /** The plan leaves it all to the worker and this way has robots do it. */
  readonly insteadOfWorker: boolean;
  /** The same robots on another way through the task. */
  readonly otherWay: boolean;
  /** Places it binds otherwise than the plan. */
  readonly otherBindings: readonly { readonly variable: string; readonly location: string }[];
}

/**
 * How a runner-up differs from the chosen plan, from the plan's data alone (the server's `why` is
 * an English sentence; this is what the other languages' sentence is made of).
 */
export function runnerUpDifference(plan: PlanWire, r: RunnerUpWire): RunnerUpDifference {
  const mine = new Set(plan.steps.map((s) => s.robot));
  const theirs = new Set(r.assignment.filter((x) => x !== '·'));
  const uses = [...theirs].filter((x) => !mine.has(x)).sort();
  const insteadOf = [...mine].filter((x) => !theirs.has(x)).sort();
  const extraCost = r.extraCost ?? Math.round((r.cost - plan.cost.total) * 1000) / 1000;
  const otherBindings = Object.entries(r.bindings)
    .filter(([v, l]) => plan.bindings[v] !== l)
    .map(([variable, location]) => ({ variable, location }));
  const sameRobots = uses.length === 0 && insteadOf.length === 0;
  return {
    extraCost,
    uses,
    insteadOf,
    insteadOfWorker: mine.size === 0 && (plan.worker?.steps.length ?? 0) > 0 && theirs.size > 0,
    otherWay: sameRobots && r.variant !== plan.variant.index,
    otherBindings,
  };
}

/**
 * A qualified node key as a person reads it: the open task's node by its label (else its id), a
 * node inside a subtask after it (`bring the object to the station › one_grab`), a second visit
 * numbered (`inspect (2)`).
 */
export function nodeKeyLabel(key: string, task: TaskDefinition | null | undefined): string {
  const top = topNodeOf(key);
  const node = task?.nodes.find((n) => n.id === top);
  const base = node?.label?.trim() || top;
  const rest = key.slice(key.search(/[:/]/) < 0 ? key.length : key.search(/[:/]/));
  const visit = /^#(\d+)/.exec(key.slice(top.length))?.[1];
  const inner = rest
    ? rest
        .split(/[:/]/)
        .pop()!
        .replace(/#(\d+)$/, ' ($1)')
    : '';
  return `${base}${visit ? ` (${visit})` : ''}${inner ? ` › ${inner}` : ''}`;
}
