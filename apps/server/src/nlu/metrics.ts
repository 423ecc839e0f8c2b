// Engine-independent measures used by evaluate.ts and the tests.

export interface ConfidenceOutcome {
  readonly confidence: number;
  readonly correct: boolean;
}

/**
 * Expected calibration error with equal-width bins: Σ_b |B_b|/n · |accuracy(B_b) − confidence(B_b)|.
 * 0 means "a prediction made with confidence 0.8 is right 80 % of the time".
 */
export function expectedCalibrationError(outcomes: readonly ConfidenceOutcome[], bins = 10): number {
  if (outcomes.length === 0) return 0;
  const n = new Array<number>(bins).fill(0);
  const conf = new Array<number>(bins).fill(0);
  const acc = new Array<number>(bins).fill(0);
  for (const o of outcomes) {
    const b = Math.min(bins - 1, Math.max(0, Math.floor(o.confidence * bins)));
    n[b]! += 1;
    conf[b]! += o.confidence;
    acc[b]! += o.correct ? 1 : 0;
  }
  let ece = 0;
  for (let b = 0; b < bins; b++) if (n[b]! > 0) ece += Math.abs(acc[b]! - conf[b]!) / outcomes.length;
  return ece;
}

/** Nearest-rank percentile (same definition as scripts/benchKit.ts). */
export function percentile(values: readonly number[], p: number): number {
  if (values.length === 0) return NaN;
  const sorted = [...values].sort((a, b) => a - b);
  const idx = Math.min(sorted.length - 1, Math.max(0, Math.ceil((p / 100) * sorted.length) - 1));
  return sorted[idx]!;
}
