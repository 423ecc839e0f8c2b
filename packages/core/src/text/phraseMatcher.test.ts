import { describe, expect, it } from 'vitest';
import { EntityMatcher } from './phraseMatcher.ts';
import { tokenize } from './tokens.ts';
import type { EntityType } from '../nlu.ts';

const types: EntityType[] = [
  {
    name: 'object',
    values: [
      { value: 'EdelGold B-', synonyms: ['gold housing'] },
      { value: 'EdelGold B+', synonyms: [] },
      { value: 'Precise Clock A3', synonyms: ['clockwork', 'Uhrwerk'] },
      { value: 'Precise Clock A4', synonyms: [] },
      { value: 'Crystalclear 45mm', synonyms: [] },
      { value: 'brown leather band', synonyms: ['braunes Lederband'] },
      { value: 'Nuts & Bolts Kit', synonyms: [] },
      { value: 'Model "X" Case', synonyms: [] },
      { value: 'Kühlkörper K2', synonyms: [] },
      { value: 'leather', synonyms: [] },
      { value: 'Gearbox G7', synonyms: ['gearbox'] },
    ],
  },
  {
    name: 'colour',
    values: [
      { value: 'red', synonyms: ['rot'] },
      { value: 'blue', synonyms: [] },
    ],
  },
  {
    name: 'direction',
    values: [
      { value: 'left', synonyms: [] },
      { value: 'top', synonyms: [] },
    ],
  },
  { name: 'location', values: [{ value: 'gearbox cell', synonyms: ['gearbox'] }] },
];

function matcher(lang = 'en', ordinaryWords: string[] = []): EntityMatcher {
  return new EntityMatcher({ lang, types, annotated: [], ordinaryWords: new Set(ordinaryWords) });
}

function find(text: string, m = matcher()) {
  return m.find(text, tokenize(text)).map((e) => ({
    text: text.slice(e.start, e.end),
    value: e.readings[0]!.value,
    entity: e.readings[0]!.entity,
    confidence: e.confidence,
    start: e.start,
    end: e.end,
  }));
}

describe('dictionary entity matching', () => {
  it('matches values and synonyms case-insensitively with exact spans into the original text', () => {
    const text = 'Bring me the GOLD housing and the Precise Clock A3';
    expect(find(text)).toEqual([
      { text: 'GOLD housing', value: 'EdelGold B-', entity: 'object', confidence: 1, start: 13, end: 25 },
      { text: 'Precise Clock A3', value: 'Precise Clock A3', entity: 'object', confidence: 1, start: 34, end: 50 },
    ]);
  });

  it('includes a value’s own trailing symbol in the span and tells B- from B+', () => {
    expect(find('bring me the EdelGold B-')).toMatchObject([
      { text: 'EdelGold B-', value: 'EdelGold B-', confidence: 1 },
    ]);
    expect(find('bring me the EdelGold B+ now')).toMatchObject([
      { text: 'EdelGold B+', value: 'EdelGold B+', confidence: 1 },
    ]);
    // Without the symbol both are equally good: reported as two readings at lower confidence.
    const text = 'bring the EdelGold B';
    const [m] = matcher().find(text, tokenize(text));
    expect(m!.readings.map((r) => r.value)).toEqual(['EdelGold B-', 'EdelGold B+']);
    expect(m!.confidence).toBeLessThan(1);
  });

  it('keeps quotes and sentence punctuation out of spans', () => {
    expect(find('bring me the "EdelGold B-", please')).toMatchObject([{ text: 'EdelGold B-', start: 14, end: 25 }]);
    expect(find('bring me the Model "X" Case.')).toMatchObject([{ text: 'Model "X" Case', value: 'Model "X" Case' }]);
    expect(find('bring me the Model X Case')).toMatchObject([{ value: 'Model "X" Case' }]);
  });

  it('matches spoken forms of symbols', () => {
    expect(find('bring me the edelgold b minus')).toMatchObject([{ text: 'edelgold b minus', value: 'EdelGold B-' }]);
    expect(find('bring me the edelgold b plus')).toMatchObject([{ value: 'EdelGold B+' }]);
    expect(find('the nuts and bolts kit')).toMatchObject([{ text: 'nuts and bolts kit', value: 'Nuts & Bolts Kit' }]);
    expect(find('die Nuts und Bolts Kit', matcher('de'))).toMatchObject([{ value: 'Nuts & Bolts Kit' }]);
    expect(find('the Nuts & Bolts Kit')).toMatchObject([{ text: 'Nuts & Bolts Kit', confidence: 1 }]);
  });

  it('prefers the longest match and never overlaps', () => {
    // "leather" alone is also a value; the longer "brown leather band" wins.
    expect(find('paint the brown leather band red')).toMatchObject([
      { text: 'brown leather band', value: 'brown leather band' },
      { text: 'red', value: 'red' },
    ]);
    expect(find('inspect the Gearbox G7')).toMatchObject([{ text: 'Gearbox G7', value: 'Gearbox G7' }]);
  });

  it('tolerates misspellings within the edit budget only', () => {
    expect(find('bring me the EdelGlod B-')).toMatchObject([
      { text: 'EdelGlod B-', value: 'EdelGold B-', confidence: 0.9 },
    ]);
    expect(find('the Crystalclaer 45mm')).toMatchObject([{ value: 'Crystalclear 45mm' }]); // 12 letters: 1 of 2 edits
    expect(find('the Crsytalclaer 45mm')).toMatchObject([{ value: 'Crystalclear 45mm', confidence: 0.8 }]);
    expect(find('the Crxstxlclxar 45mm')).toEqual([]); // 3 edits
    expect(find('the bleu one')).toMatchObject([{ value: 'blue' }]); // 4 letters: 1 edit
    expect(find('the rad one')).toEqual([]); // 3 letters: exact only
  });

  it('requires the first letter for approximate matches (glue is not blue)', () => {
    expect(find('glue it')).toEqual([]);
  });

  it('matches words the corpus uses as ordinary words only exactly', () => {
    expect(find('lift the box')).toMatchObject([{ value: 'left' }]);
    expect(find('lift the box', matcher('en', ['lift']))).toEqual([]);
  });

  it('never fuzzes digits', () => {
    expect(find('the Precise Clock A4')).toMatchObject([{ value: 'Precise Clock A4', confidence: 1 }]);
    expect(find('the Crystalclear 40mm')).toEqual([]);
  });

  it('handles German inflection, umlaut spellings and split/joined compounds', () => {
    expect(find('die Feder des Uhrwerks', matcher('de'))).toMatchObject([
      { text: 'Uhrwerks', value: 'Precise Clock A3', confidence: 0.95 },
    ]);
    expect(find('das rote Uhrwerk', matcher('de'))).toMatchObject([
      { text: 'rote', value: 'red' },
      { text: 'Uhrwerk' },
    ]);
    expect(find('das braune Lederband', matcher('de'))).toMatchObject([
      { text: 'braune Lederband', value: 'brown leather band' },
    ]);
    expect(find('den Kuehlkoerper K2', matcher('de'))).toMatchObject([{ text: 'Kuehlkoerper K2', confidence: 1 }]);
    expect(find('the crystal clear 45 mm')).toMatchObject([
      { text: 'crystal clear 45 mm', value: 'Crystalclear 45mm' },
    ]);
    expect(find('the Uhrwrek', matcher('de'))).toMatchObject([{ value: 'Precise Clock A3', confidence: 0.9 }]);
  });

  it('does not match across sentence punctuation', () => {
    expect(find('the brown, leather band')).toMatchObject([{ text: 'leather', value: 'leather' }]);
  });

  it('matches values with a decimal point or comma inside (part numbers, sizes)', () => {
    const screws: EntityType[] = [{ name: 'object', values: [{ value: 'Screw M1.0x4', synonyms: ['M1.2 screws'] }] }];
    const m = new EntityMatcher({ lang: 'en', types: screws, annotated: [], ordinaryWords: new Set(['screws']) });
    expect(find('bring the Screw M1.0x4 please', m)).toMatchObject([{ text: 'Screw M1.0x4', confidence: 1 }]);
    expect(find('give me the M1.2 screws', m)).toMatchObject([{ text: 'M1.2 screws', value: 'Screw M1.0x4' }]);
    // A decimal point inside a value is no licence to join across a real sentence break.
    expect(find('the screw. M1 0x4', m)).toEqual([]);
  });

  it('reports every type of an ambiguous surface form, in declaration order', () => {
    const text = 'the gearbox';
    const [m] = matcher().find(text, tokenize(text));
    expect(m!.readings).toEqual([
      { entity: 'object', value: 'Gearbox G7' },
      { entity: 'location', value: 'gearbox cell' },
    ]);
    expect(m!.confidence).toBe(1);
  });

  it('learns annotated surface forms as synonyms and finds only exact matches when asked', () => {
    const m = new EntityMatcher({
      lang: 'en',
      types,
      annotated: [{ entity: 'object', value: 'Precise Clock A3', text: 'ticker' }],
      ordinaryWords: new Set(),
    });
    expect(find('hand me the ticker', m)).toMatchObject([{ value: 'Precise Clock A3' }]);
    const text = 'the EdelGlod B- and the clockwork';
    expect(m.find(text, tokenize(text), true).map((e) => text.slice(e.start, e.end))).toEqual(['clockwork']);
  });
});

describe('what a speech recogniser writes', () => {
  it('matches a number said as a word to the digits of a name, and only to those', () => {
    const m = new EntityMatcher({
      lang: 'de',
      types: [
        {
          name: 'object',
          values: [
            { value: 'Crate 7', synonyms: ['Kiste 7'] },
            { value: 'Crate 1', synonyms: ['Kiste 1'] },
          ],
        },
      ],
      annotated: [],
      ordinaryWords: new Set(),
    });
    expect(find('stapel kiste sieben', m)).toMatchObject([{ text: 'kiste sieben', value: 'Crate 7' }]);
    expect(find('stack crate seven', matcherFor('en'))).toMatchObject([{ text: 'crate seven', value: 'Crate 7' }]);
    expect(find('stack crate eight', matcherFor('en')).map((e) => e.value)).not.toContain('Crate 7');
  });

  it('matches the word of a numbered name cut short, with the number said in full', () => {
    const m = matcherFor('en');
    expect(find('stack cra 7 on the pallet', m)).toMatchObject([{ text: 'cra 7', value: 'Crate 7' }]);
    expect(find('stack cra 8', m)).toEqual([]);
    expect(find('stack cr 7', m)).toEqual([]);
    expect(find('gearb please', matcher())).toEqual([]);
  });

  it('reads a German separable verb with the "zu" of an infinitive as the verb', () => {
    const m = new EntityMatcher({
      lang: 'de',
      types: [{ name: 'method', values: [{ value: 'staple', synonyms: ['tackern'] }] }],
      annotated: [],
      ordinaryWords: new Set(),
    });
    expect(find('der Deckel ist festzutackern', m)).toMatchObject([{ value: 'staple' }]);
  });
});

function matcherFor(lang: string): EntityMatcher {
  return new EntityMatcher({
    lang,
    types: [
      {
        name: 'object',
        values: [
          { value: 'Crate 7', synonyms: [] },
          { value: 'Crate 1', synonyms: [] },
        ],
      },
    ],
    annotated: [],
    ordinaryWords: new Set(),
  });
}

describe('a clock time', () => {
  it('is no name, though German "Uhr" also names a watch', () => {
    const m = new EntityMatcher({
      lang: 'de',
      types: [{ name: 'object', values: [{ value: 'Wall Clock W1', synonyms: ['Uhr', 'Wanduhr'] }] }],
      annotated: [],
      ordinaryWords: new Set(),
    });
    expect(find('häng die Uhr auf', m)).toMatchObject([{ text: 'Uhr', value: 'Wall Clock W1' }]);
    expect(find('Treffen um 15 Uhr', m)).toEqual([]);
    expect(find('gegen drei Uhr die Uhr aufhängen', m)).toMatchObject([{ text: 'Uhr', start: 19 }]);
  });
});
