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
