/**
 * The scenario's words per language (`vocabulary.yaml`): how workers say enum values ("links",
 * "rot", "kleben" for `left`, `red`, `glue`) and what parameter labels are called. The NLU corpus,
 * both exports, the embedded engine (through the corpus) and the dialogue's questions and answer
 * reading all take their words from here; the task receives the canonical value.
 */

export interface Vocabulary {
  /** Enum value → language tag → words, the first one the word the dialogue speaks. */
  readonly values: ReadonlyMap<string, Readonly<Record<string, readonly string[]>>>;
  /** Parameter label (as the task model writes it) → language tag → spoken label. */
  readonly labels: ReadonlyMap<string, Readonly<Record<string, string>>>;
}

export const EMPTY_VOCABULARY: Vocabulary = { values: new Map(), labels: new Map() };

function forLang<T>(map: Readonly<Record<string, T>> | undefined, lang: string): T | undefined {
  if (map === undefined) return undefined;
  const tag = lang.trim().toLowerCase().replace(/_/g, '-');
  if (Object.hasOwn(map, tag)) return map[tag];
  const base = tag.split('-')[0]!;
  for (const key of Object.keys(map)) if (key.toLowerCase().split('-')[0] === base) return map[key];
  return undefined;
}

/** Words for an enum value in `lang`; empty when the vocabulary has none (then the value itself is the word). */
export function valueWords(vocabulary: Vocabulary, value: string, lang: string): readonly string[] {
  return forLang(vocabulary.values.get(value), lang) ?? [];
}

/** The word the dialogue speaks for an enum value in `lang`. */
export function spokenValue(vocabulary: Vocabulary, value: string, lang: string): string {
  return valueWords(vocabulary, value, lang)[0] ?? value;
}

/** Everything a worker of `lang` may say for the value, the spoken word first; the value itself when nothing else is given. */
export function valueSurfaces(vocabulary: Vocabulary, value: string, lang: string): string[] {
  const words = valueWords(vocabulary, value, lang);
  return words.length ? [...new Set(words)] : [value];
}

/** A parameter label in `lang`, when the vocabulary translates it. */
export function spokenLabelOf(vocabulary: Vocabulary, label: string, lang: string): string | undefined {
  return forLang(vocabulary.labels.get(label), lang);
}
