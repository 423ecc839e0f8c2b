import { taskToFileData, type CoreIssue, type TaskLibrary } from '@skillflow/core';
import type { TaskFileData } from '@skillflow/editor/layout';
import { RequestThread } from '../threads/requestThread.ts';

export type Positions = Readonly<Record<string, { readonly x: number; readonly y: number }>>;

/** A task's automatic layout: every node's position and how long elkjs took, or the file's problems. */
export type LaidOut =
  | { readonly ok: true; readonly positions: Positions; readonly ms: number }
  | { readonly ok: false; readonly issues: readonly CoreIssue[] };

/**
 * The editor's automatic layout (elkjs, `apps/editor/src/canvas/layout.ts`), run by the server for
 * the browser, as Eclipse Sprotty runs ELK in its server. elkjs is 1.5 MB of compiled Java whose
 * first layout runs unoptimized: in a fresh page it took most of a second before anything was
 * drawn. Here it is loaded once, warmed on the scenario's own tasks, and then lays out a 300-node
 * task in about a tenth of that, in a thread of its own so the event loop never waits for it.
 */
export class TaskLayout {
  readonly #thread = new RequestThread<{ readonly data: TaskFileData }, LaidOut>(
    new URL('./thread.ts', import.meta.url),
    'layout thread',
  );

  /** A layout that takes longer than `timeoutMs` (a 2,000-node task takes about 2 s) stops the thread; the next one starts it again. */
  arrange(data: TaskFileData, timeoutMs = 20_000): Promise<LaidOut> {
    return this.#thread.call({ data }, timeoutMs);
  }

  /**
   * Lays out every task of the library, a few rounds, so that elkjs's code is compiled before the
   * first planner opens one (the first layouts of a fresh engine are several times slower).
   */
  async warmUp(library: TaskLibrary, stop: () => boolean, rounds = 3): Promise<void> {
    for (let round = 0; round < rounds; round++)
      for (const task of library.tasks()) {
        if (stop()) return;
        try {
          await this.arrange(taskToFileData(task) as unknown as TaskFileData);
        } catch (e) {
          // Closing the server ends the thread under a warm-up: not a failure worth telling.
          if (stop()) return;
          throw e;
        }
      }
  }

  close(): Promise<void> {
    return this.#thread.close();
  }
}
