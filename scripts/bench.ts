// Runs every benchmark of the repository: files named `*.bench.ts` under `packages/*/bench/` and
// `apps/*/bench/`. Each file's default export is a `BenchSuite` (see scripts/benchKit.ts).
// The machines are shared and noisy, so every suite reports ratios against a reference measured in
// the same run; absolute times are printed for orientation only.
import { readdirSync, existsSync, writeFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import { pathToFileURL } from 'node:url';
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

const all: Array<BenchRow & { suite: string }> = [];
for (const file of benchFiles()) {
  const rel = relative(root, file);
  if (only.length && !only.some((o) => rel.includes(o))) continue;
  const suite = (await import(pathToFileURL(file).href)).default as BenchSuite;
  console.log(`\n## ${suite.name}  (${rel})`);
  const rows = await suite.run();
  for (const r of rows) {
    const ratio = r.ratio !== undefined ? `  ratio ${fmt(r.ratio)}× ${r.reference ?? ''}` : '';
    console.log(`  ${r.name.padEnd(58)} ${fmt(r.value).padStart(10)} ${r.unit}${ratio}`);
    all.push({ suite: suite.name, ...r });
  }
}
writeFileSync(join(root, 'bench-results.json'), `${JSON.stringify(all, null, 2)}\n`);
console.log(`\n${all.length} measurements written to bench-results.json`);
