import { kindOf } from './kinds/index.ts';
import type { TaskLibrary } from './library.ts';

/**
 * iTax classes of a task (thesis §4.5.10, after Korsah et al.): in-schedule dependency (ID) when no
 * turnover, parallel or selector occurs in it or in any task it calls; cross-schedule (XD) with a
 * turnover or parallel node; complex (CD) as soon as a skill selector offers alternatives. Each
 * node kind declares what it contributes (`NodeKind.itax`).
 */
export type ITaxClass = 'ID' | 'XD' | 'CD';

const RANK: Readonly<Record<ITaxClass, number>> = { ID: 0, XD: 1, CD: 2 };

/** The iTax class of a task, its subtasks included. */
export function classifyTask(library: Pick<TaskLibrary, 'get'>, id: string): ITaxClass {
  let result: ITaxClass = 'ID';
  const seen = new Set<string>();
  const visit = (taskId: string): void => {
    if (seen.has(taskId)) return;
    seen.add(taskId);
    for (const n of library.get(taskId)?.nodes ?? []) {
      const kind = kindOf(n);
      if (kind.itax && RANK[kind.itax] > RANK[result]) result = kind.itax;
      for (const callee of kind.calls?.(n) ?? []) visit(callee);
    }
  };
  visit(id);
  return result;
}
