import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { launchBrowser, openContext, startScenarioServer, type ScenarioServer } from './harness.ts';
import { ScenarioPage } from './pages/ScenarioPage.ts';

describe('the scenario overview', () => {
  let server: ScenarioServer;
  let browser: Browser;
  beforeAll(async () => {
    [server, browser] = await Promise.all([startScenarioServer(), launchBrowser()]);
  });
  afterAll(async () => {
    await browser?.close();
    await server?.stop();
  });

  it('shows what the scenario holds and the fleet table of thesis Table 4', async () => {
    const { context, page, errors } = await openContext(browser);
    const view = new ScenarioPage(page);
    await view.open(server.url);
    expect(await view.count('robots').textContent()).toBe('7');
    expect(await view.count('locations').textContent()).toBe('5');
    expect(await view.count('tasks').textContent()).toBe('6');
    const headers = await view.fleetTable().locator('thead th').allTextContents();
    expect(headers[1]).toContain('MobiPick');
    // Kuka inspects at location 3 only (Table 4); YuMi glues and inspects in its cell (2).
    const kuka = headers.findIndex((h) => h.startsWith('Kuka')) - 1;
    expect((await view.fleetCell('inspect', kuka).textContent())?.trim()).toBe('3');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('speaks German when asked to', async () => {
    const { context, page } = await openContext(browser);
    const view = new ScenarioPage(page);
    await view.open(server.url);
    await page.getByTestId('lang.de').click();
    await page.getByRole('heading', { name: 'Fähigkeiten der Flotte' }).waitFor();
    expect(await page.getByTestId('nav.scenario').textContent()).toBe('Szenario');
    await context.close();
  });
});
