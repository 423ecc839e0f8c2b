import type { TaskDefinition } from '@skillflow/core';

/** `base`, or `base_2`, `base_3`, … — the first id no node of the task has (nor `taken`). */
export function uniqueNodeId(task: TaskDefinition, base: string, taken: ReadonlySet<string> = new Set()): string {
  const clean = base.replace(/[^A-Za-z0-9_]/g, '_') || 'node';
  const used = new Set<string>([...task.nodes.map((n) => n.id as string), ...taken]);
  if (!used.has(clean)) return clean;
  const stem = clean.replace(/_\d+$/, '');
  for (let i = 2; ; i++) if (!used.has(`${stem}_${i}`)) return `${stem}_${i}`;
}
