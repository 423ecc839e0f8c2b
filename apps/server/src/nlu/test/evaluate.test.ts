import { describe, expect, it } from 'vitest';
import { NearestNeighbourEngine } from '../baseline.ts';
import type { NluEngine } from '../engine.ts';
import { evaluateEngine, type HeldOutExample } from '../evaluate.ts';
import type { NluParse, TrainingCorpus } from '@skillflow/core';
import { robotFactoryCorpora, robotFactoryHeldOut } from './robotFactory.fixture.ts';

/** Answers from a fixed table, to check the arithmetic of the report. */
class TableEngine implements NluEngine {
  readonly kind = 'table';
  trained: readonly TrainingCorpus[] = [];
  constructor(private readonly answers: Readonly<Record<string, NluParse>>) {}
  train(corpora: readonly TrainingCorpus[]): void {
    this.trained = corpora;
  }
  parse(text: string): NluParse {
    return this.answers[text]!;
  }
}

const answer = (
  text: string,
  intent: string | null,
  confidence: number,
  entities: NluParse['entities'] = [],
): NluParse => ({
  text,
  lang: 'en',
  intent: intent === null ? null : { name: intent, confidence },
  ranking: intent === null ? [{ name: 'a', confidence: 1 - confidence }] : [{ name: intent, confidence }],
  entities,
});

describe('evaluateEngine', () => {
  it('computes accuracy, entity precision/recall/F1 and ECE', async () => {
    const obj = { entity: 'object', value: 'X', start: 4, end: 5 };
    const heldOut: HeldOutExample[] = [
      { text: 'get X', lang: 'en', intent: 'a', entities: [obj] },
      { text: 'get Y', lang: 'en', intent: 'a', entities: [{ entity: 'object', value: 'Y', start: 4, end: 5 }] },
      { text: 'zzz', lang: 'de', intent: null },
      { text: 'put X', lang: 'de', intent: 'b', entities: [] },
    ];
    const engine = new TableEngine({
      'get X': answer('get X', 'a', 0.9, [{ ...obj, text: 'X', confidence: 1 }]),
      'get Y': answer('get Y', 'a', 0.9),
      zzz: answer('zzz', null, 0.8),
      'put X': answer('put X', 'a', 0.6, [{ ...obj, text: 'X', confidence: 1 }]),
    });
    const corpus: TrainingCorpus = { lang: 'en', intents: [], entities: [] };
    const r = await evaluateEngine(engine, corpus, heldOut, { warmup: 0 });
    expect(engine.trained).toEqual([corpus]);
    expect(r.accuracy).toBe(0.75);
    expect(r.accuracyByLang).toEqual({ en: 1, de: 0.5 });
    expect(r.entities).toMatchObject({
      truePositives: 1,
      falsePositives: 1,
      falseNegatives: 1,
      precision: 0.5,
      recall: 0.5,
      f1: 0.5,
    });
    // Bins: 0.6 (wrong) → 0.6; 0.8 (right, out of scope: 1 − 0.2) → 0.2; 0.9 ×2 (right) → 0.1 each.
    expect(r.ece).toBeCloseTo((0.6 + 0.2 + 0.1 + 0.1) / 4, 10);
    expect(r.errors).toEqual([{ text: 'put X', lang: 'de', expected: 'b', predicted: 'a', confidence: 0.6 }]);
    expect(r.latencyMs.p95).toBeGreaterThanOrEqual(r.latencyMs.p50);
  });

  it('runs the nearest-neighbour baseline on the fixture', async () => {
    const r = await evaluateEngine(new NearestNeighbourEngine(), robotFactoryCorpora, robotFactoryHeldOut);
    expect(r.engine).toBe('nearest-neighbour-jaccard');
    expect(r.accuracy).toBeGreaterThan(0.3);
    expect(r.entities.recall).toBe(0);
  });
});
