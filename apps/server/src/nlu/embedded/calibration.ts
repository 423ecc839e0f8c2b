// Temperature scaling (Guo et al., "On Calibration of Modern Neural Networks", 2017): one scalar T
// divides all logits. It never changes the ranking, only how peaked the probabilities are, and a
// single parameter cannot overfit a small held-out split the way per-class (Platt / vector)
// scaling can.
//
// NLL(β) with β = 1/T is  mean(−β·z_y + log Σ exp(β·z)),  a convex function of β (log-sum-exp of
// linear functions). So it is unimodal in log β as well and a golden-section search finds the
// minimum deterministically, without a learning rate to tune.

export interface CalibrationSample {
  readonly logits: Float64Array;
  readonly label: number;
}

const MIN_T = 0.05;
const MAX_T = 20;
// 0.618^40 · ln(400) ≈ 3e-8: far below any difference that matters.
const ITERATIONS = 40;

/** Mean negative log-likelihood of the labels under softmax(logits / temperature). */
export function negativeLogLikelihood(samples: readonly CalibrationSample[], temperature: number): number {
  if (samples.length === 0) return 0;
  const beta = 1 / temperature;
  let total = 0;
  for (const { logits, label } of samples) {
    let max = -Infinity;
    for (const z of logits) if (beta * z > max) max = beta * z;
    let sum = 0;
    for (const z of logits) sum += Math.exp(beta * z - max);
    total += max + Math.log(sum) - beta * logits[label]!;
  }
  return total / samples.length;
}

/** The temperature in [0.05, 20] minimising the NLL; 1 when there is nothing to fit on. */
export function fitTemperature(samples: readonly CalibrationSample[]): number {
  if (samples.length === 0) return 1;
  const f = (logT: number): number => negativeLogLikelihood(samples, Math.exp(logT));
  const ratio = (Math.sqrt(5) - 1) / 2;
  let lo = Math.log(MIN_T);
  let hi = Math.log(MAX_T);
  let a = hi - ratio * (hi - lo);
  let b = lo + ratio * (hi - lo);
  let fa = f(a);
  let fb = f(b);
  for (let i = 0; i < ITERATIONS; i++) {
    if (fa <= fb) {
      hi = b;
      b = a;
      fb = fa;
      a = hi - ratio * (hi - lo);
      fa = f(a);
    } else {
      lo = a;
      a = b;
      fa = fb;
      b = lo + ratio * (hi - lo);
      fb = f(b);
    }
  }
  return Math.exp((lo + hi) / 2);
}

/** A sample for the in-scope calibration: the classifier's in-scope log-odds and whether it was in scope. */
export interface ScopeSample {
  readonly z: number;
  readonly inScope: boolean;
}

export interface PlattScaling {
  readonly a: number;
  readonly b: number;
}

/**
 * Platt scaling of the in-scope log-odds, P(in scope) = σ(a·z + b), fitted by Newton's method on
 * the held-out folds with both classes weighted equally (how often workers say something out of
 * scope is not something a template corpus knows). Two parameters, a convex loss, a fixed number of
 * damped steps: deterministic and cannot overfit.
 */
export function fitPlatt(samples: readonly ScopeSample[]): PlattScaling {
  const pos = samples.filter((s) => s.inScope).length;
  const neg = samples.length - pos;
  if (pos === 0 || neg === 0) return { a: 1, b: 0 };
  const wPos = samples.length / (2 * pos);
  const wNeg = samples.length / (2 * neg);
  let a = 1;
  let b = 0;
  const L2 = 1e-3;
  for (let iter = 0; iter < 50; iter++) {
    let ga = L2 * a;
    let gb = 0;
    let haa = L2;
    let hab = 0;
    let hbb = 1e-9;
    for (const s of samples) {
      const w = s.inScope ? wPos : wNeg;
      const p = 1 / (1 + Math.exp(-(a * s.z + b)));
      const r = p - (s.inScope ? 1 : 0);
      ga += w * r * s.z;
      gb += w * r;
      const h = w * p * (1 - p);
      haa += h * s.z * s.z;
      hab += h * s.z;
      hbb += h;
    }
    const det = haa * hbb - hab * hab;
    if (!(det > 0)) break;
    const da = (hbb * ga - hab * gb) / det;
    const db = (haa * gb - hab * ga) / det;
    a -= da;
    b -= db;
    if (Math.abs(da) + Math.abs(db) < 1e-9) break;
  }
  if (!Number.isFinite(a) || !Number.isFinite(b)) return { a: 1, b: 0 };
  if (a >= MIN_SLOPE && a <= MAX_SLOPE) return { a, b };
  // The folds are (nearly) separable: the template sentences are far from the negatives, so the
  // likelihood wants an ever steeper step and P(in scope) would flip from 0 to 1 on one word of a
  // real paraphrase. The slope is bounded and the offset fitted again for it.
  a = Math.min(MAX_SLOPE, Math.max(MIN_SLOPE, a));
  // Σ w·(σ(a·z + b) − y) grows with b: bisection finds its zero without overshooting.
  const excess = (bb: number) => {
    let g = 0;
    for (const s of samples)
      g += (s.inScope ? wPos : wNeg) * (1 / (1 + Math.exp(-(a * s.z + bb))) - (s.inScope ? 1 : 0));
    return g;
  };
  let lo = -50;
  let hi = 50;
  for (let iter = 0; iter < 60; iter++) {
    const mid = (lo + hi) / 2;
    if (excess(mid) > 0) hi = mid;
    else lo = mid;
  }
  return { a, b: (lo + hi) / 2 };
}

const MIN_SLOPE = 0.25;
const MAX_SLOPE = 2;
