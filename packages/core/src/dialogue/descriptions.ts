/**
 * Objects named by description (thesis ch. 8: "the blue rectangle", "the red one", "a ball", "one of
 * the balls", "die gelbe Kugel"): a head — a concept's word, a name, or a pro-form ("one") — with
 * the words for property values said right before it and the determiner before those. Definite
 * descriptions pick out one object, indefinite ones ("a ball") let the dialogue choose a fitting
 * one. The property words are the scenario's enum words (vocabulary.yaml), compared with the live
 * KB, so a ball painted red is "the red ball" and no longer "the black ball 1". A description after
 * a relation word ("right of the red ball", "vom letzten Teil") is where something goes, not what.
 */
import type { KnowledgeBase } from '../kb/knowledgeBase.ts';
import { valueSurfaces } from '../kb/vocabulary.ts';
import type { ParsedEntity } from '../nlu.ts';
import { stem } from '../text/stem.ts';
import { tokenize, type Token } from '../text/tokens.ts';
import type { TaskLibrary } from '../task/library.ts';
import { entriesOf } from '../task/kinds/index.ts';
import { isObject, objectNames } from './grounding.ts';
import { DIALOGUE_LEXICON } from './messages.ts';
import { matchNames, words, type Named } from './text.ts';
import type { DialogueLang } from './types.ts';

/** A property value said as a word ("red", "rote"). */
export interface ValueWord {
  readonly value: string;
  /** The word as said. */
  readonly word: string;
  /** Character span in the text. */
  readonly start: number;
  readonly end: number;
}

export type Determiner = 'definite' | 'indefinite' | 'none';

export interface ObjectMention {
  /** Character span of the whole mention, determiner included. */
  readonly start: number;
  readonly end: number;
  /** The mention as said ("the blue rectangle"). */
  readonly text: string;
  readonly determiner: Determiner;
  /** Concepts the head word names (`Rectangle`); empty for a pro-form or a name. */
  readonly concepts: readonly string[];
  /** Property values said before the head. */
  readonly values: readonly ValueWord[];
  /** The object a name in the mention names ("the black Ball 1"). */
  readonly named?: string;
  /** A name several objects share ("the workpiece" of each workpiece carrier): one of these is meant. */
  readonly among?: readonly string[];
  /** For a shared name: the object the NLU engine took it for. */
  readonly reading?: string;
  /** Says where something goes rather than what ("right of the red ball", "the last part"). */
  readonly anchor: boolean;
  /**
   * Refers through the situation, not the words ("my current workpiece", "the matching screws"):
   * left to grounding (§5.2.5), which knows the discourse memory and the worker's place.
   */
  readonly contextual: boolean;
}

interface Span {
  /** Token range [from, to). */
  readonly from: number;
  readonly to: number;
}

// Concept word lists are made once per KB (the TBox never changes at run time).
const conceptLists = new WeakMap<KnowledgeBase, Named[]>();

function conceptNames(kb: KnowledgeBase): Named[] {
  let out = conceptLists.get(kb);
  if (out === undefined) {
    out = [];
    for (const c of kb.tbox.getConcepts())
      if (!c.builtin && c.synonyms.length) out.push({ id: c.id, surfaces: c.synonyms });
    conceptLists.set(kb, out);
  }
  return out;
}

const valueLists = new WeakMap<KnowledgeBase, Map<string, Named[]>>();

/** Every enum value of the vocabulary with its words in `lang` (and in English, which workers mix in). */
function valueNames(kb: KnowledgeBase, lang: DialogueLang): Named[] {
  let byLang = valueLists.get(kb);
  if (byLang === undefined) {
    byLang = new Map();
    valueLists.set(kb, byLang);
  }
  let out = byLang.get(lang);
  if (out === undefined) {
    out = [...kb.vocabulary.values.keys()].map((v) => ({
      id: v,
      surfaces: [
        ...new Set([
          v,
          ...valueSurfaces(kb.vocabulary, v, lang),
          ...(lang === 'en' ? [] : valueSurfaces(kb.vocabulary, v, 'en')),
        ]),
      ],
    }));
    byLang.set(lang, out);
  }
  return out;
}

/**
 * The property values a description may name: values of the properties every object of a concept
 * has (a concept gives them a default, as `Part` gives `colour: black`) — their defaults, what
 * objects hold now, and what tasks may set them to (the enum values of a parameter of that name).
 * "the red ball" describes; "screw Rectangle 3" does not (`method` is only set once attached).
 */
export function describableValues(kb: KnowledgeBase, library?: TaskLibrary): Set<string> {
  const properties = new Set<string>();
  const out = new Set<string>();
  for (const c of kb.tbox.getConcepts()) {
    if (c.builtin) continue;
    for (const [p, v] of [...Object.entries(c.properties), ...Object.entries(c.overrides)]) {
      if (typeof v !== 'string' || p === 'location') continue;
      properties.add(p);
      out.add(v);
    }
  }
  for (const inst of kb.getInstances()) {
    for (const p of properties) {
      const v = kb.getProperty(inst.id, p);
      if (typeof v === 'string') out.add(v);
    }
  }
  for (const task of library?.tasks() ?? []) {
    for (const n of entriesOf(task))
      for (const param of n.parameters)
        if (param.type === 'enum' && properties.has(param.name)) for (const v of param.values ?? []) out.add(v);
  }
  return out;
}

/** Whether a concept word was said as it is or inflected ("Kugeln", "balls"), not misspelt ("pait" is no "part"). */
function saidAsWord(surface: string, candidates: readonly string[], lang: DialogueLang): boolean {
  const said = words(surface).map((w) => stem(w, lang));
  return candidates.some((c) => {
    const known = words(c).map((w) => stem(w, lang));
    return known.length === said.length && known.every((w, i) => w === said[i]);
  });
}

/** Token range covering the characters [start, end). */
function tokenSpan(tokens: readonly Token[], start: number, end: number): Span | undefined {
  const from = tokens.findIndex((t) => t.end > start);
  if (from < 0 || tokens[from]!.start >= end) return undefined;
  let to = from;
  while (to < tokens.length && tokens[to]!.start < end) to++;
  return { from, to };
}

/** Whether the folded words `phrase` end right before token `at` (returns the phrase's first token). */
function endsBefore(tokens: readonly Token[], at: number, phrase: readonly string[]): number | undefined {
  const first = at - phrase.length;
  if (first < 0) return undefined;
  return phrase.every((w, k) => tokens[first + k]!.folded === w) ? first : undefined;
}

/** The longest phrase of `list` ending right before token `at`: its first token, or undefined. */
function phraseBefore(tokens: readonly Token[], at: number, list: readonly string[]): number | undefined {
  let best: number | undefined;
  for (const entry of list) {
    const first = endsBefore(tokens, at, words(entry));
    if (first !== undefined && (best === undefined || first < best)) best = first;
  }
  return best;
}

/** Sentence punctuation between two tokens ends a description. */
function punctuationBetween(text: string, a: Token, b: Token): boolean {
  return /[.,;:!?]/.test(text.slice(a.end, b.start));
}

/**
 * The object mentions of `text` in text order. `entities` are the NLU's (their object names are
 * heads; their enum values are value words as well); `extraValues` are enum values of the task at
 * hand that the vocabulary does not list.
 */
export function objectMentions(
  text: string,
  lang: DialogueLang,
  kb: KnowledgeBase,
  entities: readonly ParsedEntity[] | undefined,
  describable?: ReadonlySet<string>,
): ObjectMention[] {
  const tokens = tokenize(text);
  if (tokens.length === 0) return [];
  const lexicon = DIALOGUE_LEXICON[lang];
  const taken = new Array<boolean>(tokens.length).fill(false);
  const heads: {
    span: Span;
    kind: 'named' | 'concept' | 'pro';
    id?: string;
    among?: readonly string[];
    concepts: string[];
  }[] = [];

  // Names first: what the NLU found; without a parse (an answer), what the name matcher finds.
  const names =
    entities ??
    matchNames(text, objectNames(kb), lang).map((m) => ({
      entity: 'object',
      value: m.id,
      start: tokens[m.start]!.start,
      end: tokens[m.start + m.length - 1]!.end,
      text: m.surface,
      confidence: 1,
    }));
  for (const e of names) {
    if (!isObject(kb, e.value)) continue;
    const span = tokenSpan(tokens, e.start, e.end);
    if (!span || taken.slice(span.from, span.to).some(Boolean)) continue;
    const sharing = sharedName(kb, e.text || text.slice(e.start, e.end));
    if (sharing.length > 1 && sharing.includes(e.value))
      heads.push({ span, kind: 'concept', among: sharing, id: e.value, concepts: [] });
    else heads.push({ span, kind: 'named', id: e.value, concepts: [] });
    for (let i = span.from; i < span.to; i++) taken[i] = true;
  }

  // Value words: the vocabulary's and the NLU's enum entities, those a description may name.
  const canDescribe = (v: string) => describable === undefined || describable.has(v);
  const values: { span: Span; value: string }[] = [];
  for (const m of matchNames(text, valueNames(kb, lang), lang)) {
    if (!canDescribe(m.id)) continue;
    const span = { from: m.start, to: m.start + m.length };
    if (taken.slice(span.from, span.to).some(Boolean) || values.some((v) => v.span.from === span.from)) continue;
    values.push({ span, value: m.id });
  }
  for (const e of entities ?? []) {
    if (isObject(kb, e.value) || kb.getLocation(e.value) || !canDescribe(e.value)) continue;
    const span = tokenSpan(tokens, e.start, e.end);
    if (!span || span.to - span.from !== 1 || values.some((v) => v.span.from < span.to && span.from < v.span.to))
      continue;
    values.push({ span, value: e.value });
  }
  const valueAt = (i: number) => values.find((v) => v.span.to === i);
  const isValueToken = (i: number) => values.some((v) => v.span.from <= i && i < v.span.to);

  // Concept words; a value word is never also a concept word ("black" is not a misspelt "block").
  for (const m of matchNames(text, conceptNames(kb), lang)) {
    const span = { from: m.start, to: m.start + m.length };
    if (!saidAsWord(m.surface, conceptNames(kb).find((c) => c.id === m.id)?.surfaces ?? [], lang)) continue;
    let clash = false;
    for (let i = span.from; i < span.to; i++) if (taken[i] || isValueToken(i)) clash = true;
    if (clash) continue;
    const same = heads.find((h) => h.span.from === span.from && h.span.to === span.to && h.kind === 'concept');
    if (same) same.concepts.push(m.id);
    else heads.push({ span, kind: 'concept', concepts: [m.id] });
  }
  // A concept word right beside a name explains the name ("a Crystalclear 45mm cover glass", "the housing EdelGold B-").
  for (const h of [...heads]) {
    if (h.kind !== 'concept') continue;
    const named = heads.find((n) => n.kind === 'named' && (n.span.to === h.span.from || h.span.to === n.span.from));
    if (!named) continue;
    const [a, b] = named.span.to === h.span.from ? [named.span.to - 1, h.span.from] : [h.span.to - 1, named.span.from];
    if (punctuationBetween(text, tokens[a]!, tokens[b]!)) continue;
    heads.splice(heads.indexOf(h), 1);
    named.span = { from: Math.min(named.span.from, h.span.from), to: Math.max(named.span.to, h.span.to) };
  }
  for (const h of heads) if (h.kind === 'concept') for (let i = h.span.from; i < h.span.to; i++) taken[i] = true;

  // Pro-forms: "the red one"; German needs none ("die rote"), the value word is the head there.
  const proForms = lexicon.proForms.map((w) => words(w)[0]!);
  tokens.forEach((t, i) => {
    if (!taken[i] && proForms.includes(t.folded) && valueAt(i) && !punctuationBetween(text, tokens[i - 1]!, t)) {
      heads.push({ span: { from: i, to: i + 1 }, kind: 'pro', concepts: [] });
      taken[i] = true;
    }
  });
  // German: a value word after a determiner with no noun after it ("die rote", "das blaue"); a noun
  // after it is capitalised ("die linke Seite").
  const determiners = lang === 'de' ? [...lexicon.definite, ...lexicon.indefinite].map((w) => words(w)[0]!) : [];
  for (const v of values) {
    const next = v.span.to;
    const before = tokens[v.span.from - 1];
    if (!before || !determiners.includes(before.folded)) continue;
    const after = tokens[next];
    if (
      after &&
      !punctuationBetween(text, tokens[next - 1]!, after) &&
      (taken[next] || after.raw[0] !== after.raw[0]!.toLowerCase())
    )
      continue;
    if (heads.some((h) => h.span.from <= v.span.from && v.span.from < h.span.to)) continue;
    heads.push({ span: { from: v.span.to, to: v.span.to }, kind: 'pro', concepts: [] });
  }

  const mentions: ObjectMention[] = [];
  for (const h of heads.sort((a, b) => a.span.from - b.span.from)) {
    // Walk left over the value words, the "last" words and the determiner.
    let first = h.span.from;
    const said: ValueWord[] = [];
    for (;;) {
      const v = valueAt(first);
      if (!v || punctuationBetween(text, tokens[v.span.to - 1]!, tokens[first] ?? tokens[v.span.to - 1]!)) break;
      said.unshift({
        value: v.value,
        word: text.slice(tokens[v.span.from]!.start, tokens[v.span.to - 1]!.end),
        start: tokens[v.span.from]!.start,
        end: tokens[v.span.to - 1]!.end,
      });
      first = v.span.from;
    }
    // A measure before the kind ("the 45mm glass", "das 45mm Glas") belongs to the mention: a
    // number with a unit, part of the name of the one meant (a bare number does not: "2 balls").
    while (
      h.kind !== 'named' &&
      first > 0 &&
      /\p{N}/u.test(tokens[first - 1]!.folded) &&
      /\p{L}/u.test(tokens[first - 1]!.folded) &&
      !punctuationBetween(text, tokens[first - 1]!, tokens[first]!)
    )
      first--;
    if (h.kind === 'pro' && said.length === 0) continue;
    let last = false;
    let contextual = false;
    const cue = phraseBefore(
      tokens,
      first,
      lexicon.contextCues.filter((c) => !c.endsWith('*')),
    );
    if (
      cue !== undefined ||
      (first > 0 &&
        lexicon.contextCues.some(
          (c) => c.endsWith('*') && tokens[first - 1]!.folded.startsWith(words(c.slice(0, -1))[0] ?? '\u0000'),
        ))
    ) {
      contextual = true;
      first = cue ?? first - 1;
    }
    const lastWord = phraseBefore(tokens, first, lexicon.lastWords);
    if (lastWord !== undefined) {
      last = true;
      first = lastWord;
    }
    let determiner: Determiner = 'none';
    const anyOf = phraseBefore(tokens, first, lexicon.anyOf);
    const indefinite = phraseBefore(tokens, first, lexicon.indefinite);
    const definite = phraseBefore(tokens, first, lexicon.definite);
    if (anyOf !== undefined) {
      determiner = 'indefinite';
      first = anyOf;
    } else if (indefinite !== undefined && h.kind !== 'named') {
      determiner = 'indefinite';
      first = indefinite;
    } else if (definite !== undefined) {
      determiner = 'definite';
      first = definite;
    } else {
      const possessive = phraseBefore(tokens, first, lexicon.possessives);
      if (possessive !== undefined) {
        determiner = 'definite';
        contextual = true;
        first = possessive;
      }
    }
    const anchor = last || phraseBefore(tokens, first, lexicon.anchors) !== undefined;
    const endToken = Math.max(h.span.to, first + 1) - 1;
    const start = tokens[first]!.start;
    const end = h.span.to > h.span.from ? tokens[h.span.to - 1]!.end : tokens[endToken]!.end;
    mentions.push({
      start,
      end,
      text: text.slice(start, end),
      determiner: h.kind === 'named' ? 'definite' : determiner,
      concepts: h.concepts,
      values: said,
      ...(h.id !== undefined ? (h.among !== undefined ? { among: h.among, reading: h.id } : { named: h.id }) : {}),
      anchor,
      contextual: contextual && h.kind !== 'named',
    });
  }
  return mentions;
}

const sharedNames = new WeakMap<KnowledgeBase, { count: number; byName: Map<string, string[]> }>();

/** The objects that all answer to `name` (as said, folded); one id for a name of one object. */
function sharedName(kb: KnowledgeBase, name: string): string[] {
  const count = kb.getInstanceCount();
  let known = sharedNames.get(kb);
  if (known === undefined || known.count !== count) {
    const byName = new Map<string, string[]>();
    for (const o of objectNames(kb)) {
      for (const surface of new Set(o.surfaces.map((x) => words(x).join(' '))))
        byName.set(surface, [...(byName.get(surface) ?? []), o.id]);
    }
    known = { count, byName };
    sharedNames.set(kb, known);
  }
  return known.byName.get(words(name).join(' ')) ?? [];
}

/** Natural order of names: Ball 2 before Ball 10. */
export function byName(kb: KnowledgeBase): (a: string, b: string) => number {
  return (a, b) => (kb.getInstance(a)?.name ?? a).localeCompare(kb.getInstance(b)?.name ?? b, 'en', { numeric: true });
}

/** Whether an object has every value of a description (in any of its properties). */
export function hasValues(kb: KnowledgeBase, id: string, values: readonly ValueWord[]): boolean {
  if (values.length === 0) return true;
  const own = propertyValues(kb, id);
  return values.every((v) => own.some(([, x]) => x === v.value));
}

/** The object's resolved property values (name, value) that are plain strings. */
function propertyValues(kb: KnowledgeBase, id: string): [string, string][] {
  if (!kb.getInstance(id)) return [];
  const out: [string, string][] = [];
  for (const p of kb.getPropertyNames(id)) {
    const v = kb.getProperty(id, p);
    if (typeof v === 'string') out.push([p, v]);
  }
  return out;
}

/**
 * What the object is instead of a value it was described with ("Ball 1 is red, not black"): the
 * value of the property that other objects hold the described value in. Undefined when no
 * property says.
 */
export function actualValue(kb: KnowledgeBase, id: string, wanted: string): string | undefined {
  for (const [p, v] of propertyValues(kb, id)) {
    if (v === wanted) return undefined;
    for (const other of kb.getInstances()) if (other.id !== id && kb.getProperty(other.id, p) === wanted) return v;
  }
  return undefined;
}
