// A synthetic corpus of configurable size (default ~20 intents × ~200 examples, 100 entity values)
// for measuring training cost at the scale of a real factory scenario. The words are random
// pronounceable strings; only the sizes and the sentence structure are realistic.
import { Prng } from '../embedded/prng.ts';
import type { EntitySpan, EntityType, TrainingCorpus, TrainingExample } from '@skillflow/core';

export interface SyntheticOptions {
  readonly intents?: number;
  readonly examplesPerIntent?: number;
  /** Spread over 5 entity types. */
  readonly entityValues?: number;
  readonly lang?: string;
  readonly seed?: number;
}

const CONSONANTS = 'bdfgklmnprstvz';
const VOWELS = 'aeiou';
const FUNCTION_WORDS = [
  'the',
  'a',
  'me',
  'please',
  'to',
  'for',
  'now',
  'can',
  'you',
  'would',
  'i',
  'need',
  'this',
  'it',
  'on',
  'with',
];

function word(rng: Prng): string {
  let w = '';
  const syllables = 2 + rng.int(2);
  for (let i = 0; i < syllables; i++) w += CONSONANTS[rng.int(CONSONANTS.length)]! + VOWELS[rng.int(VOWELS.length)]!;
  return w;
}

export function syntheticCorpus(options: SyntheticOptions = {}): TrainingCorpus {
  const rng = new Prng(options.seed ?? 7);
  const nIntents = options.intents ?? 20;
  const perIntent = options.examplesPerIntent ?? 200;
  const nValues = options.entityValues ?? 100;
  const types: EntityType[] = Array.from({ length: 5 }, (_, t) => ({
    name: `type${t}`,
    values: Array.from({ length: Math.ceil(nValues / 5) }, () => {
      const value = Array.from({ length: 1 + rng.int(3) }, () => word(rng)).join(' ');
      return { value, synonyms: rng.next() < 0.3 ? [word(rng)] : [] };
    }),
  }));
  const intents = Array.from({ length: nIntents }, (_, i) => {
    const verbs = Array.from({ length: 4 }, () => word(rng));
    const nouns = Array.from({ length: 3 }, () => word(rng));
    const usesTypes = [types[i % 5]!, types[(i + 2) % 5]!];
    const seen = new Set<string>();
    const examples: TrainingExample[] = [];
    for (let attempt = 0; examples.length < perIntent && attempt < perIntent * 20; attempt++) {
      const parts: Array<string | { type: EntityType }> = [];
      if (rng.next() < 0.4) parts.push(rng.pick(FUNCTION_WORDS), rng.pick(FUNCTION_WORDS));
      parts.push(rng.pick(verbs));
      if (rng.next() < 0.5) parts.push('the');
      parts.push({ type: rng.pick(usesTypes) });
      if (rng.next() < 0.5) parts.push(rng.pick(FUNCTION_WORDS), rng.pick(nouns));
      if (rng.next() < 0.3) parts.push(rng.pick(FUNCTION_WORDS), { type: rng.pick(usesTypes) });
      let text = '';
      const entities: EntitySpan[] = [];
      for (const p of parts) {
        if (text !== '') text += ' ';
        if (typeof p === 'string') {
          text += p;
        } else {
          const v = rng.pick(p.type.values);
          const surface = v.synonyms.length > 0 && rng.next() < 0.5 ? v.synonyms[0]! : v.value;
          entities.push({ entity: p.type.name, value: v.value, start: text.length, end: text.length + surface.length });
          text += surface;
        }
      }
      if (seen.has(text)) continue;
      seen.add(text);
      examples.push({ text, entities });
    }
    return { name: `intent_${i}`, examples };
  });
  return { lang: options.lang ?? 'en', intents, entities: types };
}
