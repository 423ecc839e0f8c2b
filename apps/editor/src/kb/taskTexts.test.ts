import { describe, expect, it } from 'vitest';
import { loadTaskFile, type TaskDefinition } from '@skillflow/core';
import { spokenField, spokenNodes } from '../model/registry.ts';
import { translator } from '../i18n/useT.ts';
import {
  comparePlaceholders,
  mismatchLines,
  missingTexts,
  nodeTextIn,
  phrasesIn,
  taskTitle,
  unknownParameters,
  withNodeText,
  withPhrases,
} from './taskTexts.ts';

function task(text: string): TaskDefinition {
  const r = loadTaskFile({ path: 'tasks/fetch.yaml', text });
  if (!r.ok) throw new Error(r.issues.map((i) => i.message).join('\n'));
  return r.value.task;
}

const fetch = task(
  [
    'id: fetch',
    'nodes:',
    '  start: { type: entry, callable: true, parameters: { object: { type: object } }, sentences: { en: ["fetch the {object}"] }, next: tell }',
    '  tell: { type: interaction, say: "The {object} is at {object.location}.", next: note }',
    '  note: { type: log, message: "fetched {object}", next: fail }',
    '  fail: { type: exception, message: "I cannot fetch {object}." }',
    '',
  ].join('\n'),
);

describe("a task's spoken texts", () => {
  it("are the interaction's say and the exception's message, never a log's message", () => {
    expect(spokenNodes(fetch).map((s) => [s.node.id, s.text])).toEqual([
      ['tell', 'The {object} is at {object.location}.'],
      ['fail', 'I cannot fetch {object}.'],
    ]);
    const byId = (id: string) => fetch.nodes.find((n) => n.id === id)!;
    expect(spokenField(byId('tell'))?.path).toEqual(['say']);
    expect(spokenField(byId('fail'))?.path).toEqual(['message']);
    expect(spokenField(byId('note'))).toBeUndefined();
    expect(spokenField(byId('start'))).toBeUndefined();
  });
});

describe('placeholders of a translation against its source', () => {
  const source = 'The {object} is at {object.location}.';

  it('agree in any order and spacing', () => {
    expect(comparePlaceholders(source, '{ object.location }: da ist {object}.')).toBeNull();
    expect(comparePlaceholders(source, '')).toBeNull();
  });

  it('name what the source does not have and what the translation leaves out', () => {
    expect(comparePlaceholders(source, 'Das {objekt} ist da.')).toEqual({
      unknown: ['objekt'],
      missing: ['object', 'object.location'],
    });
    expect(comparePlaceholders(source, '{object} ist da.')).toEqual({ unknown: [], missing: ['object.location'] });
  });

  it('say where a translation is no text template', () => {
    expect(comparePlaceholders(source, 'Das {object ist da.')).toMatchObject({ brokenAt: 5 });
  });

  it("are told in the planner's language, the refused ones first", () => {
    const m = comparePlaceholders(source, 'Das {objekt} ist da.');
    expect(mismatchLines(m, source, translator('de'))).toEqual([
      {
        error: true,
        text: '{objekt} steht nicht im eigenen Text des Knotens, dafür hat der Dialog keinen Wert (der Server speichert das nicht). Der Knoten hat: {object}, {object.location}',
      },
      { error: false, text: 'Ohne {object}, {object.location}: das hört der Werker dann nicht.' },
    ]);
    expect(mismatchLines(comparePlaceholders(source, 'Da {object ist'), source, translator('en'))).toEqual([
      { error: true, text: 'Not a text with placeholders: check the brace at character 4.' },
    ]);
  });

  it('of a will phrase are checked against the parameters', () => {
    expect(unknownParameters(fetch, '{object} holen')).toEqual([]);
    expect(unknownParameters(fetch, '{objekt} holen')).toEqual(['objekt']);
  });
});

describe('the vocabulary patch', () => {
  const data = {
    labels: { object: { de: 'Objekt' } },
    tasks: { fetch: { will: { en: 'fetch {object}', 'de-AT': '{object} holen' }, say: { tell: { de: 'Da.' } } } },
  };

  it('sets and clears a node text, removing what the clearing empties', () => {
    const set = withNodeText(data, 'fetch', 'fail', 'de', '  {object} kann ich nicht holen. ');
    expect(nodeTextIn(set, 'fetch', 'fail', 'de')).toBe('{object} kann ich nicht holen.');
    expect(nodeTextIn(set, 'fetch', 'tell', 'de')).toBe('Da.');
    const cleared = withNodeText(withNodeText(set, 'fetch', 'fail', 'de', ''), 'fetch', 'tell', 'de', '');
    expect(cleared).toEqual({
      labels: data.labels,
      tasks: { fetch: { will: { en: 'fetch {object}', 'de-AT': '{object} holen' } } },
    });
    // A task not in the file yet gets its entry; the labels are left as they were.
    expect(withNodeText(data, 'carry', 'tell', 'de', 'Hier.')['tasks']).toMatchObject({
      carry: { say: { tell: { de: 'Hier.' } } },
    });
    expect(withNodeText({}, 'carry', 'tell', 'de', '')).toEqual({});
  });

  it('writes one phrase as a string, several as a list, under the tag the file already uses', () => {
    expect(phrasesIn(data, 'fetch', 'will', 'de')).toEqual(['{object} holen']);
    const two = withPhrases(data, 'fetch', 'will', 'de', ['{object} holen', '{object} bringen']);
    expect((two['tasks'] as Record<string, { will: unknown }>)['fetch']!.will).toEqual({
      en: 'fetch {object}',
      'de-AT': ['{object} holen', '{object} bringen'],
    });
    const none = withPhrases(data, 'fetch', 'done', 'de', []);
    expect(none).toEqual(data);
  });

  it("names a task by its announcement in the planner's language, its parameters by their labels", () => {
    expect(taskTitle(data, fetch, 'de')).toBe('Objekt holen');
    expect(taskTitle(data, fetch, 'en')).toBe('fetch object');
    expect(taskTitle({}, fetch, 'de')).toBeUndefined();
  });

  it('counts what is missing: node texts in every other language, phrases of a callable task in every language', () => {
    const m = missingTexts(data, fetch, ['en', 'de']);
    expect(m.nodes).toEqual([{ node: 'fail', lang: 'de' }]);
    expect(m.phrases).toEqual([
      { which: 'done', lang: 'en' },
      { which: 'done', lang: 'de' },
    ]);
  });
});
