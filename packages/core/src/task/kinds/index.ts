import type { TaskId } from '../../ids.ts';
import type { NodeId, NodeType, TaskDefinition, TaskNode, Transition } from '../model.ts';
import { callKind } from './call.ts';
import { computationKind } from './computation.ts';
import { endKind } from './end.ts';
import { entryKind } from './entry.ts';
import { exceptionKind } from './exception.ts';
import { ifKind } from './if.ts';
import { interactionKind } from './interaction.ts';
import { logKind } from './log.ts';
import { parallelKind } from './parallel.ts';
import { robotKind } from './robot.ts';
import { selectorKind } from './selector.ts';
import { turnoverKind } from './turnover.ts';
import type { CreateNodeOptions, NodeHandle, NodeKind } from './types.ts';

/** The node of a given type. */
export type NodeOfType<T extends NodeType> = Extract<TaskNode, { readonly type: T }>;

/**
 * Every node kind, by type: the one place that knows which kinds exist. Order is palette and
 * schema order (`NODE_TYPES`).
 */
export const NODE_KINDS = {
  entry: entryKind,
  end: endKind,
  robot: robotKind,
  turnover: turnoverKind,
  interaction: interactionKind,
  computation: computationKind,
  if: ifKind,
  selector: selectorKind,
  parallel: parallelKind,
  call: callKind,
  exception: exceptionKind,
  log: logKind,
} as const satisfies { readonly [T in NodeType]: NodeKind<NodeOfType<T>> };

/** Every node type, in registry order. */
export const NODE_TYPES: readonly NodeType[] = Object.keys(NODE_KINDS) as NodeType[];

/** The registry's kinds as a list, in `NODE_TYPES` order. */
export const NODE_KIND_LIST: readonly NodeKind[] = NODE_TYPES.map((t) => NODE_KINDS[t] as unknown as NodeKind);

/** The kind module of a node (typed for that node). */
export function kindOf<N extends TaskNode>(node: N): NodeKind<N> {
  return NODE_KINDS[node.type as NodeType] as unknown as NodeKind<N>;
}

/** The kind module of a node type; undefined for a type that does not exist. */
/** What a node says to a person as written in the model, if it says anything (see NodeKind.spoken). */
export function spokenTextOf(node: TaskNode): string | undefined {
  return kindOf(node).spoken?.(node);
}

export function kindOfType(type: string): NodeKind | undefined {
  return Object.hasOwn(NODE_KINDS, type) ? (NODE_KINDS[type as NodeType] as unknown as NodeKind) : undefined;
}

/** Every outgoing handle of a node, connected or not (what the editor draws). */
export function handlesOf(node: TaskNode): readonly NodeHandle[] {
  return kindOf(node).handles(node);
}

/**
 * Outgoing transitions of a node: its connected handles. Generic graph algorithms use this and
 * never look at node types themselves.
 */
export function transitionsOf(node: TaskNode): Transition[] {
  const out: Transition[] = [];
  for (const h of kindOf(node).handles(node))
    if (h.target) out.push({ label: h.name, target: h.target, kind: h.kind, handle: h.id, path: h.path });
  return out;
}

/**
 * The node with `handle` pointing at `target` (undefined disconnects it; a list slot is then
 * removed); undefined when the node has no such handle. The editor turns a drawn edge into this.
 */
export function connectHandle<N extends TaskNode>(
  node: N,
  handle: string,
  target: NodeId | undefined,
  options?: { readonly insert?: boolean },
): N | undefined {
  return kindOf(node).connect(node, handle, target, options);
}

/** A new node of `type` with the kind's defaults (a robot node for `options.skill`). */
export function createNode<T extends NodeType>(type: T, id: string, options?: CreateNodeOptions): NodeOfType<T> {
  return (NODE_KINDS[type] as unknown as NodeKind<NodeOfType<T>>).create(id as NodeId, options);
}

/** Tasks a task calls directly (its subtask calls). */
export function calledTasks(task: TaskDefinition): TaskId[] {
  const out: TaskId[] = [];
  for (const n of task.nodes) {
    const calls = kindOf(n).calls;
    if (calls) out.push(...calls(n));
  }
  return out;
}

export { entryOf, entriesOf, isEntry } from './entry.ts';
