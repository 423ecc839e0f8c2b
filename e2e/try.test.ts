import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Browser } from 'playwright-core';
import { launchBrowser, openContext, startScenarioServer, type ScenarioServer } from './harness.ts';
import { EditorPage } from './pages/EditorPage.ts';
import { TryPanel } from './pages/TryPanel.ts';

describe('trying a task in the editor', { timeout: 120_000 }, () => {
  let server: ScenarioServer;
  let browser: Browser;
  beforeAll(async () => {
    [server, browser] = await Promise.all([startScenarioServer(), launchBrowser()]);
  });
  afterAll(async () => {
    await browser?.close();
    await server?.stop();
  });

  it('plans inspect_object(EdelGold B-): Kuka on the inspect node, the Mavic refusing where it was asked, runners-up, the schedule with drives, every path', async () => {
    const { context, page, errors } = await openContext(browser);
    const editor = new EditorPage(page, server.url);
    const tryPanel = new TryPanel(page);
    await editor.open('inspect_object');
    await tryPanel.open();
    // A synonym as a planner would type it; the panel says how it read it.
    await tryPanel.plan({ object: 'gold housing' });
    expect(await tryPanel.result().getAttribute('data-ok')).toBe('true');
    expect(await page.getByTestId('try.arg.object').locator('xpath=../..').textContent()).toContain('EdelGold B-');
    expect(await page.getByTestId('try.basis').textContent()).toContain('robot models');

    // The inspecting robot on the inspect node, with the place the planner chose for $location_B.
    await expect
      .poll(() => tryPanel.robotsOn('inspect').evaluateAll((els) => els.map((e) => e.getAttribute('data-robot'))))
      .toEqual(['Kuka']);
    expect(await page.getByTestId('canvas.node.inspect.plan').textContent()).toContain('$location_B = Kuka cell');
    // The subtask call that fetches the object carries MobiPick.
    expect(
      await tryPanel.robotsOn('to_station').evaluateAll((els) => els.map((e) => e.getAttribute('data-robot'))),
    ).toContain('MobiPick');

    // The drone was asked to grab the housing and refused, on the node where that happens.
    const refusal = tryPanel.refusals('to_station');
    await refusal.waitFor();
    expect(await refusal.textContent()).toMatch(/DJI Mavic 2.*weighs 0\.35 kg, more than the 0\.15 kg/);
    // The node is named as the canvas names it (its label), not by its id.
    expect(await refusal.locator('button').first().textContent()).toBe('bring the object to B');
    expect(await page.getByTestId('canvas.node.to_station.refusals').getAttribute('title')).toContain('0.15 kg');

    // Runners-up with why each lost.
    const runners = page.getByTestId('try.runnersUp').locator('li');
    expect(await runners.count()).toBeGreaterThan(0);
    expect(await runners.first().textContent()).toMatch(/costs [\d.]+ more/);

    // The schedule: a row per robot, the inspection on Kuka's row, driving as bars of their own.
    const gantt = tryPanel.gantt();
    await gantt.waitFor();
    await gantt.getByTestId('gantt.row.Kuka').waitFor();
    expect(await gantt.getByTestId('gantt.step.inspect').getAttribute('data-robot')).toBe('Kuka');
    const drives = gantt.locator('[data-testid^="gantt.travel."]');
    expect(await drives.count()).toBeGreaterThan(0);
    await drives.first().hover();
    expect(await page.getByTestId('gantt.tip').textContent()).toMatch(/Drives from .+ to .+ m/);

    // Pre-flight: every path listed; one clicked shows its nodes on the canvas, the rest dimmed.
    const paths = page.getByTestId('try.paths').locator(':scope > li');
    expect(await paths.count()).toBeGreaterThan(1);
    const ok = page.locator('[data-testid^="try.path."][data-ok="true"]').first();
    await ok.locator('button').first().click();
    await page.getByTestId('canvas.node.to_station.path').waitFor();
    await page.getByTestId('canvas.node.inspect.path').waitFor();
    expect(await page.getByTestId('canvas.node.not_inspectable.path').count()).toBe(0);
    expect(await page.locator('.ov-veil').count()).toBeGreaterThan(0);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('in German, a refusal reads in German with display names, in the list and on the canvas', async () => {
    const { context, page, errors } = await openContext(browser);
    const editor = new EditorPage(page, server.url);
    const tryPanel = new TryPanel(page);
    await editor.open('inspect_object');
    await page.getByTestId('lang.de').click();
    await tryPanel.open();
    await tryPanel.plan({ object: 'goldenes Gehäuse' });
    const refusal = tryPanel.refusals('to_station');
    await refusal.waitFor();
    // The housing has no German name of its own: its name is the same in both languages.
    expect(await refusal.textContent()).toContain(
      'DJI Mavic 2: EdelGold B- wiegt 0,35 kg, mehr als die 0,15 kg, die DJI Mavic 2 tragen kann',
    );
    expect(await refusal.textContent()).not.toMatch(/weighs|more than/);
    expect(await page.getByTestId('canvas.node.to_station.refusals').getAttribute('title')).toContain('wiegt 0,35 kg');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('plans the graph as drawn: without the hand-over before the inspection, it says which requirement no robot meets and who came closest', async () => {
    const { context, page, errors } = await openContext(browser);
    const editor = new EditorPage(page, server.url);
    const tryPanel = new TryPanel(page);
    await editor.open('inspect_object');
    // The robot that brings the object would have to inspect it too.
    await editor.selectNode('hand_to_inspector');
    await editor.shortcut('Delete');
    await editor.node('hand_to_inspector').waitFor({ state: 'detached' });
    await editor.selectNode('to_station');
    await page.getByTestId('inspector.transition.next').selectOption('inspect');
    await editor.waitUnsaved();
    await tryPanel.open();
    const result = await tryPanel.plan({ object: 'EdelGold B-' });
    expect(await result.getAttribute('data-ok')).toBe('false');
    expect(await page.getByTestId('try.basis').textContent()).toContain('unsaved');
    expect(await page.getByTestId('try.issue').getAttribute('data-code')).toBe('no_capable_robots');
    const unmatched = page.getByTestId('try.unmatched');
    expect(await unmatched.textContent()).toMatch(/\(grab, .*\(inspect, /);
    // Where those actions are, by node label: five in the subtask call, and the inspection.
    expect(await page.getByTestId('try.unmatched.nodes').textContent()).toMatch(
      /^Its actions are in bring the object to B \(\d+ actions\), inspect$/,
    );
    // MobiPick carries but cannot inspect: it is among the closest, with what it lacks.
    const mobipick = page.getByTestId('try.closest.MobiPick');
    await mobipick.waitFor();
    expect(await mobipick.textContent()).toMatch(/has .*grab.*lacks .*inspect/);
    // The node that cannot be done is what the canvas points at.
    await page.getByTestId('canvas.node.inspect.path').waitFor();
    // Running is for saved tasks: the button says so while the graph has unsaved changes.
    expect(await page.getByTestId('try.run').isDisabled()).toBe(true);
    // The planner's refusal is the answer asked for (a 422), nothing else went wrong.
    expect(errors).toEqual(['POST /api/plan: 422']);
    await context.close();
  });

  it('speaks German', async () => {
    const { context, page } = await openContext(browser);
    const editor = new EditorPage(page, server.url);
    const tryPanel = new TryPanel(page);
    await editor.open('inspect_object');
    await page.getByTestId('lang.de').click();
    await tryPanel.open();
    await tryPanel.plan({ object: 'goldenes Gehäuse' });
    expect(await page.getByTestId('toolbar.try').textContent()).toBe('Ausprobieren');
    expect(await page.getByTestId('try.basis').textContent()).toContain('Robotermodellen');
    expect(await page.getByTestId('plan.dock').textContent()).toContain('Zeitplan');
    // Why a runner-up lost, in German with display names (the server's own reason is English).
    const why = page.getByTestId('try.runnersUp').locator('li .why').first();
    expect(await why.textContent()).toMatch(/^kostet [\d.]+ mehr \(/);
    expect(await page.getByTestId('try.runnersUp').textContent()).not.toMatch(/costs|instead of|MiR_Toolbox/);
    await context.close();
  });
});

describe('trying a task that may ask the worker', { timeout: 120_000 }, () => {
  let server: ScenarioServer;
  let browser: Browser;
  beforeAll(async () => {
    // The worker-step fixture with the worker's time weighing 1: asking them is cheaper than the courier.
    const cheapWorker = (dir: string) =>
      writeFileSync(join(dir, 'planner.yaml'), 'worker:\n  location: Workplace\n  weight: 1\n');
    [server, browser] = await Promise.all([
      startScenarioServer('apps/server/test/fixtures/worker-step', cheapWorker),
      launchBrowser(),
    ]);
  });
  afterAll(async () => {
    await browser?.close();
    await server?.stop();
  });

  it('shows what the plan asks of the worker, what their time costs, their row in the schedule, and the courier as the runner-up', async () => {
    const { context, page, errors } = await openContext(browser);
    const editor = new EditorPage(page, server.url);
    const tryPanel = new TryPanel(page);
    await editor.open('fetch_part');
    await tryPanel.open();
    await tryPanel.plan({ part: 'front wheel' });
    expect(await tryPanel.result().getAttribute('data-ok')).toBe('true');
    const worker = page.getByTestId('try.worker');
    expect(await worker.getAttribute('data-asked')).toBe('true');
    expect(await worker.textContent()).toContain('works at workplace');
    expect(await page.getByTestId('try.worker.step.ask').textContent()).toContain(
      'Please fetch the front wheel from the storage.',
    );
    expect(await page.getByTestId('try.worker.cost').textContent()).toBe(
      '56 s of their time (walking 16 s of it) × weight 1 = cost 56.0',
    );
    expect(await page.getByTestId('try.worker.note').textContent()).toMatch(
      /the best way without them \(courier\) costs 155\.8/,
    );
    // The runner-up is the courier, by how much more it costs.
    const runnerUp = page.getByTestId('try.runnerUp.2');
    expect(await runnerUp.textContent()).toContain('+99.8');
    expect(await runnerUp.textContent()).toContain('courier instead of asking the worker');
    // The worker's step is a bar of its own in the schedule, with what they are asked on hover.
    const bar = tryPanel.gantt().getByTestId('gantt.worker.ask');
    await bar.hover();
    expect(await page.getByTestId('gantt.tip').textContent()).toMatch(
      /The worker is asked.*Please fetch the front wheel.*walking 16 s of it/,
    );
    expect(await tryPanel.gantt().textContent()).toContain('Worker');
    // On the canvas the worker is on the node that asks them; what the task says names the part, not its id.
    await expect
      .poll(() => tryPanel.robotsOn('ask').evaluateAll((els) => els.map((e) => e.textContent)))
      .toEqual(['Worker']);
    expect(await tryPanel.result().textContent()).toContain('“The front wheel is at your workplace.”');
    expect(await tryPanel.result().textContent()).not.toContain('part_17');

    await page.getByTestId('lang.de').click();
    await tryPanel.plan({ part: 'Vorderrad' });
    expect(await worker.textContent()).toContain('Arbeitsort: Arbeitsplatz');
    expect(await page.getByTestId('try.worker.cost').textContent()).toBe(
      '56 s seiner Zeit (davon 16 s Weg) × Gewicht 1 = Kosten 56.0',
    );
    expect(await runnerUp.locator('.why').textContent()).toBe('kostet 99.8 mehr (courier, statt den Werker zu fragen)');
    expect(await tryPanel.gantt().textContent()).toContain('Werker');
    await expect
      .poll(() => tryPanel.robotsOn('ask').evaluateAll((els) => els.map((e) => e.textContent)))
      .toEqual(['Werker']);
    expect(errors).toEqual([]);
    await context.close();
  });
});
