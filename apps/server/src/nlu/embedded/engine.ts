// The embedded NLU engine: trained in-process from the TrainingCorpus of each language.
//
// Why our own classifier and no dependency: NLP.js (the usual pure-JS choice) has had no release
// since v4.27.0 (May 2023) and is in maintenance mode. What we need is small: a multinomial
// logistic regression over word uni/bigrams and character 3–5-grams (which carry German inflection
// and typos), an implicit out-of-scope class, one temperature for calibrated confidences, and
// dictionary entity matching with fuzzy/inflection tolerance. That is a few hundred lines, trains in
// well under a second, is bit-for-bit deterministic (seeded PRNG, no clock, no Math.random), and
// every decision is explainable (`explain` lists the weighted features; entity matches follow the
// documented rules of core's text/phraseMatcher.ts). A DIET-class model would need a Python service; the adapters
// for Rasa/Mix cover that case behind the same `NluEngine` interface.
//
// Modules: core's text/ (the tokenizer, Snowball stems, the typo tolerance, the phrase matcher and
// the reference words, all shared with the dialogue) → features.ts (placeholder shapes, feature
// vectors) → softmax.ts (classifier) → calibration.ts (temperature, in-scope Platt scaling);
// noise.ts (out-of-scope negatives); languageModel.ts (the pipeline for one language).
import { LanguageModel, type EmbeddedNluOptions, type FeatureContribution } from './languageModel.ts';
import type { NluEngine } from '../engine.ts';
import type { EntityType, NluParse, TrainingCorpus, TrainingIntent } from '@skillflow/core';

export type { EmbeddedNluOptions, FeatureContribution };

function langKey(lang: string): string {
  return lang.trim().toLowerCase().replace(/_/g, '-');
}

function baseLang(lang: string): string {
  return langKey(lang).split('-')[0]!;
}

/** Corpora given twice for one language are concatenated (intents and entity types by name). */
function mergeByLanguage(corpora: readonly TrainingCorpus[]): TrainingCorpus[] {
  const byLang = new Map<
    string,
    { lang: string; intents: Map<string, TrainingIntent>; entities: Map<string, EntityType> }
  >();
  for (const c of corpora) {
    const key = langKey(c.lang);
    let m = byLang.get(key);
    if (m === undefined) {
      m = { lang: c.lang, intents: new Map(), entities: new Map() };
      byLang.set(key, m);
    }
    for (const i of c.intents) {
      const old = m.intents.get(i.name);
      m.intents.set(i.name, old === undefined ? i : { name: i.name, examples: [...old.examples, ...i.examples] });
    }
    for (const e of c.entities) {
      const old = m.entities.get(e.name);
      m.entities.set(e.name, old === undefined ? e : { name: e.name, values: [...old.values, ...e.values] });
    }
  }
  return [...byLang.values()].map((m) => ({
    lang: m.lang,
    intents: [...m.intents.values()],
    entities: [...m.entities.values()],
  }));
}

export class EmbeddedNluEngine implements NluEngine {
  readonly kind = 'embedded';
  /** Replaced as a whole, never mutated: a parse sees either the old or the new set of models. */
  private models: ReadonlyMap<string, LanguageModel> = new Map();
  private generation = 0;

  constructor(private readonly options: EmbeddedNluOptions = {}) {}

  /**
   * Trains one model per language and then swaps them in at once. It yields to the event loop
   * between languages, so the server keeps answering (with the old models) while it trains. When
   * `train` is called again before an earlier call finished, only the latest call's models are
   * installed; the earlier promise resolves without effect.
   */
  async train(corpora: readonly TrainingCorpus[]): Promise<void> {
    const generation = ++this.generation;
    const next = new Map<string, LanguageModel>();
    for (const corpus of mergeByLanguage(corpora)) {
      await new Promise<void>((resolve) => setImmediate(resolve));
      if (generation !== this.generation) return;
      next.set(langKey(corpus.lang), LanguageModel.train(corpus, this.options));
    }
    if (generation === this.generation) this.models = next;
  }

  /** Trained language tags. */
  get languages(): string[] {
    return [...this.models.keys()];
  }

  private modelFor(lang: string): LanguageModel | undefined {
    const models = this.models;
    const exact = models.get(langKey(lang));
    if (exact !== undefined) return exact;
    const base = baseLang(lang);
    const sameBase = models.get(base);
    if (sameBase !== undefined) return sameBase;
    for (const [key, model] of models) if (baseLang(key) === base) return model;
    return undefined;
  }

  parse(text: string, lang: string): NluParse {
    const model = this.modelFor(lang);
    if (model === undefined) return { text, lang, intent: null, ranking: [], entities: [] };
    return model.parse(text, lang);
  }

  explain(text: string, lang: string, limit?: number): { intent: string | null; contributions: FeatureContribution[] } {
    return this.modelFor(lang)?.explain(text, limit) ?? { intent: null, contributions: [] };
  }

  /** Temperature fitted for a language (for diagnostics). */
  temperature(lang: string): number | undefined {
    return this.modelFor(lang)?.temperature;
  }
}
