// Training corpus generation (thesis §5.1.2, §7.3.3): the annotated sentences stored in each callable
// task's entry node are expanded with entity values from the knowledge base into a TrainingCorpus per
// language, the engine-independent format that the Rasa and Mix exporters and the embedded engine read.
//
// ENTITY NAMING (one global entity list, thesis §5.1.2). An entity type is named after what kind of
// thing the parameter takes, not after the parameter, so that every engine sees one `object` list
// however the tasks name their parameters (`object`, `x`, `part`, `housing`):
//   object parameters   → entity `object`   values = union over all tasks of the instances that satisfy
//                                            the parameter's type and ALL its concept constraints
//   location parameters → entity `location` values = the KB's locations
//   number parameters   → entity `number`   open (no list); examples use digit fillers
//   enum parameters     → entity = the parameter name (`colour`), values = union of the enums' values
//   string parameters   → entity = the parameter name, open (free text)
// A name that two different kinds would share gets the kind as suffix (`colour_string`), first come
// first served in task-id order. Which parameter an `object` occurrence fills is left to the dialogue
// (constraint filtering, order), as the thesis §5.1.1 says NLU systems cannot relate two entities of
// one type; `parameterEntities` in the report records the mapping.
//
// VALUES. The canonical value is the instance id (the task receives it; `EdelGold B-`), the location
// id, the enum value. Surface forms are what a worker of the corpus's language calls the thing: the
// display name and synonyms of that language plus the synonyms common to all languages (core's
// `namesIn`: `Kugel 1` in German for the instance `Ball 1`; the id only where it is the name), and
// for enum values the words of the scenario's vocabulary.yaml (`links` for `left`; the value itself
// when the vocabulary gives no words for that language). A
// concept's synonyms ("finished wristwatch", "Uhr") are words for every instance of the concept, so
// they only become surface forms of an instance when the concept has exactly one instance in the KB
// (option `conceptSynonyms`, default 'unambiguous'); the MRK4.0 example of §7.3.3 ("send the finished
// product") is exactly that case; concept synonyms carry no language tag, so they are used in every
// language. A surface form that two values of one entity share (case-insensitively)
// stays with the first value (ids first, then model order) and is reported.
//
// EXPANSION (thesis §5.1.3: "as many example sets needed so that each value of an entity occurs at least
// once"). Per intent, sentences are visited round-robin; each sentence walks its own sequence of value
// combinations: first a staggered diagonal (so the sentences together cover every surface form of every
// parameter after about |surfaces| / |sentences| rounds), then all remaining combinations in a fixed
// stride permutation (bounded: a sentence never yields more than its combination count). Sentences
// without a placeholder yield once. Two different parameters of one entity get different values
// (no "glue the glass to the glass"); one parameter used twice gets the same value. Balance: every
// intent is filled to the same target, the largest coverage need over the intents, clamped to
// [minExamplesPerIntent, maxExamplesPerIntent]; coverage always wins over the maximum. Everything is
// deterministic: no randomness, no clock, KB model order and task-id order.
import {
  entryOf,
  namesIn,
  valueSurfaces,
  type EntitySpan,
  type EntityType,
  type EntityValue,
  type KnowledgeBase,
  type Parameter,
  type TaskDefinition,
  type TaskLibrary,
  type TrainingCorpus,
  type TrainingExample,
  type TrainingIntent,
} from '@skillflow/core';
import { normalizeText } from './text.ts';

export type EntityKind = 'list' | 'number' | 'freetext';

export interface CorpusOptions {
  /** Fixed number of examples per intent (still at least what coverage needs). Default: automatic. */
  readonly examplesPerIntent?: number;
  /** Lower bound of the automatic target (default 10). */
  readonly minExamplesPerIntent?: number;
  /** Upper bound of the automatic target (default 200); coverage of every surface form wins over it. */
  readonly maxExamplesPerIntent?: number;
  /** Whether synonyms of a concept with a single instance become surface forms of it (default 'unambiguous'). */
  readonly conceptSynonyms?: 'unambiguous' | 'none';
  /** Surface forms used to fill number placeholders (default 1, 2, 3, 5, 10). */
  readonly numberFillers?: readonly string[];
  /** Per language, fillers for free-text (string) placeholders without `values`. */
  readonly freeTextFillers?: Readonly<Record<string, readonly string[]>>;
}

export interface CorpusWarning {
  readonly code:
    | 'no_sentences'
    | 'unknown_placeholder'
    | 'empty_pool'
    | 'unused_parameter'
    | 'ambiguous_surface'
    | 'coverage_incomplete'
    | 'example_cap';
  readonly message: string;
  readonly lang?: string;
  readonly task?: string;
}

export interface CorpusStats {
  readonly intents: number;
  readonly examples: number;
  readonly examplesPerIntent: Readonly<Record<string, number>>;
  /** The balanced target every intent was filled to. */
  readonly targetPerIntent: number;
  /** Canonical values over all list entities. */
  readonly entityValues: number;
  /** Surface forms (values + synonyms) over all list entities. */
  readonly surfaceForms: number;
}

/** A placeholder sentence of an intent as written, cut at its placeholders. */
export interface SentenceTemplate {
  readonly sentence: string;
  readonly segments: readonly SentenceSegment[];
}

/**
 * An intent's sentences with what each placeholder can be filled with: every surface form of the
 * parameter's own values in the corpus's language (not the whole entity: a task's `object` may
 * take only housings). What the overlap check compares.
 */
export interface IntentTemplates {
  readonly intent: string;
  readonly sentences: readonly SentenceTemplate[];
  /** Parameter → surface forms. */
  readonly pools: Readonly<Record<string, readonly string[]>>;
  /** Parameter → entity name. */
  readonly entityOf: Readonly<Record<string, string>>;
}

export interface CorpusReport {
  readonly corpus: TrainingCorpus;
  /** Per intent of the corpus, its sentences and placeholder fillers. */
  readonly templates: readonly IntentTemplates[];
  readonly warnings: readonly CorpusWarning[];
  /** Kind of every entity of the corpus; exporters need it (Mix freetext / number concepts). */
  readonly entityKinds: Readonly<Record<string, EntityKind>>;
  /** Intent → parameter name → entity name. */
  readonly parameterEntities: Readonly<Record<string, Readonly<Record<string, string>>>>;
  readonly stats: CorpusStats;
}

const DEFAULT_NUMBER_FILLERS: readonly string[] = ['1', '2', '3', '5', '10'];
const DEFAULT_FREE_TEXT: Readonly<Record<string, readonly string[]>> = {
  en: ['something', 'the usual one', 'this and that'],
  de: ['etwas', 'das Übliche', 'dies und das'],
};
/** Safety net against pathological models; far above any real corpus. */
const HARD_CAP_PER_INTENT = 5000;

/** Kind of a parameter's entity. */
export function entityKindOfParameter(p: Parameter): EntityKind {
  switch (p.type) {
    case 'object':
    case 'location':
    case 'enum':
      return 'list';
    case 'number':
      return 'number';
    case 'string':
      return 'freetext';
  }
}

/** Base entity name of a parameter before collision handling (see the header). */
function baseEntityName(p: Parameter): string {
  switch (p.type) {
    case 'object':
    case 'location':
    case 'number':
      return p.type;
    case 'enum':
    case 'string':
      return p.name;
  }
}

/** A kind key: parameters share an entity only if they have the same key. */
function entityKey(p: Parameter): string {
  return p.type === 'enum' || p.type === 'string' ? `${p.type}:${p.name}` : p.type;
}

/** Callable tasks in id order (deterministic whatever order the library was loaded in). */
export function callableTasks(library: TaskLibrary): TaskDefinition[] {
  return library
    .tasks()
    .filter((t) => entryOf(t)?.callable === true)
    .sort((a, b) => (a.id < b.id ? -1 : a.id > b.id ? 1 : 0));
}

/**
 * Entity name of every parameter of every callable task: intent → parameter → entity. Language
 * independent, so the same parameter has the same entity in every language's corpus.
 */
export function entityNames(library: TaskLibrary): Record<string, Record<string, string>> {
  const byKey = new Map<string, string>();
  const taken = new Map<string, string>(); // name → key
  const out: Record<string, Record<string, string>> = {};
  for (const task of callableTasks(library)) {
    const entry = entryOf(task)!;
    const params: Record<string, string> = {};
    for (const p of entry.parameters) {
      const key = entityKey(p);
      let name = byKey.get(key);
      if (name === undefined) {
        name = baseEntityName(p);
        const owner = taken.get(name);
        if (owner !== undefined && owner !== key) {
          name = `${name}_${p.type}`;
          for (let i = 2; taken.has(name) && taken.get(name) !== key; i++) name = `${baseEntityName(p)}_${p.type}${i}`;
        }
        byKey.set(key, name);
        taken.set(name, key);
      }
      params[p.name] = name;
    }
    out[task.id] = params;
  }
  return out;
}

interface Surface {
  readonly text: string;
  readonly value: string;
}

/** Languages that have sentences in at least one callable task, sorted. */
export function corpusLanguages(library: TaskLibrary): string[] {
  const langs = new Set<string>();
  for (const t of callableTasks(library))
    for (const [lang, s] of Object.entries(entryOf(t)!.sentences)) if (s.length > 0) langs.add(lang);
  return [...langs].sort();
}

function uniqueNormalized(items: readonly string[]): string[] {
  const seen = new Set<string>();
  const out: string[] = [];
  for (const item of items) {
    const n = normalizeText(item);
    if (n.length === 0 || seen.has(n)) continue;
    seen.add(n);
    out.push(n);
  }
  return out;
}

/** Synonyms of concepts that have exactly one instance, per instance id (thesis §7.3.3 example). */
function unambiguousConceptSynonyms(kb: KnowledgeBase): Map<string, string[]> {
  const out = new Map<string, string[]>();
  for (const concept of kb.tbox.getConcepts()) {
    if (concept.synonyms.length === 0) continue;
    const instances = kb.instancesOf(concept.id);
    if (instances.length !== 1) continue;
    const id = instances[0]!.id;
    out.set(id, [...(out.get(id) ?? []), ...concept.synonyms]);
  }
  return out;
}

/** Allowed canonical values of a list parameter with their raw surface forms in `lang`, in model order. */
function listValues(
  kb: KnowledgeBase,
  p: Parameter,
  conceptSyn: Map<string, string[]>,
  lang: string,
): Array<{ value: string; surfaces: string[] }> {
  switch (p.type) {
    case 'object': {
      const concepts = p.concepts.length > 0 ? p.concepts : ['Object'];
      return kb
        .findInstances({ concepts })
        .map((i) => ({ value: i.id, surfaces: [...namesIn(i, lang), ...(conceptSyn.get(i.id) ?? [])] }));
    }
    case 'location':
      return [...kb.getLocations()].map((l) => ({ value: l.id, surfaces: namesIn(l, lang) }));
    case 'enum':
      return (p.values ?? []).map((v) => ({ value: v, surfaces: valueSurfaces(kb.vocabulary, v, lang) }));
    default:
      return [];
  }
}

export type SentenceSegment =
  | { readonly kind: 'text'; readonly text: string }
  | { readonly kind: 'slot'; readonly param: string };
type Segment = SentenceSegment;

/** Splits a sentence at `{placeholder}`s (the pattern core's task validation uses). */
export function parseSentence(sentence: string): Segment[] {
  const out: Segment[] = [];
  let last = 0;
  for (const m of sentence.matchAll(/\{([^}]*)\}/g)) {
    if (m.index > last) out.push({ kind: 'text', text: sentence.slice(last, m.index) });
    out.push({ kind: 'slot', param: m[1]!.trim() });
    last = m.index + m[0].length;
  }
  if (last < sentence.length) out.push({ kind: 'text', text: sentence.slice(last) });
  return out;
}

function gcd(a: bigint, b: bigint): bigint {
  while (b !== 0n) [a, b] = [b, a % b];
  return a < 0n ? -a : a;
}

/**
 * The value combinations of one sentence, in a fixed order: a diagonal with per-sentence and
 * per-parameter offsets first (fast coverage), then every other combination once, in a stride
 * permutation (spread out rather than lexicographic). `next()` returns undefined when exhausted.
 */
class CombinationWalk {
  readonly #sizes: number[];
  readonly #offsets: number[];
  readonly #diagonal: number;
  readonly #total: bigint;
  readonly #stride: bigint;
  readonly #emitted = new Set<string>();
  #step = 0;
  #perm = 0n;

  constructor(sizes: number[], offsets: number[]) {
    this.#sizes = sizes;
    this.#offsets = offsets;
    this.#diagonal = sizes.length === 0 ? 1 : Math.max(...sizes);
    this.#total = sizes.reduce((acc, s) => acc * BigInt(s), 1n);
    let stride = (this.#total * 618n) / 1000n;
    if (stride < 1n) stride = 1n;
    while (gcd(stride, this.#total) !== 1n) stride++;
    this.#stride = stride;
  }

  get total(): bigint {
    return this.#total;
  }

  next(): number[] | undefined {
    if (this.#sizes.some((s) => s === 0)) return undefined;
    while (this.#step < this.#diagonal) {
      const c = this.#step++;
      const combo = this.#sizes.map((m, k) => (c + this.#offsets[k]!) % m);
      const key = combo.join(',');
      if (this.#emitted.has(key)) continue;
      this.#emitted.add(key);
      return combo;
    }
    while (this.#perm < this.#total) {
      let idx = (this.#perm++ * this.#stride) % this.#total;
      const combo: number[] = [];
      for (const m of this.#sizes) {
        combo.push(Number(idx % BigInt(m)));
        idx /= BigInt(m);
      }
      const key = combo.join(',');
      if (this.#emitted.has(key)) continue;
      this.#emitted.add(key);
      return combo;
    }
    return undefined;
  }
}

interface SentencePlan {
  readonly sentence: string;
  readonly segments: readonly Segment[];
  /** Distinct parameters in order of first occurrence. */
  readonly params: readonly string[];
  walk: CombinationWalk;
  readonly offsets: readonly number[];
}

interface IntentPlan {
  readonly task: string;
  readonly sentences: readonly SentencePlan[];
  readonly pools: ReadonlyMap<string, readonly Surface[]>;
  readonly entityOf: Readonly<Record<string, string>>;
  /** Parameters whose pool has at least two different values. */
  readonly multiValued: ReadonlySet<string>;
}

function makeWalk(
  plan: Pick<SentencePlan, 'params' | 'offsets'>,
  pools: ReadonlyMap<string, readonly Surface[]>,
): CombinationWalk {
  return new CombinationWalk(
    plan.params.map((p) => pools.get(p)!.length),
    [...plan.offsets],
  );
}

/** Runs the round-robin expansion of one intent up to `target` examples plus full coverage. */
function expandIntent(
  plan: IntentPlan,
  target: number,
): { examples: TrainingExample[]; uncovered: number; capped: boolean } {
  for (const s of plan.sentences) s.walk = makeWalk(s, plan.pools);
  const uncovered = new Set<string>();
  for (const s of plan.sentences)
    for (const p of s.params)
      plan.pools.get(p)!.forEach((_, i) => {
        uncovered.add(`${p}\u0000${i}`);
      });
  const unused = new Set(plan.sentences.map((_, i) => i));
  const examples: TrainingExample[] = [];
  const seen = new Set<string>();
  const done = () => examples.length >= target && uncovered.size === 0 && unused.size === 0;
  let capped = false;
  while (!done()) {
    let progressed = false;
    for (let si = 0; si < plan.sentences.length && !done(); si++) {
      const s = plan.sentences[si]!;
      const combo = nextValid(s, plan);
      if (combo === undefined) {
        unused.delete(si);
        continue;
      }
      progressed = true;
      unused.delete(si);
      const example = realize(s, combo, plan);
      combo.forEach((idx, k) => {
        uncovered.delete(`${s.params[k]}\u0000${idx}`);
      });
      if (seen.has(example.text)) continue;
      seen.add(example.text);
      examples.push(example);
      if (examples.length >= HARD_CAP_PER_INTENT) {
        capped = true;
        break;
      }
    }
    if (!progressed || capped) break;
  }
  return { examples, uncovered: uncovered.size, capped };
}

/** Next combination of a sentence in which different parameters of one entity get different values. */
function nextValid(s: SentencePlan, plan: IntentPlan): number[] | undefined {
  for (;;) {
    const combo = s.walk.next();
    if (combo === undefined) return undefined;
    let ok = true;
    for (let a = 0; a < s.params.length && ok; a++) {
      for (let b = a + 1; b < s.params.length && ok; b++) {
        const pa = s.params[a]!;
        const pb = s.params[b]!;
        if (plan.entityOf[pa] !== plan.entityOf[pb]) continue;
        // Only insist on different values when both parameters have more than one to choose from.
        if (!plan.multiValued.has(pa) || !plan.multiValued.has(pb)) continue;
        if (plan.pools.get(pa)![combo[a]!]!.value === plan.pools.get(pb)![combo[b]!]!.value) ok = false;
      }
    }
    if (ok) return combo;
  }
}

function realize(s: SentencePlan, combo: readonly number[], plan: IntentPlan): TrainingExample {
  let text = '';
  const entities: EntitySpan[] = [];
  for (const seg of s.segments) {
    if (seg.kind === 'text') {
      text += seg.text;
      continue;
    }
    const k = s.params.indexOf(seg.param);
    const surface = plan.pools.get(seg.param)![combo[k]!]!;
    entities.push({
      entity: plan.entityOf[seg.param]!,
      value: surface.value,
      start: text.length,
      end: text.length + surface.text.length,
    });
    text += surface.text;
  }
  return { text, entities };
}

interface EntityRegistryEntry {
  readonly kind: EntityKind;
  /** value → raw surfaces (unnormalized, in registration order). */
  readonly values: Map<string, string[]>;
}

/**
 * Builds the corpus of one language together with what the exporters and the CLI need to know about
 * it (entity kinds, parameter mapping, warnings, counts). `buildCorpus` returns only the corpus.
 */
export function buildCorpusReport(
  kb: KnowledgeBase,
  library: TaskLibrary,
  lang: string,
  options: CorpusOptions = {},
): CorpusReport {
  const warnings: CorpusWarning[] = [];
  const names = entityNames(library);
  const conceptSyn = options.conceptSynonyms === 'none' ? new Map<string, string[]>() : unambiguousConceptSynonyms(kb);

  // 1. Intents of this language and their sentence plans (placeholders checked).
  interface Draft {
    task: TaskDefinition;
    params: readonly Parameter[];
    segments: Array<{ sentence: string; segments: Segment[] }>;
    /** Parameters that have a placeholder in at least one sentence of this language. */
    used: ReadonlySet<string>;
  }
  const drafts: Draft[] = [];
  for (const task of callableTasks(library)) {
    const entry = entryOf(task)!;
    const raw = entry.sentences[lang] ?? [];
    const sentences = uniqueNormalized(raw);
    if (sentences.length === 0) {
      warnings.push({
        code: 'no_sentences',
        lang,
        task: task.id,
        message: `callable task '${task.id}' has no '${lang}' sentences; it is not an intent of the '${lang}' corpus`,
      });
      continue;
    }
    const byName = new Map(entry.parameters.map((p) => [p.name, p]));
    const parsed: Draft['segments'] = [];
    for (const sentence of sentences) {
      const segments = parseSentence(sentence);
      const unknown = segments.filter((s) => s.kind === 'slot' && !byName.has(s.param)) as Array<{
        kind: 'slot';
        param: string;
      }>;
      if (unknown.length > 0) {
        warnings.push({
          code: 'unknown_placeholder',
          lang,
          task: task.id,
          message: `sentence '${sentence}' of '${task.id}' names {${unknown[0]!.param}}, which is not a parameter; sentence skipped`,
        });
        continue;
      }
      parsed.push({ sentence, segments });
    }
    if (parsed.length === 0) continue;
    const used = new Set(parsed.flatMap((p) => p.segments.flatMap((s) => (s.kind === 'slot' ? [s.param] : []))));
    for (const p of entry.parameters) {
      if (!used.has(p.name))
        warnings.push({
          code: 'unused_parameter',
          lang,
          task: task.id,
          message: `parameter '${p.name}' of '${task.id}' has no placeholder in any '${lang}' sentence; the NLU cannot fill it, the dialogue has to ask`,
        });
    }
    drafts.push({ task, params: entry.parameters, segments: parsed, used });
  }

  // 2. Entity registry: every list value with its surface forms, union over the parameters this
  //    language's sentences use (an entity nobody can say is not part of the corpus).
  const registry = new Map<string, EntityRegistryEntry>();
  const paramValues = new Map<string, string[]>(); // `${task}\0${param}` → allowed canonical values
  for (const d of drafts) {
    for (const p of d.params) {
      if (!d.used.has(p.name)) continue;
      const name = names[d.task.id]![p.name]!;
      const kind = entityKindOfParameter(p);
      let reg = registry.get(name);
      if (reg === undefined) {
        reg = { kind, values: new Map() };
        registry.set(name, reg);
      }
      if (kind !== 'list') continue;
      const values = listValues(kb, p, conceptSyn, lang);
      if (values.length === 0) {
        warnings.push({
          code: 'empty_pool',
          lang,
          task: d.task.id,
          message: `no KB ${p.type === 'enum' ? 'enum value' : p.type === 'location' ? 'location' : 'instance'} satisfies parameter '${p.name}' of '${d.task.id}'${p.concepts.length ? ` (${p.concepts.join(' ∧ ')})` : ''}; its sentences are skipped`,
        });
      }
      const allowed: string[] = [];
      for (const v of values) {
        // Canonical values are kept verbatim: they are what the task receives.
        allowed.push(v.value);
        reg.values.set(v.value, [...(reg.values.get(v.value) ?? []), ...v.surfaces]);
      }
      paramValues.set(`${d.task.id}\u0000${p.name}`, allowed);
    }
  }

  // 3. Surface forms per value, ambiguities resolved: canonical values own themselves first, then
  //    names/synonyms in value order.
  const surfacesOf = new Map<string, Map<string, string[]>>(); // entity → value → surfaces (first = canonical)
  for (const [name, reg] of registry) {
    if (reg.kind !== 'list') continue;
    const owner = new Map<string, string>();
    for (const value of reg.values.keys()) {
      const key = normalizeText(value).toLocaleLowerCase();
      if (!owner.has(key)) owner.set(key, value);
    }
    const perValue = new Map<string, string[]>();
    for (const [value, raw] of reg.values) {
      const kept: string[] = [];
      // The value itself is a surface only where it is one of the language's names (`EdelGold B-`),
      // not in German for `left` or `Ball 1`.
      for (const surface of uniqueNormalized(raw)) {
        const key = surface.toLocaleLowerCase();
        const o = owner.get(key);
        if (o !== undefined && o !== value) {
          warnings.push({
            code: 'ambiguous_surface',
            lang,
            message: `'${surface}' names both '${o}' and '${value}' of entity '${name}'; it is kept for '${o}' only`,
          });
          continue;
        }
        owner.set(key, value);
        kept.push(surface);
      }
      perValue.set(value, kept);
    }
    surfacesOf.set(name, perValue);
  }

  // 4. Parameter pools and sentence plans.
  const plans: IntentPlan[] = [];
  for (const d of drafts) {
    const pools = new Map<string, Surface[]>();
    const entityOf: Record<string, string> = {};
    for (const p of d.params) {
      const name = names[d.task.id]![p.name]!;
      entityOf[p.name] = name;
      if (!d.used.has(p.name)) continue;
      const kind = entityKindOfParameter(p);
      let pool: Surface[];
      if (kind === 'list') {
        const perValue = surfacesOf.get(name)!;
        pool = (paramValues.get(`${d.task.id}\u0000${p.name}`) ?? []).flatMap((value) =>
          (perValue.get(value) ?? []).map((text) => ({ text, value })),
        );
      } else if (kind === 'number') {
        pool = uniqueNormalized(options.numberFillers ?? DEFAULT_NUMBER_FILLERS).map((text) => ({ text, value: text }));
      } else {
        const fillers = p.values?.length
          ? p.values
          : (options.freeTextFillers?.[lang] ?? DEFAULT_FREE_TEXT[lang] ?? DEFAULT_FREE_TEXT['en']!);
        pool = uniqueNormalized(fillers).map((text) => ({ text, value: text }));
      }
      pools.set(p.name, pool);
    }
    // Offsets: sentence t's diagonal starts at t·m/k for a parameter used by k sentences, shifted
    // further per position inside the sentence so that two slots of one pool start apart.
    const usersOf = new Map<string, number>();
    const sentences: SentencePlan[] = [];
    const realizable = d.segments.filter((s) =>
      s.segments.every((seg) => seg.kind === 'text' || pools.get(seg.param)!.length > 0),
    );
    const countUsers = new Map<string, number>();
    for (const s of realizable)
      for (const p of new Set(s.segments.flatMap((seg) => (seg.kind === 'slot' ? [seg.param] : []))))
        countUsers.set(p, (countUsers.get(p) ?? 0) + 1);
    for (const s of realizable) {
      const params = [...new Set(s.segments.flatMap((seg) => (seg.kind === 'slot' ? [seg.param] : [])))];
      const offsets = params.map((p, q) => {
        const m = pools.get(p)!.length;
        const rank = usersOf.get(p) ?? 0;
        usersOf.set(p, rank + 1);
        return (Math.floor((rank * m) / countUsers.get(p)!) + Math.floor((q * m) / params.length)) % m;
      });
      const base = { sentence: s.sentence, segments: s.segments, params, offsets };
      sentences.push({ ...base, walk: makeWalk(base, pools) });
    }
    if (sentences.length === 0) continue;
    const multiValued = new Set(
      [...pools].filter(([, pool]) => new Set(pool.map((x) => x.value)).size >= 2).map(([p]) => p),
    );
    plans.push({ task: d.task.id, sentences, pools, entityOf, multiValued });
  }

  // 5. Balanced target: the largest coverage need, clamped; then fill every intent to it.
  const min = options.minExamplesPerIntent ?? 10;
  const max = options.maxExamplesPerIntent ?? 200;
  const need = Math.max(0, ...plans.map((p) => expandIntent(p, 0).examples.length));
  const target = options.examplesPerIntent ?? Math.min(max, Math.max(min, need));
  const intents: TrainingIntent[] = [];
  const parameterEntities: Record<string, Record<string, string>> = {};
  for (const plan of plans) {
    const r = expandIntent(plan, target);
    if (r.uncovered > 0)
      warnings.push({
        code: 'coverage_incomplete',
        lang,
        task: plan.task,
        message: `${r.uncovered} surface forms of '${plan.task}' could not be placed in any sentence`,
      });
    if (r.capped)
      warnings.push({
        code: 'example_cap',
        lang,
        task: plan.task,
        message: `'${plan.task}' reached the hard cap of ${HARD_CAP_PER_INTENT} examples`,
      });
    intents.push({ name: plan.task, examples: r.examples });
    parameterEntities[plan.task] = { ...plan.entityOf };
  }

  // 6. Entity types, in order of first use.
  const entities: EntityType[] = [];
  const entityKinds: Record<string, EntityKind> = {};
  for (const [name, reg] of registry) {
    entityKinds[name] = reg.kind;
    if (reg.kind !== 'list') {
      entities.push({ name, values: [] });
      continue;
    }
    const values: EntityValue[] = [...surfacesOf.get(name)!].map(([value, surfaces]) => ({
      value,
      synonyms: surfaces.filter((s) => s !== value),
    }));
    entities.push({ name, values });
  }

  const listEntities = entities.filter((e) => entityKinds[e.name] === 'list');
  const corpus: TrainingCorpus = { lang, intents, entities };
  const templates: IntentTemplates[] = plans.map((p) => ({
    intent: p.task,
    sentences: p.sentences.map((s) => ({ sentence: s.sentence, segments: s.segments })),
    pools: Object.fromEntries([...p.pools].map(([param, pool]) => [param, [...new Set(pool.map((x) => x.text))]])),
    entityOf: { ...p.entityOf },
  }));
  return {
    corpus,
    templates,
    warnings,
    entityKinds,
    parameterEntities,
    stats: {
      intents: intents.length,
      examples: intents.reduce((n, i) => n + i.examples.length, 0),
      examplesPerIntent: Object.fromEntries(intents.map((i) => [i.name, i.examples.length])),
      targetPerIntent: target,
      entityValues: listEntities.reduce((n, e) => n + e.values.length, 0),
      surfaceForms: listEntities.reduce((n, e) => n + e.values.reduce((m, v) => m + 1 + v.synonyms.length, 0), 0),
    },
  };
}

/** The training corpus of one language: intents = callable tasks, examples expanded from the KB. */
export function buildCorpus(
  kb: KnowledgeBase,
  library: TaskLibrary,
  lang: string,
  options: CorpusOptions = {},
): TrainingCorpus {
  return buildCorpusReport(kb, library, lang, options).corpus;
}

/** One corpus per language (default: every language that has sentences), sorted by language. */
export function buildCorpora(
  kb: KnowledgeBase,
  library: TaskLibrary,
  langs?: readonly string[],
  options: CorpusOptions = {},
): TrainingCorpus[] {
  return (langs ?? corpusLanguages(library)).map((lang) => buildCorpus(kb, library, lang, options));
}

/** One corpus report per language (default: every language that has sentences), sorted by language. */
export function buildCorpusReports(
  kb: KnowledgeBase,
  library: TaskLibrary,
  langs?: readonly string[],
  options: CorpusOptions = {},
): CorpusReport[] {
  return (langs ?? corpusLanguages(library)).map((lang) => buildCorpusReport(kb, library, lang, options));
}

/**
 * What a worker of the corpus's language says for each value of a list entity: its synonyms, and
 * the canonical value itself only where it is one of that language's names (`EdelGold B-` in
 * every language; the id `brown leather band` not in German, where it is "braunes Lederarmband").
 * The corpus places every surface form in some example (coverage), so a value is one of them
 * exactly when an example says it. Word lists of the exports (lookup tables, Mix dictionaries)
 * take these, so that no raw id becomes training text.
 */
export function spokenForms(corpus: TrainingCorpus, entity: EntityType): Map<string, string[]> {
  const said = new Set<string>();
  for (const intent of corpus.intents)
    for (const ex of intent.examples)
      for (const e of ex.entities) if (e.entity === entity.name) said.add(ex.text.slice(e.start, e.end));
  return new Map(
    entity.values.map((v) => [v.value, [...new Set([...(said.has(v.value) ? [v.value] : []), ...v.synonyms])]]),
  );
}

/**
 * Kind of an entity of a corpus that did not come with a report: `number` is a number, an entity
 * without values is free text, anything else a list.
 */
export function inferEntityKind(entity: EntityType): EntityKind {
  if (entity.values.length > 0) return 'list';
  return entity.name === 'number' ? 'number' : 'freetext';
}
