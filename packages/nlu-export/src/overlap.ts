// Disjointness check of intents (thesis §5.1.1): "the most important [requirement] is that all intents
// are disjunctive". Two tasks collide when one of their sentences, filled with the values its
// placeholders take, is word for word a sentence of the other: an NLU cannot tell which was meant.
// Sentences that only share a frame ("kannst du {object} verschicken" / "kannst du {object}
// zentrieren") do not collide — the verb tells them apart — and get no advice. Where two frames
// differ only in words the scenario knows as values (`paint the {object} red` / `… green`, with
// red and green words of an enum), the thesis's remedy is one intent with an entity for them; that
// is said as a hint, not as a collision.
import { valueWords, type TrainingExample, type Vocabulary } from '@skillflow/core';
import type { CorpusReport, SentenceTemplate } from './corpus.ts';
import { simpleTokens } from './text.ts';

export interface OverlapWarning {
  readonly lang: string;
  /**
   * `collision`: a sentence of one intent, filled, is a sentence of the other;
   * `entity_candidate`: two sentences differ only in words that are values of the scenario.
   */
  readonly kind: 'collision' | 'entity_candidate';
  readonly intents: readonly [string, string];
  /** The two sentences as written, with their placeholders. */
  readonly sentences: readonly [string, string];
  /** Collision: one text both can be, e.g. "bring me the cube". */
  readonly example?: string;
  /** Entity candidate: the words in which the sentences differ. */
  readonly words?: readonly [string, string];
  readonly message: string;
}

/** The example with every annotated span replaced by `{entity}`: what the sentence looked like. */
export function examplePattern(example: TrainingExample): string {
  let out = '';
  let last = 0;
  for (const e of [...example.entities].sort((a, b) => a.start - b.start)) {
    out += `${example.text.slice(last, e.start)}{${e.entity}}`;
    last = e.end;
  }
  return out + example.text.slice(last);
}

/** A sentence as tokens: words, and placeholders with the token sequences that may fill them. */
type Item = { readonly word: string } | { readonly fillers: readonly (readonly string[])[] };

function itemsOf(template: SentenceTemplate, pools: Readonly<Record<string, readonly string[]>>): Item[] {
  const items: Item[] = [];
  for (const seg of template.segments) {
    if (seg.kind === 'text') for (const word of simpleTokens(seg.text)) items.push({ word });
    else {
      const fillers = (pools[seg.param] ?? []).map(simpleTokens).filter((t) => t.length > 0);
      // A placeholder nothing can fill makes the sentence unsayable: it collides with nothing.
      if (!fillers.length) return [];
      items.push({ fillers });
    }
  }
  return items;
}

/**
 * The sentence as a word automaton: state = (item, filler, words of it read). Transitions on one
 * word; state `items.length` (with filler -1) accepts.
 */
class WordAutomaton {
  readonly #items: readonly Item[];

  constructor(items: readonly Item[]) {
    this.#items = items;
  }

  get end(): number {
    return this.#items.length;
  }

  /** Next states on any word from state (i, f, k), as [word, i, f, k]. */
  *next(i: number, f: number, k: number): Generator<readonly [string, number, number, number]> {
    const item = this.#items[i];
    if (!item) return;
    if ('word' in item) {
      yield [item.word, i + 1, -1, 0];
      return;
    }
    if (f >= 0) {
      const filler = item.fillers[f]!;
      yield k + 1 === filler.length ? [filler[k]!, i + 1, -1, 0] : [filler[k]!, i, f, k + 1];
      return;
    }
    for (let g = 0; g < item.fillers.length; g++) {
      const filler = item.fillers[g]!;
      yield filler.length === 1 ? [filler[0]!, i + 1, -1, 0] : [filler[0]!, i, g, 1];
    }
  }
}

/** Bound on the states one comparison explores (pathological pools); beyond it, no collision is claimed. */
const MAX_STATES = 200_000;

/**
 * A word sequence both sentences can be (filled with their own parameters' values), or undefined:
 * breadth-first search over pairs of states of the two word automata.
 */
function commonSentence(a: readonly Item[], b: readonly Item[]): string[] | undefined {
  if (!a.length || !b.length) return undefined;
  const A = new WordAutomaton(a);
  const B = new WordAutomaton(b);
  type Pair = readonly [number, number, number, number, number, number];
  const key = (p: Pair) => p.join(',');
  const start: Pair = [0, -1, 0, 0, -1, 0];
  const parent = new Map<string, { from: string; word: string } | null>([[key(start), null]]);
  const queue: Pair[] = [start];
  for (let head = 0; head < queue.length && parent.size < MAX_STATES; head++) {
    const p = queue[head]!;
    if (p[0] === A.end && p[3] === B.end) {
      const words: string[] = [];
      for (let at: string | undefined = key(p); at !== undefined; ) {
        const step = parent.get(at);
        if (!step) break;
        words.unshift(step.word);
        at = step.from;
      }
      return words;
    }
    const onB = new Map<string, [number, number, number][]>();
    for (const [word, i, f, k] of B.next(p[3], p[4], p[5])) onB.set(word, [...(onB.get(word) ?? []), [i, f, k]]);
    for (const [word, i, f, k] of A.next(p[0], p[1], p[2])) {
      for (const [j, g, l] of onB.get(word) ?? []) {
        const q: Pair = [i, f, k, j, g, l];
        const kq = key(q);
        if (parent.has(kq)) continue;
        parent.set(kq, { from: key(p), word });
        queue.push(q);
      }
    }
  }
  return undefined;
}

/** The words a sentence can begin and end with: two sentences that share none of either never collide. */
function edgesOf(items: readonly Item[]): { first: ReadonlySet<string>; last: ReadonlySet<string> } {
  const words = (item: Item | undefined, at: 'first' | 'last'): string[] =>
    !item ? [] : 'word' in item ? [item.word] : item.fillers.map((f) => (at === 'first' ? f[0]! : f[f.length - 1]!));
  return { first: new Set(words(items[0], 'first')), last: new Set(words(items[items.length - 1], 'last')) };
}

function meet(a: ReadonlySet<string>, b: ReadonlySet<string>): boolean {
  for (const x of a) if (b.has(x)) return true;
  return false;
}

/** The words two frames differ in, when the rest (placeholders included) is the same. */
function difference(a: readonly string[], b: readonly string[]): [string, string] | undefined {
  let pre = 0;
  while (pre < a.length && pre < b.length && a[pre] === b[pre]) pre++;
  let post = 0;
  while (post < a.length - pre && post < b.length - pre && a[a.length - 1 - post] === b[b.length - 1 - post]) post++;
  const da = a.slice(pre, a.length - post);
  const db = b.slice(pre, b.length - post);
  if (!da.length || !db.length || [...da, ...db].some((t) => t.startsWith('{'))) return undefined;
  return [da.join(' '), db.join(' ')];
}

/** A sentence's frame: its words, each placeholder as `{entity}`. */
function frameOf(template: SentenceTemplate, entityOf: Readonly<Record<string, string>>): string[] {
  return template.segments.flatMap((s) =>
    s.kind === 'text' ? simpleTokens(s.text) : [`{${entityOf[s.param] ?? s.param}}`],
  );
}

/** Words the scenario knows as values in `lang`: names of its things and enum words. */
function valueWordsOf(report: CorpusReport, vocabulary: Vocabulary | undefined): Set<string> {
  const words = new Set<string>();
  const add = (s: string) => words.add(simpleTokens(s).join(' '));
  for (const e of report.corpus.entities) for (const v of e.values) [v.value, ...v.synonyms].forEach(add);
  for (const value of vocabulary?.values.keys() ?? [])
    [value, ...valueWords(vocabulary!, value, report.corpus.lang)].forEach(add);
  words.delete('');
  return words;
}

/**
 * Collisions of intents (and hints where an entity would serve better), per language of `reports`,
 * in corpus, intent and sentence order. `vocabulary`: the scenario's enum words, for the hints.
 */
export function checkIntentOverlap(
  reports: CorpusReport | readonly CorpusReport[],
  vocabulary?: Vocabulary,
): OverlapWarning[] {
  const list: readonly CorpusReport[] = Array.isArray(reports) ? reports : [reports as CorpusReport];
  const warnings: OverlapWarning[] = [];
  for (const report of list) {
    const lang = report.corpus.lang;
    const known = valueWordsOf(report, vocabulary);
    const intents = report.templates.map((t) => ({
      name: t.intent,
      sentences: t.sentences.map((s) => {
        const items = itemsOf(s, t.pools);
        return { text: s.sentence, items, edges: edgesOf(items), frame: frameOf(s, t.entityOf) };
      }),
    }));
    for (let x = 0; x < intents.length; x++) {
      for (let y = x + 1; y < intents.length; y++) {
        const A = intents[x]!;
        const B = intents[y]!;
        for (const sa of A.sentences) {
          for (const sb of B.sentences) {
            const common =
              meet(sa.edges.first, sb.edges.first) && meet(sa.edges.last, sb.edges.last)
                ? commonSentence(sa.items, sb.items)
                : undefined;
            if (common) {
              const example = common.join(' ');
              warnings.push({
                lang,
                kind: 'collision',
                intents: [A.name, B.name],
                sentences: [sa.text, sb.text],
                example,
                message: `'${A.name}' and '${B.name}' (${lang}) collide: "${example}" is a sentence of both ('${sa.text}' / '${sb.text}'), so an NLU cannot tell which one the worker means. Reword one of them; if both tasks do the same with a different value, make them one task with a parameter (thesis §5.1.1)`,
              });
              continue;
            }
            const diff = difference(sa.frame, sb.frame);
            if (diff && known.has(diff[0]) && known.has(diff[1])) {
              warnings.push({
                lang,
                kind: 'entity_candidate',
                intents: [A.name, B.name],
                sentences: [sa.text, sb.text],
                words: diff,
                message: `'${A.name}' and '${B.name}' (${lang}) differ only in '${diff[0]}' / '${diff[1]}' ('${sa.text}' / '${sb.text}'), both values of the scenario: one task with a parameter for them is easier to understand (thesis §5.1.1)`,
              });
            }
          }
        }
      }
    }
  }
  return warnings;
}
