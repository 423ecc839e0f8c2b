import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { launchBrowser, openContext, startScenarioServer, type ScenarioServer } from './harness.ts';
import { EditorPage } from './pages/EditorPage.ts';

describe('editing in the task editor', { timeout: 120_000 }, () => {
  let server: ScenarioServer;
  let browser: Browser;
  beforeAll(async () => {
    [server, browser] = await Promise.all([startScenarioServer(), launchBrowser()]);
  });
  afterAll(async () => {
    await browser?.close();
    await server?.stop();
  });

  it('flags a robot node the fleet cannot do, with the reason, before anyone plans', async () => {
    const { context, page } = await openContext(browser);
    const editor = new EditorPage(page, server.url);
    await editor.open('bring_object');
    const inspect = await editor.drop('robot.inspect', { x: 120, y: 40 });
    await editor.setField('location', 'Storage');
    const problem = editor.problem('fleet_cannot', inspect);
    await problem.waitFor();
    // Table 4: only YuMi (cell 2) and Kuka (cell 3) inspect.
    expect(await problem.textContent()).toContain(
      'No robot offers “Inspect” at Storage; it is offered at YuMi cell, Kuka cell.',
    );
    await editor.setField('location', 'KukaCell');
    await problem.waitFor({ state: 'detached' });
    // Nobody in the fleet places anything: the palette says so, and the node is flagged.
    expect(await page.getByTestId('palette.robot.place').getAttribute('class')).toContain('unavailable');
    const place = await editor.drop('robot.place', { x: 460, y: 40 });
    await expect
      .poll(() => editor.problem('fleet_cannot', place).textContent())
      .toContain('No robot of the fleet offers “Place”.');
    await expect.poll(() => editor.nodeProblems(place).getAttribute('title')).toContain('No robot of the fleet offers');
    await context.close();
  });

  it('copies nodes from one task into another, renaming ids that are taken, and deletes a multi-selection', async () => {
    const { context, page } = await openContext(browser);
    const editor = new EditorPage(page, server.url);
    await editor.open('glue_objects');
    await editor.focusCanvas();
    await editor.shortcut('f');
    await editor.node('hand_back').locator('.tnode-title').click();
    await editor
      .node('back')
      .locator('.tnode-title')
      .click({ modifiers: ['Control'] });
    await page.getByTestId('inspector.many').waitFor();
    await editor.shortcut('Control+c');
    await page.getByTestId('toast').waitFor();

    await page.getByTestId('tasks.item.inspect_object').click();
    await editor.waitReady('inspect_object');
    await editor.focusCanvas();
    await editor.shortcut('Control+v');
    expect(await page.getByTestId('toast').textContent()).toBe('Pasted 2 nodes');
    await editor.node('hand_back_2').waitFor();
    await editor.node('back_2').waitFor();
    // The transition between the copied nodes follows them; the one out of the copy is cut.
    await page.locator('.react-flow__edge[data-id="hand_back_2:next"]').waitFor({ state: 'attached' });
    expect(await page.locator('.react-flow__edge[data-id="back_2:next"]').count()).toBe(0);
    await page.getByTestId('inspector.many').waitFor();

    await editor.shortcut('Delete');
    await editor.node('hand_back_2').waitFor({ state: 'detached' });
    expect(await editor.node('back_2').count()).toBe(0);
    await editor.shortcut('Control+z');
    await editor.node('back_2').waitFor();
    await editor.shortcut('Control+z');
    await editor.node('back_2').waitFor({ state: 'detached' });
    await context.close();
  });

  it('takes in a change on disk, and with unsaved work here offers to reload it', async () => {
    const file = join(server.dir, 'tasks/ship_object.yaml');
    const { context, page } = await openContext(browser);
    const editor = new EditorPage(page, server.url);
    await editor.open('ship_object');
    await page.getByTestId('status.connection').filter({ hasText: 'Live' }).waitFor();
    writeFileSync(
      file,
      readFileSync(file, 'utf8').replace(
        '  done:\n    type: end\n',
        '  done:\n    type: end\n    label: shipped and done\n',
      ),
    );
    // Nothing unsaved here: the new version is simply shown.
    await editor.node('done').filter({ hasText: 'shipped and done' }).waitFor();

    await editor.selectNode('gold');
    await editor.setField('label', 'is it gold?');
    await editor.waitUnsaved();
    writeFileSync(file, readFileSync(file, 'utf8').replace('label: shipped and done', 'label: shipped, done'));
    await page.getByTestId('conflict').waitFor();
    expect(await page.getByTestId('conflict').textContent()).toContain('“ship_object” was changed on disk');
    await page.getByTestId('conflict.reload').click();
    await editor.node('done').filter({ hasText: 'shipped, done' }).waitFor();
    expect(await editor.node('gold').textContent()).not.toContain('is it gold?');
    await editor.waitSaved();
    await context.close();
  });

  it('opens a called task on double-click, and refuses to delete a task other tasks call, naming them', async () => {
    const { context, page } = await openContext(browser);
    const editor = new EditorPage(page, server.url);
    await editor.open('inspect_object');
    await editor.selectNode('to_station');
    await editor.node('to_station').locator('.tnode-title').dblclick();
    await page.waitForURL(/\/tasks\/move_object$/);
    await editor.waitReady('move_object');

    await page.getByTestId('tasks.item.move_object.menu').click();
    await page.getByTestId('tasks.menu.delete').click();
    await page.getByTestId('dialog.confirm').click();
    const refusal = page.getByTestId('dialog');
    await refusal.filter({ hasText: 'cannot be deleted' }).waitFor();
    expect(await refusal.textContent()).toMatch(/“move_object” cannot be deleted: it is called by .*inspect_object/);
    await page.getByTestId('dialog.confirm').click();
    await page.getByTestId('tasks.item.move_object').waitFor();
    await context.close();
  });

  it('renames a task through the server and keeps it open under its new id', async () => {
    const { context, page } = await openContext(browser);
    const editor = new EditorPage(page, server.url);
    await editor.open('bring_matching_screws');
    await page.getByTestId('tasks.item.bring_matching_screws.menu').click();
    await page.getByTestId('tasks.menu.rename').click();
    await page.getByTestId('dialog.input').fill('bring matching screws');
    await page.getByTestId('dialog.error').waitFor();
    await page.getByTestId('dialog.input').fill('fetch_matching_screws');
    await page.getByTestId('dialog.confirm').click();
    await page.waitForURL(/\/tasks\/fetch_matching_screws$/);
    await editor.waitReady('fetch_matching_screws');
    await page.getByTestId('tasks.item.fetch_matching_screws').waitFor();
    expect(await page.getByTestId('tasks.item.bring_matching_screws').count()).toBe(0);
    await context.close();
  });
});
