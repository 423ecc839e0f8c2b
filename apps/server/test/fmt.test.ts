import { cpSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { unifiedDiff } from '../src/unifiedDiff.ts';
import { REPO, runCli } from './helpers.ts';

describe('skillflow fmt', () => {
  it('--check prints a unified diff of what differs and changes nothing; fmt fixes it', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skillflow-fmt-'));
    cpSync(join(REPO, 'models/mrk40'), dir, { recursive: true });
    const file = join(dir, 'tasks/inspect_object.yaml');
    const canonical = readFileSync(file, 'utf8');
    // Written by hand: a flow mapping and a quoted value the canonical form writes plain.
    const hand = canonical.replace(
      '  hand_back:\n    type: turnover\n    next: back\n',
      '  hand_back: { type: turnover, next: "back" }\n',
    );
    writeFileSync(file, hand);
    const check = await runCli(['fmt', '--models', dir, '--check']);
    expect(check.code).toBe(1);
    const shown = join(dir, 'tasks/inspect_object.yaml');
    expect(check.stdout).toBe(
      `${shown}: not in canonical form (skillflow fmt rewrites it so):\n--- ${shown}\n+++ ${shown} (canonical)\n@@ -111,7 +111,9 @@\n` +
        [
          '       - set: defect',
          '         value: "true"',
          '     next: hand_back',
          '-  hand_back: { type: turnover, next: "back" }',
          '+  hand_back:',
          '+    type: turnover',
          '+    next: back',
          '   back:',
          '     type: call',
          '     label: bring the object back to A',
        ].join('\n') +
        '\n',
    );
    expect(readFileSync(file, 'utf8')).toBe(hand);
    const fix = await runCli(['fmt', '--models', dir]);
    expect(fix.code).toBe(0);
    expect(fix.stdout).toBe(`${shown}: rewritten\n`);
    expect(readFileSync(file, 'utf8')).toBe(canonical);
    expect((await runCli(['fmt', '--models', dir, '--check'])).code).toBe(0);
  }, 90_000);

  it('unifiedDiff: hunks with context, separate hunks for far-apart changes, a missing final newline', () => {
    const a = 'a\nb\nc\nd\ne\nf\ng\nh\ni\nj\n';
    const b = 'a\nB\nc\nd\ne\nf\ng\nh\ni\nJ';
    expect(unifiedDiff(a, b, 'x', 'y', 1)).toBe(
      [
        '--- x',
        '+++ y',
        '@@ -1,3 +1,3 @@',
        ' a',
        '-b',
        '+B',
        ' c',
        '@@ -9,2 +9,2 @@',
        ' i',
        '-j',
        '+J',
        '\\ No newline at end of file',
        '',
      ].join('\n'),
    );
    expect(unifiedDiff(a, a, 'x', 'y')).toBe('');
  });
});
