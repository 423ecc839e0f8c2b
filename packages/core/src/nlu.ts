/**
 * The NLU boundary shared by the corpus generator (`@skillflow/nlu-export`), the NLU engines
 * (`apps/server`) and the dialogue manager (core). Offsets are JavaScript string indices
 * (UTF-16 code units) into `text`; exporters that need code points convert at their edge.
 */

/** One annotated entity occurrence inside an example or a parse. `end` is exclusive. */
export interface EntitySpan {
  readonly entity: string;
  /** Canonical value (e.g. the instance id `EdelGold B-` for the text "gold housing"). */
  readonly value: string;
  readonly start: number;
  readonly end: number;
}

export interface TrainingExample {
  readonly text: string;
  readonly entities: readonly EntitySpan[];
}

export interface TrainingIntent {
  /** Intent name; by convention the callable task id. */
  readonly name: string;
  readonly examples: readonly TrainingExample[];
}

export interface EntityValue {
  /** Canonical value, the one the task receives. */
  readonly value: string;
  /** Other surface forms that mean the same value ("gold housing" for `EdelGold B-`). */
  readonly synonyms: readonly string[];
}

export interface EntityType {
  readonly name: string;
  /** Closed list of values; empty for free-text entities. */
  readonly values: readonly EntityValue[];
}

/** Everything an engine is trained on, for one language. */
export interface TrainingCorpus {
  readonly lang: string;
  readonly intents: readonly TrainingIntent[];
  readonly entities: readonly EntityType[];
}

export interface IntentScore {
  readonly name: string;
  /** Calibrated probability in [0, 1]; the dialogue's confidence bands act on it. */
  readonly confidence: number;
}

export interface ParsedEntity extends EntitySpan {
  /** The surface text as it occurred in the utterance. */
  readonly text: string;
  readonly confidence: number;
}

export interface NluParse {
  readonly text: string;
  readonly lang: string;
  /** Best intent, or null when nothing was recognised at all. */
  readonly intent: IntentScore | null;
  /** All intents, best first; confidences sum to at most 1. */
  readonly ranking: readonly IntentScore[];
  readonly entities: readonly ParsedEntity[];
}
