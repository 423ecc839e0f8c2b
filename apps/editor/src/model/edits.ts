/**
 * The graph edits the editor makes, as core's typed reversible task changes. Every edit of the
 * canvas and the inspector goes through these builders, and undo/redo replays their inverses;
 * nothing edits a task in place and nothing snapshots it.
 */
import { applyTaskChanges, invertTaskChanges, type TaskChange, type TaskDefinition, type TaskNode } from '@skillflow/core';

export type { TaskChange };

export const edits = {
  addNode: (node: TaskNode, index?: number): TaskChange => ({ type: 'node_add', node, ...(index !== undefined ? { index } : {}) }) as TaskChange,
  removeNode: (node: TaskNode): TaskChange => ({ type: 'node_remove', node }) as TaskChange,
  updateNode: (before: TaskNode, after: TaskNode): TaskChange => ({ type: 'node_update', before, after }) as TaskChange,
  renameNode: (from: string, to: string): TaskChange => ({ type: 'node_rename', from, to }) as TaskChange,
};

/** The task after `changes`, and the changes that undo them. */
export function applyEdits(task: TaskDefinition, changes: readonly TaskChange[]): { task: TaskDefinition; inverse: TaskChange[] } {
  const inverse = invertTaskChanges(task, changes);
  return { task: applyTaskChanges(task, changes), inverse: [...inverse] };
}
