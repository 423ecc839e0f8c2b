// Disjointness check of intents (thesis §5.1.1): "the most important [requirement] is that all intents
// are disjunctive". Two tasks whose sentences are the same once the entity values are abstracted away
// ("paint the {object} red" / "paint the {object} green") cannot be told apart by an NLU system; the
// remedy is one intent whose difference is carried by an entity (`paint the {object} {colour}`).
import type { TrainingCorpus, TrainingExample } from '@skillflow/core';
import { simpleTokens, tokenEditDistance } from './text.ts';

export interface OverlapWarning {
  readonly lang: string;
  /**
   * `identical`: two intents share a sentence pattern; `near_identical`: patterns differ in few words;
   * `duplicate_example`: one literal example text in two intents (Rasa's `data validate` reports it too).
   */
  readonly kind: 'identical' | 'near_identical' | 'duplicate_example';
  readonly intents: readonly [string, string];
  readonly sentences: readonly [string, string];
  /** 1 − token edit distance / longer length; 1 for identical patterns. */
  readonly similarity: number;
  readonly message: string;
}

export interface OverlapOptions {
  /** Patterns at least this similar (and not identical) are reported as near-identical (default 0.75). */
  readonly threshold?: number;
  /** Patterns with fewer tokens than this are only compared for identity (default 3). */
  readonly minTokens?: number;
}

/** The example with every annotated span replaced by `{entity}`: what the sentence looked like. */
export function examplePattern(example: TrainingExample): string {
  let out = '';
  let last = 0;
  for (const e of [...example.entities].sort((a, b) => a.start - b.start)) {
    out += example.text.slice(last, e.start) + `{${e.entity}}`;
    last = e.end;
  }
  return out + example.text.slice(last);
}

function normalizePattern(p: string): string {
  return simpleTokens(p).join(' ');
}

/**
 * Warnings for every pair of intents of one language whose sentence patterns (placeholders replaced by
 * their entity type) are identical or nearly so, with the advice to merge them into one intent that an
 * entity distinguishes. Deterministic: corpus order, then intent order, then pattern order.
 */
export function checkIntentOverlap(corpora: TrainingCorpus | readonly TrainingCorpus[], options: OverlapOptions = {}): OverlapWarning[] {
  const list: readonly TrainingCorpus[] = Array.isArray(corpora) ? corpora : [corpora as TrainingCorpus];
  const threshold = options.threshold ?? 0.75;
  const minTokens = options.minTokens ?? 3;
  const warnings: OverlapWarning[] = [];
  for (const corpus of list) {
    const patterns = corpus.intents.map((intent) => {
      const seen = new Map<string, string>(); // normalized → first raw pattern
      for (const ex of intent.examples) {
        const raw = examplePattern(ex);
        const norm = normalizePattern(raw);
        if (!seen.has(norm)) seen.set(norm, raw);
      }
      return { name: intent.name, items: [...seen].map(([norm, raw]) => ({ norm, raw, tokens: norm.split(' ').filter((t) => t) })) };
    });
    for (let a = 0; a < patterns.length; a++) {
      for (let b = a + 1; b < patterns.length; b++) {
        const A = patterns[a]!;
        const B = patterns[b]!;
        for (const pa of A.items) {
          for (const pb of B.items) {
            if (pa.norm === pb.norm) {
              warnings.push({
                lang: corpus.lang,
                kind: 'identical',
                intents: [A.name, B.name],
                sentences: [pa.raw, pb.raw],
                similarity: 1,
                message: `intents '${A.name}' and '${B.name}' (${corpus.lang}) share the sentence '${pa.raw}'; an NLU cannot tell them apart. Merge them into one intent and distinguish the cases by an entity (thesis §5.1.1)`,
              });
              continue;
            }
            const longer = Math.max(pa.tokens.length, pb.tokens.length);
            if (Math.min(pa.tokens.length, pb.tokens.length) < minTokens) continue;
            const similarity = 1 - tokenEditDistance(pa.tokens, pb.tokens) / longer;
            if (similarity >= threshold) {
              warnings.push({
                lang: corpus.lang,
                kind: 'near_identical',
                intents: [A.name, B.name],
                sentences: [pa.raw, pb.raw],
                similarity,
                message: `intents '${A.name}' and '${B.name}' (${corpus.lang}) have nearly identical sentences '${pa.raw}' / '${pb.raw}' (similarity ${similarity.toFixed(2)}); if they differ only in a word like a colour, merge them into one intent and make that word an entity (thesis §5.1.1)`,
              });
            }
          }
        }
      }
    }
    // Literal duplicates across intents.
    const owner = new Map<string, string>();
    for (const intent of corpus.intents) {
      for (const ex of intent.examples) {
        const key = ex.text.toLocaleLowerCase();
        const o = owner.get(key);
        if (o === undefined) owner.set(key, intent.name);
        else if (o !== intent.name) {
          warnings.push({
            lang: corpus.lang,
            kind: 'duplicate_example',
            intents: [o, intent.name],
            sentences: [ex.text, ex.text],
            similarity: 1,
            message: `the example '${ex.text}' (${corpus.lang}) belongs to both '${o}' and '${intent.name}'`,
          });
        }
      }
    }
  }
  return warnings;
}
