import type { TaskLibrary } from './library.ts';

/**
 * iTax classes of a task (thesis §4.5.10, after Korsah et al.): in-schedule dependency (ID) when no
 * turnover, parallel or selector occurs in it or in any task it calls; cross-schedule (XD) with a
 * turnover or parallel node; complex (CD) as soon as a skill selector offers alternatives.
 */
export type ITaxClass = 'ID' | 'XD' | 'CD';

export function classifyTask(library: TaskLibrary, id: string): ITaxClass {
  let result: ITaxClass = 'ID';
  const seen = new Set<string>();
  const visit = (taskId: string): void => {
    if (seen.has(taskId)) return;
    seen.add(taskId);
    for (const n of library.get(taskId)?.nodes ?? []) {
      if (n.type === 'selector') result = 'CD';
      else if ((n.type === 'turnover' || n.type === 'parallel') && result === 'ID') result = 'XD';
      else if (n.type === 'call') visit(n.task);
    }
  };
  visit(id);
  return result;
}
