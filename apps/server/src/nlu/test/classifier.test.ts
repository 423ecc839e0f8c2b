import { describe, expect, it } from 'vitest';
import { fitTemperature, negativeLogLikelihood, type CalibrationSample } from '../embedded/calibration.ts';
import { FeatureSpace, toShape } from '../embedded/features.ts';
import { tokenize } from '@skillflow/core';
import { Prng } from '../embedded/prng.ts';
import { softmaxInPlace, trainSoftmax } from '../embedded/softmax.ts';
import { expectedCalibrationError } from '../metrics.ts';

const shapeOf = (text: string, spans: Array<{ entity: string; start: number; end: number }> = []) =>
  toShape(tokenize(text), spans);

describe('features', () => {
  it('replaces entity spans by one placeholder token each', () => {
    const text = 'bring me the EdelGold B- and the clock';
    const shape = shapeOf(text, [
      { entity: 'object', start: 13, end: 24 },
      { entity: 'object', start: 33, end: 38 },
    ]);
    expect(shape.map((t) => t.folded)).toEqual(['bring', 'me', 'the', '__object__', 'and', 'the', '__object__']);
  });

  it('maps an inflected or misspelt word onto features shared with the known form', () => {
    const space = FeatureSpace.build([shapeOf('bring mir das Uhrwerk')]);
    const known = space.vectorize(shapeOf('bring mir das Uhrwerk'));
    const inflected = space.vectorize(shapeOf('bringe mir das Uhrwerk'));
    const overlap = [...inflected.indices].filter((i) => known.indices.includes(i)).length;
    expect(overlap).toBeGreaterThan(inflected.indices.length / 2);
    expect(space.correct('brnig')).toBe('bring');
    expect(space.correct('xyzzy')).toBeUndefined();
  });

  it('keeps a mostly unknown sentence short instead of normalising it up', () => {
    const space = FeatureSpace.build([shapeOf('bring me the clock')]);
    const norm = (text: string) => Math.hypot(...space.vectorize(shapeOf(text)).values);
    expect(norm('qwzx plorf bring vrrk')).toBeLessThan(norm('bring me the clock'));
  });
});

describe('softmax regression', () => {
  it('learns a separable problem and is deterministic', () => {
    const data = [
      { x: { indices: Int32Array.of(0), values: Float64Array.of(1) }, y: 0 },
      { x: { indices: Int32Array.of(1), values: Float64Array.of(1) }, y: 1 },
      { x: { indices: Int32Array.of(2), values: Float64Array.of(1) }, y: 2 },
    ];
    const opts = { epochs: 200, learningRate: 0.5, l2: 1e-4, seed: 3 };
    const model = trainSoftmax(data, 3, 3, opts);
    for (const { x, y } of data) {
      const p = softmaxInPlace(model.logits(x));
      expect(p.indexOf(Math.max(...p))).toBe(y);
      expect(p[y]).toBeGreaterThan(0.9);
    }
    expect(trainSoftmax(data, 3, 3, opts).weights).toEqual(model.weights);
  });
});

describe('temperature scaling', () => {
  it('recovers the temperature that generated the labels', () => {
    // Logits z, labels drawn from softmax(z / 2): the NLL-optimal temperature is about 2.
    const rng = new Prng(9);
    const samples: CalibrationSample[] = [];
    for (let i = 0; i < 4000; i++) {
      const logits = Float64Array.from({ length: 4 }, () => rng.next() * 8);
      const p = softmaxInPlace(Float64Array.from(logits), 2);
      let r = rng.next();
      let label = 0;
      while (label < 3 && r > p[label]!) r -= p[label++]!;
      samples.push({ logits, label });
    }
    const t = fitTemperature(samples);
    expect(t).toBeGreaterThan(1.7);
    expect(t).toBeLessThan(2.3);
    expect(negativeLogLikelihood(samples, t)).toBeLessThan(negativeLogLikelihood(samples, 1));
    expect(fitTemperature([])).toBe(1);
  });

  it('measures expected calibration error', () => {
    expect(expectedCalibrationError([])).toBe(0);
    // Always 90 % sure, right 9 times out of 10: calibrated.
    const calibrated = Array.from({ length: 10 }, (_, i) => ({ confidence: 0.9, correct: i < 9 }));
    expect(expectedCalibrationError(calibrated)).toBeCloseTo(0, 10);
    // Always 90 % sure, right half the time: off by 0.4.
    const overconfident = Array.from({ length: 10 }, (_, i) => ({ confidence: 0.9, correct: i < 5 }));
    expect(expectedCalibrationError(overconfident)).toBeCloseTo(0.4, 10);
  });
});
