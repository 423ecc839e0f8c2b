import { taskFromFileData, taskToFileData, type CoreIssue, type TaskDefinition } from '@skillflow/core';
import type { TaskFileData } from '../api/client.ts';

/** The wire form of a task (its file's data) → the domain task; issues when the data is malformed. */
export function fromFileData(
  data: TaskFileData,
): { ok: true; task: TaskDefinition } | { ok: false; issues: readonly CoreIssue[] } {
  const r = taskFromFileData(data);
  return r.ok ? { ok: true, task: r.value } : { ok: false, issues: r.issues };
}

/** The domain task → the data the server writes into the task file. */
export function toFileData(task: TaskDefinition): TaskFileData {
  return taskToFileData(task) as unknown as TaskFileData;
}

/** Stable text of file data, for "is this what was saved?" checks. */
export function fingerprint(data: TaskFileData): string {
  return JSON.stringify(data);
}
