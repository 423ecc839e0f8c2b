// Shared helpers for `npm run bench` suites.
export interface BenchRow {
  readonly name: string;
  readonly value: number;
  readonly unit: string;
  /** Name of the reference measurement this row is compared against, measured in the same run. */
  readonly reference?: string;
  /** value / reference value. */
  readonly ratio?: number;
}

export interface BenchSuite {
  readonly name: string;
  run(): Promise<BenchRow[]>;
}

/** Median wall time in milliseconds of `fn` over `iterations` runs after `warmup` runs. */
export async function medianMs(fn: () => unknown, iterations = 15, warmup = 3): Promise<number> {
  for (let i = 0; i < warmup; i++) await fn();
  const times: number[] = [];
  for (let i = 0; i < iterations; i++) {
    const t0 = performance.now();
    await fn();
    times.push(performance.now() - t0);
  }
  return percentile(times, 50);
}

export function percentile(values: readonly number[], p: number): number {
  if (values.length === 0) return NaN;
  const sorted = [...values].sort((a, b) => a - b);
  const idx = Math.min(sorted.length - 1, Math.max(0, Math.ceil((p / 100) * sorted.length) - 1));
  return sorted[idx]!;
}
