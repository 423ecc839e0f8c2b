// Multinomial logistic regression (softmax regression) with L2 regularisation, trained by plain
// per-example SGD over sparse vectors.
//
// Why SGD and not full-batch gradient descent: a sentence has ~150 non-zero features out of tens of
// thousands, so one example costs ~150 × classes operations, whereas a full-batch step has to touch
// the whole dense weight matrix. The L2 penalty would also make every step dense; the standard
// trick (Bottou, "Stochastic Gradient Descent Tricks", 2012) stores W = scale · U, so the decay
// W ← (1 − ηλ)W is one multiplication of `scale`. The objective is convex, so the result does not
// depend on initialisation, and the seeded shuffle makes it reproducible.
import { Prng } from './prng.ts';
import type { SparseVector } from './features.ts';

/** Gradient entries below this magnitude are skipped (see the backward pass). */
const SKIP_GRADIENT = 1e-4;

export interface LabelledVector {
  readonly x: SparseVector;
  readonly y: number;
  /** Loss weight (default 1); used to balance classes. */
  readonly weight?: number;
}

export interface SoftmaxTrainOptions {
  readonly epochs: number;
  /** Initial step size η₀; decays as η₀ / (1 + η₀λt). */
  readonly learningRate: number;
  /** λ in  mean weighted cross-entropy + λ/2 ‖W‖² (the bias is not penalised). */
  readonly l2: number;
  readonly seed: number;
}

export class SoftmaxModel {
  constructor(
    readonly numFeatures: number,
    readonly numClasses: number,
    /** Row-major by feature: weights[f * numClasses + k], so a sparse row is contiguous. */
    readonly weights: Float64Array,
    readonly bias: Float64Array,
  ) {}

  logits(x: SparseVector, out: Float64Array = new Float64Array(this.numClasses)): Float64Array {
    const K = this.numClasses;
    out.set(this.bias);
    for (let n = 0; n < x.indices.length; n++) {
      const row = x.indices[n]! * K;
      const v = x.values[n]!;
      for (let k = 0; k < K; k++) out[k]! += v * this.weights[row + k]!;
    }
    return out;
  }
}

/** Softmax of logits / temperature, numerically stable, in place. */
export function softmaxInPlace(z: Float64Array, temperature = 1): Float64Array {
  let max = -Infinity;
  for (let k = 0; k < z.length; k++) if (z[k]! > max) max = z[k]!;
  let sum = 0;
  for (let k = 0; k < z.length; k++) {
    const e = Math.exp((z[k]! - max) / temperature);
    z[k] = e;
    sum += e;
  }
  for (let k = 0; k < z.length; k++) z[k]! /= sum;
  return z;
}

export function trainSoftmax(
  data: readonly LabelledVector[],
  numFeatures: number,
  numClasses: number,
  options: SoftmaxTrainOptions,
): SoftmaxModel {
  const K = numClasses;
  const u = new Float64Array(numFeatures * K);
  const bias = new Float64Array(K);
  const p = new Float64Array(K);
  const grad = new Float64Array(K);
  const cls = new Int32Array(K);
  const { learningRate: eta0, l2, epochs } = options;
  const rng = new Prng(options.seed);
  const order = Int32Array.from(data, (_, i) => i);
  let scale = 1;
  let t = 0;
  // Flattened copies: the hot loop then touches only typed arrays (measurably faster in V8 than
  // following object references per example).
  const starts = new Int32Array(data.length + 1);
  for (let i = 0; i < data.length; i++) starts[i + 1] = starts[i]! + data[i]!.x.indices.length;
  const idx = new Int32Array(starts[data.length]!);
  const val = new Float64Array(starts[data.length]!);
  const labels = new Int32Array(data.length);
  const weights = new Float64Array(data.length);
  for (let i = 0; i < data.length; i++) {
    idx.set(data[i]!.x.indices, starts[i]!);
    val.set(data[i]!.x.values, starts[i]!);
    labels[i] = data[i]!.y;
    weights[i] = data[i]!.weight ?? 1;
  }
  for (let epoch = 0; epoch < epochs; epoch++) {
    rng.shuffle(order);
    for (let o = 0; o < order.length; o++) {
      const i = order[o]!;
      const from = starts[i]!;
      const to = starts[i + 1]!;
      const weight = weights[i]!;
      const eta = eta0 / (1 + eta0 * l2 * t++);
      // Forward: p = softmax(scale · Uᵀx + b).
      for (let k = 0; k < K; k++) p[k] = bias[k]!;
      for (let n = from; n < to; n++) {
        const row = idx[n]! * K;
        const v = val[n]! * scale;
        for (let k = 0; k < K; k++) p[k] += v * u[row + k]!;
      }
      softmaxInPlace(p);
      p[labels[i]!] -= 1; // now the gradient of the cross-entropy w.r.t. the logits
      // Only classes with a non-negligible gradient are updated: once the model has learnt an
      // example, almost all of its K gradient entries are ~0, and skipping them saves most of
      // the backward pass.
      let active = 0;
      for (let k = 0; k < K; k++) {
        const g = p[k]! * weight;
        if (g > SKIP_GRADIENT || g < -SKIP_GRADIENT) {
          grad[active] = g;
          cls[active++] = k;
        }
      }
      scale *= 1 - eta * l2;
      const step = eta / scale;
      for (let n = from; n < to; n++) {
        const row = idx[n]! * K;
        const v = val[n]! * step;
        for (let a = 0; a < active; a++) u[row + cls[a]!] -= v * grad[a]!;
      }
      for (let a = 0; a < active; a++) bias[cls[a]!] -= eta * grad[a]!;
      if (scale < 1e-9) {
        for (let j = 0; j < u.length; j++) u[j] *= scale;
        scale = 1;
      }
    }
  }
  for (let j = 0; j < u.length; j++) u[j] *= scale;
  return new SoftmaxModel(numFeatures, K, u, bias);
}
