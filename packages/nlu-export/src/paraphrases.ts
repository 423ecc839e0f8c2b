// The second held-out set (models/<scenario>/nlu/paraphrases.yaml, issue 12): requests as people say
// them, written by paraphrase rules the training sentences do not use, scored on what the dialogue
// makes of them: the intent after rejection and the task arguments after grounding. This module reads
// the file and checks that it is really held out: no utterance may be an instance of a training
// sentence (a task's sentence with any words for its placeholders). Pure: text in, data out.
import yaml from 'js-yaml';
import { allNames, entryOf, foldedWords, type KnowledgeBase, type Parameter, type TaskLibrary } from '@skillflow/core';
import { callableTasks, parseSentence } from './corpus.ts';

export interface HeldOutRequest {
  readonly text: string;
  readonly lang: string;
  /** Expected intent; null = out of scope, to be turned away. */
  readonly intent: string | null;
  /** Expected task arguments after grounding (parameter → value). */
  readonly args: Readonly<Record<string, string>>;
  /** Parameters that come from the discourse memory or the worker's location, not from a name. */
  readonly grounded: readonly string[];
  /** Discourse memory before the utterance: objects, most recent first. */
  readonly memory: readonly string[];
  /** The paraphrase rules the utterance follows (verb, order, politeness, …, oos). */
  readonly rules: readonly string[];
}

export interface HeldOutRequestSet {
  /** Where the worker stands (a location id). */
  readonly workerLocation?: string;
  readonly utterances: readonly HeldOutRequest[];
}

const strings = (v: unknown): v is string[] => Array.isArray(v) && v.every((x) => typeof x === 'string');

/** Reads a paraphrase file; problems name the utterance by number and text, and that utterance is left out. */
export function parseHeldOutRequests(yamlText: string): { set: HeldOutRequestSet; problems: string[] } {
  const problems: string[] = [];
  let data: unknown;
  try {
    data = yaml.load(yamlText, { schema: yaml.CORE_SCHEMA });
  } catch (e) {
    return { set: { utterances: [] }, problems: [`YAML syntax error: ${(e as Error).message}`] };
  }
  const root = data as Record<string, unknown> | null;
  const list = root?.['utterances'];
  if (!Array.isArray(list)) return { set: { utterances: [] }, problems: ["expected a list under 'utterances'"] };
  const workerLocation = typeof root?.['workerLocation'] === 'string' ? (root['workerLocation'] as string) : undefined;
  const utterances: HeldOutRequest[] = [];
  list.forEach((item: unknown, i) => {
    const u = (item ?? {}) as Record<string, unknown>;
    const where = `utterance ${i + 1}${typeof u['text'] === 'string' ? ` ('${u['text']}')` : ''}`;
    if (typeof u['text'] !== 'string' || !u['text'].trim()) {
      problems.push(`${where}: no text`);
      return;
    }
    if (typeof u['lang'] !== 'string') {
      problems.push(`${where}: no lang`);
      return;
    }
    if (u['intent'] !== null && typeof u['intent'] !== 'string') {
      problems.push(`${where}: intent must be a task id or null`);
      return;
    }
    const args = (u['args'] ?? {}) as Record<string, unknown>;
    if (typeof args !== 'object' || Array.isArray(args) || !Object.values(args).every((v) => typeof v === 'string')) {
      problems.push(`${where}: args must map parameters to values`);
      return;
    }
    const grounded = u['grounded'] ?? [];
    const memory = u['memory'] ?? [];
    const rules = u['rules'] ?? [];
    if (!strings(grounded) || !strings(memory) || !strings(rules)) {
      problems.push(`${where}: grounded, memory and rules must be lists of names`);
      return;
    }
    const missing = grounded.filter((g) => !(g in args));
    if (missing.length) {
      problems.push(`${where}: grounded parameter '${missing[0]}' has no value in args`);
      return;
    }
    utterances.push({
      text: u['text'],
      lang: u['lang'],
      intent: (u['intent'] as string | null) ?? null,
      args: args as Record<string, string>,
      grounded,
      memory,
      rules,
    });
  });
  return { set: { ...(workerLocation !== undefined ? { workerLocation } : {}), utterances }, problems };
}

type Piece = { readonly word: string } | { readonly param: string };

function pieces(sentence: string): Piece[] {
  return parseSentence(sentence).flatMap((seg): Piece[] =>
    seg.kind === 'slot' ? [{ param: seg.param }] : foldedWords(seg.text).map((word) => ({ word })),
  );
}

/** Folded word sequences that can stand for a parameter: every name of every fitting thing, in every language. */
function fillers(kb: KnowledgeBase, p: Parameter | undefined): readonly (readonly string[])[] | 'any' {
  if (p === undefined || p.type === 'string') return 'any';
  if (p.type === 'number') return 'any';
  const surfaces: string[] = [];
  if (p.type === 'object')
    for (const i of kb.findInstances({ concepts: p.concepts.length ? p.concepts : ['Object'] }))
      surfaces.push(i.id, ...allNames(i));
  if (p.type === 'location') for (const l of kb.getLocations()) surfaces.push(l.id, ...allNames(l));
  if (p.type === 'enum')
    for (const v of p.values ?? [])
      surfaces.push(v, ...[...(kb.vocabulary.values.get(v) ? Object.values(kb.vocabulary.values.get(v)!).flat() : [])]);
  return surfaces.map((x) => foldedWords(x)).filter((w) => w.length > 0);
}

/** Whether `words` is the template with one of its parameter's names (or, for free text and numbers, any words) for each placeholder. */
function instanceOf(
  words: readonly string[],
  template: readonly Piece[],
  slot: (param: string) => readonly (readonly string[])[] | 'any',
): boolean {
  const memo = new Map<number, boolean>();
  const go = (i: number, j: number): boolean => {
    if (j === template.length) return i === words.length;
    const key = i * (template.length + 1) + j;
    const known = memo.get(key);
    if (known !== undefined) return known;
    const p = template[j]!;
    let ok = false;
    if ('word' in p) ok = words[i] === p.word && go(i + 1, j + 1);
    else {
      const f = slot(p.param);
      if (f === 'any') for (let k = i + 1; k <= words.length && !ok; k++) ok = go(k, j + 1);
      else for (const seq of f) if (!ok && seq.every((w, n) => words[i + n] === w)) ok = go(i + seq.length, j + 1);
    }
    memo.set(key, ok);
    return ok;
  };
  return go(0, 0);
}

/**
 * The training sentences an utterance has the shape of, in its language: a task's sentence whose
 * placeholders are filled with names of things that parameter takes (in any language), so the
 * utterance is one the corpus generator could produce. Empty for a really held-out utterance.
 */
export function trainingSentencesMatching(
  kb: KnowledgeBase,
  library: TaskLibrary,
  text: string,
  lang: string,
): string[] {
  const words = foldedWords(text);
  const out: string[] = [];
  for (const task of callableTasks(library)) {
    const entry = entryOf(task)!;
    const cache = new Map<string, readonly (readonly string[])[] | 'any'>();
    const slot = (param: string) => {
      let f = cache.get(param);
      if (f === undefined) {
        f = fillers(
          kb,
          entry.parameters.find((x) => x.name === param),
        );
        cache.set(param, f);
      }
      return f;
    };
    for (const sentence of entry.sentences[lang] ?? [])
      if (instanceOf(words, pieces(sentence), slot)) out.push(`${task.id}: ${sentence}`);
  }
  return out;
}
