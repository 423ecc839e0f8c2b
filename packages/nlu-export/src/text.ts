import { editDistance } from '@skillflow/core';
// Small text helpers shared by the corpus generator and both exporters. Pure functions only.

/**
 * The one normal form every sentence and surface form goes through before it enters a corpus:
 * Unicode NFC (so `Gehäuse` typed with a combining diaeresis equals the precomposed one), control
 * characters replaced by spaces (neither Rasa's one-line examples nor XML 1.0 can carry them), runs of
 * whitespace collapsed to one space, and trimmed (Rasa strips examples anyway, NLU-NOTES §1.5).
 */
export function normalizeText(s: string): string {
  return s
    .normalize('NFC')
    .replace(/[\p{Cc}\u2028\u2029]/gu, ' ')
    .replace(/\s+/g, ' ')
    .trim();
}

/**
 * Code-point offset of a UTF-16 index. Core's spans are JavaScript string indices; Rasa (Python) and
 * most external tools count code points, which differ after an astral character (NLU-NOTES §1.5).
 */
export function codePointOffset(text: string, utf16Index: number): number {
  return [...text.slice(0, utf16Index)].length;
}

/** UTF-16 index of a code-point offset (inverse of `codePointOffset`). */
export function utf16Offset(text: string, codePoints: number): number {
  return [...text].slice(0, codePoints).join('').length;
}

/** Python's `\w` under the `regex` module on str: letters, digits, marks, connector punctuation. */
const W = '\\p{L}\\p{N}\\p{M}\\p{Pc}';

/**
 * The clean-up regex of Rasa 3.x's `WhitespaceTokenizer.tokenize` (rasa/nlu/tokenizers/
 * whitespace_tokenizer.py), ported to a JavaScript Unicode regex. It removes punctuation at token
 * edges before splitting on whitespace, which is why `EdelGold B-` becomes the tokens `EdelGold`, `B`.
 */
const RASA_WS_CLEANUP = new RegExp(
  [
    // not a word character if there is a space or the end of the string after it
    `[^${W}#@&]+(?=\\s|$)`,
    // there is a space or the beginning of the string before it, not followed by a number
    `(\\s|^)[^${W}#@&]+(?=[^0-9\\s])`,
    // not between numbers and not . @ & - # or URL characters
    `(?<=[^0-9\\s])[^${W}._~:/?#\\[\\]()@!$&*+,;=-]+(?=[^0-9\\s])`,
  ].join('|'),
  'gu',
);

export interface Token {
  readonly text: string;
  /** UTF-16 offsets into the original text; `end` exclusive. */
  readonly start: number;
  readonly end: number;
}

/**
 * Tokens as Rasa's WhitespaceTokenizer finds them (approximation of its Python `regex` behaviour;
 * emoji removal is not ported). Used to warn about entity annotations that do not fall on token
 * boundaries, which DIET reports as "misaligned entity annotation" and which truncates extracted
 * values.
 */
export function rasaWhitespaceTokens(text: string): Token[] {
  let words = text
    .replace(RASA_WS_CLEANUP, ' ')
    .split(/\s+/)
    .filter((w) => w.length > 0);
  if (words.length === 0) words = [text];
  const tokens: Token[] = [];
  let offset = 0;
  for (const word of words) {
    const start = text.indexOf(word, offset);
    if (start < 0) continue;
    offset = start + word.length;
    tokens.push({ text: word, start, end: offset });
  }
  return tokens;
}

/** The part of `surface` that Rasa's tokenizer keeps as whole tokens (`EdelGold B-` → `EdelGold B`). */
export function rasaTokenAligned(surface: string): string {
  const tokens = rasaWhitespaceTokens(surface);
  if (tokens.length === 0) return surface;
  return surface.slice(tokens[0]!.start, tokens[tokens.length - 1]!.end);
}

/** Lower-case word tokens for similarity measures (not Rasa's tokenizer: punctuation is dropped). */
export function simpleTokens(text: string): string[] {
  return text
    .toLocaleLowerCase()
    .split(/[^\p{L}\p{N}{}_]+/u)
    .filter((t) => t.length > 0);
}

/** Levenshtein distance between two token sequences (core's, over tokens). */
export function tokenEditDistance(a: readonly string[], b: readonly string[]): number {
  return editDistance(a, b);
}

const ADJECTIVE_ENDINGS = ['es', 'en', 'er', 'em', 'e'];

/**
 * The other declension forms of a German name with lower-case adjectives before its noun
 * ("silbernes Gehäuse" → "silberne Gehäuse", "silbernen Gehäuse", …). Rasa's EntitySynonymMapper and
 * lookup tables match exact text only, so without these "das silberne Gehäuse" is extracted but
 * never mapped to its instance. Only words before the last one change; the given form is not repeated.
 */
export function germanDeclensions(surface: string): string[] {
  const words = surface.split(' ');
  if (words.length < 2) return [];
  let forms: string[][] = [[]];
  words.forEach((w, i) => {
    const ending =
      i < words.length - 1 && /^\p{Ll}+$/u.test(w)
        ? ADJECTIVE_ENDINGS.find((e) => w.endsWith(e) && w.length - e.length >= 3)
        : undefined;
    const variants =
      ending === undefined ? [w] : ADJECTIVE_ENDINGS.map((e) => w.slice(0, w.length - ending.length) + e);
    forms = forms.flatMap((f) => variants.map((v) => [...f, v]));
  });
  return forms.map((f) => f.join(' ')).filter((f) => f !== surface);
}
