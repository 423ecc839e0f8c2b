// Node kinds are declared once (STYLE.md §6 rule 8): no code outside `packages/core/src/task/kinds/`
// switches on a node's type. A new kind is one new module, not edits in six files.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';
import { NODE_TYPES } from '@skillflow/core';
import { REPO } from './helpers.ts';

const ROOTS = ['packages/core/src', 'packages/nlu-export/src', 'apps/server/src'];
const KINDS_DIR = 'packages/core/src/task/kinds/';

/**
 * The only places a node-kind name may appear in a `case` or a type comparison, and why: they are
 * not about task nodes.
 */
const EXCEPTIONS: readonly { readonly under: string; readonly kind: string; readonly why: string }[] = [
  {
    under: 'packages/core/src/expr/',
    kind: 'call',
    why: "the expression language's function-call syntax node (`Expr.kind === 'call'`), not a call node",
  },
];

const alternatives = NODE_TYPES.join('|');
const PATTERNS = [
  new RegExp(`case\\s*['"](${alternatives})['"]\\s*:`, 'g'),
  new RegExp(`\\.type\\s*[!=]==?\\s*['"](${alternatives})['"]`, 'g'),
  new RegExp(`['"](${alternatives})['"]\\s*[!=]==?\\s*[\\w.]+\\.type\\b`, 'g'),
];

/** Every `case 'robot':` or `x.type === 'robot'` in a text, as [kind, line]. */
function kindSwitches(text: string): [string, number][] {
  const out: [string, number][] = [];
  for (const p of PATTERNS)
    for (const m of text.matchAll(p)) out.push([m[1]!, text.slice(0, m.index).split('\n').length]);
  return out;
}

function sources(dir: string): string[] {
  const out: string[] = [];
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) out.push(...sources(path));
    else if (/\.tsx?$/.test(name) && !/\.test\.tsx?$/.test(name)) out.push(path);
  }
  return out;
}

describe('node kinds are declared once', () => {
  it('recognises a switch or a comparison on a node kind', () => {
    expect(kindSwitches("switch (n.type) {\n  case 'robot':\n")).toEqual([['robot', 2]]);
    expect(kindSwitches("if (node.type !== 'selector' && 'parallel' === n.type) …")).toEqual([
      ['selector', 1],
      ['parallel', 1],
    ]);
    expect(kindSwitches("if (p.type === 'object') …; case 'set':")).toEqual([]);
  });

  it(`no code outside ${KINDS_DIR} switches on node kinds`, () => {
    const found: string[] = [];
    const used = new Set<(typeof EXCEPTIONS)[number]>();
    for (const root of ROOTS) {
      for (const file of sources(join(REPO, root))) {
        const rel = relative(REPO, file).split('\\').join('/');
        if (rel.startsWith(KINDS_DIR)) continue;
        for (const [kind, line] of kindSwitches(readFileSync(file, 'utf8'))) {
          const exception = EXCEPTIONS.find((e) => rel.startsWith(e.under) && e.kind === kind);
          if (exception) used.add(exception);
          else found.push(`${rel}:${line}: '${kind}' (use the node-kind registry: kindOf(node).…)`);
        }
      }
    }
    expect(found).toEqual([]);
    // An exception nobody needs any more goes.
    expect(EXCEPTIONS.filter((e) => !used.has(e))).toEqual([]);
  });
});
