import type { CoreIssue } from '../issues.ts';

/**
 * A problem of a task graph, as data the editor can point at: the node, the transition (`edge`:
 * the node it leaves and its handle) and the field (`path` into the task's file data,
 * `['nodes', id, …]`); `file` and `line` when the task has a file.
 */
export interface TaskIssue extends CoreIssue {
  readonly node?: string;
  readonly edge?: { readonly source: string; readonly handle: string };
}
