import type { TaskDefinition, TaskIssue } from '@skillflow/core';

export type ValidatorRequest =
  | { readonly type: 'load'; readonly sources: Readonly<Record<string, unknown>> }
  | { readonly type: 'validate'; readonly id: number; readonly task: TaskDefinition };
export type ValidatorReply =
  | { readonly type: 'loaded' }
  | { readonly type: 'failed'; readonly message: string }
  | { readonly type: 'issues'; readonly id: number; readonly issues: readonly TaskIssue[] };

/**
 * The page's side of the validation worker: load the scenario once, then ask for the problems of
 * a graph; an answer for an older graph than the last one asked for is dropped.
 */
export class Validator {
  readonly #worker: Worker;
  #serial = 0;
  #waiting = new Map<number, (issues: readonly TaskIssue[]) => void>();
  #loaded: Promise<void>;
  #settle!: { ok: () => void; fail: (e: Error) => void };

  constructor() {
    this.#worker = new Worker(new URL('./validation.worker.ts', import.meta.url), {
      type: 'module',
      name: 'skillflow-validation',
    });
    this.#loaded = new Promise((ok, fail) => (this.#settle = { ok, fail }));
    this.#worker.onmessage = (e: MessageEvent<ValidatorReply>) => {
      const m = e.data;
      if (m.type === 'loaded') this.#settle.ok();
      else if (m.type === 'failed') this.#settle.fail(new Error(m.message));
      else {
        const done = this.#waiting.get(m.id);
        this.#waiting.delete(m.id);
        done?.(m.issues);
      }
    };
  }

  /** (Re)builds the worker's KB and library from the scenario's files. */
  load(sources: Readonly<Record<string, unknown>>): Promise<void> {
    this.#loaded = new Promise((ok, fail) => (this.#settle = { ok, fail }));
    this.#worker.postMessage({ type: 'load', sources } satisfies ValidatorRequest);
    return this.#loaded;
  }

  /** The problems of `task`; resolves to null when a newer graph was sent meanwhile. */
  async validate(task: TaskDefinition): Promise<readonly TaskIssue[] | null> {
    await this.#loaded;
    const id = ++this.#serial;
    return new Promise((resolve) => {
      this.#waiting.set(id, (issues) => resolve(id === this.#serial ? issues : null));
      this.#worker.postMessage({ type: 'validate', id, task } satisfies ValidatorRequest);
    });
  }
}
