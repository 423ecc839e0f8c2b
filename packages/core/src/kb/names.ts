/**
 * What things are called, per language. A model may give an instance or location one name and one
 * synonym list for every language (`name: Ball 1`), or a name and synonyms per language
 * (`name: {en: Ball 1, de: Kugel 1}`, `synonyms: {de: [schwarze Kugel 1]}`); both forms load into
 * the same shape. Speech uses `displayName`, the NLU corpus and the dialogue's name matching use
 * `namesIn`, so a German worker hears and may say "Kugel 1" while the task receives `Ball 1`.
 */

export interface Nameable {
  readonly id: string;
  /** Display name when no language-specific one applies (the English one, else the only one, else the id). */
  readonly name: string;
  /** Every synonym, of every language. */
  readonly synonyms: readonly string[];
  /** Display name per language tag, when the model gives them. */
  readonly names?: Readonly<Record<string, string>>;
  /** Synonyms per language tag; synonyms not listed here are used in every language. */
  readonly localSynonyms?: Readonly<Record<string, readonly string[]>>;
}

function lookup<T>(map: Readonly<Record<string, T>> | undefined, lang: string | undefined): T | undefined {
  if (map === undefined || lang === undefined) return undefined;
  const tag = lang.trim().toLowerCase().replace(/_/g, '-');
  if (Object.hasOwn(map, tag)) return map[tag];
  const base = tag.split('-')[0]!;
  if (Object.hasOwn(map, base)) return map[base];
  for (const key of Object.keys(map)) if (key.toLowerCase().split('-')[0] === base) return map[key];
  return undefined;
}

/** The name a worker of `lang` hears: the model's name for that language, else the default name. */
export function displayName(thing: Nameable, lang?: string): string {
  return lookup(thing.names, lang) ?? thing.name;
}

/** Synonyms meant for every language (those no language lists as its own). */
export function commonSynonyms(thing: Nameable): string[] {
  if (thing.localSynonyms === undefined) return [...thing.synonyms];
  const local = new Set(Object.values(thing.localSynonyms).flat());
  return thing.synonyms.filter((s) => !local.has(s));
}

/**
 * Everything a worker of `lang` may call the thing, display name first: that language's name, the
 * common synonyms and the language's own synonyms. Other languages' names are left out, except the
 * id when nothing else names the thing in `lang` (it is the default name then).
 */
export function namesIn(thing: Nameable, lang: string): string[] {
  const out = [displayName(thing, lang), ...commonSynonyms(thing), ...(lookup(thing.localSynonyms, lang) ?? [])];
  return [...new Set(out)];
}

/** Every name in every language, default name first (for matching where the language is unknown). */
export function allNames(thing: Nameable): string[] {
  return [...new Set([thing.name, ...Object.values(thing.names ?? {}), ...thing.synonyms])];
}
