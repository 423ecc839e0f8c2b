import { readFileSync } from 'node:fs';
import yaml from 'js-yaml';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { launchBrowser, openContext, runCli, startScenarioServer, type ScenarioServer } from './harness.ts';
import { KbPage } from './pages/KbPage.ts';
import { EditorPage } from './pages/EditorPage.ts';
import { TryPanel } from './pages/TryPanel.ts';

describe('the knowledge base in the browser', { timeout: 120_000 }, () => {
  let server: ScenarioServer;
  let browser: Browser;
  beforeAll(async () => {
    [server, browser] = await Promise.all([startScenarioServer(), launchBrowser()]);
  });
  afterAll(async () => {
    await browser?.close();
    await server?.stop();
  });

  it('shows concepts with all their parents, resolved properties and where each comes from, the floor plan and Table 4', async () => {
    const { context, page, errors } = await openContext(browser);
    const kb = new KbPage(page, server.url);
    await kb.open('concepts');
    // MobiPick is a MiR200, a UR_Arm and a StoreSkill: it stands under each of them.
    const rows = page.getByTestId('kb.concept.MobiPick');
    expect((await rows.evaluateAll((els) => els.map((e) => e.getAttribute('data-under')))).sort()).toEqual([
      'MiR200',
      'StoreSkill',
      'UR_Arm',
    ]);
    await rows.first().click();
    const detail = page.getByTestId('kb.conceptDetail.MobiPick');
    expect(await detail.getByTestId('kb.concept.parents.chip').allTextContents()).toEqual([
      'MiR200',
      'UR_Arm',
      'StoreSkill',
    ]);
    expect(await detail.getByTestId('kb.concept.override.value.payload_kg').inputValue()).toBe('10');

    await kb.open('instances');
    await page.getByTestId('kb.instances.search').fill('goldenes');
    await page.getByTestId('kb.instance.EdelGold B-').click();
    const resolved = page.getByTestId('kb.instance.resolved');
    await resolved.getByTestId('kb.resolved.weight_kg').waitFor();
    expect(await resolved.getByTestId('kb.resolved.weight_kg').textContent()).toContain('0.35');
    // manufacturer comes from the housing concept's override, the gripper from GoldFinish's default.
    expect(await resolved.getByTestId('kb.resolved.manufacturer').textContent()).toMatch(
      /Edelmeier.*overridden by Edelmeier_Housing/,
    );
    expect(await resolved.getByTestId('kb.resolved.required_gripper').textContent()).toMatch(
      /textile.*GoldFinish.*default/,
    );

    await kb.open('locations');
    expect(await page.locator('[data-testid^="kb.floorPlan.loc."]').count()).toBe(5);
    await page.getByTestId('kb.floorPlan.loc.KukaCell').click();
    expect(await page.getByTestId('kb.location.x').inputValue()).toBe('14');

    await kb.open('robots');
    // Table 4: Kuka inspects at location 3 only.
    const kukaColumn = await page
      .getByTestId('kb.robots.matrix')
      .locator('thead th')
      .evaluateAll((ths) => ths.findIndex((th) => th.textContent?.includes('Kuka')));
    expect(
      (
        await page
          .getByTestId('kb.matrix.inspect')
          .locator('td')
          .nth(kukaColumn - 1)
          .textContent()
      )?.trim(),
    ).toBe('3');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('shows what an edit breaks before it is saved, and refuses a stale save with a clear message', async () => {
    const a = await openContext(browser);
    const b = await openContext(browser);
    const kbA = new KbPage(a.page, server.url);
    const kbB = new KbPage(b.page, server.url);
    await kbA.open('robots');
    await kbB.open('robots');

    // Without YuMi nobody glues: glue_objects would break, and the page says so before saving.
    await a.page.getByTestId('kb.robot.YuMi').click();
    await a.page.getByTestId('kb.robot.delete').click();
    await a.page.getByTestId('dialog.confirm').click();
    await kbA.waitUnsaved();
    await a.page.getByTestId('kb.impact.task.glue_objects').first().waitFor();
    await a.page.getByTestId('kb.revert').click();
    await kbA.waitSaved();

    // Two pages edit the same file; the second to save is refused, saying what happened.
    await b.page.getByTestId('kb.robot.Kuka').click();
    await kbB.addChip('kb.robot.synonyms', 'camera arm');
    await kbB.waitUnsaved();
    await a.page.getByTestId('kb.robot.Sawyer').click();
    await kbA.addChip('kb.robot.synonyms', 'shipping arm');
    await kbA.waitUnsaved();
    await kbA.save();
    await kbA.waitSaved();
    await kbB.save();
    const conflict = b.page.getByTestId('kb.conflict');
    await conflict.waitFor();
    expect(await conflict.textContent()).toMatch(
      /Someone else saved .*robots\.yaml meanwhile.*Your changes are not saved/,
    );
    expect(b.errors).toEqual(['PUT /api/kb/files/robots: 409']);
    // Taking theirs shows the other page's change and drops this one.
    await b.page.getByTestId('kb.conflict.reload').click();
    await kbB.waitSaved();
    await b.page.getByTestId('kb.robot.Sawyer').click();
    expect(await b.page.getByTestId('kb.robot.synonyms.chip').allTextContents()).toContain('shipping arm');
    const saved = yaml.load(readFileSync(join(server.dir, 'robots.yaml'), 'utf8')) as Record<
      string,
      { synonyms?: string[] }
    >;
    expect(saved['Sawyer']!.synonyms).toEqual(['shipping arm']);
    expect(saved['Kuka']!.synonyms).toBeUndefined();
    expect(a.errors).toEqual([]);
    await a.context.close();
    await b.context.close();
  });

  it('adds a property to an object with the add button: a number stays a number in instances.yaml, and the object stays open after saving, showing it as its own', async () => {
    const { context, page, errors } = await openContext(browser);
    const kb = new KbPage(page, server.url);
    await kb.open('instances');
    await page.getByTestId('kb.instance.EdelSilver C').click();
    await page.getByTestId('kb.instanceDetail.EdelSilver C').waitFor();
    // Selecting an object edits nothing, so no check result re-renders above the table while it is filled.
    await kb.addProperty('kb.instance.properties', 'polish_minutes', '12', 'button');
    await kb.waitUnsaved();
    // The form is cleared for the next row, and the button waits for a new name.
    expect(await page.getByTestId('kb.instance.properties.newKey').inputValue()).toBe('');
    expect(await page.getByTestId('kb.instance.properties.add').isDisabled()).toBe(true);
    await kb.save();
    await kb.waitSaved();
    const text = readFileSync(join(server.dir, 'instances.yaml'), 'utf8');
    expect(text).toContain('# Housings (Fig. 75)');
    const saved = yaml.load(text) as Record<string, { properties: Record<string, unknown> }>;
    expect(saved['EdelSilver C']!.properties).toEqual({
      location: 'Storage',
      weight_kg: 0.3,
      clockwork_diameter_mm: 32,
      thread_diameter_mm: 1.2,
      hole_depth_mm: 3.0,
      polish_minutes: 12,
    });
    // The object stays open across the save (the page is not replaced by "Loading…" while the
    // scenario reloads), and the server's live KB, loaded again, lists the property as its own.
    await page.getByTestId('kb.resolved.polish_minutes').getByText('12').waitFor();
    expect(errors).toEqual([]);
    await context.close();
  });

  it('adds a robot that the very next plan offers, written into robots.yaml with its comments kept', async () => {
    const { context, page, errors } = await openContext(browser);
    const kb = new KbPage(page, server.url);
    await kb.open('robots');
    await page.getByTestId('kb.robot.new.id').fill('Kuka2');
    await page.getByTestId('kb.robot.new.concept').selectOption('Kuka');
    await page.getByTestId('kb.robot.new.location').selectOption('KukaCell');
    await page.getByTestId('kb.robot.new.add').click();
    await page.getByTestId('kb.robotDetail.Kuka2').waitFor();
    // A faster inspection than Kuka's 25 s.
    await kb.addProperty('kb.robot.durations', 'inspect', '15');
    await kb.waitUnsaved();
    await kb.save();
    await kb.waitSaved();
    const text = readFileSync(join(server.dir, 'robots.yaml'), 'utf8');
    // Written the comment-keeping way: the header and the other robots' lines as they were.
    expect(text).toContain('# The seven robots of thesis Table 4');
    expect(text).toContain('    durations: { grab: 8, store: 4, move_per_m: 0.25 }\n');
    expect((yaml.load(text) as Record<string, unknown>)['Kuka2']).toEqual({
      concepts: ['Kuka'],
      name: 'Kuka2',
      location: 'KukaCell',
      locations: ['KukaCell'],
      properties: { durations: { inspect: 15 } },
    });
    expect(runCli(['validate', '--models', server.dir]).code).toBe(0);

    const editor = new EditorPage(page, server.url);
    const tryPanel = new TryPanel(page);
    await editor.open('inspect_object');
    await tryPanel.open();
    await tryPanel.plan({ object: 'EdelGold B-' });
    expect(await page.getByTestId('try.basis').textContent()).toContain('Kuka2');
    await expect
      .poll(() => tryPanel.robotsOn('inspect').evaluateAll((els) => els.map((e) => e.getAttribute('data-robot'))))
      .toEqual(['Kuka2']);
    expect(errors).toEqual([]);
    await context.close();
  });
});
