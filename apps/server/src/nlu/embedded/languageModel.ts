// One language's trained model: the training pipeline and `parse`.
//
// Training (all deterministic, seeded from the options seed and the language tag):
//  1. Entity matcher from the corpus' entity values and synonyms, plus every annotated surface form.
//  2. Each example → tokens → entity spans (annotated, plus exact dictionary matches that were not
//     annotated, because `parse` will find those too) → placeholder "shape" → dedupe per intent.
//     Template-generated corpora repeat one shape with many values; after the placeholder
//     substitution those are the same example, and counting them once keeps both the class
//     balance and the held-out calibration split honest (a duplicate on both sides of the split
//     is not held out).
//  3. Out-of-scope negatives (noise.ts) as one extra class, plus copies of up to 50 sentences per
//     intent with one unknown word, so that an unfamiliar word alone does not mean "out of scope".
//     All classes get the same total loss weight.
//  4. Calibration on k held-out folds (small corpora) or one 20 % split (large ones, to bound
//     training time) over the deduplicated examples; each fold builds its own vocabulary, so
//     held-out sentences meet unknown words as real input does (calibration.ts): a temperature T for
//     the distribution over the intents (fitted on in-scope sentences), and Platt scaling of the
//     in-scope log-odds (in-scope sentences against the out-of-scope negatives).
//  5. Final classifier on everything.
//
// In-domain evidence. The out-of-scope decision rests on what a sentence brings for the domain, not
// on how much else it says: the features of each group are normalised over the whole sentence, so
// in a long sentence with many words the corpus never saw ("ich glaube, das Precise Clock A3 ist
// beschädigt, kann das jemand überprüfen") the name's placeholder weighed little, and the unknown
// words, through the norm, turned it away. `#named` (features.ts) says "names something the
// knowledge base knows" with the same value in a sentence of any length.
//
// Confidence. An intent's confidence is P(in scope) · P(intent | in scope), each calibrated, so it
// estimates the chance that the intent is right; the ranking holds every intent this way and sums to
// P(in scope). The best intent is always returned: whether to act, confirm or turn it away is the
// dialogue's decision (§5.2.3), which also looks at the margin to the runner-up (a clear winner at
// 0.45 over 0.005 is confirmed, thesis §7.5).
//
// References. A word that refers to an object instead of naming it ("bring it to me", "kleb es oben
// an"; core's text/references.ts) fills the object slot of the sentence shape, in training and in
// parsing alike: "bring __object__ to me" is a bring request. It is no entity of the parse: the
// dialogue grounds it (§5.2.5).
//
// Parsing: dictionary entities → placeholders (a span listed under several entity types gets the
// corpus-wide most used type) → calibrated class probabilities; if a span was ambiguous, its type
// is re-chosen with the best intent's preferences (`chooseReading`) and the sentence classified
// once more. The out-of-scope class is not in the ranking but keeps its probability mass.
import {
  fitPlatt,
  fitTemperature,
  type CalibrationSample,
  type PlattScaling,
  type ScopeSample,
} from './calibration.ts';
import { CONCEPT_DEPTH, FeatureSpace, shapeKey, toShape, type ShapeToken, type SpanLike } from './features.ts';
import { GENERIC_OUT_OF_SCOPE, pseudoWords, withSynonym, withUnknownWord, wordSalads } from './noise.ts';
import { hashString, Prng } from './prng.ts';
import { bundledLexicon, type Lexicon } from '../lexicon/lexicon.ts';
import { softmaxInPlace, trainSoftmax, type LabelledVector, type SoftmaxModel } from './softmax.ts';
import {
  EntityMatcher,
  referenceSpans,
  tokenize,
  type AnnotatedSurface,
  type EntityMatch,
  type EntityReading,
  type IntentScore,
  type NluParse,
  type ParsedEntity,
  type Token,
  type TrainingCorpus,
  heardText,
} from '@skillflow/core';

export interface EmbeddedNluOptions {
  /** Base seed; the per-language seed also hashes the language tag. Default 1. */
  readonly seed?: number;
  /** SGD passes; default chosen from the corpus size (about 15 000 updates, 4–40 passes). */
  readonly epochs?: number;
  /** L2 strength λ. Default 1e-4. */
  readonly l2?: number;
  /** Initial SGD step size. Default 0.5. */
  readonly learningRate?: number;
  /** Folds for the calibration fit; 1 = a single held-out part. Default 4 up to 1000 examples, else 1. */
  readonly calibrationFolds?: number;
  /** Train the implicit out-of-scope class. Default true. */
  readonly outOfScope?: boolean;
  /**
   * Lexical knowledge per language (synonyms, hypernyms) whose concepts become features; default:
   * the bundled WordNet / OpenThesaurus lexicons (../lexicon/). `false`: none.
   */
  readonly lexicon?: ((lang: string) => Lexicon | null) | false;
}

export interface FeatureContribution {
  readonly feature: string;
  readonly weight: number;
}

interface Example {
  readonly shape: readonly ShapeToken[];
  readonly y: number;
  /** Real language (in-domain or generic off-domain): its features define the vocabulary. */
  readonly inVocabulary: boolean;
  /** For an augmented copy, the index of its original: both go to the same calibration fold. */
  readonly origin?: number;
}

interface Resolved {
  readonly match: EntityMatch;
  readonly reading: EntityReading;
  readonly confidence: number;
}

const PARTITIONS = 4;
const MIN_UPDATES = 15_000;
const MIN_EPOCHS = 4;
const AUGMENT_PER_INTENT = 50;
const SYNONYMS_PER_INTENT = 50;
const MAX_EPOCHS = 40;
const KFOLD_LIMIT = 1000;

type Usage = ReadonlyMap<string, number>;

function count(m: Map<string, number>, key: string): void {
  m.set(key, (m.get(key) ?? 0) + 1);
}

/**
 * Picks one reading of an ambiguous span. Entity type, lexicographically by: (1) the intent's
 * training examples use the type at all, (2) no other span of the utterance already fills it,
 * (3) how often the intent uses it, (4) how often the whole corpus uses it, (5) declaration order.
 * When several values of the chosen type remain, the first is taken and the confidence is divided
 * by their number, which signals "ask back" to the dialogue.
 */
function chooseReading(
  readings: readonly EntityReading[],
  usage: Usage,
  global: Usage,
  filled: ReadonlySet<string>,
): { reading: EntityReading; share: number } {
  const types = [...new Set(readings.map((r) => r.entity))];
  let bestType = types[0]!;
  if (types.length > 1) {
    const key = (t: string): number[] => [
      (usage.get(t) ?? 0) > 0 ? 1 : 0,
      filled.has(t) ? 0 : 1,
      usage.get(t) ?? 0,
      global.get(t) ?? 0,
    ];
    let bestKey = key(bestType);
    for (const t of types.slice(1)) {
      const k = key(t);
      const cmp = k.findIndex((v, i) => v !== bestKey[i]);
      if (cmp >= 0 && k[cmp]! > bestKey[cmp]!) {
        bestType = t;
        bestKey = k;
      }
    }
  }
  const ofType = readings.filter((r) => r.entity === bestType);
  return { reading: ofType[0]!, share: 1 / ofType.length };
}

function unambiguousTypes(matches: readonly EntityMatch[]): Set<string> {
  const filled = new Set<string>();
  for (const m of matches) {
    const types = new Set(m.readings.map((r) => r.entity));
    if (types.size === 1) filled.add(m.readings[0]!.entity);
  }
  return filled;
}

interface Range {
  readonly start: number;
  readonly end: number;
}

function overlaps(a: Range, b: Range): boolean {
  return a.start < b.end && b.start < a.end;
}

/** The entity type of object parameters in corpora from @skillflow/nlu-export (corpus.ts). */
const REFERENCE_ENTITY = 'object';

function sigmoid(x: number): number {
  return 1 / (1 + Math.exp(-x));
}

/** log Σ_intents exp(l) − l_out-of-scope: the classifier's log-odds of "in scope". */
function inScopeLogOdds(logits: Float64Array, intents: number): number {
  let max = -Infinity;
  for (let i = 0; i < intents; i++) if (logits[i]! > max) max = logits[i]!;
  let sum = 0;
  for (let i = 0; i < intents; i++) sum += Math.exp(logits[i]! - max);
  return max + Math.log(sum) - logits[intents]!;
}

/** Words that join two clauses: after one, a pronoun may point back to what the first clause named. */
const CLAUSE_JOINERS = new Set(['and', 'then', 'so', 'und', 'dann', 'also']);

/**
 * Entity spans plus the reference words outside them, as spans of the reference entity. A one-word
 * reference in a later clause than a named object of that type ("the watch is done, ship it", "die
 * Uhr ist fertig, schick sie los") points back to that object, the usual reading of such a pronoun:
 * it fills the object slot of the shape but is no second object ("two objects" is gluing one thing
 * to another). In the same clause it stays a referent of its own ("stick the glass onto it").
 */
export function withReferences(
  text: string,
  tokens: readonly Token[],
  spans: readonly SpanLike[],
  lang: string,
  entity: string | null,
): SpanLike[] {
  if (entity === null) return [...spans];
  const taken = tokens.map((t) => spans.some((s) => s.start < t.end && t.start < s.end));
  const named = spans.filter((s) => s.entity === entity);
  const clauseBreakBetween = (from: number, to: number): boolean =>
    /[.,;:!?]/.test(text.slice(from, to)) ||
    tokens.some((t) => t.start >= from && t.end <= to && CLAUSE_JOINERS.has(t.folded));
  return [
    ...spans,
    ...referenceSpans(text, tokens, lang, taken).map((r) => {
      const anaphoric =
        r.tokenEnd - r.tokenStart === 1 && named.some((s) => s.end <= r.start && clauseBreakBetween(s.end, r.start));
      return { entity, start: r.start, end: r.end, reference: true, ...(anaphoric ? { anaphoric } : {}) };
    }),
  ];
}

export class LanguageModel {
  private constructor(
    readonly lang: string,
    /** Class order of the classifier; the out-of-scope class is index `intents.length`. */
    readonly intents: readonly string[],
    private readonly space: FeatureSpace,
    private readonly classifier: SoftmaxModel | null,
    readonly temperature: number,
    private readonly matcher: EntityMatcher,
    private readonly usageByIntent: readonly Usage[],
    private readonly globalUsage: Usage,
    /** P(in scope) = σ(a·z + b) of the in-scope log-odds z; null without an out-of-scope class. */
    readonly scope: PlattScaling | null,
    /** Entity type whose placeholder a reference word takes ("it" → `__object__`), if the corpus has one. */
    private readonly referenceEntity: string | null,
    private readonly lexicon: Lexicon | null,
  ) {}

  static train(corpus: TrainingCorpus, options: EmbeddedNluOptions = {}): LanguageModel {
    const seed = hashString(corpus.lang.toLowerCase(), options.seed ?? 1);
    const rng = new Prng(seed);
    const intents = corpus.intents.map((i) => i.name);
    const K = intents.length + 1;
    const oos = intents.length;
    const lexicon = options.lexicon === false ? null : (options.lexicon ?? bundledLexicon)(corpus.lang);

    // 1. Entity matcher.
    const annotated: AnnotatedSurface[] = [];
    const ordinaryWords = new Set<string>();
    const tokenized = corpus.intents.map((intent) =>
      intent.examples.map((ex) => {
        const tokens = tokenize(ex.text);
        for (const t of tokens) if (!ex.entities.some((s) => overlaps(s, t))) ordinaryWords.add(t.folded);
        for (const s of ex.entities)
          annotated.push({ entity: s.entity, value: s.value, text: ex.text.slice(s.start, s.end) });
        return tokens;
      }),
    );
    const matcher = new EntityMatcher({ lang: corpus.lang, types: corpus.entities, annotated, ordinaryWords });
    const referenceEntity = corpus.entities.some((e) => e.name === REFERENCE_ENTITY) ? REFERENCE_ENTITY : null;

    // 2. Shapes. Annotated types are counted first so that the ambiguous auto-detected spans can be
    //    resolved with the same rule as at parse time.
    const usageByIntent = corpus.intents.map(() => new Map<string, number>());
    const globalUsage = new Map<string, number>();
    corpus.intents.forEach((intent, i) => {
      for (const ex of intent.examples) {
        for (const s of ex.entities) {
          count(usageByIntent[i]!, s.entity);
          count(globalUsage, s.entity);
        }
      }
    });
    const examples: Example[] = [];
    const seen = new Set<string>();
    const inDomainKeys = new Set<string>();
    corpus.intents.forEach((intent, i) => {
      intent.examples.forEach((ex, j) => {
        const tokens = tokenized[i]![j]!;
        const spans: SpanLike[] = [...ex.entities];
        const auto = matcher.find(ex.text, tokens, true).filter((m) => !ex.entities.some((s) => overlaps(s, m)));
        const filled = new Set(ex.entities.map((s) => s.entity));
        for (const m of auto) {
          const { reading } = chooseReading(m.readings, usageByIntent[i]!, globalUsage, filled);
          spans.push({ entity: reading.entity, start: m.start, end: m.end });
        }
        const shape = toShape(
          tokens,
          withReferences(ex.text, tokens, spans, corpus.lang, referenceEntity),
          corpus.lang,
          lexicon,
        );
        if (shape.length === 0) return;
        const key = shapeKey(shape);
        inDomainKeys.add(key);
        if (seen.has(`${i}\u0000${key}`)) return;
        seen.add(`${i}\u0000${key}`);
        examples.push({ shape, y: i, inVocabulary: true });
      });
    });

    // 3. Out-of-scope negatives, and in-domain sentences with an unknown word (noise.ts says why).
    if (options.outOfScope !== false && intents.length > 0) {
      const real = examples.length;
      const vocabulary = new Map<string, ShapeToken>();
      // Salads of ordinary words only: a request names or refers to something, a salad of words does not.
      for (const e of examples)
        for (const t of e.shape) if (!t.placeholder && !vocabulary.has(t.folded)) vocabulary.set(t.folded, t);
      const perIntent = real / intents.length;
      const salads = Math.min(150, Math.max(15, Math.round(perIntent)));
      const generic = GENERIC_OUT_OF_SCOPE[corpus.lang.split('-')[0]!.toLowerCase()] ?? [];
      for (const phrase of generic) {
        const tokens = tokenize(phrase);
        if (matcher.find(phrase, tokens).length > 0) continue;
        const shape = toShape(tokens, [], corpus.lang, lexicon);
        if (!inDomainKeys.has(shapeKey(shape))) examples.push({ shape, y: oos, inVocabulary: true });
      }
      for (const shape of wordSalads([...vocabulary.values()], salads, rng)) {
        if (!inDomainKeys.has(shapeKey(shape))) examples.push({ shape, y: oos, inVocabulary: false });
      }
      for (const shape of pseudoWords(Math.ceil(salads / 2), rng))
        examples.push({ shape, y: oos, inVocabulary: false });
      const knownStems = new Set([...vocabulary.values()].map((t) => t.stem));
      // Capped per intent: large corpora have enough natural variety, and training time is linear.
      for (let k = 0; k < intents.length; k++) {
        const members = examples.slice(0, real).flatMap((e, idx) => (e.y === k ? [idx] : []));
        for (const i of rng
          .shuffle(members)
          .slice(0, AUGMENT_PER_INTENT)
          .sort((a, b) => a - b)) {
          // One to three unknown words: people's paraphrases bring several words a template never had.
          examples.push({
            shape: withUnknownWord(examples[i]!.shape, rng, 1 + rng.int(3)),
            y: k,
            inVocabulary: false,
            origin: i,
          });
        }
        if (lexicon !== null) {
          for (const i of rng
            .shuffle(members)
            .slice(0, SYNONYMS_PER_INTENT)
            .sort((a, b) => a - b)) {
            const shape = withSynonym(examples[i]!.shape, lexicon, knownStems, rng, CONCEPT_DEPTH);
            if (shape !== undefined) examples.push({ shape, y: k, inVocabulary: false, origin: i });
          }
        }
      }
    }

    const n = examples.length;
    const train = (subset: readonly Example[], foldSeed: number): { space: FeatureSpace; model: SoftmaxModel } => {
      const space = FeatureSpace.build(subset.filter((e) => e.inVocabulary).map((e) => e.shape));
      // Balanced class weights: every class, out-of-scope included, carries the same total weight.
      // A template corpus' class sizes reflect how many templates someone wrote, not how often
      // workers ask for a task, and the noise class would otherwise dominate the prior.
      const sizes = new Array<number>(K).fill(0);
      for (const e of subset) sizes[e.y]! += 1;
      const present = sizes.filter((s) => s > 0).length;
      const data: LabelledVector[] = subset.map((e) => ({
        x: space.vectorize(e.shape),
        y: e.y,
        weight: subset.length / (present * sizes[e.y]!),
      }));
      const epochs =
        options.epochs ?? Math.min(MAX_EPOCHS, Math.max(MIN_EPOCHS, Math.ceil(MIN_UPDATES / Math.max(1, data.length))));
      const model = trainSoftmax(data, space.size, K, {
        epochs,
        learningRate: options.learningRate ?? 0.5,
        l2: options.l2 ?? 1e-4,
        seed: foldSeed,
      });
      return { space, model };
    };

    if (intents.length === 0 || n === 0) {
      return new LanguageModel(
        corpus.lang,
        intents,
        FeatureSpace.build([]),
        null,
        1,
        matcher,
        usageByIntent,
        globalUsage,
        null,
        referenceEntity,
        lexicon,
      );
    }

    // 4. Temperature on held-out folds, stratified by class.
    const partition = new Array<number>(n).fill(0);
    for (let k = 0; k < K; k++) {
      const members = examples.flatMap((e, idx) => (e.y === k && e.origin === undefined ? [idx] : []));
      rng.shuffle(members).forEach((idx, pos) => {
        partition[idx] = pos % PARTITIONS;
      });
    }
    examples.forEach((e, idx) => {
      if (e.origin !== undefined) partition[idx] = partition[e.origin]!;
    });
    const folds = Math.min(PARTITIONS, Math.max(1, options.calibrationFolds ?? (n <= KFOLD_LIMIT ? PARTITIONS : 1)));
    const samples: CalibrationSample[] = [];
    const scopeSamples: ScopeSample[] = [];
    const withOutOfScope = options.outOfScope !== false;
    for (let f = 0; f < folds; f++) {
      const { space, model } = train(
        examples.filter((_, idx) => partition[idx] !== f),
        seed + f + 1,
      );
      examples.forEach((e, idx) => {
        if (partition[idx] !== f) return;
        const logits = model.logits(space.vectorize(e.shape));
        if (e.y !== oos) samples.push({ logits: logits.slice(0, intents.length), label: e.y });
        if (withOutOfScope) scopeSamples.push({ z: inScopeLogOdds(logits, intents.length), inScope: e.y !== oos });
      });
    }
    const temperature = fitTemperature(samples);
    const scope = withOutOfScope ? fitPlatt(scopeSamples) : null;

    // 5. Final model.
    const { space, model } = train(examples, seed);
    return new LanguageModel(
      corpus.lang,
      intents,
      space,
      model,
      temperature,
      matcher,
      usageByIntent,
      globalUsage,
      scope,
      referenceEntity,
      lexicon,
    );
  }

  /**
   * Calibrated confidences for a tokenised sentence with resolved entities: per intent
   * P(in scope) · P(intent | in scope); the last entry is P(out of scope).
   */
  private probabilities(text: string, tokens: readonly Token[], resolved: readonly Resolved[]): Float64Array | null {
    if (this.classifier === null) return null;
    const spans = resolved.map((r) => ({ entity: r.reading.entity, start: r.match.start, end: r.match.end }));
    const x = this.space.vectorize(
      toShape(
        tokens,
        withReferences(text, tokens, spans, this.lang, this.referenceEntity),
        this.lang,
        this.lexicon,
        true,
        text,
      ),
    );
    const logits = this.classifier.logits(x);
    const k = this.intents.length;
    const inScope = this.scope === null ? 1 : sigmoid(this.scope.a * inScopeLogOdds(logits, k) + this.scope.b);
    const p = softmaxInPlace(logits.slice(0, k), this.temperature);
    const out = new Float64Array(k + 1);
    for (let i = 0; i < k; i++) out[i] = inScope * p[i]!;
    out[k] = 1 - inScope;
    return out;
  }

  private resolve(matches: readonly EntityMatch[], usage: Usage): Resolved[] {
    const filled = unambiguousTypes(matches);
    return matches.map((match) => {
      const { reading, share } = chooseReading(match.readings, usage, this.globalUsage, filled);
      return { match, reading, confidence: match.confidence * share };
    });
  }

  private bestIntent(p: Float64Array): number {
    let best = 0;
    for (let k = 1; k < this.intents.length; k++) if (p[k]! > p[best]!) best = k;
    return best;
  }

  parse(text: string, lang: string = this.lang): NluParse {
    // What a listener keeps: a self-repair's slip ("the EdelGold, sorry, the EdelSilver C") and a
    // question tag ("…, won't you?") are gone, blanked so that the offsets still point into what was said.
    const heard = heardText(text, this.lang);
    const tokens = tokenize(heard);
    // Nothing said, nothing recognised.
    if (tokens.length === 0) return { text, lang, intent: null, ranking: [], entities: [] };
    const matches = this.matcher.find(heard, tokens);
    let resolved = this.resolve(matches, this.globalUsage);
    let p = this.probabilities(heard, tokens, resolved);
    const ambiguous = matches.some((m) => new Set(m.readings.map((r) => r.entity)).size > 1);
    if (p !== null && ambiguous) {
      // Second pass: re-read ambiguous spans with the preferences of the best intent, once.
      const again = this.resolve(matches, this.usageByIntent[this.bestIntent(p)]!);
      if (again.some((r, i) => r.reading !== resolved[i]!.reading)) {
        resolved = again;
        p = this.probabilities(heard, tokens, resolved);
      }
    }
    const entities: ParsedEntity[] = resolved.map((r) => ({
      entity: r.reading.entity,
      value: r.reading.value,
      text: text.slice(r.match.start, r.match.end),
      start: r.match.start,
      end: r.match.end,
      confidence: r.confidence,
    }));
    if (p === null) return { text, lang, intent: null, ranking: [], entities };
    const ranking: IntentScore[] = this.intents
      .map((name, k) => ({ name, confidence: p[k]!, k }))
      .sort((a, b) => b.confidence - a.confidence || a.k - b.k)
      .map(({ name, confidence }) => ({ name, confidence }));
    return { text, lang, intent: ranking[0] ?? null, ranking, entities };
  }

  /** The features that pushed the best intent (or out-of-scope) most, for debugging a corpus. */
  explain(text: string, limit = 10): { intent: string | null; contributions: FeatureContribution[] } {
    if (this.classifier === null) return { intent: null, contributions: [] };
    const heard = heardText(text, this.lang);
    const tokens = tokenize(heard);
    const resolved = this.resolve(this.matcher.find(heard, tokens), this.globalUsage);
    const spans = resolved.map((r) => ({ entity: r.reading.entity, start: r.match.start, end: r.match.end }));
    const shape = toShape(
      tokens,
      withReferences(heard, tokens, spans, this.lang, this.referenceEntity),
      this.lang,
      this.lexicon,
      true,
      heard,
    );
    const x = this.space.vectorize(shape);
    const p = softmaxInPlace(this.classifier.logits(x), this.temperature);
    let k = 0;
    for (let c = 1; c < p.length; c++) if (p[c]! > p[k]!) k = c;
    const K = this.classifier.numClasses;
    const names = this.space.describe(shape, x);
    const contributions: FeatureContribution[] = [
      { feature: '(bias)', weight: this.classifier.bias[k]! / this.temperature },
    ];
    for (let n = 0; n < x.indices.length; n++) {
      const weight = (x.values[n]! * this.classifier.weights[x.indices[n]! * K + k]!) / this.temperature;
      contributions.push({ feature: names[n]!, weight });
    }
    contributions.sort((a, b) => Math.abs(b.weight) - Math.abs(a.weight) || (a.feature < b.feature ? -1 : 1));
    return { intent: k < this.intents.length ? this.intents[k]! : null, contributions: contributions.slice(0, limit) };
  }
}
