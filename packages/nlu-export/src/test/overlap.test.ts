import { describe, expect, it } from 'vitest';
import { buildCorpusReports, checkIntentOverlap, examplePattern } from '../index.ts';
import { fixture, loadMrk40 } from './helpers.ts';

const task = (id: string, sentences: Record<string, string[]>, params = 'x: { type: object, concepts: [Part] }') =>
  `id: ${id}\nnodes:\n  start:\n    type: entry\n    callable: true\n    parameters:\n      ${params}\n    sentences:\n${Object.entries(
    sentences,
  )
    .map(([lang, s]) => `      ${lang}: ${JSON.stringify(s)}`)
    .join('\n')}\n    next: done\n  done: { type: end }\n`;

const overlapOf = (f: ReturnType<typeof fixture>) =>
  checkIntentOverlap(buildCorpusReports(f.kb, f.library), f.kb.vocabulary);

describe('checkIntentOverlap (thesis §5.1.1): sentences that collide once filled', () => {
  const f = fixture({
    concepts: 'Part:\n  parents: [Object, PaintableEntity]\nTool:\n  parents: [Object]\n',
    instances:
      'cube:\n  concepts: [Part]\n  synonyms: [Würfel]\nball:\n  concepts: [Part]\nhammer:\n  concepts: [Tool]\n',
    vocabulary: 'values:\n  red: { en: [red], de: [rot] }\n  green: { en: [green], de: [grün] }\n',
    tasks: {
      // The issue's case, as a new user wrote it: one frame, two different verbs.
      ship_part: task('ship_part', { de: ['kannst du {x} verschicken'], en: ['can you ship {x}'] }),
      centre_part: task('centre_part', { de: ['kannst du {x} zentrieren'], en: ['can you centre {x}'] }),
      // A real collision: the same words for the same parts.
      fetch_part: task('fetch_part', { en: ['bring me the {x}'], de: ['bring mir {x}'] }),
      get_part: task('get_part', { en: ['bring me the {x}'] }),
      // The same frame, but the values never meet: a tool is not a part.
      get_tool: task('get_tool', { en: ['bring me the {x}'] }, 'x: { type: object, concepts: [Tool] }'),
      // A sentence without placeholder that a filled one of another task says word for word.
      fetch_cube: task(
        'fetch_cube',
        { en: ['Bring me the cube!'] },
        'x: { type: object, concepts: [Part], optional: true }',
      ),
      // The thesis's own example: differing only in a value word.
      paint_red: task('paint_red', { en: ['paint the {x} red'] }),
      paint_green: task('paint_green', { en: ['paint the {x} green'] }),
    },
  });
  const warnings = overlapOf(f);
  const between = (a: string, b: string) => warnings.filter((w) => w.intents.includes(a) && w.intents.includes(b));

  it('gives no advice for tasks that only share a sentence frame ("kannst du {object} verschicken" / "… zentrieren")', () => {
    expect(between('ship_part', 'centre_part')).toEqual([]);
    expect(warnings.some((w) => /verschicken|zentrieren/.test(w.message))).toBe(false);
  });

  it('warns on sentences that collide once filled, with a sentence both can be', () => {
    const c = between('fetch_part', 'get_part');
    expect(c.map((w) => [w.kind, w.lang, w.sentences])).toEqual([
      ['collision', 'en', ['bring me the {x}', 'bring me the {x}']],
    ]);
    expect(c[0]!.example).toBe('bring me the cube');
    expect(c[0]!.message).toMatch(/"bring me the cube" is a sentence of both/);
    // Case and punctuation do not tell sentences apart either.
    expect(between('fetch_cube', 'fetch_part').map((w) => [w.kind, w.example])).toEqual([
      ['collision', 'bring me the cube'],
    ]);
  });

  it('does not warn when the frames are the same but the values never meet', () => {
    expect(between('get_tool', 'fetch_part')).toEqual([]);
    expect(between('get_tool', 'get_part')).toEqual([]);
  });

  it('hints at one task with a parameter where sentences differ only in value words (red / green)', () => {
    expect(between('paint_red', 'paint_green').map((w) => [w.kind, w.words])).toEqual([
      ['entity_candidate', ['green', 'red']],
    ]);
  });

  it('finds nothing in models/mrk40', () => {
    const { kb, library } = loadMrk40();
    expect(checkIntentOverlap(buildCorpusReports(kb, library), kb.vocabulary)).toEqual([]);
  });

  it('compares patterns in which values are replaced by their entity type', () => {
    expect(
      examplePattern({
        text: 'glue the cube to the ball',
        entities: [
          { entity: 'object', value: 'ball', start: 21, end: 25 },
          { entity: 'object', value: 'cube', start: 9, end: 13 },
        ],
      }),
    ).toBe('glue the {object} to the {object}');
  });
});
