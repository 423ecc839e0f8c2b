import { TaskLibrary, type LoadedTask, type TaskDefinition, type TaskId } from '@skillflow/core';

/**
 * The task library the running server shares between the executor, the dialogue and the editor
 * API: the same object for all of them, whose tasks change when the editor saves or a file changes
 * on disk. Core's `TaskLibrary` can replace a task but not remove one; this one can.
 */
export class LiveTaskLibrary extends TaskLibrary {
  readonly #tasks = new Map<string, LoadedTask>();

  constructor(tasks: Iterable<LoadedTask>) {
    const list = [...tasks];
    super(list);
    for (const t of list) this.#tasks.set(t.task.id, t);
  }

  static of(library: TaskLibrary): LiveTaskLibrary {
    return new LiveTaskLibrary(library.ids().map((id) => library.getLoaded(id)!));
  }

  override replace(task: LoadedTask): void {
    super.replace(task);
    this.#tasks.set(task.task.id, task);
  }

  remove(id: string): void {
    this.#tasks.delete(id);
  }

  override get(id: string): TaskDefinition | undefined {
    return this.#tasks.get(id)?.task;
  }

  override getLoaded(id: string): LoadedTask | undefined {
    return this.#tasks.get(id);
  }

  override ids(): TaskId[] {
    return [...this.#tasks.values()].map((t) => t.task.id);
  }

  override tasks(): TaskDefinition[] {
    return [...this.#tasks.values()].map((t) => t.task);
  }

  /** The loaded tasks, e.g. to build a candidate library that has one of them changed. */
  loaded(): LoadedTask[] {
    return [...this.#tasks.values()];
  }
}
