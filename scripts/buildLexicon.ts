// Builds the embedded NLU engine's lexicon (apps/server/src/nlu/lexicon/{en,de}.txt) from two real
// lexical resources, so that a verb or noun no training sentence uses can still be understood
// through the words it is related to ("mail" is a way to "send", "Auftraggeber" is a "Kunde"):
//   en: Princeton WordNet 3.0 (Debian `wordnet-base`, /usr/share/wordnet): the first senses of
//       common verbs and nouns (those with a sense-tagged occurrence in SemCor), with their hypernyms;
//   de: OpenThesaurus (Debian `openthesaurus-de-text`, /usr/share/openthesaurus-de): synonym sets
//       of single verbs and nouns, and of verbal idioms by their fixed part ("unter die Lupe").
// The generated files are committed (the server runs without these packages); rerun this script
// after `apt-get install wordnet-base openthesaurus-de-text` to refresh them:
//   npx tsx scripts/buildLexicon.ts [--wordnet DIR] [--openthesaurus FILE]
//
// File format (read by apps/server/src/nlu/lexicon/lexicon.ts): UTF-8 lines; '#' starts a comment.
// Words are stored as the engine looks them up, by their lexicon key (core's Snowball stem of the
// folded word; a term of several words: their stems joined by spaces), so reading costs no stemming.
//   a synset:   keys separated by ',' ('-' for none), then optionally TAB and the line numbers
//               (1-based, counting synset lines only) of its hypernyms;
//   an inflection:  '=' TAB form TAB lemma  (irregular English forms: "brought" → "bring").
// Only what can relate two words is kept: a synset with one word and no hypernym link says nothing.
import { readFileSync, writeFileSync } from 'node:fs';
import { lexiconKey } from '../apps/server/src/nlu/lexicon/lexicon.ts';

interface Args {
  readonly wordnet: string;
  readonly openthesaurus: string;
  readonly out: string;
}

function parseArgs(argv: readonly string[]): Args {
  const get = (name: string, fallback: string): string => {
    const i = argv.indexOf(`--${name}`);
    return i >= 0 && argv[i + 1] !== undefined ? argv[i + 1]! : fallback;
  };
  return {
    wordnet: get('wordnet', '/usr/share/wordnet'),
    openthesaurus: get('openthesaurus', '/usr/share/openthesaurus-de/openthesaurus.txt'),
    out: get('out', new URL('../apps/server/src/nlu/lexicon/', import.meta.url).pathname),
  };
}

function read(path: string, what: string): string {
  try {
    return readFileSync(path, 'utf8');
  } catch (e) {
    throw new Error(`${path}: cannot read ${what} (${(e as Error).message}); install it with apt-get or pass its path`);
  }
}

/** The words' lexicon keys, each once, in order. */
function keys(words: readonly string[], lang: string): string[] {
  return [...new Set(words.map((w) => lexiconKey(w, lang)).filter((k) => k !== ''))];
}

// ── English: WordNet ─────────────────────────────────────────────────────────────────────────────

/** Senses per lemma (WordNet lists them most frequent first). */
const SENSES = { verb: 3, noun: 2 } as const;
/** Hypernym levels above a kept sense. */
const HYPERNYM_DEPTH = 1;

interface WnSynset {
  readonly words: readonly string[];
  readonly hypernyms: readonly string[];
}

/**
 * WordNet's verb and noun synsets, and for each common lemma (one with a sense-tagged occurrence
 * in SemCor, WordNet's measure of use) its first senses.
 */
function parseWordNet(dir: string): {
  synsets: Map<string, WnSynset>;
  senses: Map<string, string[]>;
  exceptions: [string, string][];
} {
  const synsets = new Map<string, WnSynset>();
  const senses = new Map<string, string[]>();
  const exceptions: [string, string][] = [];
  for (const pos of ['verb', 'noun'] as const) {
    const tag = pos[0]!;
    for (const line of read(`${dir}/data.${pos}`, `WordNet data.${pos}`).split('\n')) {
      if (line === '' || line.startsWith(' ')) continue; // the licence header's lines start with spaces
      const f = line.split(' | ')[0]!.split(' ');
      const count = parseInt(f[3]!, 16);
      const words: string[] = [];
      // "get_off", "turn(a)" → "get off", "turn"
      for (let i = 0; i < count; i++)
        words.push(
          f[4 + 2 * i]!.toLowerCase()
            .replace(/\(.*\)$/, '')
            .replace(/_/g, ' '),
        );
      let p = 4 + 2 * count;
      const pointers = parseInt(f[p++]!, 10);
      const hypernyms: string[] = [];
      for (let i = 0; i < pointers; i++, p += 4)
        if (f[p] === '@' || f[p] === '@i') hypernyms.push(f[p + 2]! + f[p + 1]!);
      synsets.set(tag + f[0]!, { words: [...new Set(words)], hypernyms });
    }
    for (const line of read(`${dir}/index.${pos}`, `WordNet index.${pos}`).split('\n')) {
      if (line === '' || line.startsWith(' ')) continue;
      const f = line.trim().split(' ');
      const lemma = f[0]!.replace(/_/g, ' ');
      const senseCount = parseInt(f[2]!, 10);
      const pointerKinds = parseInt(f[3]!, 10);
      const tagged = parseInt(f[5 + pointerKinds]!, 10);
      if (tagged < 1 || /[^a-z' -]/.test(lemma)) continue;
      const offsets = f.slice(6 + pointerKinds, 6 + pointerKinds + senseCount);
      const list = senses.get(lemma) ?? [];
      list.push(...offsets.slice(0, SENSES[pos]).map((o) => tag + o));
      senses.set(lemma, list);
    }
    for (const line of read(`${dir}/${pos}.exc`, `WordNet ${pos}.exc`).split('\n')) {
      const [form, lemma] = line.split(' ');
      if (form && lemma) exceptions.push([form.replace(/_/g, ' '), lemma.replace(/_/g, ' ')]);
    }
  }
  return { synsets, senses, exceptions };
}

/**
 * Synset lines. A synset lists only the words it is one of the first senses of (so that "hand"
 * is not also a "handwriting"), and a hypernym that no kept word has as a sense is a line without
 * words: it still relates its hyponyms ("mail" and "send" are both ways to "transfer").
 */
function synsetLines(
  synsets: ReadonlyMap<string, WnSynset>,
  senses: ReadonlyMap<string, readonly string[]>,
): { ids: string[]; words: Map<string, string[]>; hypernyms: Map<string, string[]> } {
  const words = new Map<string, string[]>();
  for (const [lemma, ids] of senses) for (const id of ids) (words.get(id) ?? words.set(id, []).get(id)!).push(lemma);
  const hypernyms = new Map<string, string[]>();
  const visit = (id: string, depth: number): void => {
    if (hypernyms.has(id)) return;
    const above = depth < HYPERNYM_DEPTH ? synsets.get(id)!.hypernyms : [];
    hypernyms.set(id, [...above]);
    for (const h of above) visit(h, depth + 1);
  };
  for (const id of words.keys()) visit(id, 0);
  // Keep a line only while it relates two words: through its own words, or through a hypernym
  // link to or from another line.
  for (let changed = true; changed; ) {
    changed = false;
    const below = new Map<string, number>();
    for (const hs of hypernyms.values()) for (const h of hs) below.set(h, (below.get(h) ?? 0) + 1);
    for (const [id, hs] of hypernyms) {
      const own = words.get(id)?.length ?? 0;
      const links = hs.length + (below.get(id) ?? 0);
      if (own + links < 2 || (own === 0 && (below.get(id) ?? 0) < 2)) {
        hypernyms.delete(id);
        changed = true;
      }
    }
    for (const [id, hs] of hypernyms)
      hypernyms.set(
        id,
        hs.filter((h) => hypernyms.has(h)),
      );
  }
  return { ids: [...hypernyms.keys()].sort(), words, hypernyms };
}

/** The words of a synset that is there only to relate its hyponyms. */
const NO_WORDS = '-';

function buildEnglish(dir: string): string {
  const { synsets, senses, exceptions } = parseWordNet(dir);
  const { ids, words, hypernyms } = synsetLines(synsets, senses);
  const number = new Map(ids.map((id, i) => [id, i + 1]));
  const used = new Set<string>();
  const out: string[] = [];
  for (const id of ids) {
    const own = words.get(id) ?? [];
    for (const w of own) used.add(w);
    const above = hypernyms.get(id)!;
    out.push(
      (own.length ? keys(own, 'en').join(',') : NO_WORDS) +
        (above.length ? `\t${above.map((h) => number.get(h)).join(' ')}` : ''),
    );
  }
  const inflections = new Set<string>();
  for (const [form, lemma] of exceptions) {
    const [f, k] = [lexiconKey(form, 'en'), lexiconKey(lemma, 'en')];
    if (used.has(lemma) && f !== k && !form.includes(' ')) inflections.add(`=\t${f}\t${k}`);
  }
  out.push(...inflections);
  return `${out.join('\n')}\n`;
}

// ── German: OpenThesaurus ────────────────────────────────────────────────────────────────────────

/** Registers that a worker does not use for a request, or senses that are not the everyday one. */
const DROPPED_REGISTERS =
  /\((?:[^)]*\b(?:vulg|derb|abwertend|veraltet|lit|christl|Amtsdeutsch|fachspr|Jargon|scherzh|ironisch|verhüllend|Slang|selten|historisch)\b[^)]*)\)/;

/** A German verb is written in lower case and ends like an infinitive ("liefern", "sammeln", "tun"). */
const GERMAN_VERB = /^\p{Ll}[\p{L}-]*(?:en|rn|ln|tun|sein)$/u;
/** A German noun is written with a capital. */
const GERMAN_NOUN = /^\p{Lu}/u;
/**
 * Nouns are kept when they have two or more senses (lines): a word's number of senses grows with
 * how often it is used, and OpenThesaurus lists no frequencies. Rare nouns are mostly compounds,
 * which the engine looks up by their head ("Qualitätsprüfung" → "Prüfung").
 */
const MIN_NOUN_SENSES = 2;

/** Words that stand for the idiom's arguments ("etwas unter die Lupe nehmen"), not part of it. */
const IDIOM_SLOTS = new Set(['etwas', 'jemanden', 'jemandem', 'jemandes', 'sich', 'einem', 'einen', 'jmdn', 'jmdm']);

/**
 * The fixed part of a verbal idiom, without its verb and argument slots: "etwas unter die Lupe
 * nehmen" → "unter die Lupe", "auf Herz und Nieren prüfen" → "auf Herz und Nieren". In a request
 * the verb moves to the front ("nimm das Gehäuse unter die Lupe") or is inflected irregularly, while
 * the fixed part stays together and in order, so that part is the term the engine looks for; it has
 * to hold a noun and two words at least, to be a phrase no ordinary sentence has by chance.
 * Undefined for multi-word terms that are no verbal idiom ("Mittel gegen Erbrechen").
 */
function verbalIdiom(term: string): string | undefined {
  const words = term.split(' ');
  if (words.length < 3 || !GERMAN_VERB.test(words.at(-1)!)) return undefined;
  const fixed = words.slice(0, -1);
  while (fixed.length > 0 && IDIOM_SLOTS.has(fixed[0]!)) fixed.shift();
  if (fixed.length < 2 || !fixed.some((w) => GERMAN_NOUN.test(w)) || fixed.some((w) => /[^\p{L}-]/u.test(w)))
    return undefined;
  return fixed.join(' ');
}

function buildGerman(path: string): string {
  const sets: string[][] = [];
  for (const line of read(path, 'OpenThesaurus').split('\n')) {
    if (line === '' || line.startsWith('#')) continue;
    const words: string[] = [];
    for (const term of line.split(';')) {
      if (DROPPED_REGISTERS.test(term)) continue;
      const word = term
        .replace(/\([^)]*\)/g, ' ')
        .replace(/\s+/g, ' ')
        .trim();
      const idiom = word.includes(' ') ? verbalIdiom(word) : undefined;
      if (idiom !== undefined) {
        if (!words.includes(idiom)) words.push(idiom);
        continue;
      }
      if (word === '' || word.includes(' ') || /[^\p{L}-]/u.test(word)) continue;
      if (!words.includes(word)) words.push(word);
    }
    sets.push(words);
  }
  const senses = new Map<string, number>();
  for (const words of sets) for (const w of words) senses.set(w, (senses.get(w) ?? 0) + 1);
  const out: string[] = [];
  const seen = new Set<string>();
  for (const words of sets) {
    const kept = words.filter(
      (w) => w.includes(' ') || GERMAN_VERB.test(w) || (GERMAN_NOUN.test(w) && senses.get(w)! >= MIN_NOUN_SENSES),
    );
    const stems = keys(kept, 'de');
    if (stems.length < 2) continue;
    const key = [...stems].sort().join(',');
    if (seen.has(key)) continue;
    seen.add(key);
    out.push(stems.join(','));
  }
  return `${out.join('\n')}\n`;
}

const HEADER = {
  en: [
    '# Skillflow NLU lexicon, English: generated by scripts/buildLexicon.ts from Princeton WordNet 3.0',
    '# (https://wordnet.princeton.edu; WordNet 3.0 Copyright 2006 by Princeton University. All rights',
    '# reserved. Licence: LICENSE-WordNet in this folder). The first senses of common verbs (3) and nouns',
    '# (2) with their hypernyms; words stored as lexicon keys (stems). Line format: see the script.',
  ],
  de: [
    '# Skillflow NLU lexicon, German: generated by scripts/buildLexicon.ts from OpenThesaurus',
    '# (https://www.openthesaurus.de, snapshot 2016-04-24 as packaged by Debian; Copyright (C) 2003-2014',
    '# Daniel Naber and the OpenThesaurus contributors). This file is a modified version of it and is',
    '# distributed under the GNU Lesser General Public License 2.1 or later (COPYING.LGPL-2.1 here).',
    '# Synonym sets of single verbs and nouns and of verbal idioms (by their fixed part, "unt die lup"),',
    '# one per line, words stored as lexicon keys (stems).',
    '# Line format: see the script.',
  ],
};

const args = parseArgs(process.argv.slice(2));
for (const [lang, text] of [
  ['en', buildEnglish(args.wordnet)],
  ['de', buildGerman(args.openthesaurus)],
] as const) {
  const file = `${args.out}${lang}.txt`;
  writeFileSync(file, `${HEADER[lang].join('\n')}\n${text}`);
  console.log(`${file}: ${text.split('\n').length - 1} lines, ${(Buffer.byteLength(text) / 1024).toFixed(0)} KB`);
}
