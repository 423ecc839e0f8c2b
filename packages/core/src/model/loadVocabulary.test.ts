import { describe, expect, it } from 'vitest';
import { displayName, namesIn } from '../kb/names.ts';
import { spokenLabelOf, spokenValue, valueSurfaces } from '../kb/vocabulary.ts';
import { loadKnowledgeBase } from './loadKnowledgeBase.ts';

const concepts = 'Part:\n  parents: [Object, GraspableEntity]\n';

describe('words per language in the model files', () => {
  it('loads per-language names and synonyms, and the plain forms for every language', () => {
    const r = loadKnowledgeBase({
      concepts: { path: 'concepts.yaml', text: concepts },
      instances: {
        path: 'instances.yaml',
        text: [
          'Ball 1:',
          '  concepts: [Part]',
          '  name: { en: Ball 1, de: Kugel 1 }',
          '  synonyms: { en: [black ball 1], de: [schwarze Kugel 1] }',
          'EdelGold B-:',
          '  concepts: [Part]',
          '  synonyms: [gold housing]',
          '',
        ].join('\n'),
      },
      locations: {
        path: 'locations.yaml',
        text: 'Bench:\n  name: { en: Workbench, de: Werkbank }\n  synonyms: { de: [Arbeitstisch] }\n',
      },
    });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    const ball = r.value.getInstance('Ball 1')!;
    expect([displayName(ball, 'en'), displayName(ball, 'de-DE'), displayName(ball, 'fr')]).toEqual([
      'Ball 1',
      'Kugel 1',
      'Ball 1',
    ]);
    expect(namesIn(ball, 'de')).toEqual(['Kugel 1', 'schwarze Kugel 1']);
    expect(namesIn(ball, 'en')).toEqual(['Ball 1', 'black ball 1']);
    expect(ball.synonyms).toEqual(['black ball 1', 'schwarze Kugel 1']);
    // A plain list is for every language; with no name the id is the name.
    const gold = r.value.getInstance('EdelGold B-')!;
    expect(namesIn(gold, 'de')).toEqual(['EdelGold B-', 'gold housing']);
    const bench = r.value.getLocation('Bench')!;
    expect([displayName(bench, 'de'), ...namesIn(bench, 'de').slice(1)]).toEqual(['Werkbank', 'Arbeitstisch']);
  });

  it('loads vocabulary.yaml: enum words per language, the first one spoken, and labels', () => {
    const r = loadKnowledgeBase({
      vocabulary: {
        path: 'vocabulary.yaml',
        text: 'values:\n  left: { en: left, de: [links, linke Seite] }\nlabels:\n  direction: { de: Richtung }\n',
      },
    });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    const v = r.value.vocabulary;
    expect([spokenValue(v, 'left', 'de'), spokenValue(v, 'left', 'en'), spokenValue(v, 'up', 'de')]).toEqual([
      'links',
      'left',
      'up',
    ]);
    expect(valueSurfaces(v, 'left', 'de-AT')).toEqual(['links', 'linke Seite']);
    expect(spokenLabelOf(v, 'direction', 'de')).toBe('Richtung');
    expect(spokenLabelOf(v, 'direction', 'en')).toBeUndefined();
    // A fork of the KB keeps its words.
    expect(r.value.fork().vocabulary).toBe(v);
  });

  it('names file and line of a word two values share, and of a bad language tag', () => {
    const r = loadKnowledgeBase({
      vocabulary: {
        path: 'vocabulary.yaml',
        text: 'values:\n  glue: { de: [Kleber, kleben] }\n  screw:\n    de: [schrauben, Kleben]\n',
      },
      instances: { path: 'instances.yaml', text: 'x:\n  concepts: [Object]\n  name: { German: Ding }\n' },
    });
    expect(r.ok).toBe(false);
    if (r.ok) return;
    expect(r.issues.map((i) => ({ code: i.code, file: i.file, line: i.line }))).toEqual([
      { code: 'invalid_shape', file: 'instances.yaml', line: 3 },
      { code: 'ambiguous_word', file: 'vocabulary.yaml', line: 4 },
    ]);
    expect(r.issues[1]!.message).toBe(
      "'Kleben' (de) is a word for both 'glue' and 'screw'; a worker saying it could mean either",
    );
  });
});
