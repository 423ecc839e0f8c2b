// A deliberately trivial reference engine for the bench: the intent of the most similar training
// sentence by Jaccard similarity of word sets. If the embedded engine does not clearly beat this,
// its features or training are broken. No entities, no out-of-scope handling.
import type { NluEngine } from './engine.ts';
import { tokenize } from '@skillflow/core';
import type { NluParse, TrainingCorpus } from '@skillflow/core';

interface Sample {
  readonly intent: string;
  readonly words: ReadonlySet<string>;
}

function words(text: string): Set<string> {
  return new Set(tokenize(text).map((t) => t.folded));
}

export class NearestNeighbourEngine implements NluEngine {
  readonly kind = 'nearest-neighbour-jaccard';
  private samples: ReadonlyMap<string, readonly Sample[]> = new Map();

  train(corpora: readonly TrainingCorpus[]): void {
    const next = new Map<string, Sample[]>();
    for (const c of corpora) {
      const list = next.get(c.lang.toLowerCase()) ?? [];
      for (const intent of c.intents) {
        for (const ex of intent.examples) list.push({ intent: intent.name, words: words(ex.text) });
      }
      next.set(c.lang.toLowerCase(), list);
    }
    this.samples = next;
  }

  parse(text: string, lang: string): NluParse {
    const query = words(text);
    let best: Sample | undefined;
    let bestSim = 0;
    for (const s of this.samples.get(lang.toLowerCase()) ?? []) {
      let inter = 0;
      for (const w of query) if (s.words.has(w)) inter++;
      const union = query.size + s.words.size - inter;
      const sim = union === 0 ? 0 : inter / union;
      if (sim > bestSim) {
        bestSim = sim;
        best = s;
      }
    }
    const intent = best === undefined ? null : { name: best.intent, confidence: bestSim };
    return { text, lang, intent, ranking: intent === null ? [] : [intent], entities: [] };
  }
}
