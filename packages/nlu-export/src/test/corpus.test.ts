import { describe, expect, it } from 'vitest';
import { entryOf, loadTaskFile, TaskLibrary, type TrainingCorpus } from '@skillflow/core';
import { buildCorpora, buildCorpus, buildCorpusReport, callableTasks, entityNames, parseSentence } from '../index.ts';
import { fixture, loadMrk40, SPECIAL } from './helpers.ts';

const MRK40_INTENTS = ['bring_matching_screws', 'bring_object', 'glue_objects', 'inspect_object', 'ship_object'];

function spansOk(corpus: TrainingCorpus): void {
  const values = new Map(
    corpus.entities.map((e) => [e.name, new Map(e.values.map((v) => [v.value, new Set([v.value, ...v.synonyms])]))]),
  );
  for (const intent of corpus.intents) {
    for (const ex of intent.examples) {
      let last = 0;
      for (const s of [...ex.entities].sort((a, b) => a.start - b.start)) {
        expect(s.start).toBeGreaterThanOrEqual(last);
        expect(s.end).toBeGreaterThan(s.start);
        const surface = ex.text.slice(s.start, s.end);
        const list = values.get(s.entity);
        expect(list, `entity ${s.entity} declared`).toBeDefined();
        if (list!.size > 0)
          expect(list!.get(s.value)?.has(surface), `'${surface}' is a surface of ${s.value}`).toBe(true);
        else expect(s.value).toBe(surface);
        last = s.end;
      }
      expect(ex.text).toBe(ex.text.trim());
      expect(ex.text).not.toMatch(/\s{2}/);
    }
  }
}

describe('buildCorpus on models/mrk40', () => {
  const { kb, library } = loadMrk40();

  it('has one intent per callable task, named by task id, in both languages', () => {
    const corpora = buildCorpora(kb, library);
    expect(corpora.map((c) => c.lang)).toEqual(['de', 'en']);
    for (const c of corpora) expect(c.intents.map((i) => i.name)).toEqual(MRK40_INTENTS);
    expect(callableTasks(library).map((t) => t.id)).toEqual(MRK40_INTENTS); // move_object is not callable
  });

  it('uses one global entity `object` for all object parameters whatever they are called', () => {
    expect(entityNames(library)).toEqual({
      bring_matching_screws: { housing: 'object', clockwork: 'object' },
      bring_object: { object: 'object' },
      glue_objects: { part: 'object', workpiece: 'object' },
      inspect_object: { object: 'object' },
      ship_object: { x: 'object' },
    });
    const en = buildCorpus(kb, library, 'en');
    expect(en.entities.map((e) => e.name)).toEqual(['object']);
  });

  for (const lang of ['en', 'de']) {
    it(`${lang}: every value and every synonym occurs in an example, spans are exact`, () => {
      const report = buildCorpusReport(kb, library, lang);
      const corpus = report.corpus;
      expect(report.warnings).toEqual([]);
      spansOk(corpus);
      const occurring = new Set(
        corpus.intents.flatMap((i) =>
          i.examples.flatMap((e) => e.entities.map((s) => `${s.value}\u0000${e.text.slice(s.start, s.end)}`)),
        ),
      );
      // The value itself is a surface only where it is a name in this language (not `brown leather band` in German).
      const surfacesOf = (v: { value: string; synonyms: readonly string[] }) =>
        lang === 'en' ? [v.value, ...v.synonyms] : v.synonyms;
      for (const entity of corpus.entities) {
        for (const v of entity.values)
          for (const s of surfacesOf(v)) expect(occurring.has(`${v.value}\u0000${s}`), `${v.value} / ${s}`).toBe(true);
      }
      // Per intent, every surface form the intent's constraints allow occurs in that intent.
      for (const intent of corpus.intents) {
        const values = new Set(intent.examples.flatMap((e) => e.entities.map((s) => s.value)));
        const surfaces = new Set(intent.examples.flatMap((e) => e.entities.map((s) => e.text.slice(s.start, s.end))));
        for (const v of corpus.entities[0]!.values) {
          if (!values.has(v.value)) continue;
          for (const s of surfacesOf(v)) expect(surfaces.has(s), `${intent.name}: ${s}`).toBe(true);
        }
      }
    });

    it(`${lang}: values respect the parameters' concept constraints`, () => {
      const corpus = buildCorpus(kb, library, lang);
      const valuesOf = (name: string) =>
        new Set(corpus.intents.find((i) => i.name === name)!.examples.flatMap((e) => e.entities.map((s) => s.value)));
      expect([...valuesOf('ship_object')]).toEqual(['Watch 0815']); // ObjectEntity ∧ FinishedWristwatch
      expect([...valuesOf('glue_objects')].sort()).toEqual([
        'Crystalclear 40mm',
        'Crystalclear 45mm',
        'EdelGold B-',
        'EdelSilver C',
      ]);
      for (const v of valuesOf('bring_matching_screws'))
        expect(kb.isA(v, 'Housing') || kb.isA(v, 'Clockwork')).toBe(true);
      for (const v of valuesOf('bring_object'))
        expect(kb.isA(v, 'GraspableEntity') && kb.isA(v, 'StorableEntity')).toBe(true);
      expect(valuesOf('bring_object').size).toBe(13);
    });

    it(`${lang}: intents are balanced and each sentence is used`, () => {
      const report = buildCorpusReport(kb, library, lang);
      const counts = Object.values(report.stats.examplesPerIntent);
      // ship_object (de) has only 4 sentences × 10 surface forms = 40 combinations.
      for (const [name, n] of Object.entries(report.stats.examplesPerIntent)) {
        expect(n === report.stats.targetPerIntent || (lang === 'de' && name === 'ship_object' && n === 40)).toBe(true);
      }
      expect(Math.max(...counts) - Math.min(...counts)).toBeLessThanOrEqual(report.stats.targetPerIntent);
      for (const task of callableTasks(library)) {
        const intent = report.corpus.intents.find((i) => i.name === task.id)!;
        for (const sentence of entryOf(task)!.sentences[lang] ?? []) {
          const literal = parseSentence(sentence)
            .filter((s) => s.kind === 'text')
            .map((s) => (s as { text: string }).text);
          expect(
            intent.examples.some((e) => literal.every((t) => e.text.includes(t))),
            sentence,
          ).toBe(true);
        }
      }
      // A sentence without placeholders appears exactly once (Rasa drops duplicates anyway).
      const screws = report.corpus.intents.find((i) => i.name === 'bring_matching_screws')!;
      const fixed = lang === 'en' ? 'hand me the appropriate screws' : 'gib mir die passenden Schrauben';
      expect(screws.examples.filter((e) => e.text === fixed)).toHaveLength(1);
      // No duplicate example in an intent.
      for (const i of report.corpus.intents)
        expect(new Set(i.examples.map((e) => e.text)).size).toBe(i.examples.length);
    });
  }

  it('two different parameters of one entity get different values (glue_objects)', () => {
    const corpus = buildCorpus(kb, library, 'en');
    for (const ex of corpus.intents.find((i) => i.name === 'glue_objects')!.examples) {
      expect(ex.entities).toHaveLength(2);
      expect(ex.entities[0]!.value).not.toBe(ex.entities[1]!.value);
    }
  });

  it('concept synonyms become surface forms only of a concept with a single instance', () => {
    const corpus = buildCorpus(kb, library, 'en');
    const values = corpus.entities[0]!.values;
    const watch = values.find((v) => v.value === 'Watch 0815')!;
    expect(watch.synonyms).toEqual(
      expect.arrayContaining(['finished wristwatch', 'finished product', 'assembled watch', 'fertige Uhr']),
    );
    // Housing has three instances: "housing"/"Gehäuse" name none of them.
    for (const v of values) expect(v.synonyms).not.toContain('Gehäuse');
    const without = buildCorpus(kb, library, 'en', { conceptSynonyms: 'none' }).entities[0]!.values.find(
      (v) => v.value === 'Watch 0815',
    )!;
    expect(without.synonyms).toEqual(['finished watch', 'the watch']);
    // In German the watch is called by its German names (instances.yaml: synonyms per language).
    const de = buildCorpus(kb, library, 'de', { conceptSynonyms: 'none' }).entities[0]!.values.find(
      (v) => v.value === 'Watch 0815',
    )!;
    expect(de.synonyms).toEqual(['Uhr 0815', 'fertige Uhr', 'die Uhr']);
  });

  it('is deterministic, whatever order the library lists its tasks in', () => {
    const a = buildCorpora(kb, library);
    const b = buildCorpora(kb, library);
    expect(JSON.stringify(b)).toBe(JSON.stringify(a));
    const reversed = new TaskLibrary([...library.ids()].reverse().map((id) => library.getLoaded(id)!));
    expect(JSON.stringify(buildCorpora(kb, reversed))).toBe(JSON.stringify(a));
  });

  it('honours examplesPerIntent and never gives up coverage for it', () => {
    const small = buildCorpusReport(kb, library, 'en', { examplesPerIntent: 5 });
    // Coverage needs more than 5 for every intent.
    for (const n of Object.values(small.stats.examplesPerIntent)) expect(n).toBeGreaterThan(5);
    const large = buildCorpusReport(kb, library, 'en', { examplesPerIntent: 120 });
    expect(large.stats.examplesPerIntent['bring_object']).toBe(120);
    expect(large.stats.examplesPerIntent['ship_object']).toBe(120);
    // With a cap above what exists, an intent gets every combination and no more: ship_object's
    // sentences each name the watch once, and the one finished watch has 9 English surface forms
    // (its name and 2 synonyms, 7 of its concept's synonyms less the one it shares: "finished watch").
    const all = buildCorpusReport(kb, library, 'en', { examplesPerIntent: 100_000 });
    const sentences = entryOf(library.get('ship_object')!)!.sentences['en']!.length;
    expect(all.stats.examplesPerIntent['ship_object']).toBe(sentences * 9);
  });
});

describe('buildCorpus on a fixture with every parameter type', () => {
  const f = fixture(SPECIAL);

  it('names entities per kind: object, location, number; enums and strings by parameter name', () => {
    const report = buildCorpusReport(f.kb, f.library, 'en');
    expect(report.parameterEntities).toEqual({
      bring_part: { item: 'object' },
      move_part: { item: 'object', target: 'location' },
      paint_part: { item: 'object', colour: 'colour', coats: 'number', note: 'note' },
    });
    expect(report.entityKinds).toEqual({
      object: 'list',
      location: 'list',
      colour: 'list',
      number: 'number',
      note: 'freetext',
    });
    const byName = new Map(report.corpus.entities.map((e) => [e.name, e]));
    expect(byName.get('location')!.values.map((v) => v.value)).toEqual(['Storage', 'QA & Test']);
    expect(byName.get('colour')!.values.map((v) => v.value)).toEqual(['red', 'blue', 'grün']);
    expect(byName.get('number')!.values).toEqual([]);
    expect(byName.get('note')!.values).toEqual([]);
    spansOk(report.corpus);
  });

  it('fills one parameter used twice with the same value, and several placeholders together', () => {
    const corpus = buildCorpus(f.kb, f.library, 'en');
    const paint = corpus.intents.find((i) => i.name === 'paint_part')!;
    const twice = paint.examples.filter((e) => e.text.endsWith(' again'));
    expect(twice.length).toBeGreaterThan(0);
    for (const e of twice) expect(e.entities[1]!.value).toBe(e.entities[2]!.value);
    const four = paint.examples.filter((e) => e.entities.length === 4);
    expect(four.length).toBeGreaterThan(0);
    expect(new Set(four.flatMap((e) => e.entities.filter((s) => s.entity === 'number').map((s) => s.value)))).toEqual(
      new Set(['1', '2', '3', '5', '10']),
    );
    expect(new Set(four.flatMap((e) => e.entities.filter((s) => s.entity === 'note').map((s) => s.value)))).toEqual(
      new Set(['handle with care', 'no rush']),
    );
    expect(
      corpus.intents.find((i) => i.name === 'move_part')!.examples.filter((e) => e.text === 'clear the table'),
    ).toHaveLength(1);
  });

  it('reports parameters without a placeholder in a language', () => {
    const report = buildCorpusReport(f.kb, f.library, 'de');
    expect(report.warnings.map((w) => `${w.code}:${w.task}`)).toEqual([
      'unused_parameter:paint_part',
      'unused_parameter:paint_part',
    ]);
    // Entities nobody can say in German are not part of the German corpus.
    expect(report.corpus.entities.map((e) => e.name)).toEqual(['object', 'location', 'colour']);
    spansOk(report.corpus);
  });

  it('gives a name of two kinds a suffix and reports ambiguous surfaces', () => {
    const g = fixture({
      concepts: 'Part:\n  parents: [Object]\n',
      instances: 'A1:\n  concepts: [Part]\n  synonyms: [alpha]\nB2:\n  concepts: [Part]\n  synonyms: [Alpha, beta]\n',
      tasks: {
        a_task: `id: a_task\nnodes:\n  start:\n    type: entry\n    callable: true\n    parameters:\n      mode: { type: enum, values: [fast, slow] }\n      x: { type: object, concepts: [Part] }\n    sentences:\n      en: ["do {x} {mode}"]\n    next: done\n  done: { type: end }\n`,
        b_task: `id: b_task\nnodes:\n  start:\n    type: entry\n    callable: true\n    parameters:\n      mode: { type: string }\n    sentences:\n      en: ["say {mode}"]\n    next: done\n  done: { type: end }\n`,
      },
    });
    expect(entityNames(g.library)).toEqual({ a_task: { mode: 'mode', x: 'object' }, b_task: { mode: 'mode_string' } });
    const report = buildCorpusReport(g.kb, g.library, 'en');
    expect(report.warnings.filter((w) => w.code === 'ambiguous_surface')).toHaveLength(1);
    const object = report.corpus.entities.find((e) => e.name === 'object')!;
    expect(object.values).toEqual([
      { value: 'A1', synonyms: ['alpha'] },
      { value: 'B2', synonyms: ['beta'] },
    ]);
  });

  it('skips sentences with unknown placeholders and tasks without sentences in a language', () => {
    const g = fixture({
      concepts: 'Part:\n  parents: [Object]\n',
      instances: 'A1:\n  concepts: [Part]\n',
      tasks: {
        only_de: `id: only_de\nnodes:\n  start:\n    type: entry\n    callable: true\n    parameters:\n      x: { type: object, concepts: [Part] }\n    sentences:\n      de: ["nimm {x}"]\n    next: done\n  done: { type: end }\n`,
      },
    });
    const en = buildCorpusReport(g.kb, g.library, 'en');
    expect(en.corpus.intents).toEqual([]);
    expect(en.warnings.map((w) => w.code)).toEqual(['no_sentences']);
    expect(buildCorpus(g.kb, g.library, 'de').intents[0]!.examples.map((e) => e.text)).toEqual(['nimm A1']);
    // Core's library validation rejects unknown placeholders; a library built without it must not crash us.
    const loaded = loadTaskFile({
      path: 'tasks/typo.yaml',
      text: `id: typo\nnodes:\n  start:\n    type: entry\n    callable: true\n    parameters:\n      x: { type: object, concepts: [Part] }\n    sentences:\n      en: ["take {y}", "take {x}"]\n    next: done\n  done: { type: end }\n`,
    });
    if (!loaded.ok) throw new Error('fixture task does not parse');
    const typo = buildCorpusReport(g.kb, new TaskLibrary([loaded.value]), 'en');
    expect(typo.warnings.map((w) => w.code)).toEqual(['unknown_placeholder']);
    expect(typo.corpus.intents[0]!.examples.map((e) => e.text)).toEqual(['take A1']);
  });
});
