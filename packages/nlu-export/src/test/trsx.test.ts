import { XMLParser } from 'fast-xml-parser';
import { describe, expect, it } from 'vitest';
import { entryOf, type TrainingCorpus } from '@skillflow/core';
import {
  buildCorpora,
  buildCorpusReport,
  examplePattern,
  exportTrsx,
  mixLocale,
  mixName,
  parseTrsx,
  trsxNames,
  trsxSamples,
  trsxSegments,
  validateTrsx,
} from '../index.ts';
import { fixture, loadMrk40, readSharedFile, SPECIAL } from './helpers.ts';

/** The parts of a TRSX document these tests read, in fast-xml-parser's plain object form. */
interface PlainTrsx {
  project: {
    '@xml:lang': string;
    '@xmlns:nuance': string;
    '@nuance:version': string;
    ontology: { '@base': string; concepts: { concept: Record<string, string>[] } };
    samples: { sample: unknown[] };
    dictionaries: { dictionary: { entry: { '@literal': string }[] }[] };
  };
}

/** fast-xml-parser's plain object form, independent of our own reader. */
function plain(xml: string): PlainTrsx {
  return new XMLParser({
    ignoreAttributes: false,
    attributeNamePrefix: '@',
    isArray: (name) =>
      ['intent', 'link', 'concept', 'dictionary', 'entry', 'sample', 'annotation', 'relation'].includes(name),
  }).parse(xml);
}

/** The sample text the exporter intends: corpus text with single spaces around annotations. */
function expectedSample(example: TrainingCorpus['intents'][number]['examples'][number]): {
  text: string;
  spans: Array<[string, string]>;
} {
  const segs = trsxSegments(example);
  return {
    text: segs
      .map((s) => s.text)
      .join('')
      .replace(/\s+/g, ' ')
      .trim(),
    spans: segs.flatMap((s) => ('span' in s ? [[s.span.entity, s.text] as [string, string]] : [])),
  };
}

function expectComplete(xml: string, corpus: TrainingCorpus): void {
  expect(validateTrsx(xml)).toEqual([]);
  const doc = parseTrsx(xml);
  const names = trsxNames(corpus);
  // Every intent, with links to the concepts its examples use.
  expect(doc.intents.map((i) => i.name)).toEqual(corpus.intents.map((i) => names.intents.get(i.name)));
  for (const intent of corpus.intents) {
    const used = new Set(intent.examples.flatMap((e) => e.entities.map((s) => names.concepts.get(s.entity))));
    expect(new Set(doc.intents.find((i) => i.name === names.intents.get(intent.name))!.links)).toEqual(used);
  }
  // Every entity is a concept; every value and synonym is a dictionary literal of its value.
  expect(doc.concepts.map((c) => c.name)).toEqual(corpus.entities.map((e) => names.concepts.get(e.name)));
  for (const entity of corpus.entities) {
    if (entity.values.length === 0) continue;
    const dict = doc.dictionaries.find((d) => d.conceptref === names.concepts.get(entity.name))!;
    // The canonical value is a literal only where the language says it (never a raw id).
    const said = new Set(
      corpus.intents.flatMap((i) =>
        i.examples.flatMap((e) =>
          e.entities.filter((s) => s.entity === entity.name).map((s) => e.text.slice(s.start, s.end)),
        ),
      ),
    );
    for (const v of entity.values) {
      for (const literal of v.synonyms) expect(dict.entries).toContainEqual({ literal, value: v.value });
      expect(dict.entries.some((e) => e.literal === v.value)).toBe(said.has(v.value));
    }
    expect(dict.entries).toHaveLength(
      entity.values.reduce(
        (n, v) => n + (said.has(v.value) ? 1 : 0) + v.synonyms.filter((s) => s !== v.value).length,
        0,
      ),
    );
  }
  // One sample per sentence pattern, text and annotation spans exact.
  const samples = trsxSamples(corpus);
  const patterns = corpus.intents.reduce((n, i) => n + new Set(i.examples.map(examplePattern)).size, 0);
  expect(samples).toHaveLength(patterns);
  expect(doc.samples).toHaveLength(patterns);
  doc.samples.forEach((s, k) => {
    const { intent, example } = samples[k]!;
    expect(s.intent).toBe(names.intents.get(intent));
    expect(s.count).toBe('1');
    const want = expectedSample(example);
    expect(s.text).toBe(want.text);
    expect(s.annotations.map((a) => [a.concept, a.text])).toEqual(
      want.spans.map(([e, t]) => [names.concepts.get(e), t]),
    );
    for (const a of s.annotations) expect(s.text.slice(a.start, a.end)).toBe(a.text);
  });
}

describe('exportTrsx on models/mrk40', () => {
  const { kb, library } = loadMrk40();
  const corpora = buildCorpora(kb, library);

  for (const lang of ['en', 'de']) {
    it(`${lang}: has every intent, concept, literal and sentence, and validates`, () => {
      const corpus = corpora.find((c) => c.lang === lang)!;
      const xml = exportTrsx(corpus);
      expectComplete(xml, corpus);
      const p = plain(xml);
      expect(p['project']['@xml:lang']).toBe(lang === 'en' ? 'eng-USA' : 'deu-DEU');
      expect(p['project']['@xmlns:nuance']).toBe('https://developer.nuance.com/mix/nlu/trsx');
      expect(p['project']['@nuance:version']).toBe('2.6');
      expect(p['project']['ontology']['@base']).toBe('http://localhost:8080/resources/ontology-1.0.xml');
      expect(p['project']['ontology']['concepts']['concept']).toEqual([{ '@name': 'object', '@dataType': 'alphanum' }]);
      // §5.1.4: no duplication per value: each task sentence is one sample.
      const sentences = library
        .tasks()
        .filter((t) => corpus.intents.some((i) => i.name === t.id))
        .reduce((n, t) => n + (entryOf(t)!.sentences[lang]?.length ?? 0), 0);
      expect(p['project']['samples']['sample']).toHaveLength(sentences);
    });
  }

  it('writes each sample on one line with spaces around annotations', () => {
    const xml = exportTrsx(corpora.find((c) => c.lang === 'en')!);
    expect(xml.startsWith('<?xml version="1.0" encoding="UTF-8" standalone="yes"?>\n<project ')).toBe(true);
    const lines = xml.split('\n').filter((l) => l.includes('<sample '));
    expect(lines.length).toBeGreaterThan(0);
    for (const l of lines) expect(l.trim()).toMatch(/^<sample [^>]*>.*<\/sample>$/);
    expect(xml).toContain(
      'which screws fit the <annotation conceptref="object">EdelSilver</annotation> ? bring them</sample>',
    );
  });

  it('is deterministic', () => {
    const en = corpora.find((c) => c.lang === 'en')!;
    expect(exportTrsx(en)).toBe(exportTrsx(buildCorpora(kb, library, ['en'])[0]!));
  });
});

describe('exportTrsx with special characters and every entity kind', () => {
  const f = fixture(SPECIAL);

  for (const lang of ['en', 'de']) {
    it(`${lang}: escapes &, quotes and keeps umlauts, dashes and # through the round trip`, () => {
      const report = buildCorpusReport(f.kb, f.library, lang);
      const xml = exportTrsx(report.corpus, { entityKinds: report.entityKinds });
      expectComplete(xml, report.corpus);
      expect(xml).toContain('literal="Nuts &amp; Bolts Kit"');
      expect(xml).toContain('literal="the &quot;big&quot; kit"');
      expect(xml).toContain('literal="O\'Brien\'s kit"');
      expect(xml).toContain('literal="Kühlkörper K2"');
      expect(xml).not.toMatch(/&(?!amp;|quot;|lt;|gt;|apos;)/);
      const p = plain(xml);
      const literals = p['project']['dictionaries']['dictionary'].flatMap((d) => d['entry'].map((e) => e['@literal']));
      expect(literals).toEqual(
        expect.arrayContaining([
          'EdelGold B-',
          'Gehäuse #1',
          'Nuts & Bolts Kit',
          'the "big" kit',
          'QA & Test',
          'Prüf-Labor',
        ]),
      );
    });
  }

  it('declares numbers as isA nuance_CARDINAL_NUMBER (nested annotation) and free text as freetext', () => {
    const report = buildCorpusReport(f.kb, f.library, 'en');
    const xml = exportTrsx(report.corpus, { entityKinds: report.entityKinds, dynamicEntities: ['object'] });
    expect(validateTrsx(xml)).toEqual([]);
    const doc = parseTrsx(xml);
    expect(doc.concepts.find((c) => c.name === 'number')).toEqual({
      name: 'number',
      attrs: { name: 'number', dataType: 'number' },
      relations: [{ type: 'isA', conceptref: 'nuance_CARDINAL_NUMBER' }],
    });
    expect(doc.concepts.find((c) => c.name === 'note')!.attrs).toEqual({ name: 'note', freetext: 'true' });
    expect(doc.concepts.find((c) => c.name === 'object')!.attrs).toEqual({
      name: 'object',
      dataType: 'alphanum',
      dynamic: 'true',
    });
    expect(doc.dictionaries.map((d) => d.conceptref)).toEqual(['object', 'location', 'colour']);
    const withNumber = doc.samples.find((s) => s.annotations.some((a) => a.concept === 'number'))!;
    const n = withNumber.annotations.find((a) => a.concept === 'number')!;
    expect(n.children.map((c) => [c.concept, c.text])).toEqual([['nuance_CARDINAL_NUMBER', n.text]]);
  });
});

describe('validateTrsx', () => {
  const good = exportTrsx({
    lang: 'en',
    intents: [
      {
        name: 'bring',
        examples: [{ text: 'bring the cube', entities: [{ entity: 'object', value: 'cube', start: 10, end: 14 }] }],
      },
    ],
    entities: [{ name: 'object', values: [{ value: 'cube', synonyms: ['Würfel'] }] }],
  });

  it('accepts a good file', () => {
    expect(validateTrsx(good)).toEqual([]);
  });

  const broken: Array<[string, (x: string) => string, RegExp]> = [
    ['not well-formed', (x) => x.replace('</samples>', ''), /not well-formed/],
    [
      'wrong root',
      (x) => x.replace(/<project /, '<projekt ').replace('</project>', '</projekt>'),
      /root element must be <project>/,
    ],
    ['wrong namespace', (x) => x.replace('https://developer.nuance.com/mix/nlu/trsx', 'urn:x'), /xmlns:nuance must be/],
    ['bad locale', (x) => x.replace('eng-USA', 'en'), /not a Mix locale/],
    [
      'undeclared concept in an annotation',
      (x) => x.replace('<annotation conceptref="object">', '<annotation conceptref="thing">'),
      /'thing', which is not declared/,
    ],
    [
      'concept not linked by the intent',
      (x) =>
        x
          .replace('<concepts>', '<concepts><concept name="other"/>')
          .replace('<annotation conceptref="object">', '<annotation conceptref="other">'),
      /does not link 'other'/,
    ],
    [
      'unknown intent',
      (x) => x.replace('intentref="bring"', 'intentref="fetch"'),
      /intentref 'fetch' names no declared intent/,
    ],
    ['bad count', (x) => x.replace('count="1"', 'count="0"'), /not a positive integer/],
    [
      'dictionary of an undeclared concept',
      (x) => x.replace('<dictionary conceptref="object">', '<dictionary conceptref="obj">'),
      /dictionary for 'obj'/,
    ],
    [
      'one literal, two values',
      (x) =>
        x.replace(
          '<entry literal="Würfel" value="cube"/>',
          '<entry literal="Würfel" value="cube"/><entry literal="Würfel" value="ball"/>',
        ),
      /has two values/,
    ],
    [
      'wrong order',
      (x) => x.replace(/<metadata>[\s\S]*?<\/metadata>/, '').replace('</project>', '<metadata/></project>'),
      /comes after/,
    ],
    ['unknown element', (x) => x.replace('<samples>', '<samples><example/>'), /<example> is not allowed/],
    ['text in a structural element', (x) => x.replace('<concepts>', '<concepts>hello'), /unexpected text 'hello'/],
    [
      'nested annotation without a relation',
      (x) =>
        x.replace(
          '<annotation conceptref="object">cube</annotation>',
          '<annotation conceptref="object"><annotation conceptref="object">cube</annotation></annotation>',
        ),
      /has no relation to it/,
    ],
  ];
  for (const [name, mutate, message] of broken) {
    it(`finds: ${name}`, () => {
      const xml = mutate(good);
      expect(xml).not.toBe(good);
      const problems = validateTrsx(xml);
      expect(
        problems.some((p) => message.test(p.message)),
        JSON.stringify(problems),
      ).toBe(true);
    });
  }

  it('knows Mix locales and safe names', () => {
    expect(mixLocale('de')).toBe('deu-DEU');
    expect(mixLocale('en-GB')).toBe('eng-GBR');
    expect(mixLocale('fra-can')).toBe('fra-CAN');
    expect(mixLocale('xx')).toBeUndefined();
    expect(() => exportTrsx({ lang: 'xx', intents: [], entities: [] })).toThrow(/no Mix locale/);
    expect(mixName('bring object!')).toBe('bring_object_');
    expect(
      trsxNames({
        lang: 'en',
        intents: [
          { name: 'a-b', examples: [] },
          { name: 'a_b', examples: [] },
        ],
        entities: [{ name: 'DATE', values: [] }],
      }),
    ).toEqual({
      intents: new Map([
        ['a-b', 'a_b'],
        ['a_b', 'a_b_2'],
      ]),
      concepts: new Map([['DATE', 'x_DATE']]),
    });
  });
});

describe('validateTrsx on real Mix exports', () => {
  for (const file of [
    'nuance-quickstart-travel-ivr-digital.en-US.trsx',
    'nuance-quickstart-omnichannel-showcase.en-US.trsx',
  ]) {
    it(`accepts ${file} and reads its samples like Mix`, () => {
      const xml = readSharedFile(`formats/trsx/${file}`);
      expect(validateTrsx(xml)).toEqual([]);
      const doc = parseTrsx(xml);
      expect(doc.samples.length).toBeGreaterThan(50);
      for (const s of doc.samples) for (const a of s.annotations) expect(s.text.slice(a.start, a.end)).toBe(a.text);
    });
  }

  it('reads element edges as token breaks (travel export)', () => {
    const doc = parseTrsx(readSharedFile('formats/trsx/nuance-quickstart-travel-ivr-digital.en-US.trsx'));
    const s = doc.samples[0]!;
    expect(s.text).toBe('Make it on August 5th');
    expect(s.annotations[0]!.concept).toBe('eDepartureDate');
    expect(s.annotations[0]!.children[0]!.children[0]).toMatchObject({
      concept: 'nuance_CALENDARX',
      text: 'August 5th',
      start: 11,
      end: 21,
    });
  });
});
