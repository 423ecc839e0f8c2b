import type { NluParse, TrainingCorpus } from '@skillflow/core';

/**
 * What the dialogue needs from an NLU engine, whether it runs in-process (`embedded`) or behind an
 * HTTP/gRPC adapter (Rasa, Mix). `train` gets one corpus per language; an engine that trains
 * asynchronously must keep answering `parse` with the previous model until the new one is complete.
 */
export interface NluEngine {
  readonly kind: string;
  train(corpora: readonly TrainingCorpus[]): void | Promise<void>;
  parse(text: string, lang: string): NluParse | Promise<NluParse>;
}
