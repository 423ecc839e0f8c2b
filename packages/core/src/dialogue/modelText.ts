/**
 * The task model's own texts (interaction and exception nodes) in the worker's language. The model
 * writes them once, in English, with `{expression}` placeholders; the executor and the simulation
 * render them with ids ("The Ball 1 is red now"). The dialogue finds the node's template, reads the
 * values back out of the rendered text, and renders the vocabulary's text for the session's
 * language (`tasks.<task>.say.<node>`) with display names and enum words — or, in English, the
 * model's own template with display names ("front wheel", not "part_17").
 */
import type { KnowledgeBase } from '../kb/knowledgeBase.ts';
import { spokenValue as vocabularyWord, taskNodeText } from '../kb/vocabulary.ts';
import { parseTemplate } from '../expr/template.ts';
import type { TaskLibrary } from '../task/library.ts';
import { spokenTextOf } from '../task/kinds/index.ts';
import { nameOf } from './grounding.ts';
import type { DialogueLang, ModelText } from './types.ts';

/** The language the task files write their texts in. */
export const MODEL_LANG: DialogueLang = 'en';

interface Piece {
  readonly text?: string;
  readonly source?: string;
}

const pieceCache = new Map<string, readonly Piece[] | null>();

function pieces(template: string): readonly Piece[] | null {
  let out = pieceCache.get(template);
  if (out === undefined) {
    const t = parseTemplate(template);
    out = t.ok
      ? t.template.segments.map((s) => (s.kind === 'text' ? { text: s.text } : { source: s.source.trim() }))
      : null;
    if (pieceCache.size > 2000) pieceCache.clear();
    pieceCache.set(template, out);
  }
  return out;
}

const escapeRegExp = (s: string) => s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');

/** The placeholder values of `text` if it is a rendering of `template`, by expression source. */
export function readBack(template: string, text: string): Map<string, string> | null {
  const ps = pieces(template);
  if (!ps) return null;
  const sources: string[] = [];
  const pattern = ps
    .map((p) => {
      if (p.text !== undefined) return escapeRegExp(p.text);
      sources.push(p.source!);
      return '(.+?)';
    })
    .join('');
  const m = new RegExp(`^${pattern}$`, 's').exec(text.trim());
  if (!m) return null;
  const values = new Map<string, string>();
  for (let i = 0; i < sources.length; i++) {
    const v = m[i + 1]!;
    const before = values.get(sources[i]!);
    if (before !== undefined && before !== v) return null;
    values.set(sources[i]!, v);
  }
  return values;
}

/** A value read back, as a worker of `lang` says it: display names, the vocabulary's enum words. */
function spoken(kb: KnowledgeBase, value: string, lang: DialogueLang): string {
  if (kb.getInstance(value) || kb.getLocation(value)) return nameOf(kb, value, lang);
  if (kb.vocabulary.values.has(value)) return vocabularyWord(kb.vocabulary, value, lang);
  if (lang === 'de' && /^-?\d+\.\d+$/.test(value)) return value.replace('.', ',');
  return value;
}

/** Renders `template` with the values read back; undefined when it needs one that is not there. */
function fill(
  template: string,
  values: ReadonlyMap<string, string>,
  kb: KnowledgeBase,
  lang: DialogueLang,
): string | undefined {
  const ps = pieces(template);
  if (!ps) return undefined;
  let out = '';
  for (const p of ps) {
    if (p.text !== undefined) out += p.text;
    else {
      const v = values.get(p.source!);
      if (v === undefined) return undefined;
      out += spoken(kb, v, lang);
    }
  }
  return out;
}

function templateOf(library: TaskLibrary, task: string, node: string): string | undefined {
  const n = library.get(task)?.nodes.find((x) => x.id === node);
  if (!n) return undefined;
  return spokenTextOf(n);
}

/** `(task, node)` of a qualified node key: `bring/move_part:go` → (move_part, go); `tell` → (the run's task, tell). */
function nodeOf(task: string, key: string): { task: string; node: string } {
  const last = key.split('/').at(-1)!;
  const colon = last.lastIndexOf(':');
  return colon > 0 ? { task: last.slice(0, colon), node: last.slice(colon + 1) } : { task, node: last };
}

/** Every (task, node, template) that may have produced a text of `task`'s run: its own nodes first, then every other task's. */
function* templates(library: TaskLibrary, ref: ModelText): Generator<{ task: string; node: string; template: string }> {
  if (ref.node !== undefined) {
    const { task, node } = nodeOf(ref.task, ref.node);
    const template = templateOf(library, task, node);
    if (template !== undefined) yield { task, node, template };
    return;
  }
  const order = [ref.task, ...library.ids().filter((id) => id !== ref.task)];
  for (const task of order) {
    for (const n of library.get(task)?.nodes ?? []) {
      const template = templateOf(library, task, n.id);
      if (template !== undefined) yield { task, node: n.id, template };
    }
  }
}

/**
 * The model's text in `lang`, or null when it cannot be said there (no text of that language, or
 * not a text of the model). A text given per language is taken as it is.
 */
export function modelSpeech(
  library: TaskLibrary,
  kb: KnowledgeBase,
  ref: ModelText,
  lang: DialogueLang,
): string | null {
  if (typeof ref.text !== 'string') return ref.text[lang] ?? null;
  for (const t of templates(library, ref)) {
    const values = readBack(t.template, ref.text);
    if (!values) continue;
    const target = taskNodeText(kb.vocabulary, t.task, t.node, lang) ?? (lang === MODEL_LANG ? t.template : undefined);
    return target === undefined ? null : (fill(target, values, kb, lang) ?? null);
  }
  return null;
}
