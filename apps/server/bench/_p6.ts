import { join } from 'node:path';
import { modelOracle, planTask, SimulationCache, type FeasibilityOracle } from '@skillflow/core';
import { loadScenarioDir } from '../src/scenario.ts';
import { warmUpPlanner } from '../src/execution/warmup.ts';
const REPO = new URL('../../../', import.meta.url).pathname;
const mrk = loadScenarioDir(join(REPO, 'models/mrk40'));
if (!mrk.ok) throw new Error('x');
const { library, planner } = mrk.value;
const kb = mrk.value.kb;
await warmUpPlanner(kb, library, planner);
const m = modelOracle(kb);
// Like the fleet: answers only by asking (prefetch), no model shortcut.
const oracle: FeasibilityOracle = { name: 'fleet', assess: m.assess, assessAll: m.assessAll! };
const ctx = { kb, library, oracle, config: planner };
const parts = ['Crystalclear 45mm', 'Crystalclear 40mm', 'EdelSilver C'];
const T: Record<string, number> = {};
let last = 0;
const trace = (p: string) => { const now = performance.now(); T[p] = (T[p] ?? 0) + now - last; last = now; };
const rounds = Number(process.argv[2] ?? 3);
let n = 0;
const t0 = performance.now();
for (let r = 0; r < rounds; r++) for (const part of parts) {
  last = performance.now();
  const p = await planTask({ ...ctx, cache: new SimulationCache(), trace }, { task: 'glue_objects', args: { part, workpiece: 'EdelGold B-' } });
  if (p.ok) n++;
}
console.log(n, 'plans', ((performance.now() - t0) / n).toFixed(1), 'ms each', Object.fromEntries(Object.entries(T).map(([k, v]) => [k, (v / n).toFixed(1)])));
