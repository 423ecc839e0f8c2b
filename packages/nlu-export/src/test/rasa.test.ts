import yaml from 'js-yaml';
import { describe, expect, it } from 'vitest';
import type { TrainingCorpus } from '@skillflow/core';
import {
  buildCorpora,
  buildCorpusReport,
  codePointOffset,
  compilePykwalifySchema,
  DOMAIN_SCHEMA_YAML,
  exportRasa,
  germanDeclensions,
  MODEL_CONFIG_SCHEMA_YAML,
  NLU_SCHEMA_YAML,
  readRasaNlu,
  renderRasaExample,
  RESPONSES_SCHEMA_YAML,
  validatePykwalify,
  validateRasaConfig,
  validateRasaDomain,
  validateRasaNlu,
} from '../index.ts';
import { fixture, loadMrk40, readSharedFile, SPECIAL } from './helpers.ts';

/** Everything Rasa would learn from an nlu.yml, compared with the corpus it came from. */
function expectRoundTrip(nluYml: string, corpus: TrainingCorpus): void {
  const data = readRasaNlu(yaml.load(nluYml));
  expect(data.warnings).toEqual([]);
  expect(data.version).toBe('3.1');
  expect(data.intents.map((i) => i.name)).toEqual(corpus.intents.map((i) => i.name));
  for (const intent of corpus.intents) {
    const got = data.intents.find((i) => i.name === intent.name)!;
    expect(got.examples.map((e) => e.text)).toEqual(intent.examples.map((e) => e.text));
    got.examples.forEach((e, k) => {
      const ex = intent.examples[k]!;
      expect(e.entities.map((s) => ({ ...s }))).toEqual(
        [...ex.entities]
          .sort((a, b) => a.start - b.start)
          .map((s) => ({
            entity: s.entity,
            value: s.value,
            start: codePointOffset(ex.text, s.start),
            end: codePointOffset(ex.text, s.end),
          })),
      );
    });
  }
  // Every synonym of every value maps to its canonical value, every surface of the language is in
  // the lookup table — the canonical value only where the language says it (never a raw id).
  for (const entity of corpus.entities) {
    if (entity.values.length === 0) continue;
    const lookup = data.lookups.find((l) => l.name === entity.name)!;
    const said = new Set(
      corpus.intents.flatMap((i) =>
        i.examples.flatMap((e) =>
          e.entities.filter((s) => s.entity === entity.name).map((s) => e.text.slice(s.start, s.end)),
        ),
      ),
    );
    for (const v of entity.values) {
      if (said.has(v.value)) expect(lookup.elements).toContain(v.value);
      else expect(lookup.elements).not.toContain(v.value);
      for (const s of v.synonyms) {
        expect(data.synonyms.get(s), `${s} → ${v.value}`).toBe(v.value);
        expect(lookup.elements).toContain(s);
      }
    }
  }
}

describe('exportRasa on models/mrk40', () => {
  const { kb, library } = loadMrk40();
  const corpora = buildCorpora(kb, library);
  const out = exportRasa(corpora);

  it('writes one Rasa project per language', () => {
    expect(Object.keys(out.files).sort()).toEqual([
      'de/config.yml',
      'de/data/nlu.yml',
      'de/domain.yml',
      'en/config.yml',
      'en/data/nlu.yml',
      'en/domain.yml',
    ]);
    // The only warning: `EdelGold B-` ends in a character WhitespaceTokenizer drops.
    expect(out.warnings.map((w) => [w.lang, w.code])).toEqual([
      ['de', 'misaligned_entity'],
      ['en', 'misaligned_entity'],
    ]);
  });

  it('passes Rasa’s own schemas and reader checks', () => {
    for (const lang of ['en', 'de']) {
      expect(validateRasaNlu(out.files[`${lang}/data/nlu.yml`]!)).toEqual([]);
      expect(validateRasaDomain(out.files[`${lang}/domain.yml`]!)).toEqual([]);
      expect(validateRasaConfig(out.files[`${lang}/config.yml`]!)).toEqual([]);
    }
  });

  it('reads back to exactly the corpus: every intent, example, span, synonym and lookup entry', () => {
    for (const corpus of corpora) expectRoundTrip(out.files[`${corpus.lang}/data/nlu.yml`]!, corpus);
  });

  it('writes the version quoted, examples as literal blocks, and the JSON form only for synonyms', () => {
    const text = out.files['en/data/nlu.yml']!;
    expect(text).toMatch(/^version: "3\.1"$/m);
    expect(text).toMatch(/^ {4}examples: \|$/m);
    expect(text).toContain('- please bring me the [EdelGold B-](object)\n');
    expect(text).toContain('[gold housing]{"entity": "object", "value": "EdelGold B-"}');
    // DIET extracts "EdelGold B" (the tokenizer drops the dash); a synonym maps it back.
    expect(readRasaNlu(yaml.load(text)).synonyms.get('EdelGold B')).toBe('EdelGold B-');
  });

  it('config and domain are what `rasa train nlu` needs', () => {
    const config = yaml.load(out.files['de/config.yml']!) as Record<string, unknown>;
    expect(config['language']).toBe('de');
    const names = (config['pipeline'] as Array<{ name: string }>).map((c) => c.name);
    expect(names).toEqual([
      'WhitespaceTokenizer',
      'RegexFeaturizer',
      'LexicalSyntacticFeaturizer',
      'CountVectorsFeaturizer',
      'CountVectorsFeaturizer',
      'DIETClassifier',
      'RegexEntityExtractor',
      'EntitySynonymMapper',
      'FallbackClassifier',
    ]);
    const domain = yaml.load(out.files['de/domain.yml']!) as Record<string, unknown>;
    expect(domain).toEqual({ version: '3.1', intents: corpora[0]!.intents.map((i) => i.name), entities: ['object'] });
  });

  it('is deterministic', () => {
    expect(exportRasa(buildCorpora(kb, library))).toEqual(out);
  });
});

describe('exportRasa with special characters', () => {
  const f = fixture(SPECIAL);

  for (const lang of ['en', 'de']) {
    it(`${lang}: dashes, umlauts, &, quotes, # and colons survive the round trip`, () => {
      const report = buildCorpusReport(f.kb, f.library, lang);
      const out = exportRasa(report.corpus, { entityKinds: report.entityKinds });
      const nlu = out.files[`${lang}/data/nlu.yml`]!;
      expect(validateRasaNlu(nlu)).toEqual([]);
      expect(validateRasaDomain(out.files[`${lang}/domain.yml`]!)).toEqual([]);
      expectRoundTrip(nlu, report.corpus);
      expect(out.warnings.filter((w) => w.code !== 'misaligned_entity')).toEqual([]);
      for (const literal of ['Kühlkörper K2', 'Nuts & Bolts Kit', 'the "big" kit', "O'Brien's kit", 'Gehäuse #1'])
        expect(nlu).toContain(literal);
    });
  }

  it('leaves out what Rasa cannot represent and says why', () => {
    const corpus: TrainingCorpus = {
      lang: 'en',
      intents: [
        {
          name: 'odd',
          examples: [
            { text: 'take [this](thing) away', entities: [] },
            { text: 'take the a]b part', entities: [{ entity: 'object', value: 'ab', start: 9, end: 12 }] },
            { text: 'take the x part', entities: [{ entity: 'object', value: 'v}w)', start: 9, end: 10 }] },
            { text: 'take the y part', entities: [{ entity: 'object', value: 'v}w', start: 9, end: 10 }] },
            { text: 'take it', entities: [] },
          ],
        },
      ],
      entities: [{ name: 'object', values: [] }],
    };
    const out = exportRasa(corpus, { entityKinds: { object: 'freetext' } });
    expect(out.warnings.map((w) => w.code)).toEqual([
      'unrepresentable_example',
      'unrepresentable_example',
      'unrepresentable_example',
    ]);
    const data = readRasaNlu(yaml.load(out.files['en/data/nlu.yml']!));
    // `}` in a value falls back to the deprecated `[text](entity:value)` form.
    expect(data.intents[0]!.examples.map((e) => e.raw)).toEqual(['take the [y](object:v}w) part', 'take it']);
    expect(data.intents[0]!.examples[0]!.entities[0]!.value).toBe('v}w');
  });

  it('renders the short form when the text is the value and JSON otherwise (Rasa writer order)', () => {
    expect(renderRasaExample({ text: 'a b', entities: [{ entity: 'e', value: 'b', start: 2, end: 3 }] })).toEqual({
      line: 'a [b](e)',
    });
    expect(renderRasaExample({ text: 'a b', entities: [{ entity: 'e', value: 'B "x"', start: 2, end: 3 }] })).toEqual({
      line: 'a [b]{"entity": "e", "value": "B \\"x\\""}',
    });
    expect(renderRasaExample({ text: '😀 b', entities: [{ entity: 'e', value: 'b', start: 3, end: 4 }] })).toEqual({
      line: '😀 [b](e)',
    });
  });
});

describe('validateRasaNlu finds what Rasa rejects or skips', () => {
  const ok = 'version: "3.1"\nnlu:\n- intent: greet\n  examples: |\n    - hello\n';

  it('accepts a minimal file and NLU-NOTES’ example', () => {
    expect(validateRasaNlu(ok)).toEqual([]);
    const notes = `version: "3.1"
nlu:
- intent: order_coffee
  examples: |
    - ich hätte gern einen [Latte Macchiato](coffee_type)
    - zwei [Milchkaffee]{"entity": "coffee_type", "value": "cafe_au_lait"} bitte
    - von [Berlin]{"entity": "city", "role": "departure"} nach [Hamburg]{"entity": "city", "role": "destination"}
- intent: goodbye
  examples: |
    - tschüss
- synonym: cafe_au_lait
  examples: |
    - Milchkaffee
- regex: order_number
  examples: |
    - \\bA-\\d{6}\\b
- lookup: coffee_type
  examples: |
    - Espresso
`;
    expect(validateRasaNlu(notes)).toEqual([]);
  });

  it('rejects an unquoted version (a float for YAML), like pykwalify does', () => {
    const p = validateRasaNlu(ok.replace('"3.1"', '3.1'));
    expect(p).toEqual([
      { source: 'schema', path: '/version', message: "Value '3.1' is not of type 'str'. Path: '/version'" },
    ]);
  });

  it('rejects an item that matches none of the nlu item schemas', () => {
    const p = validateRasaNlu('version: "3.1"\nnlu:\n- intent: greet\n  examples: |\n    - hi\n  color: red\n');
    expect(p.map((x) => x.source)).toContain('schema');
    expect(p.some((x) => x.message.includes("Key 'color' was not defined"))).toBe(true);
    expect(validateRasaNlu('version: "3.1"\nnlu: hello\n')[0]!.message).toMatch(/is not a list/);
  });

  it('reports reader problems: lines without "-", bad entity JSON, unknown items, newer versions, YAML errors', () => {
    expect(validateRasaNlu(`${ok}    hello again\n`).map((p) => p.source)).toEqual(['reader']); // a block line without '-'
    expect(validateRasaNlu('version: "3.1"\nnlu:\n- intent: greet\n  examples: "- hi\\nhello"\n')[0]!.message).toMatch(
      /doesn't start with a '-'/,
    );
    expect(
      validateRasaNlu('version: "3.1"\nnlu:\n- intent: greet\n  examples: |\n    - hi [x]{"entity": 3}\n')[0]!.message,
    ).toMatch(/'entity' must be a string/);
    expect(validateRasaNlu('version: "3.1"\nnlu:\n- examples: |\n    - hi\n')[0]!.message).toMatch(/supported key/);
    expect(validateRasaNlu('version: "4.0"\nnlu: []\n')[0]!.message).toMatch(/greater than/);
    expect(validateRasaNlu('version: "3.1"\nnlu:\n- intent: a\n  intent: b\n')[0]!.source).toBe('yaml');
    expect(validateRasaNlu('')[0]!.source).toBe('yaml');
  });

  it('checks domains and configs against their schemas', () => {
    expect(validateRasaDomain('version: "3.1"\nintents: greet\n')[0]!.message).toMatch(/is not a list/);
    expect(validateRasaDomain('version: "3.1"\nintents: [greet]\nentities: [{city: {roles: [from, to]}}]\n')).toEqual(
      [],
    );
    expect(validateRasaDomain('responses:\n  utter_hi:\n  - image: x.png\n')[0]!.message).toMatch(
      /Missing 'text' or 'custom'/,
    );
    expect(validateRasaConfig('language: en\npipeline:\n- epochs: 3\n')[0]!.message).toMatch(
      /Cannot find required key 'name'/,
    );
    expect(validateRasaConfig('pipeline:\n- name: WhitespaceTokenizer\n')[0]!.message).toMatch(/needs a language/);
  });
});

describe('the pykwalify port', () => {
  it('keeps pykwalify’s semantics: default type str, nullable, required, regex keys, allowempty', () => {
    const schema = compilePykwalifySchema({
      type: 'map',
      mapping: {
        a: { type: 'str', required: true },
        b: { type: 'int', nullable: false },
        c: { type: 'seq', sequence: [{ type: 'str' }, { type: 'bool' }] },
        'regex;(^x_)': { type: 'number' },
      },
    });
    expect(validatePykwalify({ a: 'hi', b: 1, c: ['s', true], x_1: 2.5 }, schema)).toEqual([]);
    expect(validatePykwalify({ a: 'hi', c: null, x_1: null }, schema)).toEqual([]); // null passes where nullable (the default)
    expect(validatePykwalify({ a: null }, schema)[0]!.message).toBe("required.novalue : '/a'");
    const problems = validatePykwalify({ b: null, c: [3], y: 1, x_2: 'no' }, schema).map((p) => p.message);
    expect(problems).toEqual([
      "Cannot find required key 'a'. Path: ''",
      "nullable.novalue : '/b'",
      "Value '3' is not of type 'str'. Path: '/c/0'",
      "Value '3' is not of type 'bool'. Path: '/c/0'",
      "Key 'y' does not match any regex '^x_'. Path: ''",
      "Value 'no' is not of type 'number'. Path: '/x_2'",
    ]);
    expect(validatePykwalify({ z: 1 }, compilePykwalifySchema({ mapping: { a: {} } }))[0]!.message).toBe(
      "Key 'z' was not defined. Path: ''",
    );
    expect(validatePykwalify({ z: 1 }, compilePykwalifySchema({ allowempty: true, mapping: { a: {} } }))).toEqual([]);
    expect(() => compilePykwalifySchema({ type: 'timestamp' })).toThrow(/unsupported type/);
  });
});

describe('Rasa schema data', () => {
  it('is a verbatim copy of shared/formats/rasa', () => {
    expect(NLU_SCHEMA_YAML).toBe(readSharedFile('formats/rasa/nlu.yml'));
    expect(RESPONSES_SCHEMA_YAML).toBe(readSharedFile('formats/rasa/responses.yml'));
    expect(DOMAIN_SCHEMA_YAML).toBe(readSharedFile('formats/rasa/domain.yml'));
    expect(MODEL_CONFIG_SCHEMA_YAML).toBe(readSharedFile('formats/rasa/model_config.yml'));
  });

  it("accepts Rasa's default config", () => {
    expect(validateRasaConfig(readSharedFile('formats/rasa/default_config.yml'))).toEqual([]);
  });
});

describe('exportRasa in German: what lets Rasa find the object (issue 12)', () => {
  const { kb, library } = loadMrk40();
  const data = readRasaNlu(yaml.load(exportRasa(buildCorpora(kb, library, ['de'])).files['de/data/nlu.yml']!));

  it('writes German names in German examples, not the English ids', () => {
    const texts = data.intents.flatMap((i) => i.examples.map((e) => e.text)).join('\n');
    expect(texts).toContain('Stahlarmband');
    expect(texts).not.toContain('steel band');
    expect(texts).not.toContain('brown leather band');
  });

  it('maps declined German names to their instance, as synonyms and in the lookup tables', () => {
    expect(germanDeclensions('silbernes Gehäuse')).toEqual([
      'silbernen Gehäuse',
      'silberner Gehäuse',
      'silbernem Gehäuse',
      'silberne Gehäuse',
    ]);
    expect(germanDeclensions('Stahlarmband')).toEqual([]);
    expect([
      data.synonyms.get('silbernes Gehäuse'),
      data.synonyms.get('silberne Gehäuse'),
      data.synonyms.get('EdelGold B'),
    ]).toEqual(['EdelSilver C', 'EdelSilver C', 'EdelGold B-']);
    expect(data.lookups.find((l) => l.name === 'object')!.elements).toEqual(
      expect.arrayContaining(['silberne Gehäuse', 'EdelGold B', 'EdelGold B-']),
    );
  });

  it('keeps English ids out of the German word lists, and declines only German names', () => {
    const words = [...data.lookups.flatMap((l) => l.elements), ...data.synonyms.keys()];
    for (const id of ['brown leather band', 'steel band', 'Screw M1.0x4']) expect(words).not.toContain(id);
    expect(words.some((w) => /^brown leathe/.test(w))).toBe(false);
    expect(words).toEqual(expect.arrayContaining(['braunes Lederarmband', 'Stahlarmband', 'Schraube M1.0x4']));
  });
});
