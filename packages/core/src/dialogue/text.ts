/**
 * Text helpers of the dialogue: tokens, word-list lookups and matching of KB names inside a
 * transcribed answer (§5.2.3: the answers to an enquiry are checked against the valid values).
 */
import { editDistance } from '../editDistance.ts';
import { DIALOGUE_LEXICON, type GridDirection } from './messages.ts';
import type { DialogueLang } from './types.ts';

export interface Token {
  /** Normalised (lower case, NFC) token. */
  readonly norm: string;
  /** As written, for case-sensitive checks (`Sie`). */
  readonly raw: string;
  readonly start: number;
  readonly end: number;
}

// Letters, digits and the characters ids are made of (`EdelGold B-`, `M1.0x4`, `YuMi-Zelle`).
const TOKEN = /[\p{L}\p{N}\p{M}][\p{L}\p{N}\p{M}.+\-'’_/]*/gu;

export function tokenize(text: string): Token[] {
  const out: Token[] = [];
  for (const m of text.normalize('NFC').matchAll(TOKEN)) {
    let raw = m[0];
    // A sentence's full stop or an apostrophe of quotation is no part of the word.
    while (raw.length > 1 && /[.'’]$/.test(raw)) raw = raw.slice(0, -1);
    out.push({ norm: raw.toLowerCase().replace(/’/g, "'"), raw, start: m.index, end: m.index + raw.length });
  }
  return out;
}

export function words(text: string): string[] {
  return tokenize(text).map((t) => t.norm);
}

/**
 * Crude German stem for inflection-tolerant matching (`das goldene Gehäuse` ~ `goldenes Gehäuse`):
 * one common ending off words of more than four letters; both sides get the same treatment.
 */
function stem(word: string): string {
  if (word.length <= 4 || !/\p{L}$/u.test(word)) return word;
  return word.replace(/(?:en|em|er|es|e|n|s)$/u, '');
}

export type MatchMode = 'exact' | 'stem' | 'fuzzy';

function tokenEqual(a: string, b: string, mode: MatchMode): boolean {
  if (a === b) return true;
  if (mode === 'exact') return false;
  if (stem(a) === stem(b)) return true;
  // One typo in a long word (`brwn leather band` is not one, `leathr` is).
  return mode === 'fuzzy' && a.length >= 5 && b.length >= 5 && editDistance(a, b) <= 1;
}

/** Start indices where `phrase` occurs as a token sequence in `tokens`. */
export function findPhrase(tokens: readonly string[], phrase: readonly string[], mode: MatchMode = 'exact'): number[] {
  const hits: number[] = [];
  if (!phrase.length) return hits;
  for (let i = 0; i + phrase.length <= tokens.length; i++) {
    if (phrase.every((p, j) => tokenEqual(tokens[i + j]!, p, mode))) hits.push(i);
  }
  return hits;
}

/** Whether any entry of a word list occurs; entries ending in `*` are prefixes of one token. */
export function containsAny(tokens: readonly string[], list: readonly string[]): boolean {
  return list.some((entry) => {
    if (entry.endsWith('*')) {
      const prefix = entry.slice(0, -1);
      return tokens.some((t) => t.startsWith(prefix));
    }
    return findPhrase(tokens, words(entry)).length > 0;
  });
}

/** A thing with the names it can be called by. */
export interface Named {
  readonly id: string;
  readonly surfaces: readonly string[];
}

export interface NameMatch {
  readonly id: string;
  readonly surface: string;
  /** Token span in the text. */
  readonly start: number;
  readonly length: number;
}

/**
 * Names occurring in `text`: the longest first, a match inside a longer one dropped (so `EdelGold B-`
 * is not also `EdelGold`). Tried exactly first; German inflection and single typos only when
 * nothing matches exactly.
 */
export function matchNames(text: string, candidates: readonly Named[], lang: DialogueLang): NameMatch[] {
  const tokens = words(text);
  const modes: MatchMode[] = lang === 'de' ? ['exact', 'stem', 'fuzzy'] : ['exact', 'fuzzy'];
  for (const mode of modes) {
    const all: NameMatch[] = [];
    for (const c of candidates) {
      for (const surface of c.surfaces) {
        const phrase = words(surface);
        for (const start of findPhrase(tokens, phrase, mode)) all.push({ id: c.id, surface, start, length: phrase.length });
      }
    }
    all.sort((a, b) => b.length - a.length || a.start - b.start);
    const kept: NameMatch[] = [];
    for (const m of all) {
      const overlaps = kept.some((k) => m.start < k.start + k.length && k.start < m.start + m.length);
      if (!overlaps) kept.push(m);
    }
    if (kept.length) return kept.sort((a, b) => a.start - b.start);
  }
  return [];
}

/** Distinct ids of matches, in text order. */
export function distinctIds(matches: readonly NameMatch[]): string[] {
  return [...new Set(matches.map((m) => m.id))];
}

export type YesNo = 'yes' | 'no' | null;

/** A yes/no answer in either language; a "no" word wins ("not correct"). */
export function yesOrNo(text: string, lang: DialogueLang): YesNo {
  const tokens = words(text);
  const lexicons = lang === 'de' ? [DIALOGUE_LEXICON.de, DIALOGUE_LEXICON.en] : [DIALOGUE_LEXICON.en, DIALOGUE_LEXICON.de];
  if (lexicons.some((l) => containsAny(tokens, l.no))) return 'no';
  if (lexicons.some((l) => containsAny(tokens, l.yes))) return 'yes';
  return null;
}

/** Whether the whole answer is only "no" (then a question for a value is as good as cancelled). */
export function onlyNo(text: string): boolean {
  const tokens = words(text);
  const no = new Set([...DIALOGUE_LEXICON.en.no, ...DIALOGUE_LEXICON.de.no]);
  return tokens.length > 0 && tokens.every((t) => no.has(t));
}

export function isCancel(text: string): boolean {
  const tokens = words(text);
  return containsAny(tokens, DIALOGUE_LEXICON.en.cancel) || containsAny(tokens, DIALOGUE_LEXICON.de.cancel);
}

/** A word that refers to the last object; German `sie` only in lower case (`Sie` is "you"). */
export function hasObjectPronoun(text: string, lang: DialogueLang): boolean {
  const tokens = tokenize(text);
  const norms = tokens.map((t) => t.norm);
  const list = DIALOGUE_LEXICON[lang].objectPronouns;
  if (lang === 'de') {
    const others = list.filter((w) => w !== 'sie');
    return containsAny(norms, others) || tokens.some((t) => t.raw === 'sie');
  }
  return containsAny(norms, list);
}

export function hasLocationPronoun(text: string, lang: DialogueLang): boolean {
  return containsAny(words(text), DIALOGUE_LEXICON[lang].locationPronouns);
}

export function hasContextCue(text: string, lang: DialogueLang): boolean {
  return containsAny(words(text), DIALOGUE_LEXICON[lang].contextCues);
}

/** A relative position ("to the left", "links daneben"); the first one named wins. */
export function directionIn(text: string, lang: DialogueLang): { direction: GridDirection; word: string } | null {
  const tokens = words(text);
  for (const l of lang === 'de' ? [DIALOGUE_LEXICON.de, DIALOGUE_LEXICON.en] : [DIALOGUE_LEXICON.en]) {
    const found: { direction: GridDirection; word: string; at: number }[] = [];
    for (const [direction, list] of Object.entries(l.directions) as [GridDirection, readonly string[]][]) {
      for (const word of list) {
        const at = findPhrase(tokens, words(word))[0];
        if (at !== undefined) found.push({ direction, word, at });
      }
    }
    const first = found.sort((a, b) => a.at - b.at)[0];
    if (first) return { direction: first.direction, word: first.word };
  }
  return null;
}

/** A number in digits (`2.5`, German `2,5`) or a small number word. */
export function numberIn(text: string, lang: DialogueLang): number | null {
  const digits = text.match(lang === 'de' ? /(?<![\p{L}\d.,])-?\d+(?:[.,]\d+)?(?![\p{L}\d])/u : /(?<![\p{L}\d.])-?\d+(?:\.\d+)?(?![\p{L}\d])/u);
  if (digits) return Number(digits[0].replace(',', '.'));
  const tokens = words(text);
  for (const l of lang === 'de' ? [DIALOGUE_LEXICON.de, DIALOGUE_LEXICON.en] : [DIALOGUE_LEXICON.en]) {
    for (const t of tokens) {
      const i = l.numbers.indexOf(t);
      if (i >= 0) return i;
    }
  }
  return null;
}
