/**
 * Text helpers of the dialogue: word-list lookups and matching of KB names inside a transcribed
 * answer (§5.2.3: the answers to an enquiry are checked against the valid values). Tokens, stems,
 * the typo tolerance and the name matcher are core's text primitives (`../text/`), the same the
 * embedded NLU engine uses: a name the engine accepts in a request is accepted in an answer too.
 */
import { EntityMatcher } from '../text/phraseMatcher.ts';
import { hasRelativeReference } from '../text/references.ts';
import { stem } from '../text/stem.ts';
import { foldedWords, tokenize, type Token } from '../text/tokens.ts';
import { DIALOGUE_LEXICON, type GridDirection } from './messages.ts';
import type { DialogueLang } from './types.ts';

export { tokenize, type Token };

/** Folded words (lower case, umlauts spelt out) of a text. */
export function words(text: string): string[] {
  return foldedWords(text);
}

/** Start indices where `phrase` occurs as a sequence of folded words in `tokens`. */
function findPhrase(tokens: readonly string[], phrase: readonly string[]): number[] {
  const hits: number[] = [];
  if (!phrase.length) return hits;
  for (let i = 0; i + phrase.length <= tokens.length; i++) {
    if (phrase.every((p, j) => tokens[i + j] === p)) hits.push(i);
  }
  return hits;
}

/**
 * Whether any entry of a word list occurs in the folded words `tokens`. An entry ending in `*` is
 * the start of one word; with `lang`, a one-word entry also matches any word of its Snowball stem
 * ("passenden" for "passend").
 */
export function containsAny(tokens: readonly string[], list: readonly string[], lang?: string): boolean {
  return list.some((entry) => {
    if (entry.endsWith('*')) {
      const prefix = words(entry.slice(0, -1))[0] ?? '';
      return prefix !== '' && tokens.some((t) => t.startsWith(prefix));
    }
    const phrase = words(entry);
    if (findPhrase(tokens, phrase).length > 0) return true;
    if (lang === undefined || phrase.length !== 1) return false;
    const s = stem(phrase[0]!, lang);
    return s.length >= 4 && tokens.some((t) => stem(t, lang) === s);
  });
}

/** A thing with the names it can be called by. */
export interface Named {
  readonly id: string;
  readonly surfaces: readonly string[];
}

export interface NameMatch {
  readonly id: string;
  /** The words as said. */
  readonly surface: string;
  /** Token span in the text. */
  readonly start: number;
  readonly length: number;
}

// A matcher per candidate list and language; lists of KB names are made once per KB (grounding.ts).
const matchers = new WeakMap<readonly Named[], Map<string, EntityMatcher>>();

function matcherFor(candidates: readonly Named[], lang: DialogueLang): EntityMatcher {
  let byLang = matchers.get(candidates);
  if (byLang === undefined) {
    byLang = new Map();
    matchers.set(candidates, byLang);
  }
  let m = byLang.get(lang);
  if (m === undefined) {
    m = new EntityMatcher({
      lang,
      types: [{ name: 'name', values: candidates.map((c) => ({ value: c.id, synonyms: c.surfaces })) }],
      annotated: [],
      ordinaryWords: new Set(),
    });
    byLang.set(lang, m);
  }
  return m;
}

/**
 * Names occurring in `text`, in text order: the longest first, a match inside a longer one dropped
 * (so `EdelGold B-` is not also `EdelGold`). Exact, inflected (Snowball stem), compound and
 * misspelt forms are accepted by the same rules as in the NLU engine (text/phraseMatcher.ts); a
 * span that names several candidates equally well gives one match per candidate.
 */
export function matchNames(text: string, candidates: readonly Named[], lang: DialogueLang): NameMatch[] {
  if (candidates.length === 0) return [];
  const tokens = tokenize(text);
  const out: NameMatch[] = [];
  for (const m of matcherFor(candidates, lang).find(text, tokens)) {
    for (const r of m.readings)
      out.push({
        id: r.value,
        surface: text.slice(m.start, m.end),
        start: m.tokenStart,
        length: m.tokenEnd - m.tokenStart,
      });
  }
  return out;
}

/** Distinct ids of matches, in text order. */
export function distinctIds(matches: readonly NameMatch[]): string[] {
  return [...new Set(matches.map((m) => m.id))];
}

export type YesNo = 'yes' | 'no' | null;

/** A yes/no answer in either language; a "no" word wins ("not correct"). */
export function yesOrNo(text: string, lang: DialogueLang): YesNo {
  const tokens = words(text);
  const lexicons =
    lang === 'de' ? [DIALOGUE_LEXICON.de, DIALOGUE_LEXICON.en] : [DIALOGUE_LEXICON.en, DIALOGUE_LEXICON.de];
  if (lexicons.some((l) => containsAny(tokens, l.no))) return 'no';
  if (lexicons.some((l) => containsAny(tokens, l.yes))) return 'yes';
  return null;
}

/** Whether the whole answer is only "no" (then a question for a value is as good as cancelled). */
export function onlyNo(text: string): boolean {
  const tokens = words(text);
  const no = new Set([...DIALOGUE_LEXICON.en.no, ...DIALOGUE_LEXICON.de.no].flatMap((w) => words(w)));
  return tokens.length > 0 && tokens.every((t) => no.has(t));
}

export function isCancel(text: string): boolean {
  const tokens = words(text);
  return containsAny(tokens, DIALOGUE_LEXICON.en.cancel) || containsAny(tokens, DIALOGUE_LEXICON.de.cancel);
}

/**
 * A word that refers to the last object, or a reference by what happened to it ("the one you just
 * brought"); German `sie` only in lower case (`Sie` is "you").
 */
export function hasObjectPronoun(text: string, lang: DialogueLang): boolean {
  const tokens = tokenize(text);
  if (hasRelativeReference(text, lang, tokens)) return true;
  const folded = tokens.map((t) => t.folded);
  const list = DIALOGUE_LEXICON[lang].objectPronouns;
  if (lang === 'de') {
    const others = list.filter((w) => w !== 'sie');
    return containsAny(folded, others) || tokens.some((t) => t.raw === 'sie');
  }
  return containsAny(folded, list);
}

export function hasLocationPronoun(text: string, lang: DialogueLang): boolean {
  return containsAny(words(text), DIALOGUE_LEXICON[lang].locationPronouns);
}

export function hasContextCue(text: string, lang: DialogueLang): boolean {
  return containsAny(words(text), DIALOGUE_LEXICON[lang].contextCues, lang);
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
  const digits = text.match(
    lang === 'de' ? /(?<![\p{L}\d.,])-?\d+(?:[.,]\d+)?(?![\p{L}\d])/u : /(?<![\p{L}\d.])-?\d+(?:\.\d+)?(?![\p{L}\d])/u,
  );
  if (digits) return Number(digits[0].replace(',', '.'));
  const tokens = words(text);
  for (const l of lang === 'de' ? [DIALOGUE_LEXICON.de, DIALOGUE_LEXICON.en] : [DIALOGUE_LEXICON.en]) {
    for (const t of tokens) {
      const i = l.numbers.map((n) => words(n)[0]).indexOf(t);
      if (i >= 0) return i;
    }
  }
  return null;
}
