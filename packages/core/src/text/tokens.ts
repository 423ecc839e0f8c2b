// The one tokenizer of Skillflow's language handling: the embedded NLU engine, the entity matcher and
// the dialogue's answer reading all cut text with it, so a word is the same word everywhere.
//
// Tokens are found in the ORIGINAL text (so their offsets are UTF-16 indices into what the user
// said) and normalized one by one afterwards. Normalizing the whole string first would be simpler
// but NFKC changes lengths (ligatures, full-width forms), which would break the offsets that
// entity spans must report.

export interface Token {
  /** As written (for case-sensitive checks: a capitalised German `Sie` is "you"). */
  readonly raw: string;
  /** NFKC, lower case. Keeps umlauts: "grün". */
  readonly norm: string;
  /** `norm` with German umlauts spelt out and other Latin diacritics removed: "gruen". */
  readonly folded: string;
  /** UTF-16 offsets into the original text; `end` is exclusive. */
  readonly start: number;
  readonly end: number;
}

// Letters, digits and combining marks (so decomposed "a\u0308" stays one token). Everything
// else (spaces, punctuation, symbols such as - & " +) separates tokens; symbols that belong to a
// name (`EdelGold B-`) are handled by the phrase matcher, which looks at the text between tokens.
const WORD_RUN = /[\p{L}\p{N}\p{M}]+/gu;
const NOT_WORD = /[^\p{L}\p{N}\p{M}]+/gu;
// Only the Latin/Greek/Cyrillic combining-diacritics block is stripped when folding; marks of
// other scripts (e.g. Devanagari vowel signs) carry meaning and stay.
const LATIN_DIACRITICS = /[\u0300-\u036f]/g;
const GERMAN_FOLDS: Readonly<Record<string, string>> = { ä: 'ae', ö: 'oe', ü: 'ue', ß: 'ss' };
const GERMAN_FOLD_RE = /[äöüß]/g;

/** NFKC + lower case, non-word characters removed (NFKC can produce some, e.g. "½" → "1⁄2"). */
export function normalizeWord(raw: string): string {
  return raw.normalize('NFKC').toLowerCase().replace(NOT_WORD, '');
}

/** "Größe" → "groesse", "café" → "cafe". Lets "gruen" (ASCII keyboards, ASR) match "grün". */
export function foldWord(norm: string): string {
  const german = norm.replace(GERMAN_FOLD_RE, (c) => GERMAN_FOLDS[c] ?? c);
  return german.normalize('NFD').replace(LATIN_DIACRITICS, '').normalize('NFC');
}

export function tokenize(text: string): Token[] {
  const tokens: Token[] = [];
  for (const m of text.matchAll(WORD_RUN)) {
    const norm = normalizeWord(m[0]);
    if (norm.length === 0) continue;
    const start = m.index;
    tokens.push({ raw: m[0], norm, folded: foldWord(norm), start, end: start + m[0].length });
  }
  return tokens;
}

/** Folded words of a text, for word-list lookups. */
export function foldedWords(text: string): string[] {
  return tokenize(text).map((t) => t.folded);
}

export function hasDigit(s: string): boolean {
  return /\p{N}/u.test(s);
}
