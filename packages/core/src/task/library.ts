import type { TaskId } from '../ids.ts';
import type { CoreIssue } from '../issues.ts';
import type { KnowledgeBase } from '../kb/knowledgeBase.ts';
import type { SourceFile } from '../model/yamlSource.ts';
import type { TaskDefinition } from './model.ts';
import { loadTaskFile, type LoadedTask } from './taskFile.ts';
import { validateLibrary } from './validate.ts';

/** All tasks of a scenario, by id. The library is never modified by planning or execution. */
export class TaskLibrary {
  readonly #tasks: Map<TaskId, LoadedTask>;
  readonly #unreadable: ReadonlySet<string>;

  /** `unreadable`: ids of task files that could not be read (their errors are reported at the file). */
  constructor(tasks: Iterable<LoadedTask>, unreadable: Iterable<string> = []) {
    this.#tasks = new Map([...tasks].map((t) => [t.task.id, t]));
    this.#unreadable = new Set(unreadable);
  }

  /** Whether a task's file exists but could not be read: calls to it are not reported again. */
  unreadable(id: string): boolean {
    return this.#unreadable.has(id) && !this.#tasks.has(id as TaskId);
  }

  /** A planner's edit of a task (e.g. a sentence learnt from use); planning never calls it. */
  replace(task: LoadedTask): void {
    this.#tasks.set(task.task.id, task);
  }

  get(id: string): TaskDefinition | undefined {
    return this.#tasks.get(id as TaskId)?.task;
  }

  getLoaded(id: string): LoadedTask | undefined {
    return this.#tasks.get(id as TaskId);
  }

  ids(): TaskId[] {
    return [...this.#tasks.keys()];
  }

  tasks(): TaskDefinition[] {
    return [...this.#tasks.values()].map((t) => t.task);
  }
}

/**
 * Loads every task file and validates the whole library against the KB: every problem of every
 * file at once. `errors` empty means the library can be used; warnings do not block.
 */
export function loadTaskLibrary(files: readonly SourceFile[], kb: KnowledgeBase): { library: TaskLibrary; issues: CoreIssue[] } {
  const issues: CoreIssue[] = [];
  const loaded: LoadedTask[] = [];
  const seen = new Map<string, string>();
  const unreadable: string[] = [];
  for (const file of files) {
    const r = loadTaskFile(file);
    if (!r.ok) {
      issues.push(...r.issues);
      unreadable.push(file.path.replace(/^.*[\\/]/, '').replace(/\.ya?ml$/, ''));
      continue;
    }
    const prior = seen.get(r.value.task.id);
    if (prior) {
      issues.push({ code: 'duplicate_task', file: file.path, line: 1, message: `task id '${r.value.task.id}' is already used by ${prior}`, severity: 'error' });
      continue;
    }
    const expected = file.path.replace(/^.*[\\/]/, '').replace(/\.ya?ml$/, '');
    if (expected !== r.value.task.id) {
      issues.push({ code: 'task_id_mismatch', file: file.path, line: 1, message: `task id '${r.value.task.id}' differs from its file name '${expected}'`, severity: 'error' });
    }
    seen.set(r.value.task.id, file.path);
    loaded.push(r.value);
  }
  const library = new TaskLibrary(loaded, unreadable);
  issues.push(...validateLibrary(library, kb));
  return { library, issues };
}
