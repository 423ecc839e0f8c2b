// Runs every benchmark of the repository: files named `*.bench.ts` under `packages/*/bench/` and
// `apps/*/bench/`. Each file's default export is a `BenchSuite` (see scripts/benchKit.ts).
// The machines are shared and noisy, so every suite reports ratios against a reference measured in
// the same run; absolute times are printed for orientation only.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, relative } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import type { BenchSuite, BenchRow } from './benchKit.ts';

const root = new URL('..', import.meta.url).pathname;
const only = process.argv.slice(2);

function benchFiles(): string[] {
  const files: string[] = [];
  for (const group of ['packages', 'apps']) {
    const groupDir = join(root, group);
    for (const pkg of readdirSync(groupDir)) {
      const dir = join(groupDir, pkg, 'bench');
      if (!existsSync(dir)) continue;
      for (const f of readdirSync(dir)) if (f.endsWith('.bench.ts')) files.push(join(dir, f));
    }
  }
  return files.sort();
}

function fmt(n: number): string {
  if (!Number.isFinite(n)) return String(n);
  if (Math.abs(n) >= 100) return n.toFixed(0);
  if (Math.abs(n) >= 1) return n.toFixed(2);
  return n.toPrecision(3);
}

/**
 * Runs one suite and prints its rows. Told `BENCH_ROWS`, also writes them there as JSON (the parent's
 * way of collecting them).
 */
async function runSuite(file: string): Promise<Array<BenchRow & { suite: string }>> {
  const rel = relative(root, file);
  const suite = (await import(pathToFileURL(file).href)).default as BenchSuite;
  console.log(`\n## ${suite.name}  (${rel})`);
  const rows = await suite.run();
  for (const r of rows) {
    const ratio = r.ratio !== undefined ? `  ratio ${fmt(r.ratio)}× ${r.reference ?? ''}` : '';
    console.log(`  ${r.name.padEnd(58)} ${fmt(r.value).padStart(10)} ${r.unit}${ratio}`);
  }
  return rows.map((r) => ({ suite: suite.name, ...r }));
}

/**
 * Each suite in a process of its own: a suite measured after others ran in the same process
 * inherits their heap and the runtime's compiled code — planning ship_object took 5.35 ms p50
 * after the NLU suite had trained its models, and 2.54 ms alone. A suite's figures must not
 * depend on which suites ran before it.
 */
function runInChild(file: string): Array<BenchRow & { suite: string }> {
  const out = join(mkdtempSync(join(tmpdir(), 'skillflow-bench-')), 'rows.json');
  const child = spawnSync(process.execPath, [...process.execArgv, fileURLToPath(import.meta.url)], {
    stdio: 'inherit',
    env: { ...process.env, BENCH_SUITE: file, BENCH_ROWS: out },
  });
  if (child.status !== 0 || !existsSync(out))
    throw new Error(`${relative(root, file)}: the suite's process ended with ${child.status ?? child.signal}`);
  return JSON.parse(readFileSync(out, 'utf8')) as Array<BenchRow & { suite: string }>;
}

const suiteFile = process.env['BENCH_SUITE'];
if (suiteFile) {
  const rows = await runSuite(suiteFile);
  if (process.env['BENCH_ROWS']) writeFileSync(process.env['BENCH_ROWS'], JSON.stringify(rows));
} else {
  const all: Array<BenchRow & { suite: string }> = [];
  for (const file of benchFiles()) {
    const rel = relative(root, file);
    if (only.length && !only.some((o) => rel.includes(o))) continue;
    all.push(...runInChild(file));
  }
  writeFileSync(join(root, 'bench-results.json'), `${JSON.stringify(all, null, 2)}\n`);
  console.log(`\n${all.length} measurements written to bench-results.json`);
}
