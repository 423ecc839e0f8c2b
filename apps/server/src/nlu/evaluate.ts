// Engine-independent evaluation on a held-out list: the bench runs it on our fixture corpus now and
// on the scenarios' own held-out sets later, for the embedded engine and any adapter alike.
import type { NluEngine } from './engine.ts';
import { expectedCalibrationError, percentile, type ConfidenceOutcome } from './metrics.ts';
import { confidenceBand, type EntitySpan, type NluParse, type TrainingCorpus } from '@skillflow/core';

export interface HeldOutExample {
  readonly text: string;
  readonly lang: string;
  /** Expected intent; null means the utterance is out of scope. */
  readonly intent: string | null;
  /** Expected entities; when omitted the example is not scored for entities. */
  readonly entities?: readonly EntitySpan[];
}

export interface EntityScores {
  readonly precision: number;
  readonly recall: number;
  readonly f1: number;
  readonly truePositives: number;
  readonly falsePositives: number;
  readonly falseNegatives: number;
}

export interface EvaluationError {
  readonly text: string;
  readonly lang: string;
  readonly expected: string | null;
  readonly predicted: string | null;
  readonly confidence: number;
}

export interface EvaluationReport {
  readonly engine: string;
  /** Wall time of `engine.train` (0 when `train: false`). */
  readonly trainMs: number;
  readonly examples: number;
  /**
   * Share of held-out examples whose predicted intent is the expected one, where an utterance the
   * dialogue would turn away (its confidence band, §5.2.3) counts as predicted out of scope (null).
   */
  readonly accuracy: number;
  readonly accuracyByLang: Readonly<Record<string, number>>;
  /** An entity counts as found when entity type, canonical value, start and end all agree. */
  readonly entities: EntityScores;
  /** Of the predicted label's confidence (for "out of scope": 1 − Σ ranking). */
  readonly ece: number;
  readonly latencyMs: { readonly p50: number; readonly p95: number; readonly p99: number; readonly max: number };
  readonly errors: readonly EvaluationError[];
}

export interface EvaluateOptions {
  /** Train the engine on `corpus` first (default true). */
  readonly train?: boolean;
  /** Untimed parses before measuring latency, so JIT warm-up does not count (default 20). */
  readonly warmup?: number;
  /** Extra timed passes over the held-out list for steadier latency percentiles (default 0). */
  readonly extraLatencyPasses?: number;
}

function predictedConfidence(parse: NluParse): number {
  if (confidenceBand(parse) !== 'rephrase') return parse.intent!.confidence;
  const inScope = parse.ranking.reduce((s, r) => s + r.confidence, 0);
  return Math.min(1, Math.max(0, 1 - inScope));
}

function entityKey(e: EntitySpan): string {
  return `${e.entity}\u0000${e.value}\u0000${e.start}\u0000${e.end}`;
}

export async function evaluateEngine(
  engine: NluEngine,
  corpus: TrainingCorpus | readonly TrainingCorpus[],
  heldOut: readonly HeldOutExample[],
  options: EvaluateOptions = {},
): Promise<EvaluationReport> {
  const corpora: readonly TrainingCorpus[] = Array.isArray(corpus) ? corpus : [corpus as TrainingCorpus];
  let trainMs = 0;
  if (options.train !== false) {
    const t0 = performance.now();
    await engine.train(corpora);
    trainMs = performance.now() - t0;
  }
  const warmup = Math.min(options.warmup ?? 20, heldOut.length);
  for (let i = 0; i < warmup; i++) await engine.parse(heldOut[i]!.text, heldOut[i]!.lang);

  const latencies: number[] = [];
  const outcomes: ConfidenceOutcome[] = [];
  const errors: EvaluationError[] = [];
  const perLang = new Map<string, { n: number; correct: number }>();
  let correct = 0;
  let tp = 0;
  let fp = 0;
  let fn = 0;
  for (const ex of heldOut) {
    const t0 = performance.now();
    const parse = await engine.parse(ex.text, ex.lang);
    latencies.push(performance.now() - t0);
    const predicted = confidenceBand(parse) === 'rephrase' ? null : (parse.intent?.name ?? null);
    const confidence = predictedConfidence(parse);
    const ok = predicted === ex.intent;
    outcomes.push({ confidence, correct: ok });
    if (ok) correct++;
    else errors.push({ text: ex.text, lang: ex.lang, expected: ex.intent, predicted, confidence });
    const lang = perLang.get(ex.lang) ?? { n: 0, correct: 0 };
    perLang.set(ex.lang, { n: lang.n + 1, correct: lang.correct + (ok ? 1 : 0) });
    if (ex.entities !== undefined) {
      const gold = new Set(ex.entities.map(entityKey));
      const found = new Set(parse.entities.map(entityKey));
      for (const k of found)
        if (gold.has(k)) tp++;
        else fp++;
      for (const k of gold) if (!found.has(k)) fn++;
    }
  }
  for (let pass = 0; pass < (options.extraLatencyPasses ?? 0); pass++) {
    for (const ex of heldOut) {
      const t0 = performance.now();
      await engine.parse(ex.text, ex.lang);
      latencies.push(performance.now() - t0);
    }
  }
  const precision = tp + fp === 0 ? 1 : tp / (tp + fp);
  const recall = tp + fn === 0 ? 1 : tp / (tp + fn);
  return {
    engine: engine.kind,
    trainMs,
    examples: heldOut.length,
    accuracy: heldOut.length === 0 ? NaN : correct / heldOut.length,
    accuracyByLang: Object.fromEntries([...perLang].map(([lang, s]) => [lang, s.correct / s.n])),
    entities: {
      precision,
      recall,
      f1: precision + recall === 0 ? 0 : (2 * precision * recall) / (precision + recall),
      truePositives: tp,
      falsePositives: fp,
      falseNegatives: fn,
    },
    ece: expectedCalibrationError(outcomes),
    latencyMs: {
      p50: percentile(latencies, 50),
      p95: percentile(latencies, 95),
      p99: percentile(latencies, 99),
      max: latencies.length === 0 ? NaN : Math.max(...latencies),
    },
    errors,
  };
}
