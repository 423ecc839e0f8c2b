import { beforeAll, describe, expect, it } from 'vitest';
import { EmbeddedNluEngine } from '../embedded/index.ts';
import { evaluateEngine, type EvaluationReport } from '../evaluate.ts';
import { shapeKey, toShape } from '../embedded/features.ts';
import { confidenceBand, tokenize } from '@skillflow/core';
import type { EntitySpan, NluParse, TrainingCorpus } from '@skillflow/core';
import {
  robotFactoryCorpora,
  robotFactoryHeldOut,
  robotFactoryHeldOutDe,
  robotFactoryHeldOutEn,
  robotFactoryOutOfScope,
} from './robotFactory.fixture.ts';

const engine = new EmbeddedNluEngine();
let report: EvaluationReport;

beforeAll(async () => {
  report = await evaluateEngine(engine, robotFactoryCorpora, [...robotFactoryHeldOut, ...robotFactoryOutOfScope]);
});

const parse = (text: string, lang = 'en'): NluParse => engine.parse(text, lang);
const oos = (p: NluParse): number => 1 - p.ranking.reduce((s, r) => s + r.confidence, 0);

describe('fixture', () => {
  it('holds out paraphrases whose sentence shape is not in training', () => {
    expect(robotFactoryHeldOutEn.length).toBeGreaterThanOrEqual(30);
    expect(robotFactoryHeldOutDe.length).toBeGreaterThanOrEqual(20);
    // Shape = the sentence with entity values replaced by placeholders, which is what the
    // classifier sees; a held-out sentence differing only in its values would not be held out.
    const shape = (text: string, spans: readonly EntitySpan[]) => shapeKey(toShape(tokenize(text), spans));
    const training = new Set(
      robotFactoryCorpora.flatMap((c) => c.intents.flatMap((i) => i.examples.map((e) => shape(e.text, e.entities)))),
    );
    for (const h of robotFactoryHeldOut) expect(training.has(shape(h.text, h.entities ?? [])), h.text).toBe(false);
  });
});

describe('embedded engine on the held-out robot-factory paraphrases', () => {
  it('classifies at least 90 % correctly in each language', () => {
    // The misclassified utterances are the failure message, to make a regression easy to read.
    const errors = JSON.stringify(report.errors, null, 1);
    expect(report.accuracyByLang['en'], errors).toBeGreaterThanOrEqual(0.9);
    expect(report.accuracyByLang['de'], errors).toBeGreaterThanOrEqual(0.9);
  });

  it('extracts the entities with exact spans', () => {
    expect(report.entities.f1).toBeGreaterThanOrEqual(0.95);
    expect(report.entities.precision).toBeGreaterThanOrEqual(0.95);
  });

  it('reports calibrated confidences (ECE < 0.15)', () => {
    expect(report.ece).toBeLessThan(0.15);
  });
});

describe('embedded engine behaviour', () => {
  it('survives misspellings of values and words', () => {
    const p = parse('bring me the EdelGlod B-');
    expect(p.intent?.name).toBe('bring_object');
    expect(p.entities).toEqual([
      { entity: 'object', value: 'EdelGold B-', text: 'EdelGlod B-', start: 13, end: 24, confidence: 0.9 },
    ]);
    expect(parse('brnig me the clockwork').intent?.name).toBe('bring_object');
    expect(parse('pls inspcet the gold housing').intent?.name).toBe('inspect_object');
  });

  it('understands German inflection', () => {
    expect(parse('Bring mir das Uhrwerk', 'de')).toMatchObject({
      intent: { name: 'bring_object' },
      entities: [{ entity: 'object', value: 'Precise Clock A3', text: 'Uhrwerk', start: 14, end: 21, confidence: 1 }],
    });
    expect(parse('bringe mir bitte das Uhrwerk', 'de').intent?.name).toBe('bring_object');
    expect(parse('bringen Sie mir das Uhrglas', 'de').intent?.name).toBe('bring_object');
    const paint = parse('lackiere das Uhrwerk in grüner Farbe', 'de');
    expect(paint.intent?.name).toBe('paint_object');
    expect(paint.entities.map((e) => [e.entity, e.value, e.text])).toEqual([
      ['object', 'Precise Clock A3', 'Uhrwerk'],
      ['colour', 'green', 'grüner'],
    ]);
    expect(parse('prüfe die Feder des Uhrwerks', 'de').entities[0]).toMatchObject({
      text: 'Uhrwerks',
      value: 'Precise Clock A3',
    });
  });

  it('understands a verb no training sentence uses through the lexicon (WordNet, OpenThesaurus)', async () => {
    // No sentence of the fixture says "scrutinize" or "begutachten"; their lexicon senses are those of "inspect" and "prüfen".
    for (const [text, lang] of [
      ['scrutinize the gold housing', 'en'],
      ['begutachte das Uhrwerk', 'de'],
    ] as const) {
      const p = parse(text, lang);
      expect(p.intent?.name, text).toBe('inspect_object');
      expect(confidenceBand(p), text).toBe('act');
    }
    const without = new EmbeddedNluEngine({ lexicon: false });
    await without.train(robotFactoryCorpora);
    const p = without.parse('scrutinize the gold housing', 'en');
    expect(p.intent?.name === 'inspect_object' && confidenceBand(p) === 'act').toBe(false);
  });

  it('handles special characters: trailing hyphens, ampersands, quotes, umlauts, digits', () => {
    expect(parse('bring me the "EdelGold B-", please').entities).toMatchObject([
      { text: 'EdelGold B-', start: 14, end: 25 },
    ]);
    expect(parse('bring me the EdelGold B minus').entities).toMatchObject([{ value: 'EdelGold B-' }]);
    expect(parse('inspect the Nuts & Bolts Kit').entities).toMatchObject([
      { text: 'Nuts & Bolts Kit', value: 'Nuts & Bolts Kit' },
    ]);
    expect(parse('ship Kühlkörper K2 to the lab').entities.map((e) => e.text)).toEqual(['Kühlkörper K2', 'lab']);
    expect(parse('paint the crystal clear 45 mm red').entities).toMatchObject([
      { value: 'Crystalclear 45mm', text: 'crystal clear 45 mm' },
      { value: 'red' },
    ]);
    expect(parse('Bring mir das Goldgehaeuse!', 'de').entities).toMatchObject([
      { value: 'EdelGold B-', text: 'Goldgehaeuse' },
    ]);
  });

  it('resolves a surface form listed under two entity types by the intent', () => {
    // "gearbox" is an object (Gearbox G7) and a location (gearbox cell).
    expect(parse('inspect the gearbox').entities).toMatchObject([{ entity: 'object', value: 'Gearbox G7' }]);
    expect(parse('ship the clockwork to the gearbox').entities).toMatchObject([
      { entity: 'object', value: 'Precise Clock A3' },
      { entity: 'location', value: 'gearbox cell' },
    ]);
    expect(parse('ship the gearbox to the warehouse').entities).toMatchObject([
      { entity: 'object', value: 'Gearbox G7' },
      { entity: 'location', value: 'warehouse' },
    ]);
  });

  it('is not confident about gibberish and off-domain requests: the dialogue turns them away', () => {
    for (const h of robotFactoryOutOfScope) {
      const p = parse(h.text, h.lang);
      expect(p.intent?.confidence ?? 0, h.text).toBeLessThan(0.5);
      expect(confidenceBand(p), h.text).toBe('rephrase');
    }
    expect(parse('').intent).toBeNull();
  });

  it('returns confidences in [0, 1], a sorted ranking of all intents, summing to at most 1', () => {
    for (const h of [...robotFactoryHeldOut, ...robotFactoryOutOfScope]) {
      const p = parse(h.text, h.lang);
      expect(p.ranking).toHaveLength(6);
      const sum = p.ranking.reduce((s, r) => s + r.confidence, 0);
      expect(sum).toBeLessThanOrEqual(1 + 1e-9);
      for (let i = 0; i < p.ranking.length; i++) {
        expect(p.ranking[i]!.confidence).toBeGreaterThanOrEqual(0);
        expect(p.ranking[i]!.confidence).toBeLessThanOrEqual(1);
        if (i > 0) expect(p.ranking[i]!.confidence).toBeLessThanOrEqual(p.ranking[i - 1]!.confidence);
      }
      // The best intent is always given; the rest of the mass is P(out of scope).
      expect(p.intent).toEqual(p.ranking[0]);
      expect(oos(p)).toBeGreaterThanOrEqual(-1e-9);
      for (const e of p.entities) {
        expect(e.confidence).toBeGreaterThan(0);
        expect(e.confidence).toBeLessThanOrEqual(1);
        expect(h.text.slice(e.start, e.end)).toBe(e.text);
      }
    }
  });

  it('is deterministic: the same corpus gives identical parses', async () => {
    const other = new EmbeddedNluEngine();
    await other.train(robotFactoryCorpora);
    for (const h of [...robotFactoryHeldOut, ...robotFactoryOutOfScope]) {
      expect(other.parse(h.text, h.lang)).toEqual(parse(h.text, h.lang));
    }
    expect(other.temperature('en')).toBe(engine.temperature('en'));
  });

  it('falls back from a regional tag to the language and returns an empty parse for unknown languages', () => {
    expect(parse('Bring mir das Uhrwerk', 'de-DE').intent?.name).toBe('bring_object');
    expect(parse('Bring mir das Uhrwerk', 'fr')).toEqual({
      text: 'Bring mir das Uhrwerk',
      lang: 'fr',
      intent: null,
      ranking: [],
      entities: [],
    });
  });

  it('explains a decision by its strongest features', () => {
    const { intent, contributions } = engine.explain('bring me the clockwork', 'en', 5);
    expect(intent).toBe('bring_object');
    expect(contributions).toHaveLength(5);
    expect(contributions.map((c) => c.feature).join(' ')).toMatch(/bring/);
  });
});

describe('retraining', () => {
  const tiny = (intent: string, texts: string[]): TrainingCorpus => ({
    lang: 'en',
    intents: [
      { name: intent, examples: texts.map((text) => ({ text, entities: [] })) },
      {
        name: 'stop',
        examples: ['stop', 'halt', 'stop now', 'stop moving', 'emergency stop'].map((text) => ({ text, entities: [] })),
      },
    ],
    entities: [],
  });

  it('swaps the model atomically: parses during training see the old model', async () => {
    const e = new EmbeddedNluEngine();
    await e.train([tiny('greet', ['hello', 'hi there', 'good morning', 'hello robot', 'hey'])]);
    expect(
      e
        .parse('hello robot', 'en')
        .ranking.map((r) => r.name)
        .sort(),
    ).toEqual(['greet', 'stop']);
    const training = e.train([tiny('wave', ['wave', 'wave at me', 'wave your arm', 'please wave', 'give me a wave'])]);
    expect(
      e
        .parse('hello robot', 'en')
        .ranking.map((r) => r.name)
        .sort(),
    ).toEqual(['greet', 'stop']);
    await training;
    expect(
      e
        .parse('wave at me', 'en')
        .ranking.map((r) => r.name)
        .sort(),
    ).toEqual(['stop', 'wave']);
  });

  it('installs only the latest of overlapping trainings', async () => {
    const e = new EmbeddedNluEngine();
    const first = e.train([tiny('greet', ['hello', 'hi there', 'good morning'])]);
    const second = e.train([tiny('wave', ['wave', 'wave at me', 'please wave'])]);
    await Promise.all([first, second]);
    expect(
      e
        .parse('wave', 'en')
        .ranking.map((r) => r.name)
        .sort(),
    ).toEqual(['stop', 'wave']);
  });

  it('learns surface forms of free-text entity types from annotations', async () => {
    const e = new EmbeddedNluEngine();
    const ex = (text: string, surface: string) => {
      const start = text.indexOf(surface);
      return {
        text,
        entities: [{ entity: 'station', value: surface.toLowerCase(), start, end: start + surface.length }],
      };
    };
    await e.train([
      {
        lang: 'en',
        intents: [
          {
            name: 'goto',
            examples: [
              ex('go to Dock 4', 'Dock 4'),
              ex("drive to O'Neill bay", "O'Neill bay"),
              ex('move to the paint shop', 'paint shop'),
            ],
          },
          { name: 'stop', examples: ['stop', 'halt', 'stop now'].map((text) => ({ text, entities: [] })) },
        ],
        entities: [{ name: 'station', values: [] }],
      },
    ]);
    expect(e.parse("please go to o'neill bay", 'en').entities).toMatchObject([
      { entity: 'station', value: "o'neill bay", text: "o'neill bay" },
    ]);
    expect(e.parse('go to dock 4', 'en').entities).toMatchObject([{ value: 'dock 4' }]);
  });

  it('trains a corpus without intents or entities without failing', async () => {
    const e = new EmbeddedNluEngine();
    await e.train([{ lang: 'en', intents: [], entities: [] }]);
    expect(e.parse('anything', 'en')).toMatchObject({ intent: null, ranking: [], entities: [] });
  });
});
