import { aboxChanges, readableChanges, type ReadableChange } from '../kb/diff.ts';
import { ROBOT_CONCEPT } from '../kb/builtins.ts';
import type { KbChange, KnowledgeBase } from '../kb/knowledgeBase.ts';
import { displayName } from '../kb/names.ts';
import { aggregate, formatTaskRequirement, simpleRequirement } from '../requirements.ts';
import type { ArgumentIssue } from '../task/argumentIssue.ts';
import { initializeTask, type TaskCall } from '../task/initialize.ts';
import type { TaskLibrary } from '../task/library.ts';
import {
  simulateVariants,
  type PlannedAction,
  type SimulationOptions,
  type SpeechEvent,
  type VariantChoice,
} from '../task/simulate.ts';

/**
 * Pre-flight (issue 16, "Try"): every path of a task simulated on a copy of the KB, before any
 * robot is asked — whether it gets to an end, what it changes in the KB, and which skills at which
 * places it needs. Pure; the planner's own simulation, listed instead of searched.
 */

export interface PreflightAction {
  readonly key: string;
  readonly nodeId: string;
  readonly taskId: string;
  readonly skill: string;
  /** A location id, or the open `$variable` the planner would bind. */
  readonly location: string;
}

export interface PreflightPath {
  /** Position in the order the paths were explored (the planner's order). */
  readonly index: number;
  /** The variant's index, for a path that gets to an end (the plan's `variant.index`). */
  readonly variant?: number;
  /** The decisions that make this path: selector branches, assumptions about open places. */
  readonly choices: readonly string[];
  readonly ok: boolean;
  readonly problem?: { readonly code: string; readonly message: string; readonly node: string };
  /** What the path changes in the KB, instances by display name. */
  readonly kbChanges: readonly ReadableChange[];
  /** The skill × location requirement, one robot requirement per segment (Definition 7). */
  readonly requirement: string;
  readonly actions: readonly PreflightAction[];
  /**
   * Qualified keys of the nodes the path goes through, in order: its robot actions, the calls they
   * sit in, its decisions, the nodes that spoke or wrote to the KB.
   */
  readonly nodes: readonly string[];
}

export interface Preflight {
  readonly task: string;
  readonly paths: readonly PreflightPath[];
  /** More paths exist than `maxPaths`. */
  readonly truncated: boolean;
}

export interface PreflightOptions {
  /** Paths listed at most (default 200). */
  readonly maxPaths?: number;
  readonly simulation?: SimulationOptions;
  /** Language of display names. */
  readonly lang?: string;
}

export function preflightTask(
  library: TaskLibrary,
  kb: KnowledgeBase,
  call: TaskCall,
  options: PreflightOptions = {},
):
  | { ok: true; value: Preflight }
  | { ok: false; issue: { code: 'invalid_arguments'; message: string; arguments: readonly ArgumentIssue[] } } {
  const init = initializeTask(library, kb, call);
  if (!init.ok)
    return {
      ok: false,
      issue: {
        code: 'invalid_arguments',
        message: init.issues.map((i) => i.message).join('; '),
        arguments: init.issues,
      },
    };
  const maxPaths = options.maxPaths ?? 200;
  const paths: PreflightPath[] = [];
  let truncated = false;
  for (const o of simulateVariants(library, kb, init.value, options.simulation)) {
    if (paths.length >= maxPaths) {
      truncated = true;
      break;
    }
    const index = paths.length;
    if (o.kind === 'variant') {
      const v = o.variant;
      const name = (id: string) => {
        const thing = v.finalKb.getInstance(id) ?? kb.getInstance(id);
        return thing ? displayName(thing, options.lang) : id;
      };
      paths.push({
        index,
        variant: v.index,
        choices: v.choices.map((c) => c.label),
        ok: true,
        kbChanges: readableChanges(
          aboxChanges(kb, v.finalKb).filter((c) => !standIn(kb, c)),
          name,
        ),
        requirement: formatTaskRequirement(v.requirement),
        actions: v.actions.map(actionView),
        nodes: visitedNodes(v.actions, v.choices, v.messages, v.writes),
      });
    } else {
      const p = o.problem;
      const actions = p.actions ?? [];
      // Up to the problem: the segments' requirements so far.
      const segments = [...new Set(actions.map((a) => a.segment))].map((s) =>
        aggregate(actions.filter((a) => a.segment === s).map((a) => simpleRequirement(a.skill, [a.location]))),
      );
      paths.push({
        index,
        choices: p.choices.map((c) => c.label),
        ok: false,
        problem: { code: p.code, message: p.message, node: p.node },
        kbChanges: [],
        requirement: formatTaskRequirement(segments),
        actions: actions.map(actionView),
        nodes: [...visitedNodes(actions, p.choices, [], []).filter((n) => n !== p.node), p.node],
      });
    }
  }
  return { ok: true, value: { task: call.task, paths, truncated } };
}

/**
 * Simulation stands in an instance for "the robot of segment n" (who it is, the planner decides
 * later); its appearance is no change of the KB a person would see.
 */
function standIn(kb: KnowledgeBase, c: KbChange): boolean {
  return (
    c.type !== 'property_set' &&
    !kb.getInstance(c.instance.id) &&
    c.instance.concepts.some((k) => kb.tbox.resolve(k) === kb.tbox.resolve(ROBOT_CONCEPT))
  );
}

function actionView(a: PlannedAction): PreflightAction {
  return { key: a.key, nodeId: a.node, taskId: a.task, skill: a.skill, location: a.location };
}

/** `to_station:one_go` → `to_station:` (the calls a node sits in); '' at the top. */
function prefixOf(key: string): string {
  const i = key.lastIndexOf(':');
  return i < 0 ? '' : key.slice(0, i + 1);
}

/**
 * The nodes of a path in order, from what the simulation records of it: the robot actions in
 * order, each call node before the first node inside it, KB writes after the actions they follow,
 * and decisions and spoken texts before the first action of the call they sit in.
 * TODO(execution helper): simulation is to record every visited node; use that list when it lands.
 */
function visitedNodes(
  actions: readonly PlannedAction[],
  choices: readonly VariantChoice[],
  messages: readonly SpeechEvent[],
  writes: readonly { readonly node: string; readonly after: readonly string[] }[],
): string[] {
  const position = new Map(actions.map((a, i) => [a.key, i] as const));
  // Items placed before action i (i = actions.length: after the last).
  const before = new Map<number, string[]>();
  const put = (i: number, node: string) => before.set(i, [...(before.get(i) ?? []), node]);
  let cursor = 0;
  for (const node of [...choices.map((c) => c.node), ...messages.map((m) => m.node)]) {
    const prefix = prefixOf(node);
    let i = cursor;
    while (
      i < actions.length &&
      prefixOf(actions[i]!.key) !== prefix &&
      !(prefix && actions[i]!.key.startsWith(prefix))
    )
      i++;
    if (i === actions.length) i = Math.min(cursor, actions.length);
    put(i, node);
    cursor = i;
  }
  for (const w of writes) put(Math.max(-1, ...w.after.map((k) => position.get(k) ?? -1)) + 1, w.node);
  const out: string[] = [];
  const seen = new Set<string>();
  const add = (node: string) => {
    // The call nodes a node sits in come first: `to_station:one_go` is inside call `to_station`.
    const parts = node.split(':');
    for (let k = 1; k < parts.length; k++) {
      const call = parts.slice(0, k).join(':');
      if (!seen.has(call)) {
        seen.add(call);
        out.push(call);
      }
    }
    if (!seen.has(node)) {
      seen.add(node);
      out.push(node);
    }
  };
  for (let i = 0; i <= actions.length; i++) {
    for (const n of before.get(i) ?? []) add(n);
    if (i < actions.length) add(actions[i]!.key);
  }
  return out;
}
