/**
 * A task's texts per language as `vocabulary.yaml` keeps them (`tasks.<task>.will|done|say`): how
 * the dialogue speaks about the task, and its nodes' spoken texts in further languages. Reading
 * and patching the file's data, and comparing a translation's `{placeholders}` with its source;
 * pure, so the Wörter tab, the canvas and the inspector agree and the tests need no page.
 */
import { entryOf, parseTemplate, taskNodeText, type TaskDefinition, type Vocabulary } from '@skillflow/core';
import { spokenNodes } from '../model/registry.ts';
import type { Translate } from '../i18n/useT.ts';
import type { KbData } from './kbFiles.ts';

/**
 * The language task files write their texts in (core's `MODEL_LANG`): a node's own text is the
 * source every other language translates.
 */
export const SOURCE_LANG = 'en';

type Words = string | readonly string[];
type Record_ = Readonly<Record<string, unknown>>;

const isRecord = (v: unknown): v is Record_ => v !== null && typeof v === 'object' && !Array.isArray(v);
const recordAt = (v: unknown, key: string): Record_ => (isRecord(v) && isRecord(v[key]) ? v[key] : {});
const asList = (w: unknown): string[] =>
  typeof w === 'string' ? [w] : Array.isArray(w) ? w.filter((x): x is string => typeof x === 'string') : [];

/**
 * The key a language has in a per-language record: `de` finds `de-AT` as well, the way core reads
 * the file (a region tag stays the one written, rather than a second entry beside it).
 */
function langKey(perLang: Record_, lang: string): string {
  if (Object.hasOwn(perLang, lang)) return lang;
  return Object.keys(perLang).find((k) => k.toLowerCase().split(/[-_]/)[0] === lang) ?? lang;
}

/** The words of one task in the file's data, as written (`{}` when the file has none). */
function taskEntry(data: KbData, task: string): Record_ {
  return recordAt(recordAt(data, 'tasks'), task);
}

/** The `will` or `done` phrases of a task in `lang` (the first one is spoken). */
export function phrasesIn(data: KbData, task: string, which: 'will' | 'done', lang: string): string[] {
  const perLang = recordAt(taskEntry(data, task), which);
  return asList(perLang[langKey(perLang, lang)]);
}

/** A node's text in `lang` as the file gives it; '' when it has none. */
export function nodeTextIn(data: KbData, task: string, node: string, lang: string): string {
  const perLang = recordAt(recordAt(taskEntry(data, task), 'say'), node);
  const v = perLang[langKey(perLang, lang)];
  return typeof v === 'string' ? v : '';
}

/**
 * `data` with the value at `tasks.<task>.<path>` replaced (undefined removes it). Emptied records
 * on the way up are removed, so clearing the last translation leaves no `say: {}` behind.
 */
function withTaskValue(data: KbData, task: string, path: readonly string[], value: unknown): KbData {
  const put = (record: Record_, keys: readonly string[]): Record_ | undefined => {
    const [key, ...rest] = keys as [string, ...string[]];
    const next: Record<string, unknown> = { ...record };
    const inner = rest.length ? put(recordAt(record, key), rest) : value;
    if (inner === undefined) delete next[key];
    else next[key] = inner;
    return Object.keys(next).length ? next : undefined;
  };
  const tasks = put(recordAt(data, 'tasks'), [task, ...path]);
  const out: Record<string, unknown> = { ...data };
  if (tasks) out['tasks'] = tasks;
  else delete out['tasks'];
  return out;
}

/**
 * What a planner calls a task: its first `will` phrase in `lang` with each `{parameter}` said by
 * its label in that language ("Objekt zu Ihrem Arbeitsplatz bringen"); undefined without a phrase.
 */
export function taskTitle(data: KbData, task: TaskDefinition, lang: string): string | undefined {
  const phrase = phrasesIn(data, task.id, 'will', lang)[0];
  if (phrase === undefined) return undefined;
  const labels = recordAt(data, 'labels');
  const params = new Map((entryOf(task)?.parameters ?? []).map((p) => [p.name, p.label || p.name]));
  return phrase.replace(/\{([^{}]*)\}/g, (whole, name: string) => {
    const label = params.get(name.trim());
    if (label === undefined) return whole;
    const perLang = recordAt(labels, label);
    const said = perLang[langKey(perLang, lang)];
    return typeof said === 'string' && said ? said : label;
  });
}

/** Sets a task's `will` or `done` phrases in `lang`; one is written as a string, several as a list, none removes the language. */
export function withPhrases(
  data: KbData,
  task: string,
  which: 'will' | 'done',
  lang: string,
  phrases: readonly string[],
): KbData {
  const words = phrases.map((p) => p.trim()).filter(Boolean);
  const value: Words | undefined = words.length === 0 ? undefined : words.length === 1 ? words[0]! : words;
  return withTaskValue(data, task, [which, langKey(recordAt(taskEntry(data, task), which), lang)], value);
}

/** Sets a node's text in `lang`; an empty text removes the translation. */
export function withNodeText(data: KbData, task: string, node: string, lang: string, text: string): KbData {
  const perLang = recordAt(recordAt(taskEntry(data, task), 'say'), node);
  return withTaskValue(data, task, ['say', node, langKey(perLang, lang)], text.trim() || undefined);
}

/** The `{expression}` placeholders of a text, by their source (`object.location`), or why it is no text template. */
export function placeholdersOf(
  text: string,
): { readonly ok: true; readonly names: readonly string[] } | { readonly ok: false; readonly column: number } {
  const t = parseTemplate(text);
  if (!t.ok) return { ok: false, column: t.issues[0]?.column ?? 1 };
  return { ok: true, names: t.template.segments.flatMap((s) => (s.kind === 'expression' ? [s.source.trim()] : [])) };
}

/** How a translation's placeholders differ from its source's; null when they do not. */
export interface PlaceholderMismatch {
  /**
   * In the translation, not in the source: the dialogue reads the values back out of what the
   * executor said in the source's words, so it has none for these (the server refuses them).
   */
  readonly unknown: readonly string[];
  /** In the source, not in the translation: the worker would not hear that value. */
  readonly missing: readonly string[];
  /** Set when the translation is no text template (a brace without its partner): at this character. */
  readonly brokenAt?: number;
}

export function comparePlaceholders(source: string, translation: string): PlaceholderMismatch | null {
  if (!translation.trim()) return null;
  const own = placeholdersOf(source);
  const theirs = placeholdersOf(translation);
  if (!theirs.ok) return { unknown: [], missing: [], brokenAt: theirs.column };
  if (!own.ok) return null; // the source's own problem is the inspector's to show
  const known = new Set(own.names);
  const used = new Set(theirs.names);
  const unknown = [...used].filter((p) => !known.has(p));
  const missing = [...known].filter((p) => !used.has(p));
  return unknown.length || missing.length ? { unknown, missing } : null;
}

/** The placeholders a mismatch is about, as the planner reads them: `{a}, {b}`. */
export const braces = (names: readonly string[]) => names.map((n) => `{${n}}`).join(', ');

/** What is wrong with a translation's placeholders, in the planner's language; errors first. */
export function mismatchLines(
  m: PlaceholderMismatch | null,
  source: string,
  t: Translate,
): { readonly error: boolean; readonly text: string }[] {
  if (!m) return [];
  if (m.brokenAt !== undefined) return [{ error: true, text: t('kb.texts.broken', { column: m.brokenAt }) }];
  const own = placeholdersOf(source);
  const known = own.ok ? [...new Set(own.names)] : [];
  return [
    ...(m.unknown.length
      ? [
          {
            error: true,
            text: t('kb.texts.unknownPlaceholder', {
              placeholders: braces(m.unknown),
              known: known.length ? braces(known) : t('kb.texts.none'),
            }),
          },
        ]
      : []),
    ...(m.missing.length
      ? [{ error: false, text: t('kb.texts.missingPlaceholder', { placeholders: braces(m.missing) }) }]
      : []),
  ];
}

/** A `will`/`done` phrase's placeholders that are no parameter of the task (the server refuses these). */
export function unknownParameters(task: TaskDefinition, phrase: string): string[] {
  const params = new Set(entryOf(task)?.parameters.map((p) => p.name) ?? []);
  return [...phrase.matchAll(/\{([^}]*)\}/g)].map((m) => m[1]!.trim()).filter((name) => !params.has(name));
}

/** What a task still lacks in the file, per language: phrases (of a task workers can ask for) and node texts. */
export interface MissingTexts {
  /** `will`/`done` without a phrase in a language, e.g. `will de`. */
  readonly phrases: readonly { readonly which: 'will' | 'done'; readonly lang: string }[];
  /** Spoken nodes without a text in a language other than the source. */
  readonly nodes: readonly { readonly node: string; readonly lang: string }[];
}

export function missingTexts(data: KbData, task: TaskDefinition, langs: readonly string[]): MissingTexts {
  const callable = entryOf(task)?.callable === true;
  const phrases = callable
    ? (['will', 'done'] as const).flatMap((which) =>
        langs.filter((lang) => phrasesIn(data, task.id, which, lang).length === 0).map((lang) => ({ which, lang })),
      )
    : [];
  const nodes = spokenNodes(task).flatMap(({ node }) =>
    langs
      .filter((lang) => lang !== SOURCE_LANG && !nodeTextIn(data, task.id, node.id, lang))
      .map((lang) => ({ node: node.id, lang })),
  );
  return { phrases, nodes };
}

/**
 * What a spoken node's card says in `lang`: the vocabulary's text, marked with its language, where
 * the vocabulary has one (the worker hears that); undefined where the card shows the source.
 */
export function translationOf(
  vocabulary: Vocabulary | undefined,
  task: string,
  node: string,
  lang: string,
): { readonly text: string; readonly lang: string } | undefined {
  if (!vocabulary) return undefined;
  const text = taskNodeText(vocabulary, task, node, lang);
  return text ? { text, lang } : undefined;
}
