// The editor in real Chromium against the real server: opening (fetch, parse, automatic layout
// with elkjs in the server's warm layout thread, first render) of a generated 300-node task, beside the same for a 30-node task in
// the same run, and a save round trip (edit → PUT → saved) beside a plain GET of the task.
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Browser } from 'playwright-core';
import { percentile, type BenchRow, type BenchSuite } from '../../../scripts/benchKit.ts';
import { launchBrowser, openContext, startScenarioServer } from '../../../e2e/harness.ts';
import { EditorPage } from '../../../e2e/pages/EditorPage.ts';

const RUNS = 7;

/**
 * A valid task of `size` nodes without positions (so opening lays it out): an entry, then segments
 * of grab → if → log, every tenth segment a skill selector with two grab branches, and an end.
 */
export function generatedTask(id: string, size: number): string {
  const nodes: Record<string, unknown> = {};
  const segments = Math.floor((size - 2) / 3);
  const pads = size - 2 - segments * 3;
  const seg = (i: number) => (i < segments ? (i % 10 === 9 ? `s${i}_sel` : `s${i}_go`) : pads > 0 ? 'pad0' : 'done');
  nodes['start'] = {
    type: 'entry',
    parameters: { object: { type: 'object', concepts: ['GraspableEntity'] } },
    next: seg(0),
  };
  const grab = (next: string) => ({
    type: 'robot',
    skill: 'grab',
    location: 'Storage',
    inputs: { object: 'object' },
    next,
  });
  for (let i = 0; i < segments; i++) {
    if (i % 10 === 9) {
      nodes[`s${i}_sel`] = { type: 'selector', branches: [`s${i}_a`, `s${i}_b`], next: seg(i + 1) };
      nodes[`s${i}_a`] = grab(seg(i + 1));
      nodes[`s${i}_b`] = {
        type: 'robot',
        skill: 'grab',
        location: 'Workplace',
        inputs: { object: 'object' },
        next: seg(i + 1),
      };
    } else {
      nodes[`s${i}_go`] = grab(`s${i}_check`);
      nodes[`s${i}_check`] = {
        type: 'if',
        condition: 'object.location == location("Storage")',
        // biome-ignore lint/suspicious/noThenProperty: `then` is the if-node's branch in the task file format (thesis: if/then/else); these objects are never awaited
        then: seg(i + 1),
        else: `s${i}_log`,
      };
      nodes[`s${i}_log`] = { type: 'log', message: `segment ${i}: {object}`, next: seg(i + 1) };
    }
  }
  for (let k = 0; k < pads; k++)
    nodes[`pad${k}`] = { type: 'log', message: 'padding', next: k + 1 < pads ? `pad${k + 1}` : 'done' };
  nodes['done'] = { type: 'end' };
  // JSON is YAML: the server reads it like any hand-written task file.
  return `${JSON.stringify({ id, nodes }, null, 1)}\n`;
}

async function openTimes(
  browser: Browser,
  url: string,
  task: string,
  nodes: number,
): Promise<{ total: number[]; layout: number[]; inView: number }> {
  const total: number[] = [];
  const layout: number[] = [];
  let shown = 0;
  for (let run = 0; run <= RUNS; run++) {
    const { context, page } = await openContext(browser);
    await page.goto(`${url}/tasks/${task}`);
    await page.waitForFunction(() => performance.getEntriesByName('skillflow:drawn').length > 0);
    // Measured in the page: from the start of navigation to the first frame with the task in view.
    const [elapsed, l, drawn, inView, start] = await page.evaluate(() => {
      const mark = performance.getEntriesByName('skillflow:drawn')[0] as PerformanceMark;
      const detail = mark.detail as { nodes: number; inView: number };
      return [
        mark.startTime,
        performance.getEntriesByName('skillflow:layout')[0]?.duration ?? NaN,
        detail.nodes,
        detail.inView,
        document.querySelector('[data-testid="canvas.node.start"]') ? 1 : 0,
      ];
    });
    // Honest only if the whole task was opened and what the planner looks at, its start, is drawn.
    if (drawn !== nodes || !start || inView < Math.min(nodes, 3))
      throw new Error(`opened ${drawn} of ${nodes} nodes, ${inView} drawn in view, start ${start ? '' : 'not '}drawn`);
    if (run > 0) {
      total.push(elapsed);
      layout.push(l);
      shown = inView;
    }
    await context.close();
  }
  return { total, layout, inView: shown };
}

const suite: BenchSuite = {
  name: 'Editor in Chromium (open and lay out, save round trip)',
  async run(): Promise<BenchRow[]> {
    // The server reads the task files when it starts: write them into the copy first.
    const withTasks = await startScenarioServer('mrk40', (dir) => {
      writeFileSync(join(dir, 'tasks/bench_300.yaml'), generatedTask('bench_300', 300));
      writeFileSync(join(dir, 'tasks/bench_30.yaml'), generatedTask('bench_30', 30));
    });
    const browser = await launchBrowser();
    try {
      const small = await openTimes(browser, withTasks.url, 'bench_30', 30);
      const big = await openTimes(browser, withTasks.url, 'bench_300', 300);
      const p50 = (xs: number[]) => percentile(xs, 50);

      // Save round trip on the big task: one edit, Save, until the status says saved.
      const { context, page } = await openContext(browser);
      const editor = new EditorPage(page, withTasks.url);
      await editor.open('bench_300');
      await editor.selectNode('s0_go');
      const saves: number[] = [];
      const gets: number[] = [];
      for (let run = 0; run <= RUNS; run++) {
        await editor.setField('label', `label ${run}`);
        await editor.waitUnsaved();
        const t0 = performance.now();
        await editor.save();
        await editor.waitSaved();
        const dt = performance.now() - t0;
        const get = await page.evaluate(async () => {
          const t = performance.now();
          await (await fetch('/api/library/bench_300')).json();
          return performance.now() - t;
        });
        if (run > 0) {
          saves.push(dt);
          gets.push(get);
        }
      }
      await context.close();
      return [
        { name: 'open 30-node task (navigation start → laid out and drawn) p50', value: p50(small.total), unit: 'ms' },
        {
          name: 'open 300-node task (navigation start → laid out and drawn) p50',
          value: p50(big.total),
          unit: 'ms',
          reference: '30-node task',
          ratio: p50(big.total) / p50(small.total),
        },
        { name: '  300-node task: nodes rendered on opening (those in view)', value: big.inView, unit: 'nodes' },
        {
          name: '  of which the layout request (POST /api/layout, elkjs), 30 nodes p50',
          value: p50(small.layout),
          unit: 'ms',
        },
        {
          name: '  of which the layout request, 300 nodes p50',
          value: p50(big.layout),
          unit: 'ms',
          reference: 'layout of 30 nodes',
          ratio: p50(big.layout) / p50(small.layout),
        },
        {
          name: 'open 300-node task p50 against the 1 s goal',
          value: p50(big.total) / 1000,
          unit: 's',
          reference: 'goal 1 s',
          ratio: p50(big.total) / 1000,
        },
        // The machine is shared: the fastest run shows what the editor needs when it gets the cores.
        {
          name: 'open 300-node task, fastest of the runs',
          value: Math.min(...big.total),
          unit: 'ms',
          reference: 'fastest 30-node open',
          ratio: Math.min(...big.total) / Math.min(...small.total),
        },
        { name: '  of which the layout request, fastest of the runs', value: Math.min(...big.layout), unit: 'ms' },
        {
          name: 'save round trip, 300-node task (click → saved) p50',
          value: p50(saves),
          unit: 'ms',
          reference: 'GET of the same task from the page',
          ratio: p50(saves) / p50(gets),
        },
        { name: 'GET /api/library/:id of the 300-node task from the page p50', value: p50(gets), unit: 'ms' },
      ];
    } finally {
      await browser.close();
      await withTasks.stop();
    }
  },
};

export default suite;
