// Nuance/Cerence Mix.nlu export as TRSX (thesis §5.1.4), one file per language, modelled on the two
// real Mix exports in shared/formats/trsx and NLU-NOTES §2:
//   <project xmlns:nuance=… xml:lang="eng-USA" nuance:version="2.6" nuance:enginePackVersion="hosted">
//     metadata · sources (nuance_custom_data) · ontology (intents with links, concepts) · dictionaries · samples
// Entities: a list entity is a concept with a dictionary (literal → canonical value); free text is
// `freetext="true"`; a number is a concept with `isA nuance_CARDINAL_NUMBER`, annotated nested
// (outer = our concept, inner = the predefined one). Mix keeps entity lists itself, so unlike Rasa no
// sample is repeated per value: every sentence pattern (example with its spans abstracted to the entity)
// becomes one sample, annotated with the surface of its first example, `count="1"`.
// Whitespace: each <sample> is written on one line with single spaces around annotations (Mix breaks
// tokens at element edges anyway); layout whitespace is only added between elements that hold no
// text. Built with xmlbuilder2, which escapes `&`, `<`, `>` in text and `"` in attributes.
import { create } from 'xmlbuilder2';
import type { XMLBuilder } from 'xmlbuilder2/lib/interfaces.js';
import type { EntitySpan, TrainingCorpus, TrainingExample } from '@skillflow/core';
import { inferEntityKind, spokenForms, type EntityKind } from './corpus.ts';
import { examplePattern } from './overlap.ts';

export const TRSX_NAMESPACE = 'https://developer.nuance.com/mix/nlu/trsx';
export const TRSX_ONTOLOGY_BASE = 'http://localhost:8080/resources/ontology-1.0.xml';
/** The predefined number concept Mix's number entities relate to (isA). */
export const MIX_CARDINAL_NUMBER = 'nuance_CARDINAL_NUMBER';

/** xml:lang of common languages (Mix locales are ISO 639-3 + ISO 3166 alpha-3, e.g. `deu-DEU`). */
const LOCALES: Readonly<Record<string, string>> = {
  en: 'eng-USA',
  'en-us': 'eng-USA',
  'en-gb': 'eng-GBR',
  'en-au': 'eng-AUS',
  de: 'deu-DEU',
  'de-de': 'deu-DEU',
  'de-at': 'deu-AUT',
  'de-ch': 'deu-CHE',
  fr: 'fra-FRA',
  'fr-ca': 'fra-CAN',
  es: 'spa-ESP',
  it: 'ita-ITA',
  nl: 'nld-NLD',
  pt: 'por-PRT',
  'pt-br': 'por-BRA',
  ja: 'jpn-JPN',
};

/** The Mix locale of a language tag (`en` → `eng-USA`), or undefined when unknown. */
export function mixLocale(lang: string): string | undefined {
  const key = lang.trim().toLowerCase().replace(/_/g, '-');
  if (/^[a-z]{3}-[a-z]{3}$/.test(key)) return `${key.slice(0, 3)}-${key.slice(4).toUpperCase()}`;
  return LOCALES[key];
}

/** A Mix-safe name: `[A-Za-z0-9_]`, not starting with a digit (NLU-NOTES §2.4). */
export function mixName(name: string): string {
  let n = name.replace(/[^A-Za-z0-9_]/g, '_');
  if (n === '' || /^[0-9]/.test(n)) n = `_${n}`;
  return n;
}

export interface TrsxExportOptions {
  /** `xml:lang`; default from the corpus language (`en` → `eng-USA`, `de` → `deu-DEU`). */
  readonly locale?: string;
  /** `nuance:version` (default 2.6, the current TRSX version). */
  readonly version?: string;
  /** Text of the metadata `description` entry. */
  readonly description?: string;
  /** Entities to declare `dynamic="true"` (lists the runtime may extend with wordsets); default none. */
  readonly dynamicEntities?: boolean | readonly string[];
  /** Kinds of entities; default: inferred. */
  readonly entityKinds?: Readonly<Record<string, EntityKind>>;
}

/** Intent and concept names as written to the TRSX file (after `mixName`, made unique). */
export interface TrsxNames {
  readonly intents: ReadonlyMap<string, string>;
  readonly concepts: ReadonlyMap<string, string>;
}

const RESERVED = /^(nuance_.*|NO_INTENT|DATE|TIME|YES_NO|REF_[A-Z]+)$/;

/** The names the export uses; an adapter maps Mix results back with it. */
export function trsxNames(corpus: TrainingCorpus): TrsxNames {
  const taken = new Set<string>();
  const unique = (raw: string): string => {
    let base = mixName(raw);
    if (RESERVED.test(base)) base = `x_${base}`;
    let n = base;
    for (let i = 2; taken.has(n); i++) n = `${base}_${i}`;
    taken.add(n);
    return n;
  };
  const intents = new Map(corpus.intents.map((i) => [i.name, unique(i.name)]));
  const concepts = new Map(corpus.entities.map((e) => [e.name, unique(e.name)]));
  return { intents, concepts };
}

/** One sample per sentence pattern: the first example of each pattern, in corpus order. */
export function trsxSamples(corpus: TrainingCorpus): Array<{ intent: string; example: TrainingExample }> {
  const out: Array<{ intent: string; example: TrainingExample }> = [];
  for (const intent of corpus.intents) {
    const seen = new Set<string>();
    for (const example of intent.examples) {
      const p = examplePattern(example);
      if (seen.has(p)) continue;
      seen.add(p);
      out.push({ intent: intent.name, example });
    }
  }
  return out;
}

/**
 * The text segments of a sample: plain text and annotated spans, with a single space inserted where
 * an annotation touches a non-space character (NLU-NOTES §2.4).
 */
export function trsxSegments(example: TrainingExample): Array<{ text: string } | { text: string; span: EntitySpan }> {
  const pieces: Array<{ text: string; span?: EntitySpan }> = [];
  let last = 0;
  for (const span of [...example.entities].sort((a, b) => a.start - b.start)) {
    pieces.push({ text: example.text.slice(last, span.start) });
    pieces.push({ text: example.text.slice(span.start, span.end), span });
    last = span.end;
  }
  pieces.push({ text: example.text.slice(last) });
  const out: Array<{ text: string } | { text: string; span: EntitySpan }> = [];
  pieces.forEach((p, i) => {
    if (p.span) {
      out.push({ text: p.text, span: p.span });
      return;
    }
    const afterAnnotation = i > 0;
    const beforeAnnotation = i < pieces.length - 1;
    let t = p.text;
    if (t.length === 0) {
      if (afterAnnotation && beforeAnnotation) out.push({ text: ' ' });
      return;
    }
    if (afterAnnotation && !/^\s/.test(t)) t = ` ${t}`;
    if (beforeAnnotation && !/\s$/.test(t)) t = `${t} `;
    out.push({ text: t });
  });
  return out;
}

/** Adds `name` under `parent` on its own indented line (layout only between element-only content). */
function child(parent: XMLBuilder, depth: number, name: string, attrs: Record<string, string> = {}): XMLBuilder {
  parent.txt(`\n${'    '.repeat(depth + 1)}`);
  return parent.ele(name, attrs);
}

function closeLayout(node: XMLBuilder, depth: number): void {
  node.txt(`\n${'    '.repeat(depth)}`);
}

/** The TRSX file of one corpus (one language). */
export function exportTrsx(corpus: TrainingCorpus, options: TrsxExportOptions = {}): string {
  const locale = options.locale ?? mixLocale(corpus.lang);
  if (locale === undefined)
    throw new Error(`exportTrsx: no Mix locale known for '${corpus.lang}'; pass options.locale (e.g. 'fra-FRA')`);
  const names = trsxNames(corpus);
  const kindOf = (name: string): EntityKind =>
    options.entityKinds?.[name] ??
    inferEntityKind(corpus.entities.find((e) => e.name === name) ?? { name, values: [] });
  const dynamic = (name: string): boolean =>
    options.dynamicEntities === true
      ? true
      : Array.isArray(options.dynamicEntities)
        ? options.dynamicEntities.includes(name)
        : false;
  const samples = trsxSamples(corpus);

  const doc = create({ version: '1.0', encoding: 'UTF-8', standalone: true });
  const project = doc.ele('project', {
    'xmlns:nuance': TRSX_NAMESPACE,
    'xml:lang': locale,
    'nuance:version': options.version ?? '2.6',
    'nuance:enginePackVersion': 'hosted',
  });

  const metadata = child(project, 0, 'metadata');
  child(metadata, 1, 'entry', { key: 'description' }).txt(
    options.description ?? `Skillflow NLU training data (${corpus.lang}), generated from the task models`,
  );
  child(metadata, 1, 'entry', { key: 'created_by' }).txt('@skillflow/nlu-export');
  closeLayout(metadata, 1);

  const sources = child(project, 0, 'sources');
  child(sources, 1, 'source', {
    name: 'nuance_custom_data',
    displayName: 'nuance_custom_data',
    version: '1.0',
    type: 'CUSTOM',
    useForOOV: 'true',
  });
  closeLayout(sources, 1);

  const ontology = child(project, 0, 'ontology', { base: TRSX_ONTOLOGY_BASE });
  const intents = child(ontology, 1, 'intents');
  for (const intent of corpus.intents) {
    const used = [...new Set(intent.examples.flatMap((e) => e.entities.map((s) => s.entity)))];
    const node = child(intents, 2, 'intent', { name: names.intents.get(intent.name)! });
    if (used.length > 0) {
      const links = child(node, 3, 'links');
      for (const e of used) child(links, 4, 'link', { conceptref: names.concepts.get(e) ?? mixName(e) });
      closeLayout(links, 4);
      closeLayout(node, 3);
    }
  }
  closeLayout(intents, 2);
  const concepts = child(ontology, 1, 'concepts');
  for (const entity of corpus.entities) {
    const name = names.concepts.get(entity.name)!;
    const kind = kindOf(entity.name);
    const attrs: Record<string, string> = { name };
    if (kind === 'list') attrs['dataType'] = 'alphanum';
    if (kind === 'number') attrs['dataType'] = 'number';
    if (kind === 'freetext') attrs['freetext'] = 'true';
    if (kind === 'list' && dynamic(entity.name)) attrs['dynamic'] = 'true';
    const node = child(concepts, 2, 'concept', attrs);
    if (kind === 'number') {
      const relations = child(node, 3, 'relations');
      child(relations, 4, 'relation', { type: 'isA', conceptref: MIX_CARDINAL_NUMBER });
      closeLayout(relations, 4);
      closeLayout(node, 3);
    }
  }
  closeLayout(concepts, 2);
  closeLayout(ontology, 1);

  const lists = corpus.entities.filter((e) => kindOf(e.name) === 'list' && e.values.length > 0);
  if (lists.length > 0) {
    const dictionaries = child(project, 0, 'dictionaries');
    for (const entity of lists) {
      const dict = child(dictionaries, 1, 'dictionary', { conceptref: names.concepts.get(entity.name)! });
      const literals = new Set<string>();
      // Literals are what a worker of this language says, never an id that is no name here.
      const spoken = spokenForms(corpus, entity);
      for (const v of entity.values) {
        for (const literal of spoken.get(v.value)!) {
          if (literal.length === 0 || literals.has(literal)) continue;
          literals.add(literal);
          child(dict, 2, 'entry', { literal, value: v.value });
        }
      }
      closeLayout(dict, 2);
    }
    closeLayout(dictionaries, 1);
  }

  const samplesNode = child(project, 0, 'samples');
  for (const { intent, example } of samples) {
    const sample = child(samplesNode, 1, 'sample', { intentref: names.intents.get(intent)!, count: '1' });
    for (const seg of trsxSegments(example)) {
      if (!('span' in seg)) {
        sample.txt(seg.text);
        continue;
      }
      const concept = names.concepts.get(seg.span.entity) ?? mixName(seg.span.entity);
      const a = sample.ele('annotation', { conceptref: concept });
      if (kindOf(seg.span.entity) === 'number') a.ele('annotation', { conceptref: MIX_CARDINAL_NUMBER }).txt(seg.text);
      else a.txt(seg.text);
    }
  }
  closeLayout(samplesNode, 1);
  closeLayout(project, 0);
  // The writer puts the root element right after the XML declaration; real exports start it on a new
  // line (whitespace there is insignificant).
  return `${doc.end({ prettyPrint: false }).replace(/^(<\?xml[^>]*\?>)/, '$1\n')}\n`;
}
