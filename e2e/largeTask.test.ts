import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { parse } from 'yaml';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { taskFromFileData } from '@skillflow/core';
import { launchBrowser, openContext, startScenarioServer, type ScenarioServer } from './harness.ts';
import { EditorPage } from './pages/EditorPage.ts';
import { generatedTask } from '../apps/editor/bench/editor.bench.ts';
import { toFlow } from '../apps/editor/src/canvas/toFlow.ts';

const SIZE = 300;
const TASK = generatedTask('big_task', SIZE);

/** Every drawn card's handles as the page lays them out, relative to the card, in flow units. */
function drawnHandles(page: Page) {
  return page.evaluate(() => {
    const vp = document.querySelector('.react-flow__viewport') as HTMLElement;
    const zoom = Number(/scale\(([\d.]+)\)/.exec(vp.style.transform)![1]);
    const out: Record<string, { id: string; x: number; y: number; width: number; height: number }[]> = {};
    for (const n of Array.from(document.querySelectorAll('.react-flow__node-task')) as HTMLElement[]) {
      const nb = n.getBoundingClientRect();
      out[n.dataset['id']!] = (Array.from(n.querySelectorAll('.react-flow__handle')) as HTMLElement[]).map((h) => {
        const b = h.getBoundingClientRect();
        return {
          id: h.dataset['handleid']!,
          x: Math.round((b.left - nb.left) / zoom),
          y: Math.round((b.top - nb.top) / zoom),
          width: Math.round(b.width / zoom),
          height: Math.round(b.height / zoom),
        };
      });
    }
    return out;
  });
}

describe('a large task in the editor', { timeout: 120_000 }, () => {
  let server: ScenarioServer;
  let browser: Browser;
  beforeAll(async () => {
    [server, browser] = await Promise.all([
      startScenarioServer('mrk40', (dir) => writeFileSync(join(dir, 'tasks/big_task.yaml'), TASK)),
      launchBrowser(),
    ]);
  });
  afterAll(async () => {
    await browser?.close();
    await server?.stop();
  });

  it('opens at its start drawing only what is in view, and edges meet handles where the cards draw them', async () => {
    const { context, page, errors } = await openContext(browser);
    const editor = new EditorPage(page, server.url);
    await editor.open('big_task');
    await editor.node('start').waitFor();
    // The whole task is open (the status bar counts it), but only the cards in view are in the page.
    await expect.poll(() => page.getByText(`${SIZE} nodes`).count()).toBe(1);
    const shown = await page.locator('.react-flow__node').count();
    expect(shown).toBeGreaterThan(1);
    expect(shown).toBeLessThan(SIZE / 4);

    // React Flow is told where each card's handles are (so it need not render a card to measure
    // it); that must be where the card's CSS puts them, or edges end beside their handles.
    const parsed = taskFromFileData(parse(TASK));
    if (!parsed.ok) throw new Error('the generated task does not parse');
    const told = new Map(
      toFlow(parsed.value, { lang: 'en', more: (n) => `+${n}` }).nodes.map((n) => [
        n.id,
        (n.handles ?? []).map(({ id, x, y, width, height }) => ({ id, x, y, width, height })),
      ]),
    );
    const before = await drawnHandles(page);
    expect(Object.keys(before).length).toBeGreaterThan(1);
    for (const [id, handles] of Object.entries(before)) expect(handles, id).toEqual(told.get(id));

    // Panning brings further cards into the page, drawn the same way, with their edges.
    await editor.find('s1_check');
    await editor.node('s1_check').waitFor();
    await page.locator('.react-flow__edge[data-id="s1_go:success"]').waitFor();
    const after = await drawnHandles(page);
    expect(Object.keys(after)).toContain('s1_check');
    for (const [id, handles] of Object.entries(after)) expect(handles, id).toEqual(told.get(id));
    expect(errors).toEqual([]);
    await context.close();
  });
});
