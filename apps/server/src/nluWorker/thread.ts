// The NLU worker thread: one embedded engine, trained and queried by messages (see index.ts).
import { parentPort } from 'node:worker_threads';
import type { TrainingCorpus } from '@skillflow/core';
import { EmbeddedNluEngine } from '../nlu/embedded/index.ts';

type Request = { readonly id: number } & (
  | { readonly kind: 'train'; readonly corpora: readonly TrainingCorpus[] }
  | { readonly kind: 'parse'; readonly text: string; readonly lang: string }
);

const engine = new EmbeddedNluEngine();
const port = parentPort!;
port.on('message', (m: Request) => {
  void (async () => {
    try {
      const value = m.kind === 'train' ? await engine.train(m.corpora) : engine.parse(m.text, m.lang);
      port.postMessage({ id: m.id, ok: true, value });
    } catch (e) {
      port.postMessage({ id: m.id, ok: false, message: (e as Error).message });
    }
  })();
});
