import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { launchBrowser, openContext, startScenarioServer } from './e2e/harness.ts';
import { generatedTask } from './apps/editor/bench/editor.bench.ts';
const srv = await startScenarioServer('mrk40', (dir) => {
  writeFileSync(join(dir, 'tasks/bench_300.yaml'), generatedTask('bench_300', 300));
  writeFileSync(join(dir, 'tasks/bench_30.yaml'), generatedTask('bench_30', 30));
});
const browser = await launchBrowser();
for (const task of ['bench_30', 'bench_300', 'bench_300']) {
  const xs: number[] = []; const ls: number[] = [];
  for (let r = 0; r < 6; r++) {
    const { context, page } = await openContext(browser);
    page.on('console', (m) => m.type() === 'error' && console.log('page error', m.text()));
    await page.goto(`${srv.url}/tasks/${task}`);
    await page.waitForFunction(() => performance.getEntriesByName('skillflow:drawn').length > 0);
    const [a, b] = await page.evaluate(() => [performance.getEntriesByName('skillflow:drawn')[0].startTime, performance.getEntriesByName('skillflow:layout')[0]?.duration ?? -1]);
    xs.push(a); ls.push(b);
    await context.close();
  }
  console.log(task, xs.map((x) => x.toFixed(0)).join(' '), '| layout', ls.map((x) => x.toFixed(0)).join(' '));
}
await browser.close(); await srv.stop();
