import { existsSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { formatIssue, loadTaskFile, saveTaskFile } from '@skillflow/core';
import { unifiedDiff } from './unifiedDiff.ts';

/**
 * `skillflow fmt --models DIR [--check]`: task files in canonical form (what the editor writes), so
 * hand edits and saves never fight. `--check` changes nothing: it prints a unified diff of what
 * `fmt` would change and exits 1 when there is any.
 */
export function fmtCommand(args: readonly string[], out = process.stdout, err = process.stderr): number {
  const { values } = parseArgs({
    args: [...args],
    options: { models: { type: 'string' }, check: { type: 'boolean' } },
    strict: true,
  });
  if (!values.models) {
    err.write('skillflow fmt: --models DIR is required\n');
    return 2;
  }
  const dir = join(resolve(values.models), 'tasks');
  if (!existsSync(dir)) {
    err.write(`skillflow fmt: no tasks folder in ${values.models}\n`);
    return 1;
  }
  let failed = 0;
  let changed = 0;
  for (const name of readdirSync(dir)
    .filter((f) => f.endsWith('.yaml'))
    .sort()) {
    const path = join(dir, name);
    const shown = join(values.models, 'tasks', name);
    const text = readFileSync(path, 'utf8');
    const r = loadTaskFile({ path: shown, text });
    if (!r.ok) {
      for (const issue of r.issues) err.write(`${formatIssue(issue)}\n`);
      failed++;
      continue;
    }
    const canonical = saveTaskFile(r.value.task);
    if (canonical === text) continue;
    changed++;
    if (values.check)
      out.write(
        `${shown}: not in canonical form (skillflow fmt rewrites it so):\n${unifiedDiff(text, canonical, `${shown}`, `${shown} (canonical)`)}`,
      );
    else {
      writeFileSync(path, canonical);
      out.write(`${shown}: rewritten\n`);
    }
  }
  return failed ? 1 : values.check && changed ? 1 : 0;
}
