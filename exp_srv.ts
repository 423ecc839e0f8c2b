import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { startScenarioServer } from './e2e/harness.ts';
import { generatedTask } from './apps/editor/bench/editor.bench.ts';
const srv = await startScenarioServer('mrk40', () => {});
const data = JSON.parse(generatedTask('x', 300));
const small = JSON.parse(generatedTask('y', 30));
for (let i = 0; i < 12; i++) {
  for (const [n, d] of [['300', data], ['30', small]] as const) {
    const t = performance.now();
    const r = await fetch(`${srv.url}/api/layout`, { method: 'POST', headers: { 'content-type': 'application/json', origin: srv.url }, body: JSON.stringify({ data: d }) });
    const b = await r.json();
    console.log(i, n, r.status, (performance.now() - t).toFixed(0), b.ms?.toFixed(0), b.message ?? '');
  }
}
await srv.stop();
