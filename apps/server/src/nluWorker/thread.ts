// The NLU worker thread: one embedded engine, trained and queried by messages (see index.ts).
import type { TrainingCorpus } from '@skillflow/core';
import { EmbeddedNluEngine } from '../nlu/embedded/index.ts';
import { serveRequests } from '../threads/requestThread.ts';

export type NluRequest =
  | { readonly kind: 'train'; readonly corpora: readonly TrainingCorpus[] }
  | { readonly kind: 'parse'; readonly text: string; readonly lang: string };

const engine = new EmbeddedNluEngine();
serveRequests<NluRequest>((m) => (m.kind === 'train' ? engine.train(m.corpora) : engine.parse(m.text, m.lang)));
