/**
 * The graph edits the editor makes, as core's typed reversible task changes. Every edit of the
 * canvas and the inspector goes through core's change builders, and undo/redo replays their
 * inverses; nothing edits a task in place and nothing snapshots it.
 */
import {
  applyTaskChanges,
  invertTaskChanges,
  nodeId,
  type TaskChange,
  type TaskDefinition,
  type TaskNode,
} from '@skillflow/core';

export type { TaskChange };
export {
  addNodeChanges,
  removeNodesChanges,
  connectChanges,
  updateNodeFieldChanges,
  pasteNodesChanges,
} from '@skillflow/core';

/** A node dragged to `p` (positions are part of the task, so moving is an undoable edit too). */
export function moveChange(node: TaskNode, p: { x: number; y: number }): TaskChange {
  return {
    type: 'node_move',
    node: node.id,
    ...(node.position ? { from: node.position } : {}),
    to: { x: Math.round(p.x), y: Math.round(p.y) },
  };
}

/** A node's id changed; transitions into it follow. */
export function renameChange(from: string, to: string): TaskChange {
  return { type: 'node_rename', from: nodeId(from), to: nodeId(to) };
}

/** The task after `changes`, and the changes that undo them. */
export function applyEdits(
  task: TaskDefinition,
  changes: readonly TaskChange[],
): { task: TaskDefinition; inverse: TaskChange[] } {
  return { task: applyTaskChanges(task, changes), inverse: invertTaskChanges(changes) };
}

/**
 * Where the working copy's nodes came from: per node id that is not the one it has in the saved
 * version, the saved node it is (renamed), or null (added since, or its id freed by a rename or a
 * removal). Ids not listed are the saved nodes of that id. The server moves a renamed node's
 * translations to its new id (`renames` of a save), so their lineage must survive every edit,
 * undo and redo between two saves.
 */
export type NodeOrigins = ReadonlyMap<string, string | null>;

/** A removed node's origin, for the undo that adds that very node back (changes are values: the undo carries it). */
const removedOrigins = new WeakMap<TaskNode, string | null>();

/** The origins after `changes` were applied; `saved` are the node ids of the saved version. */
export function followOrigins(
  origins: NodeOrigins,
  changes: readonly TaskChange[],
  saved: ReadonlySet<string>,
): NodeOrigins {
  let next: Map<string, string | null> | undefined;
  const originOf = (id: string) => ((next ?? origins).has(id) ? (next ?? origins).get(id)! : saved.has(id) ? id : null);
  for (const c of changes) {
    if (c.type !== 'node_rename' && c.type !== 'node_add' && c.type !== 'node_remove') continue;
    next ??= new Map(origins);
    if (c.type === 'node_rename') {
      next.set(c.to, originOf(c.from));
      next.set(c.from, null);
    } else if (c.type === 'node_remove') {
      removedOrigins.set(c.node, originOf(c.node.id));
      next.set(c.node.id, null);
    } else {
      // Undoing a removal adds the removed node itself back: it is the node it was.
      next.set(c.node.id, removedOrigins.get(c.node) ?? null);
    }
  }
  if (!next) return origins;
  // Back where it started (undo): nothing to say about it.
  for (const [id, o] of next) if (o === id) next.delete(id);
  return next;
}

/** The renames a save names: saved node → its id now, for the nodes the task still has. */
export function renamesOf(origins: NodeOrigins, task: TaskDefinition): { from: string; to: string }[] {
  const ids = new Set(task.nodes.map((n) => n.id as string));
  return [...origins].flatMap(([to, from]) => (from !== null && from !== to && ids.has(to) ? [{ from, to }] : []));
}
