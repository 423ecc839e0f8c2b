// Sentence → sparse feature vector for the intent classifier.
//
// Entity occurrences are first replaced by a placeholder token (`__object__`), so that the
// classifier learns sentence shapes ("bring me the __object__") rather than the 100 object names.
// Features, each group L2-normalised on its own so that the ~100 character n-grams of a sentence do
// not drown its ~10 words:
//   w:  word unigrams (NFKC lower case, plus the umlaut-folded spelling when it differs, plus the
//       Snowball stem: "befestige"/"befestigen"), and for German the verb of a separable or
//       prefixed verb both ways: "mal … an" also gives "anmal" (= stem of "anmalen"), "anmalen"
//       also gives "mal",
//   b:  word bigrams over folded words, with sentence boundaries <s> … </s>, and again with the
//       articles left out ("klebe __object__ an das __object__" also gives "an __object__", as
//       "klebe {part} an {workpiece}" does),
//   c:  character 3–5-grams of each folded word padded with '#' ("#brin", "inge#"), which carry
//       German inflection (bringe/bring/bringen) and misspellings,
//   #oov: the share of words the training corpus never contained (as NLP.js' "None" feature): it
//       lets the out-of-scope class recognise unfamiliar input.
//   #named: in-domain evidence, the same in a sentence of any length: the sentence names an entity
//       (1) or refers to one (0.5). Without it a long request with many unknown words lost the
//       weight of its object's placeholder to the group norm and was taken for out of scope.
// A word the corpus does not know is replaced, for the unigram and bigram features, by the nearest
// known word within the entity matcher's edit budget ("brnig" → "bring"); its own character
// n-grams stay. Placeholders cannot collide with user words: the tokeniser drops underscores.
// Unknown features are dropped but still count in the group norms, so a sentence that is mostly
// unknown yields a short vector and a low-confidence, near-prior prediction instead of letting one
// accidentally known trigram speak for the whole sentence.
import { baseLanguage, foldWord, hasDigit, stem, typoDistance, type Token } from '@skillflow/core';
import type { Lexicon } from '../lexicon/lexicon.ts';
import type { Concept, ShapeToken } from './shapeToken.ts';
import { statedRequest } from './requestFrames.ts';

export type { Concept, ShapeToken } from './shapeToken.ts';

export interface SparseVector {
  /** Ascending feature indices. */
  readonly indices: Int32Array;
  readonly values: Float64Array;
}

export interface SpanLike {
  readonly entity: string;
  readonly start: number;
  readonly end: number;
  /** A reference to an object named earlier in the sentence: a placeholder, but no object of its own. */
  readonly anaphoric?: boolean;
  /** A reference word, not a name (see `ShapeToken.reference`). */
  readonly reference?: boolean;
}

export function placeholderFor(entity: string): string {
  return `__${entity.toLowerCase()}__`;
}

/**
 * Replaces the tokens overlapping each span by one placeholder token per span; stems are taken in
 * `lang`, and with a lexicon each word gets its concepts (`withConcepts`). With `frames`, a request
 * wrapped in a wish or plea is read as the request it states (requestFrames.ts): at parse time only,
 * so that the training sentences keep the shapes they were written in and the classifier weighs
 * them as before; the stated request is a shape the training sentences teach.
 */
export function toShape(
  tokens: readonly Token[],
  spans: readonly SpanLike[],
  lang = '',
  lexicon: Lexicon | null = null,
  frames = false,
  text?: string,
): ShapeToken[] {
  const german = baseLanguage(lang) === 'de';
  const sorted = [...spans].sort((a, b) => a.start - b.start);
  const shape: ShapeToken[] = [];
  let s = 0;
  let lastSpan: SpanLike | undefined;
  let previousEnd = -1;
  let pause = false;
  for (const t of tokens) {
    pause = text !== undefined && previousEnd >= 0 && CLAUSE_PAUSE.test(text.slice(previousEnd, t.start));
    previousEnd = t.end;
    while (s < sorted.length && sorted[s]!.end <= t.start) s++;
    const span = sorted[s];
    if (span !== undefined && span.start < t.end && span.end > t.start) {
      if (span !== lastSpan) {
        const p = placeholderFor(span.entity);
        shape.push({
          folded: p,
          norm: p,
          placeholder: true,
          stem: p,
          ...(span.anaphoric ? { anaphoric: true } : {}),
          ...(span.reference ? { reference: true } : {}),
          ...(pause ? { clauseStart: true } : {}),
        });
        lastSpan = span;
      }
      continue;
    }
    shape.push({
      folded: t.folded,
      norm: t.norm,
      placeholder: false,
      stem: lang ? stem(t.folded, lang) : t.folded,
      ...(german ? { german } : {}),
      ...(pause ? { clauseStart: true } : {}),
    });
  }
  const stated = frames ? statedRequest(shape, lang, lexicon) : shape;
  return lexicon === null ? stated : withConcepts(stated, lexicon);
}

const CLAUSE_PAUSE = /[,;:]/;

/**
 * German strong verbs change their vowel in the imperative ("sieh … nach" is "nachsehen", "gib …
 * zurück" is "zurückgeben"): the infinitive's stem for the imperatives of the common ones (a closed
 * class of the grammar), so a separable verb joins to the verb the training sentences use.
 */
const STRONG_IMPERATIVES: Readonly<Record<string, string>> = {
  sieh: 'seh',
  gib: 'geb',
  nimm: 'nehm',
  lies: 'les',
  hilf: 'helf',
  wirf: 'werf',
  miss: 'mess',
  sprich: 'sprech',
  brich: 'brech',
  tritt: 'tret',
  stich: 'stech',
  vergiss: 'vergess',
  befiehl: 'befehl',
  empfiehl: 'empfehl',
};

function presentStem(folded: string): string {
  return STRONG_IMPERATIVES[folded] ?? folded;
}

/**
 * The verb a German separable particle at the end belongs to: the first word of the particle's own
 * clause after politeness and modals ("ich glaube, es hat was abbekommen, sieh bitte nach" → "sieh"),
 * of the sentence where no clause pauses are known.
 */
function particleVerb(shape: readonly ShapeToken[]): ShapeToken | undefined {
  const isWord = (t: ShapeToken) => !t.placeholder && !BEFORE_VERB.has(t.folded);
  let last = shape.length - 1;
  while (last >= 0 && shape[last]!.placeholder) last--;
  let from = last;
  while (from > 0 && shape[from]!.clauseStart !== true) from--;
  return shape.slice(from, last).find(isWord) ?? shape.find(isWord);
}

/** Hypernym levels above a word's senses that become features. */
export const CONCEPT_DEPTH = 1;
/** Shortest head of a German compound looked up for the whole word ("Qualitätsprüfung" → "Prüfung"). */
const MIN_HEAD = 4;

/**
 * The lexicon's concepts of each word: its senses and their hypernyms. A term of several words
 * ("hand over", "pick up") gives its concepts to its first word; in German, a separable verb's
 * particle at the end of the sentence joins the verb ("schau … an" → "anschauen"), and a compound
 * the lexicon does not list is looked up by its head.
 */
function withConcepts(shape: ShapeToken[], lexicon: Lexicon): ShapeToken[] {
  const words = shape.filter((t) => !t.placeholder);
  if (words.length === 0) return shape;
  const german = words[0]!.german === true;
  const extra = new Map<ShapeToken, string>();
  if (german) {
    const first = particleVerb(shape);
    const last = words[words.length - 1]!;
    if (first !== undefined && first !== last && PARTICLES.has(last.folded))
      extra.set(first, stem(last.folded + presentStem(first.folded), 'de'));
  }
  return shape.map((t, i) => {
    // Politeness, modals, pronouns and articles carry no request, and their homographs would
    // (German "mal" is also "malen", "paint"; "sich" shares its stem with "sicher").
    if (t.placeholder || BEFORE_VERB.has(t.folded) || ARTICLES.has(t.folded)) return t;
    // A particle or preposition alone is no concept ("over" is no cricket term here), only as part of a term ("hand over").
    const alone = !PARTICLES.has(t.folded) && !PREPOSITIONS.has(t.folded);
    const found = new Map<number, number>();
    if (alone) lexicon.concepts(t.stem, CONCEPT_DEPTH, found);
    // Terms of several words and joined separable verbs are phrases: their concepts count even
    // where each word is known ("look" and "over" are, "look over" says "examine").
    const phrase = new Map<number, number>();
    let key = t.stem;
    for (let j = i + 1; j < shape.length && j < i + lexicon.maxTermWords && !shape[j]!.placeholder; j++) {
      key += ` ${shape[j]!.stem}`;
      lexicon.concepts(key, CONCEPT_DEPTH, phrase);
    }
    const joined = extra.get(t);
    if (joined !== undefined && joined !== t.stem) lexicon.concepts(joined, CONCEPT_DEPTH, phrase);
    if (german && phrase.size === 0 && !hasDigit(t.norm)) {
      // A noun in -ung names the act of its verb ("Begutachtung" is "begutachten"): the verb's senses join the noun's.
      const verb = nominalizedVerb(t.norm);
      if (verb !== undefined) lexicon.concepts(verb, CONCEPT_DEPTH, found);
      if (found.size === 0 && t.norm.length >= 2 * MIN_HEAD) {
        // Cut the written word, not the folded one, so that an umlaut stays whole ("gehäuse" is no "…aeuse").
        for (let k = MIN_HEAD - 1; k <= t.norm.length - MIN_HEAD && found.size === 0; k++) {
          const head = t.norm.slice(k);
          const key = stem(foldWord(head), 'de');
          if (key.length >= MIN_HEAD) lexicon.concepts(key, CONCEPT_DEPTH, found);
          const headVerb = nominalizedVerb(head);
          if (headVerb !== undefined) lexicon.concepts(headVerb, CONCEPT_DEPTH, found);
        }
      }
    }
    const lexical = alone && lexicon.senses(t.stem).length > 0;
    if (found.size === 0 && phrase.size === 0) return t;
    const concepts: Concept[] = [...phrase].map(([id, level]) => ({ id, level, phrase: true }));
    for (const [id, level] of found) if (!phrase.has(id)) concepts.push({ id, level });
    return { ...t, concepts, ...(lexical ? { lexical } : {}) };
  });
}

/**
 * The stem of the verb a German noun in -ung is made from ("Prüfung" → "prüfen" → "pruf", "Lieferung"
 * → "liefer"), the most productive German nominalisation; undefined for other words. Snowball leaves
 * the suffix on, so without this the noun and its verb share no feature.
 */
export function nominalizedVerb(word: string): string | undefined {
  if (word.length < 6 || !word.endsWith('ung')) return undefined;
  const verb = stem(foldWord(`${word.slice(0, -3)}en`.toLowerCase()), 'de');
  return verb.length >= 3 ? verb : undefined;
}

/** "Two objects" is a feature of its own: gluing one thing to another, screws for two parts. */
function placeholderCounts(shape: readonly ShapeToken[], out: string[]): void {
  const counts = new Map<string, number>();
  for (const t of shape)
    if (t.placeholder && t.anaphoric !== true) counts.set(t.folded, (counts.get(t.folded) ?? 0) + 1);
  for (const [p, n] of counts) if (n >= 2) out.push(`${p}x${Math.min(n, 3)}`);
}

/** German separable-verb particles and verb prefixes ("mal … an" / "anmalen", "bemalen" ~ "malen"). */
const PARTICLES = new Set([
  'an',
  'auf',
  'ab',
  'aus',
  'ein',
  'her',
  'hin',
  'zu',
  'mit',
  'fest',
  'dran',
  'drauf',
  'rueber',
  'vorbei',
  'weg',
  'zusammen',
  'nach',
  'los',
  'heran',
  'herbei',
  'hoch',
  'runter',
  'raus',
  'rein',
]);
const PREFIXES = [...PARTICLES, 'be', 'ver'].sort((a, b) => b.length - a.length);

/** English particles and prepositions (German ones are PARTICLES). */
const PREPOSITIONS = new Set([
  'over',
  'up',
  'out',
  'off',
  'in',
  'on',
  'onto',
  'into',
  'to',
  'for',
  'with',
  'from',
  'at',
  'by',
  'down',
  'away',
  'back',
  'around',
  'about',
  'of',
  'fuer',
  'von',
  'vom',
  'zum',
  'zur',
  'im',
  'am',
  'ins',
  'aufs',
  'fuers',
  'bei',
  'beim',
]);

/** Words before the verb of a request: politeness, modal verbs, pronouns, fillers (folded). */
const BEFORE_VERB = new Set([
  'please',
  'could',
  'would',
  'can',
  'will',
  'you',
  'i',
  'we',
  'kindly',
  'just',
  'so',
  'ok',
  'okay',
  'um',
  'uh',
  'er',
  'hey',
  'now',
  'then',
  'also',
  'd',
  'll',
  'bitte',
  'kannst',
  'koenntest',
  'koennten',
  'koennen',
  'wuerden',
  'wuerdest',
  'du',
  'sie',
  'mal',
  'aehm',
  'aeh',
  'also',
  'jetzt',
  'eben',
  'ich',
  'mir',
  'dir',
  'sich',
]);

/**
 * Features of the verb, which carries the request: "v:" + the stem of the first word after
 * politeness, modals and fillers ("could you please cement …" → "v:cement"); for German also a
 * sentence-final infinitive ("würden Sie … ausliefern" → "v:ausliefer") and, for separable and
 * prefixed verbs, both forms: "mal … an" gives "v:anmal" (= the stem of "anmalen") and "anmalen"
 * also gives "v:mal".
 */
function verbStems(shape: readonly ShapeToken[], out: string[]): void {
  const words = shape.filter((t) => !t.placeholder);
  if (words.length === 0) return;
  const first = words.find((t) => !BEFORE_VERB.has(t.folded));
  const verbs: ShapeToken[] = first ? [first] : [];
  if (!words[0]!.german) {
    for (const v of verbs) out.push(`v:${v.stem}`);
    const particle = verbParticle(shape);
    if (particle >= 0) out.push(`v:${first!.stem} ${shape[particle]!.folded}`);
    return;
  }
  const last = words[words.length - 1]!;
  if (last !== first && /(?:en|ern|eln)$/.test(last.folded) && last.folded.length >= 5) verbs.push(last);
  for (const v of verbs) out.push(`v:${v.stem}`);
  const joined = particleVerb(shape);
  if (joined && words.length > 1 && PARTICLES.has(last.folded) && joined.stem.length >= 2)
    out.push(`v:${last.folded}${stem(presentStem(joined.folded), 'de')}`);
  for (const t of words) {
    if (t.folded.length < 7) continue;
    const prefix = PREFIXES.find(
      (p) => t.folded.startsWith(p) && t.stem.length - p.length >= 3 && t.stem.startsWith(p),
    );
    if (prefix !== undefined) out.push(`v:${t.stem.slice(prefix.length)}`);
  }
}

/** English adverbial particles that make a phrasal verb with the verb they follow ("look over", "send off"). */
const VERB_PARTICLES = new Set(['over', 'up', 'out', 'off', 'down', 'away', 'back', 'around', 'through']);

/**
 * The index of an English particle right after the verb ("look over the …", "check out the …"),
 * or -1. Such a particle belongs to the verb, as a German separable verb's particle does: it is a
 * feature of the verb ("v:look over"), not a word of its own, since "over" after a verb means
 * something else than the "over here" of "bring the … over here" it shares its spelling with.
 */
function verbParticle(shape: readonly ShapeToken[]): number {
  const v = shape.findIndex((t) => !t.placeholder && !BEFORE_VERB.has(t.folded));
  if (v < 0 || shape[v]!.german === true) return -1;
  const next = shape[v + 1];
  return next !== undefined && !next.placeholder && VERB_PARTICLES.has(next.folded) ? v + 1 : -1;
}

export function shapeKey(shape: readonly ShapeToken[]): string {
  return shape.map((t) => t.folded).join(' ');
}

const OOV_INDEX = 0;
const NAMED_INDEX = 1;
// `named` is small: every training request names something and no negative does, so a large value
// would let the classifier learn "no name, no request" and turn away "bitte verschicken"; chosen as
// the largest of 1, 0.5, 0.25 that keeps the project's paraphrase sets (paraphrases.yaml) where they were.
const WEIGHT = { word: 1, bigram: 0.8, char: 1, concept: 0.7, oov: 1, named: 0.25 } as const;
/** A reference word ("it", "es") is half the evidence of a name: "ich glaube, es schneit bald" names nothing. */
const REFERENCE_EVIDENCE = 0.5;
/** A hypernym counts less than a sense, by this factor per level. */
const HYPERNYM_DECAY = 0.5;
const MIN_N = 3;
const MAX_N = 5;
/** A correction found for a misspelt word counts half as unknown. */
const CORRECTED_OOV = 0.5;
const CORRECTION_CACHE_LIMIT = 10_000;
const PAD = 35; // '#'
const SPACE = 32;

// Features are identified by a 32-bit FNV-1a hash of their name, computed straight from the
// characters, so featurising builds no strings (it was the most expensive part of training). A
// collision merely makes two rare features share a weight; names are recomputed for `explain`.
const SEED = { word: 0x811c9dc5, bigram: 0x01000193, char: 0x050c5d1f, concept: 0x2f6b3a91 } as const;

function mix(h: number, code: number): number {
  return Math.imul(h ^ code, 0x01000193) >>> 0;
}

function hashWord(seed: number, w: string): number {
  let h = seed;
  for (let i = 0; i < w.length; i++) h = mix(h, w.charCodeAt(i));
  return h;
}

function hashConcept(id: number): number {
  return mix(mix(mix(SEED.concept, id & 0xff), (id >>> 8) & 0xff), id >>> 16);
}

function hashBigram(a: string, b: string): number {
  let h: number = SEED.bigram;
  for (let i = 0; i < a.length; i++) h = mix(h, a.charCodeAt(i));
  h = mix(h, SPACE);
  for (let i = 0; i < b.length; i++) h = mix(h, b.charCodeAt(i));
  return h;
}

/** Hashes of the character n-grams of "#word#". */
function charNgrams(word: string, into: number[]): void {
  const len = word.length + 2;
  for (let n = MIN_N; n <= MAX_N; n++) {
    for (let i = 0; i + n <= len; i++) {
      let h: number = SEED.char;
      for (let j = i; j < i + n; j++) h = mix(h, j === 0 || j === len - 1 ? PAD : word.charCodeAt(j - 1));
      into.push(h);
    }
  }
}

/** One feature group of a sentence: distinct hashes with their counts, and the L2 norm. */
interface Group {
  readonly hashes: readonly number[];
  readonly counts: readonly number[];
  readonly norm: number;
}

interface RawFeatures {
  readonly word: Group;
  readonly bigram: Group;
  readonly char: Group;
  readonly concept: Group;
  readonly oov: number;
  /**
   * In-domain evidence, not normalised by sentence length: 1 when the sentence names something the
   * knowledge base knows, REFERENCE_EVIDENCE when it only refers to something, else 0.
   */
  readonly named: number;
}

function group(all: readonly number[], weights?: readonly number[]): Group {
  const counts = new Map<number, number>();
  all.forEach((h, i) => {
    counts.set(h, (counts.get(h) ?? 0) + (weights?.[i] ?? 1));
  });
  let sumSq = 0;
  for (const c of counts.values()) sumSq += c * c;
  return { hashes: [...counts.keys()], counts: [...counts.values()], norm: Math.sqrt(sumSq) };
}

/**
 * Raw features of shapes without corrections, which do not depend on the vocabulary when every
 * word is known. Training vectorises each sentence for every calibration fold and the final model;
 * computing them once saves about half of the featurisation time.
 */
const plainFeatures = new WeakMap<readonly ShapeToken[], RawFeatures>();

function plainRawFeatures(shape: readonly ShapeToken[]): RawFeatures {
  let raw = plainFeatures.get(shape);
  if (raw === undefined) {
    raw = rawFeatures(shape, (w) => w);
    plainFeatures.set(shape, raw);
  }
  return raw;
}

const BOS = '<s>';
const EOS = '</s>';

const STEM_MARK = '~';
const ARTICLES = new Set([
  'the',
  'a',
  'an',
  'der',
  'die',
  'das',
  'den',
  'dem',
  'des',
  'ein',
  'eine',
  'einen',
  'einem',
  'einer',
  'eines',
]);

/**
 * The corpus word a token stands for: itself, a correction of a misspelling, or undefined. A word the
 * lexicon knows is no misspelling: German "schauen" is not a typo of the corpus's "schrauben".
 */
function correctUnlessWord(t: ShapeToken, correct: (folded: string) => string | undefined): string | undefined {
  const corrected = correct(t.folded);
  return corrected !== t.folded && t.lexical === true ? undefined : corrected;
}

function rawFeatures(shape: readonly ShapeToken[], correct: (folded: string) => string | undefined): RawFeatures {
  const word: number[] = [];
  const bigram: number[] = [];
  const char: number[] = [];
  const concept: number[] = [];
  const conceptWeight: number[] = [];
  let unknown = 0;
  let words = 0;
  let prev = BOS;
  const extra: string[] = [];
  verbStems(shape, extra);
  placeholderCounts(shape, extra);
  for (const s of extra) word.push(hashWord(SEED.word, STEM_MARK + s));
  const particle = verbParticle(shape);
  shape.forEach((t, i) => {
    let effective = t.folded;
    if (i === particle) {
      // Part of the verb (verbParticle): only its place in the bigrams.
      bigram.push(hashBigram(prev, effective));
      prev = effective;
      return;
    }
    word.push(hashWord(SEED.word, t.folded));
    if (!t.placeholder) {
      words++;
      if (t.norm !== t.folded) word.push(hashWord(SEED.word, t.norm));
      if (t.stem !== t.folded) word.push(hashWord(SEED.word, STEM_MARK + t.stem));
      charNgrams(t.folded, char);
      const corrected = correctUnlessWord(t, correct);
      for (const c of t.concepts ?? []) {
        // A corpus word's own concepts add nothing its word feature does not say, and training
        // sees them only on words the corpus lacks (withSynonym); a phrase's concepts say more.
        if (c.phrase === true || corrected === undefined) {
          concept.push(hashConcept(c.id));
          conceptWeight.push(HYPERNYM_DECAY ** c.level);
        }
      }
      if (corrected === undefined) {
        unknown++;
      } else if (corrected !== t.folded) {
        // "brnig" → "bring": the known word joins the unigrams and takes its place in the bigrams.
        unknown += CORRECTED_OOV;
        word.push(hashWord(SEED.word, corrected));
        effective = corrected;
      }
    }
    bigram.push(hashBigram(prev, effective));
    prev = effective;
  });
  bigram.push(hashBigram(prev, EOS));
  // Bigrams without articles; only where an article was skipped, so plain sentences are not counted twice.
  let last = BOS;
  let skipped = false;
  for (const t of shape) {
    if (!t.placeholder && ARTICLES.has(t.folded)) {
      skipped = true;
      continue;
    }
    if (skipped) bigram.push(hashBigram(last, t.folded));
    skipped = false;
    last = t.folded;
  }
  return {
    word: group(word),
    bigram: group(bigram),
    char: group(char),
    concept: group(concept, conceptWeight),
    oov: words === 0 ? 0 : unknown / words,
    named: shape.some((t) => t.placeholder && t.reference !== true)
      ? 1
      : shape.some((t) => t.placeholder)
        ? REFERENCE_EVIDENCE
        : 0,
  };
}

/** Human-readable names of a shape's features by hash, for `explain` (not used in training). */
function featureNames(
  shape: readonly ShapeToken[],
  correct: (folded: string) => string | undefined,
): Map<number, string> {
  const names = new Map<number, string>();
  let prev = BOS;
  const extra: string[] = [];
  verbStems(shape, extra);
  placeholderCounts(shape, extra);
  for (const s of extra) names.set(hashWord(SEED.word, STEM_MARK + s), `w:~${s}`);
  for (const t of shape) {
    let effective = t.folded;
    names.set(hashWord(SEED.word, t.folded), `w:${t.folded}`);
    if (!t.placeholder) {
      names.set(hashWord(SEED.word, t.norm), `w:${t.norm}`);
      names.set(hashWord(SEED.word, STEM_MARK + t.stem), `w:~${t.stem}`);
      const padded = `#${t.folded}#`;
      const hashes: number[] = [];
      charNgrams(t.folded, hashes);
      for (const c of t.concepts ?? [])
        names.set(hashConcept(c.id), `s:${c.id + 1}${c.level ? `^${c.level}` : ''}(${t.folded})`);
      let h = 0;
      for (let n = MIN_N; n <= MAX_N; n++) {
        for (let i = 0; i + n <= padded.length; i++) names.set(hashes[h++]!, `c:${padded.slice(i, i + n)}`);
      }
      const corrected = correctUnlessWord(t, correct);
      if (corrected !== undefined && corrected !== t.folded) {
        names.set(hashWord(SEED.word, corrected), `w:${corrected}`);
        effective = corrected;
      }
    }
    names.set(hashBigram(prev, effective), `b:${prev} ${effective}`);
    prev = effective;
  }
  names.set(hashBigram(prev, EOS), `b:${prev} ${EOS}`);
  return names;
}

/**
 * The vocabulary: feature hashes ↔ indices, plus the set of known words used for the `#oov`
 * feature and for correcting misspelt words to their nearest known word.
 */
export class FeatureSpace {
  private readonly index = new Map<number, number>();
  /** Hash of each feature index (indices 0, `#oov`, and 1, `#named`, have none). */
  private readonly hashes: number[] = [0, 0];
  private readonly words = new Set<string>();
  /** A known word per stem of 4 letters or more, for the heads of German compounds. */
  private readonly wordOfStem = new Map<string, string>();
  private german = false;
  /** Known words by first character: misspellings rarely hit the first letter (see core's text/editDistance.ts). */
  private readonly wordsByInitial = new Map<string, string[]>();
  private readonly corrections = new Map<string, string | undefined>();
  private scratch = new Float64Array(0);

  /** Registers every feature of the given (in-domain, real-language) sentences. */
  static build(shapes: Iterable<readonly ShapeToken[]>): FeatureSpace {
    const space = new FeatureSpace();
    for (const shape of shapes) {
      for (const t of shape) {
        if (t.placeholder || space.words.has(t.folded)) continue;
        space.words.add(t.folded);
        if (t.german) space.german = true;
        if (t.stem.length >= 4 && !space.wordOfStem.has(t.stem)) space.wordOfStem.set(t.stem, t.folded);
        const initial = t.folded[0]!;
        let list = space.wordsByInitial.get(initial);
        if (list === undefined) {
          list = [];
          space.wordsByInitial.set(initial, list);
        }
        list.push(t.folded);
      }
      const raw = plainRawFeatures(shape);
      for (const t of shape) {
        for (const c of t.concepts ?? []) {
          const h = hashConcept(c.id);
          if (!space.index.has(h)) {
            space.index.set(h, space.hashes.length);
            space.hashes.push(h);
          }
        }
      }
      for (const g of [raw.word, raw.bigram, raw.char, raw.concept]) {
        for (const h of g.hashes) {
          if (!space.index.has(h)) {
            space.index.set(h, space.hashes.length);
            space.hashes.push(h);
          }
        }
      }
    }
    return space;
  }

  get size(): number {
    return this.hashes.length;
  }

  /** A readable name for each feature index of `x`, given the shape it was computed from. */
  describe(shape: readonly ShapeToken[], x: SparseVector): string[] {
    const names = featureNames(shape, (w) => this.correct(w));
    return Array.from(x.indices, (i) =>
      i === OOV_INDEX ? '#oov' : i === NAMED_INDEX ? '#named' : (names.get(this.hashes[i]!) ?? `#${i}`),
    );
  }

  /** The word itself if known, else the nearest known word within the edit budget, else undefined. */
  correct(folded: string): string | undefined {
    if (this.words.has(folded)) return folded;
    if (this.corrections.has(folded)) return this.corrections.get(folded);
    let best: string | undefined;
    if (folded.length >= 4 && !hasDigit(folded)) {
      let bestDistance = Infinity;
      for (const w of this.wordsByInitial.get(folded[0]!) ?? []) {
        const d = typoDistance(folded, w);
        if (d !== undefined && d < bestDistance) {
          bestDistance = d;
          best = w;
        }
      }
    }
    // A German compound stands for its head: "Qualitätsprüfung" is a kind of "Prüfung" (the
    // longest known stem the word ends with, of 4 letters or more).
    if (best === undefined && this.german && folded.length >= 8 && !hasDigit(folded)) {
      for (let k = 3; k <= folded.length - 4 && best === undefined; k++) {
        const head = folded.slice(k);
        best = this.words.has(head) ? head : this.wordOfStem.get(stem(head, 'de'));
      }
    }
    // A noun in -ung stands for its verb when the corpus knows the verb ("Qualitätsprüfung" → "prüfe"),
    // also as the head of a compound.
    if (best === undefined && this.german && !hasDigit(folded)) {
      for (let k = 0; k <= folded.length - 6 && best === undefined; k = k === 0 ? 3 : k + 1) {
        const verb = nominalizedVerb(folded.slice(k));
        if (verb !== undefined && verb.length >= 4) best = this.wordOfStem.get(verb);
      }
    }
    // A compound whose head the corpus does not know names the act by its modifier: a "Klebejob" is a
    // job of gluing, a "Versandauftrag" an order to ship (the longest known stem the word begins with,
    // of 4 letters or more, before a head of 3 or more).
    if (best === undefined && this.german && folded.length >= 7 && !hasDigit(folded)) {
      for (let k = folded.length - 3; k >= 4 && best === undefined; k--) {
        const modifier = folded.slice(0, k);
        best = this.words.has(modifier) ? modifier : this.wordOfStem.get(stem(modifier, 'de'));
      }
    }
    // Parse-time input is unbounded; keep the cache from growing without limit.
    if (this.corrections.size >= CORRECTION_CACHE_LIMIT) this.corrections.clear();
    this.corrections.set(folded, best);
    return best;
  }

  vectorize(shape: readonly ShapeToken[]): SparseVector {
    const allKnown = shape.every((t) => t.placeholder || this.words.has(t.folded));
    const raw = allKnown ? plainRawFeatures(shape) : rawFeatures(shape, (w) => this.correct(w));
    // Accumulate into a dense scratch row and remember which entries were touched: cheaper than
    // a Map per sentence, and vectorize runs for every training sentence of every fold.
    if (this.scratch.length < this.size) this.scratch = new Float64Array(this.size);
    const acc = this.scratch;
    const touched: number[] = [];
    const add = (g: Group, weight: number): void => {
      if (g.norm === 0) return;
      // The norm runs over ALL features, known or not (see the file comment).
      const scale = weight / g.norm;
      for (let j = 0; j < g.hashes.length; j++) {
        const i = this.index.get(g.hashes[j]!);
        if (i === undefined) continue;
        if (acc[i] === 0) touched.push(i);
        acc[i] += g.counts[j]! * scale;
      }
    };
    add(raw.word, WEIGHT.word);
    add(raw.bigram, WEIGHT.bigram);
    add(raw.char, WEIGHT.char);
    add(raw.concept, WEIGHT.concept);
    if (raw.oov > 0) {
      touched.push(OOV_INDEX);
      acc[OOV_INDEX] = raw.oov * WEIGHT.oov;
    }
    if (raw.named > 0) {
      touched.push(NAMED_INDEX);
      acc[NAMED_INDEX] = raw.named * WEIGHT.named;
    }
    const indices = Int32Array.from(touched).sort();
    const values = new Float64Array(indices.length);
    for (let k = 0; k < indices.length; k++) {
      values[k] = acc[indices[k]!]!;
      acc[indices[k]!] = 0;
    }
    return { indices, values };
  }
}
