// Question tags ("you'll glue it underneath, won't you?", "du holst mir die Kugel, oder?"): a short
// last clause that asks for agreement and adds nothing to the request, but brings words no request
// of the corpus has, which the engine would take for a sign of something else. Told by its form: the
// last clause after a pause, an auxiliary with a personal pronoun ("won't you", "isn't it") or one
// agreement particle ("right?", "oder?", "gell?").
import { baseLanguage } from './stem.ts';
import { tokenize, type Token } from './tokens.ts';
import type { TextRange } from './selfRepair.ts';

interface TagWords {
  readonly auxiliaries: readonly string[];
  readonly pronouns: readonly string[];
  /** Agreement particles, folded; several words are a phrase. */
  readonly particles: readonly string[];
}

const WORDS: Readonly<Record<string, TagWords>> = {
  en: {
    auxiliaries: [
      'is',
      'isn',
      'was',
      'wasn',
      'are',
      'aren',
      'do',
      'does',
      'doesn',
      'did',
      'didn',
      'don',
      'will',
      'won',
      'would',
      'wouldn',
      'can',
      'could',
      'couldn',
      'should',
      'shouldn',
      'has',
      'hasn',
      'have',
      'haven',
    ],
    pronouns: ['you', 'it', 'i', 'we', 'they', 'he', 'she'],
    particles: ['right', 'yes', 'yeah', 'ok', 'okay', 'eh', 'correct'],
  },
  de: {
    auxiliaries: [],
    pronouns: [],
    particles: ['oder', 'ja', 'gell', 'ne', 'nicht wahr', 'oder nicht', 'stimmt s', 'stimmts', 'ok', 'okay', 'richtig'],
  },
};

const PAUSE = /[,;:\u2013\u2014-]/;

/** The question tag at the end of an utterance, if it has one. */
export function questionTag(text: string, lang: string, tokens: readonly Token[] = tokenize(text)): TextRange | null {
  const w = WORDS[baseLanguage(lang)];
  if (w === undefined || tokens.length < 2) return null;
  let from = tokens.length - 1;
  while (from > 0 && !PAUSE.test(text.slice(tokens[from - 1]!.end, tokens[from]!.start))) from--;
  if (from === 0) return null;
  const tag = tokens.slice(from).map((t) => t.folded);
  const particle = w.particles.includes(tag.join(' '));
  // "won't you": auxiliary, the clitic of "n't", pronoun.
  const words = tag.filter((t) => t !== 't' && t !== 'not');
  const auxiliary = words.length === 2 && w.auxiliaries.includes(words[0]!) && w.pronouns.includes(words[1]!);
  if (!particle && !auxiliary) return null;
  return { start: tokens[from]!.start, end: tokens.at(-1)!.end };
}

/** The text with its question tag blanked out by spaces (offsets kept). */
export function withoutQuestionTag(text: string, lang: string): string {
  const tag = questionTag(text, lang);
  return tag === null ? text : text.slice(0, tag.start) + ' '.repeat(tag.end - tag.start) + text.slice(tag.end);
}
