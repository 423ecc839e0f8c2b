/**
 * Screenshots of the editor in real Chromium against the real server on a copy of models/mrk40:
 * `npm run screenshots` writes the README's `docs/img/editor.png`; `-- --out DIR` writes every
 * view at 1440×900 and 1024×768 into DIR instead, for looking at the UI while building it.
 */
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { parseArgs } from 'node:util';
import { launchBrowser, openContext, REPO, startScenarioServer } from './harness.ts';
import { EditorPage } from './pages/EditorPage.ts';

const { values } = parseArgs({ options: { out: { type: 'string' }, only: { type: 'string' } } });
const server = await startScenarioServer();
const browser = await launchBrowser();
try {
  const sizes = values.out ? [{ width: 1440, height: 900 }, { width: 1024, height: 768 }] : [{ width: 1440, height: 900 }];
  for (const viewport of sizes) {
    const { context, page, errors } = await openContext(browser, viewport);
    const editor = new EditorPage(page, server.url);
    const shots: [string, () => Promise<void>][] = [
      ['scenario', async () => {
        await page.goto(`${server.url}/scenario`);
        await page.getByTestId('view.scenario').waitFor();
      }],
      ['empty', async () => {
        await page.goto(`${server.url}/tasks`);
        await page.getByTestId('tasks').waitFor();
      }],
      ['inspect_object', async () => {
        await editor.open('inspect_object');
        await editor.selectNode('inspect');
      }],
      ['bring_object', async () => {
        await editor.open('bring_object');
      }],
      ['de', async () => {
        await editor.open('inspect_object');
        await page.getByTestId('lang.de').click();
        await editor.selectNode('start');
      }],
      ['problems', async () => {
        await page.getByTestId('lang.en').click();
        await editor.open('bring_object');
        await editor.drop('robot.inspect', { x: 120, y: 40 });
        await editor.setField('location', 'Storage');
        await page.getByTestId('problems.item.fleet_cannot').waitFor();
      }],
    ];
    for (const [name, show] of shots) {
      if (values.only && !values.only.split(',').includes(name)) continue;
      await show();
      if (values.out) {
        mkdirSync(values.out, { recursive: true });
        await page.screenshot({ path: join(values.out, `${name}-${viewport.width}.png`) });
      } else if (name === 'inspect_object') {
        mkdirSync(join(REPO, 'docs/img'), { recursive: true });
        await page.screenshot({ path: join(REPO, 'docs/img/editor.png') });
      }
    }
    if (errors.length) console.error(`page errors at ${viewport.width}×${viewport.height}:\n  ${errors.join('\n  ')}`);
    await context.close();
  }
} finally {
  await browser.close();
  await server.stop();
}
