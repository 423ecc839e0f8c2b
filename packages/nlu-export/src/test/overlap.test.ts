import { describe, expect, it } from 'vitest';
import { buildCorpora, checkIntentOverlap, examplePattern } from '../index.ts';
import { fixture, loadMrk40 } from './helpers.ts';

const task = (id: string, sentences: Record<string, string[]>, params = 'x: { type: object, concepts: [Part] }') =>
  `id: ${id}\nnodes:\n  start:\n    type: entry\n    callable: true\n    parameters:\n      ${params}\n    sentences:\n${Object.entries(sentences)
    .map(([lang, s]) => `      ${lang}: ${JSON.stringify(s)}`)
    .join('\n')}\n    next: done\n  done: { type: end }\n`;

describe('checkIntentOverlap (thesis §5.1.1)', () => {
  // The thesis's own example: "paint red" and "paint green" are two intents that overlap.
  const f = fixture({
    concepts: 'Part:\n  parents: [Object, PaintableEntity]\n',
    instances: 'cube:\n  concepts: [Part]\n  synonyms: [Würfel]\nball:\n  concepts: [Part]\n',
    tasks: {
      paint_red: task('paint_red', { en: ['paint the {x} red', 'colour {x} red'], de: ['male {x} rot an'] }),
      paint_green: task('paint_green', { en: ['paint the {x} green', 'make {x} green'], de: ['male {x} grün an'] }),
      fetch_part: task('fetch_part', { en: ['bring me the {x}'], de: ['bring mir {x}'] }),
      get_part: task('get_part', { en: ['bring me the {x}'] }),
    },
  });
  const corpora = buildCorpora(f.kb, f.library);
  const warnings = checkIntentOverlap(corpora);

  it('flags near-identical sentences and suggests one intent with an entity', () => {
    const near = warnings.filter((w) => w.kind === 'near_identical' && w.intents.includes('paint_red') && w.intents.includes('paint_green'));
    expect(near.map((w) => [w.lang, w.sentences])).toEqual([
      ['de', ['male {object} grün an', 'male {object} rot an']],
      ['en', ['paint the {object} green', 'paint the {object} red']],
    ]);
    expect(near[1]!.similarity).toBe(0.75);
    expect(near[1]!.message).toMatch(/merge them into one intent/);
  });

  it('flags identical patterns and literal duplicates', () => {
    const identical = warnings.filter((w) => w.kind === 'identical');
    expect(identical.map((w) => [w.lang, w.intents, w.sentences[0]])).toEqual([['en', ['fetch_part', 'get_part'], 'bring me the {object}']]);
    expect(warnings.filter((w) => w.kind === 'duplicate_example').map((w) => w.sentences[0])).toEqual(['bring me the cube', 'bring me the Würfel', 'bring me the ball']);
  });

  it('does not flag sentences that merely share words, and nothing in models/mrk40', () => {
    expect(warnings.some((w) => w.intents.includes('fetch_part') && w.intents.includes('paint_red'))).toBe(false);
    const { kb, library } = loadMrk40();
    expect(checkIntentOverlap(buildCorpora(kb, library))).toEqual([]);
  });

  it('compares patterns in which values are replaced by their entity type', () => {
    expect(examplePattern({ text: 'glue the cube to the ball', entities: [{ entity: 'object', value: 'ball', start: 21, end: 25 }, { entity: 'object', value: 'cube', start: 9, end: 13 }] })).toBe(
      'glue the {object} to the {object}',
    );
  });
});
