import type { NluParse, TrainingCorpus } from '@skillflow/core';
import type { NluEngine } from '../nlu/engine.ts';
import { RequestThread } from '../threads/requestThread.ts';
import type { NluRequest } from './thread.ts';

/**
 * The embedded NLU engine in a worker thread, so that training (after an adopted utterance, up
 * to a second of CPU) never blocks the event loop. Parses go to the same thread; while it trains
 * they wait at most one language's training, since the engine yields between languages and keeps
 * answering with the previous models until the new ones are complete. A worker that dies is
 * started again and retrained with the last corpora, so the next utterance is understood as before.
 */
export class WorkerNluEngine implements NluEngine {
  readonly kind = 'embedded';
  #corpora: readonly TrainingCorpus[] | undefined;
  readonly #thread = new RequestThread<NluRequest, unknown>(
    new URL('./thread.ts', import.meta.url),
    'NLU worker',
    () => {
      if (this.#corpora) void this.train(this.#corpora).catch(() => {});
    },
  );

  train(corpora: readonly TrainingCorpus[]): Promise<void> {
    this.#corpora = corpora;
    return this.#thread.call({ kind: 'train', corpora }) as Promise<void>;
  }

  parse(text: string, lang: string): Promise<NluParse> {
    return this.#thread.call({ kind: 'parse', text, lang }) as Promise<NluParse>;
  }

  close(): Promise<void> {
    return this.#thread.close();
  }
}
