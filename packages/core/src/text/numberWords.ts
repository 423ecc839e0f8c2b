// The small numbers as words, zero to twelve, per language: what a speech recogniser writes for a
// spoken number ("block seven", "Kugel zwei") and what a worker answers to "how many?". The dialogue
// reads answers with them (dialogue/text.ts numberIn), the phrase matcher matches them against the
// digits of a name ("Rectangle 7").
import { baseLanguage } from './stem.ts';
import { foldWord, normalizeWord } from './tokens.ts';

export const NUMBER_WORDS: Readonly<Record<'en' | 'de', readonly string[]>> = {
  en: ['zero', 'one', 'two', 'three', 'four', 'five', 'six', 'seven', 'eight', 'nine', 'ten', 'eleven', 'twelve'],
  de: ['null', 'eins', 'zwei', 'drei', 'vier', 'fünf', 'sechs', 'sieben', 'acht', 'neun', 'zehn', 'elf', 'zwölf'],
};

const FOLDED: Readonly<Record<string, readonly string[]>> = Object.fromEntries(
  Object.entries(NUMBER_WORDS).map(([lang, words]) => [lang, words.map((w) => foldWord(normalizeWord(w)))]),
);

/** The number a folded word names in `lang` ("sieben" → 7), or undefined. */
export function numberWordValue(folded: string, lang: string): number | undefined {
  const i = FOLDED[baseLanguage(lang)]?.indexOf(folded) ?? -1;
  return i >= 0 ? i : undefined;
}
