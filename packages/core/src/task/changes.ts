import { taskId } from '../ids.ts';
import { writeNodeField } from './kinds/fields.ts';
import { handlesOf, kindOf } from './kinds/index.ts';
import type { FieldPath } from './kinds/types.ts';
import { nodeId, type NodeId, type TaskDefinition, type TaskNode } from './model.ts';

/**
 * Typed, reversible changes of a task graph (STYLE.md §6 rule 4, after xyflow's `NodeChange` and
 * tldraw's `RecordsDiff`): the editor's undo/redo, copy/paste and server sync all carry these.
 * Every change holds what it replaces, so `invertTaskChanges` needs nothing but the changes.
 */

/** A node position on the editor's canvas. */
export interface NodePosition {
  readonly x: number;
  readonly y: number;
}

/** A node added at `index` of the task's node list (file order). */
export interface NodeAddChange {
  readonly type: 'node_add';
  readonly node: TaskNode;
  readonly index: number;
}

/** A node removed from `index`; transitions into it are cleared by separate changes before it. */
export interface NodeRemoveChange {
  readonly type: 'node_remove';
  readonly node: TaskNode;
  readonly index: number;
}

/** A node's fields edited (same id). */
export interface NodeUpdateChange {
  readonly type: 'node_update';
  readonly from: TaskNode;
  readonly to: TaskNode;
}

/** A node dragged on the canvas. */
export interface NodeMoveChange {
  readonly type: 'node_move';
  readonly node: NodeId;
  readonly from?: NodePosition;
  readonly to?: NodePosition;
}

/** A node's id changed; every transition into it follows. */
export interface NodeRenameChange {
  readonly type: 'node_rename';
  readonly from: NodeId;
  readonly to: NodeId;
}

/**
 * One handle of a node pointed elsewhere (an edge drawn, moved or deleted). On a list slot
 * (`branch:1`), `from` undefined inserts a new slot and `to` undefined removes it. A robot
 * outcome that gets a transition takes its place in the skill's outcome order (what the editor
 * writes), so undo is exact for files in that order.
 */
export interface TransitionSetChange {
  readonly type: 'transition_set';
  readonly node: NodeId;
  readonly handle: string;
  readonly from?: NodeId;
  readonly to?: NodeId;
}

/** The task's own fields. */
export interface TaskProperties {
  readonly id: string;
  readonly description?: string;
}

/** The task's id or description edited. */
export interface TaskUpdateChange {
  readonly type: 'task_update';
  readonly from: TaskProperties;
  readonly to: TaskProperties;
}

/** Every change of a task graph, keyed by `type`. */
export type TaskChange =
  | NodeAddChange
  | NodeRemoveChange
  | NodeUpdateChange
  | NodeMoveChange
  | NodeRenameChange
  | TransitionSetChange
  | TaskUpdateChange;

/**
 * The task after `changes`, applied in order; `task` itself is not changed. Throws when a change
 * does not fit the task (its `from` is not what the task holds): that is a bug in whoever made
 * the changes (e.g. an undo stack out of step), never a user error.
 */
export function applyTaskChanges(task: TaskDefinition, changes: readonly TaskChange[]): TaskDefinition {
  let nodes = [...task.nodes];
  let props: TaskProperties = {
    id: task.id,
    ...(task.description !== undefined ? { description: task.description } : {}),
  };
  const indexOf = (id: string, change: TaskChange): number => {
    const i = nodes.findIndex((n) => n.id === id);
    if (i < 0) throw new Error(`${change.type}: task '${props.id}' has no node '${id}'`);
    return i;
  };
  for (const c of changes) {
    switch (c.type) {
      case 'node_add':
        if (nodes.some((n) => n.id === c.node.id))
          throw new Error(`node_add: task '${props.id}' already has a node '${c.node.id}'`);
        if (c.index < 0 || c.index > nodes.length)
          throw new Error(`node_add: index ${c.index} is outside 0..${nodes.length}`);
        nodes.splice(c.index, 0, c.node);
        break;
      case 'node_remove': {
        const i = indexOf(c.node.id, c);
        if (i !== c.index || !sameValue(nodes[i], c.node))
          throw new Error(`node_remove: node '${c.node.id}' is not the one the change removes`);
        nodes.splice(i, 1);
        break;
      }
      case 'node_update': {
        if (c.from.id !== c.to.id)
          throw new Error(`node_update: '${c.from.id}' → '${c.to.id}' changes the id; use node_rename`);
        const i = indexOf(c.from.id, c);
        if (!sameValue(nodes[i], c.from))
          throw new Error(`node_update: node '${c.from.id}' is not what the change updates`);
        nodes[i] = c.to;
        break;
      }
      case 'node_move': {
        const i = indexOf(c.node, c);
        const n = nodes[i]!;
        if (!sameValue(n.position, c.from))
          throw new Error(`node_move: node '${c.node}' is not at the position the change moves it from`);
        const { position: _old, ...rest } = n;
        nodes[i] = (c.to ? { ...rest, position: { x: c.to.x, y: c.to.y } } : rest) as TaskNode;
        break;
      }
      case 'node_rename': {
        const i = indexOf(c.from, c);
        if (nodes.some((n) => n.id === c.to))
          throw new Error(`node_rename: task '${props.id}' already has a node '${c.to}'`);
        nodes[i] = { ...nodes[i]!, id: c.to };
        nodes = nodes.map((n) => retarget(n, c.from, c.to));
        break;
      }
      case 'transition_set': {
        const i = indexOf(c.node, c);
        nodes[i] = setTransition(nodes[i]!, c);
        break;
      }
      case 'task_update':
        if (!sameValue(props, c.from))
          throw new Error(`task_update: task '${props.id}' is not what the change updates`);
        props = c.to;
        break;
      default:
        throw new Error(`unknown task change ${JSON.stringify(c satisfies never)}`);
    }
  }
  return {
    id: taskId(props.id),
    ...(props.description !== undefined ? { description: props.description } : {}),
    nodes,
  };
}

/** The changes that undo `changes` (in reverse order, each inverted). */
export function invertTaskChanges(changes: readonly TaskChange[]): TaskChange[] {
  return changes.map(invert).reverse();
}

function invert(c: TaskChange): TaskChange {
  switch (c.type) {
    case 'node_add':
      return { type: 'node_remove', node: c.node, index: c.index };
    case 'node_remove':
      return { type: 'node_add', node: c.node, index: c.index };
    case 'node_update':
      return { type: 'node_update', from: c.to, to: c.from };
    case 'node_move':
      return { type: 'node_move', node: c.node, ...(c.to ? { from: c.to } : {}), ...(c.from ? { to: c.from } : {}) };
    case 'node_rename':
      return { type: 'node_rename', from: c.to, to: c.from };
    case 'transition_set':
      return {
        type: 'transition_set',
        node: c.node,
        handle: c.handle,
        ...(c.to ? { from: c.to } : {}),
        ...(c.from ? { to: c.from } : {}),
      };
    case 'task_update':
      return { type: 'task_update', from: c.to, to: c.from };
    default:
      throw new Error(`unknown task change ${JSON.stringify(c satisfies never)}`);
  }
}

function setTransition(node: TaskNode, c: TransitionSetChange): TaskNode {
  const h = handlesOf(node).find((x) => x.id === c.handle);
  if (h?.adds)
    throw new Error(
      `transition_set: '${c.handle}' of node '${node.id}' stands for a new slot; make the change with connectChanges`,
    );
  // A list slot beyond the last one (or any slot when `from` is empty) is inserted, not replaced.
  const insert = c.from === undefined && (h === undefined || h.slot === true);
  if (!insert && h?.target !== c.from)
    throw new Error(
      `transition_set: '${c.handle}' of node '${node.id}' goes to '${h?.target ?? 'nothing'}', not to '${c.from ?? 'nothing'}'`,
    );
  const next = kindOf(node).connect(node, c.handle, c.to, { insert });
  if (!next) throw new Error(`transition_set: node '${node.id}' has no handle '${c.handle}'`);
  return next;
}

function retarget(node: TaskNode, from: NodeId, to: NodeId): TaskNode {
  let n = node;
  for (const h of handlesOf(node)) if (h.target === from) n = kindOf(n).connect(n, h.id, to)!;
  return n;
}

/** Structural equality of change payloads (plain data: objects, arrays, scalars). */
function sameValue(a: unknown, b: unknown): boolean {
  if (a === b) return true;
  if (a === null || b === null || typeof a !== 'object' || typeof b !== 'object') return false;
  if (Array.isArray(a) !== Array.isArray(b)) return false;
  const ka = Object.keys(a).filter((k) => (a as Record<string, unknown>)[k] !== undefined);
  const kb = Object.keys(b).filter((k) => (b as Record<string, unknown>)[k] !== undefined);
  if (ka.length !== kb.length) return false;
  return ka.every((k) => sameValue((a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k]));
}

// ——— Changes for what planners do in the editor ———

/** Adds a node at the end of the task (file order). */
export function addNodeChanges(task: TaskDefinition, node: TaskNode): TaskChange[] {
  return [{ type: 'node_add', node, index: task.nodes.length }];
}

/**
 * Removes nodes, and before that clears every transition of the remaining nodes that points at
 * them (a required one becomes unconnected, a branch slot goes), so one undo restores all.
 */
export function removeNodesChanges(task: TaskDefinition, ids: Iterable<string>): TaskChange[] {
  const gone = new Set<string>(ids);
  const changes: TaskChange[] = [];
  for (const n of task.nodes) {
    if (gone.has(n.id)) continue;
    // Last slot first, so that the slot numbers of the others stay valid.
    for (const h of [...handlesOf(n)].reverse())
      if (h.target !== undefined && gone.has(h.target))
        changes.push({ type: 'transition_set', node: n.id, handle: h.id, from: h.target });
  }
  task.nodes.forEach((n, index) => {
    if (gone.has(n.id))
      changes.push({
        type: 'node_remove',
        node: n,
        index: index - changes.filter((c) => c.type === 'node_remove').length,
      });
  });
  return changes;
}

/**
 * Points a node's handle at `target` (undefined deletes the edge): the change an edge drawn on
 * the canvas makes. A selector's "add branch" handle becomes a new slot.
 */
export function connectChanges(
  task: TaskDefinition,
  node: string,
  handle: string,
  target: string | undefined,
): TaskChange[] {
  const n = task.nodes.find((x) => x.id === node);
  if (!n) throw new Error(`connectChanges: task '${task.id}' has no node '${node}'`);
  const h = handlesOf(n).find((x) => x.id === handle);
  if (!h) throw new Error(`connectChanges: node '${node}' has no handle '${handle}'`);
  const to = target === undefined ? undefined : nodeId(target);
  if (h.adds) {
    if (to === undefined) return [];
    const after = kindOf(n).connect(n, h.id, to)!;
    const slot = handlesOf(after).find((x) => x.slot && x.target === to && sameValue(x.path, h.path))!;
    return [{ type: 'transition_set', node: n.id, handle: slot.id, to }];
  }
  if (h.target === to) return [];
  return [
    {
      type: 'transition_set',
      node: n.id,
      handle: h.id,
      ...(h.target ? { from: h.target } : {}),
      ...(to ? { to } : {}),
    },
  ];
}

/** Sets one inspector field of a node (undefined clears an optional one). */
export function updateNodeFieldChanges(
  task: TaskDefinition,
  node: string,
  path: FieldPath,
  value: unknown,
): TaskChange[] {
  const from = task.nodes.find((x) => x.id === node);
  if (!from) throw new Error(`updateNodeFieldChanges: task '${task.id}' has no node '${node}'`);
  const to = writeNodeField(from, path, value);
  return sameValue(from, to) ? [] : [{ type: 'node_update', from, to }];
}

/**
 * Pastes copied nodes (from this or another task): ids that are taken get a suffix (`grab_2`),
 * transitions between the pasted nodes follow them, transitions to nodes that were not copied
 * are left unconnected, and positions move by `offset`.
 */
export function pasteNodesChanges(
  task: TaskDefinition,
  nodes: readonly TaskNode[],
  offset: NodePosition = { x: 0, y: 0 },
): TaskChange[] {
  const taken = new Set<string>(task.nodes.map((n) => n.id));
  const ids = new Map<string, NodeId>();
  for (const n of nodes) {
    let id: string = n.id;
    for (let i = 2; taken.has(id); i++) id = `${n.id}_${i}`;
    taken.add(id);
    ids.set(n.id, nodeId(id));
  }
  return nodes.map((original, i): TaskChange => {
    let n: TaskNode = { ...original, id: ids.get(original.id)! };
    for (const h of [...handlesOf(n)].reverse()) {
      if (h.target === undefined) continue;
      n = kindOf(n).connect(n, h.id, ids.get(h.target))!;
    }
    if (n.position) n = { ...n, position: { x: n.position.x + offset.x, y: n.position.y + offset.y } };
    return { type: 'node_add', node: n, index: task.nodes.length + i };
  });
}
