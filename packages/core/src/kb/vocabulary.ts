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
  /** Task id → how the dialogue speaks about the task and the task's own texts per language. */
  readonly tasks: ReadonlyMap<string, TaskWords>;
}

/**
 * What a task is called in speech. `will` and `done` are phrases with `{parameter}` placeholders
 * ("paint {part} {colour}" → "I'll paint Ball 1 red"); of several, the first whose placeholders all
 * have values is spoken. `say` gives the task's own texts (its interaction and exception nodes, by
 * node id) in further languages, with the same `{expression}` placeholders as the node's text.
 */
export interface TaskWords {
  readonly will: Readonly<Record<string, readonly string[]>>;
  readonly done: Readonly<Record<string, readonly string[]>>;
  readonly say: ReadonlyMap<string, Readonly<Record<string, string>>>;
}

export const EMPTY_VOCABULARY: Vocabulary = { values: new Map(), labels: new Map(), tasks: new Map() };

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

/** The phrases of a task's `will` or `done` words in `lang` (empty when the vocabulary has none). */
export function taskPhrases(
  vocabulary: Vocabulary,
  task: string,
  which: 'will' | 'done',
  lang: string,
): readonly string[] {
  return forLang(vocabulary.tasks.get(task)?.[which], lang) ?? [];
}

/** A task node's own text in `lang`, when the vocabulary gives one. */
export function taskNodeText(vocabulary: Vocabulary, task: string, node: string, lang: string): string | undefined {
  return forLang(vocabulary.tasks.get(task)?.say.get(node), lang);
}

/** A parameter label in `lang`, when the vocabulary translates it. */
export function spokenLabelOf(vocabulary: Vocabulary, label: string, lang: string): string | undefined {
  return forLang(vocabulary.labels.get(label), lang);
}
