import type { TaskId } from '../ids.ts';
import type { TaskDefinition } from './model.ts';
import type { LoadedTask } from './taskFile.ts';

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
