import { Worker } from 'node:worker_threads';
import type { NluParse, TrainingCorpus } from '@skillflow/core';
import type { NluEngine } from '../nlu/engine.ts';

/**
 * The embedded NLU engine in a worker thread, so that training (after an adopted utterance, up
 * to a second of CPU) never blocks the event loop: `/api/health`, the executor and MQTT stay
 * responsive while it trains. Parses go to the same thread; while it trains they wait at most
 * one language's training, since the engine yields between languages and keeps answering with
 * the previous models until the new ones are complete. A worker that dies is started again and
 * retrained with the last corpora.
 */
export class WorkerNluEngine implements NluEngine {
  readonly kind = 'embedded';
  #worker: Worker | undefined;
  #next = 0;
  readonly #pending = new Map<number, { resolve: (v: unknown) => void; reject: (e: Error) => void }>();
  #corpora: readonly TrainingCorpus[] | undefined;
  #closed = false;

  train(corpora: readonly TrainingCorpus[]): Promise<void> {
    this.#corpora = corpora;
    return this.#call({ kind: 'train', corpora }) as Promise<void>;
  }

  parse(text: string, lang: string): Promise<NluParse> {
    return this.#call({ kind: 'parse', text, lang }) as Promise<NluParse>;
  }

  async close(): Promise<void> {
    this.#closed = true;
    const w = this.#worker;
    this.#worker = undefined;
    await w?.terminate();
  }

  #call(
    message: { kind: 'train'; corpora: readonly TrainingCorpus[] } | { kind: 'parse'; text: string; lang: string },
  ): Promise<unknown> {
    if (this.#closed) return Promise.reject(new Error('the NLU engine was closed'));
    const worker = this.#worker ?? this.#start();
    const id = ++this.#next;
    return new Promise((resolve, reject) => {
      this.#pending.set(id, { resolve, reject });
      worker.postMessage({ id, ...message });
    });
  }

  #start(): Worker {
    const worker = new Worker(new URL('./boot.mjs', import.meta.url));
    // The HTTP server keeps the process alive; an idle NLU thread must not.
    worker.unref();
    worker.on('message', (m: { id: number; ok: boolean; value?: unknown; message?: string }) => {
      const p = this.#pending.get(m.id);
      if (!p) return;
      this.#pending.delete(m.id);
      if (m.ok) p.resolve(m.value);
      else p.reject(new Error(m.message ?? 'NLU worker error'));
    });
    const lost = (why: string) => {
      if (this.#worker !== worker) return;
      this.#worker = undefined;
      for (const p of this.#pending.values()) p.reject(new Error(`the NLU worker stopped: ${why}`));
      this.#pending.clear();
      // Started again with what it knew, so the next utterance is understood as before.
      if (!this.#closed && this.#corpora) void this.train(this.#corpora).catch(() => {});
    };
    worker.on('error', (e) => lost(e.message));
    worker.on('exit', (code) => lost(`exit ${code}`));
    this.#worker = worker;
    return worker;
  }
}
