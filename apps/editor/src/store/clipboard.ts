import type { TaskDefinition, TaskNode } from '@skillflow/core';
import { pasteNodesChanges, type TaskChange } from '../model/edits.ts';

/**
 * Copy and paste of nodes, within a task and between tasks (the clipboard lives in localStorage,
 * so it also crosses tabs). Pasted nodes get fresh ids where theirs are taken; transitions among
 * the copied nodes follow the renaming, transitions to nodes that were not copied are cut.
 */
const KEY = 'skillflow.clipboard';
const OFFSET = 40;

export function copyNodes(task: TaskDefinition, ids: readonly string[]): number {
  const nodes = task.nodes.filter((n) => ids.includes(n.id));
  if (!nodes.length) return 0;
  localStorage.setItem(KEY, JSON.stringify({ nodes }));
  return nodes.length;
}

export function hasClipboard(): boolean {
  return localStorage.getItem(KEY) !== null;
}

/** The changes that paste the clipboard into `task` (core's paste), and the ids of the pasted nodes. */
export function pasteChanges(task: TaskDefinition): { changes: TaskChange[]; ids: string[] } {
  let nodes: TaskNode[];
  try {
    nodes = (JSON.parse(localStorage.getItem(KEY) ?? '{}') as { nodes?: TaskNode[] }).nodes ?? [];
  } catch {
    nodes = [];
  }
  if (!Array.isArray(nodes) || nodes.length === 0) return { changes: [], ids: [] };
  const changes = pasteNodesChanges(task, nodes, { x: OFFSET, y: OFFSET });
  return { changes, ids: changes.flatMap((c) => (c.type === 'node_add' ? [c.node.id as string] : [])) };
}
