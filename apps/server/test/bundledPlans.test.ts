// The plans of the bundled scenarios stay what they were: every callable task of models/mrk40 and
// models/workshop (and mrk40 with the gold housing at the Workplace, as the bench has it), with
// several argument sets each, planned by branch-and-bound and compared with
// what planTask returned before the search was made faster (plan, costs, runners-up, refusals —
// everything but the search's own statistics). A change of the cost model changes these on
// purpose: then regenerate the file with `SKILLFLOW_WRITE_GOLDEN=1 npx vitest run <this file>`
// and say why in the commit.
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { modelOracle, planTask, type KnowledgeBase, type Parameter, type TaskLibrary } from '@skillflow/core';
import { loadScenarioDir } from '../src/scenario.ts';
import { REPO } from './helpers.ts';

const GOLDEN = join(REPO, 'apps/server/test/fixtures/bundledPlans.golden.json');

function load(name: string) {
  const s = loadScenarioDir(join(REPO, 'models', name));
  if (!s.ok) throw new Error(`${name}: ${JSON.stringify(s.issues)}`);
  return { kb: s.value.kb, library: s.value.library, config: s.value.planner };
}

/** What a parameter may take in the scenario, sorted. */
function candidates(kb: KnowledgeBase, p: Parameter): string[] {
  if (p.type === 'enum') return [...(p.values ?? [])];
  if (p.type === 'location') return [...kb.getLocations()].map((l) => l.id as string).sort();
  if (p.type === 'object')
    return [...kb.getInstances()]
      .filter((i) => p.concepts.every((c) => kb.isA(i.id, c)))
      .map((i) => i.id as string)
      .sort();
  return [];
}

/** Up to `most` argument sets per callable task, spread over the product of the candidates. */
function argumentSets(
  kb: KnowledgeBase,
  library: TaskLibrary,
  most: number,
): { task: string; args: Record<string, string> }[] {
  const out: { task: string; args: Record<string, string> }[] = [];
  for (const id of [...library.ids()].sort()) {
    const entry = library.get(id)!.nodes.find((n) => n.type === 'entry');
    if (entry?.type !== 'entry' || !entry.callable) continue;
    const params = entry.parameters.filter((p) => !p.optional);
    const choices = params.map((p) => candidates(kb, p));
    if (choices.some((c) => c.length === 0)) continue;
    const total = choices.reduce((n, c) => n * c.length, 1);
    const step = Math.max(1, Math.floor(total / most));
    for (let k = 0; k < total && out.filter((x) => x.task === id).length < most; k += step) {
      let rest = k;
      const args: Record<string, string> = {};
      params.forEach((p, i) => {
        args[p.name] = choices[i]![rest % choices[i]!.length]!;
        rest = Math.floor(rest / choices[i]!.length);
      });
      out.push({ task: id, args });
    }
  }
  return out;
}

/** Numbers to 6 decimals, so that the comparison is about the plans and not about float printing. */
function rounded(x: unknown): unknown {
  return JSON.parse(JSON.stringify(x, (_k, v) => (typeof v === 'number' ? Math.round(v * 1e6) / 1e6 : v)));
}

async function summaries(): Promise<Record<string, unknown>> {
  const out: Record<string, unknown> = {};
  // mrk40 also as the bench and the §7.4 tests set it up: the gold housing at the Workplace.
  for (const name of ['mrk40', 'mrk40 (EdelGold B- at Workplace)', 'workshop']) {
    const { kb, library, config } = load(name.split(' ')[0]!);
    if (name !== 'mrk40' && name.startsWith('mrk40')) kb.setProperty('EdelGold B-', 'location', 'Workplace');
    const calls = argumentSets(kb, library, 5);
    // The hard glue case of issue 13 (a metal-gripped housing: the largest search space).
    if (name.startsWith('mrk40'))
      calls.push(
        { task: 'glue_objects', args: { part: 'Crystalclear 40mm', workpiece: 'EdelSilver C' } },
        { task: 'glue_objects', args: { part: 'Crystalclear 45mm', workpiece: 'EdelGold B-' } },
      );
    const ctx = { kb, library, oracle: modelOracle(kb), config };
    for (const call of calls) {
      const p = await planTask(ctx, call);
      const key = `${name} ${call.task} ${JSON.stringify(call.args)}`;
      if (!p.ok) out[key] = { issue: rounded(p.issue) };
      else {
        const { stats: _stats, ...plan } = p.plan;
        out[key] = rounded(plan);
      }
    }
  }
  return out;
}

describe('the bundled scenarios plan as before', () => {
  it('every callable task of mrk40 and workshop, several argument sets each: same plans, costs, runners-up and refusals', async () => {
    const now = await summaries();
    if (process.env['SKILLFLOW_WRITE_GOLDEN']) writeFileSync(GOLDEN, `${JSON.stringify(now, null, 1)}\n`);
    const before = JSON.parse(readFileSync(GOLDEN, 'utf8')) as Record<string, unknown>;
    expect(Object.keys(now).sort()).toEqual(Object.keys(before).sort());
    // Real plans, not only refusals.
    expect(Object.values(now).filter((x) => !(x as { issue?: unknown }).issue).length).toBeGreaterThan(10);
    for (const key of Object.keys(before)) expect(now[key], key).toEqual(before[key]);
  }, 120_000);
});
