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
