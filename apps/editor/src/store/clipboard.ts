import type { TaskDefinition, TaskNode } from '@skillflow/core';
import { handlesOf, connectHandle } from '../model/registry.ts';
import { edits, type TaskChange } from '../model/edits.ts';
import { uniqueNodeId } from '../model/ids.ts';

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

/** The changes that paste the clipboard into `task`, and the ids of the pasted nodes. */
export function pasteChanges(task: TaskDefinition): { changes: TaskChange[]; ids: string[] } {
  let nodes: TaskNode[];
  try {
    nodes = (JSON.parse(localStorage.getItem(KEY) ?? '{}') as { nodes?: TaskNode[] }).nodes ?? [];
  } catch {
    nodes = [];
  }
  if (!Array.isArray(nodes) || nodes.length === 0) return { changes: [], ids: [] };
  const rename = new Map<string, string>();
  const taken = new Set<string>();
  for (const n of nodes) {
    const id = uniqueNodeId(task, n.id, taken);
    taken.add(id);
    rename.set(n.id, id);
  }
  const pasted = nodes.map((n) => {
    let node = { ...n, id: rename.get(n.id)! as TaskNode['id'], ...(n.position ? { position: { x: n.position.x + OFFSET, y: n.position.y + OFFSET } } : {}) } as TaskNode;
    // Handles in reverse: disconnecting a list slot (a branch) shifts the slots after it.
    for (const h of [...handlesOf(node)].reverse()) {
      if (!h.target) continue;
      const target = rename.get(h.target);
      const next = connectHandle(node, h.id, target as TaskNode['id'] | undefined);
      if (next) node = next;
    }
    return node;
  });
  return { changes: pasted.map((n) => edits.addNode(n)), ids: pasted.map((n) => n.id) };
}
