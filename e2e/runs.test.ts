import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { launchBrowser, openContext, startScenarioServer, type ScenarioServer } from './harness.ts';
import { startSimRobots, type SimFleet } from './fleet.ts';
import { EditorPage } from './pages/EditorPage.ts';
import { TryPanel } from './pages/TryPanel.ts';
import { RunPage } from './pages/RunPage.ts';

/** The nodes of inspect_object a run without a defect passes, in the order it reaches them. */
const PATH = [
  'start',
  'locate',
  'inspectable',
  'to_station',
  'hand_to_inspector',
  'inspect',
  'hand_back',
  'back',
  'verdict',
  'done',
];

/**
 * Records, after every change of the page, which canvas nodes show a run state: the order in
 * which nodes light up, seen by the page itself (installed before the page's own scripts run).
 */
async function recordLitNodes(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const w = window as unknown as { __lit: string[][] };
    w.__lit = [];
    const take = () => {
      const lit = Array.from(document.querySelectorAll('[data-testid$=".run"][data-run-state]')).map((e) =>
        e
          .getAttribute('data-testid')!
          .replace(/^canvas\.node\./, '')
          .replace(/\.run$/, ''),
      );
      const last = w.__lit[w.__lit.length - 1];
      if (!last || last.join() !== lit.join()) w.__lit.push(lit);
    };
    new MutationObserver(take).observe(document, {
      subtree: true,
      childList: true,
      attributes: true,
      attributeFilter: ['data-run-state'],
    });
  });
}

const litSnapshots = (page: Page) => page.evaluate(() => (window as unknown as { __lit: string[][] }).__lit);

describe('running a task from the editor on the simulated fleet', { timeout: 180_000 }, () => {
  let server: ScenarioServer;
  let browser: Browser;
  let fleet: SimFleet;
  beforeAll(async () => {
    [server, browser] = await Promise.all([startScenarioServer('mrk40', undefined, { data: true }), launchBrowser()]);
    fleet = await startSimRobots(server, 7, ['--speed', '5']);
  }, 90_000);
  afterAll(async () => {
    await fleet?.stop();
    await browser?.close();
    await server?.stop();
  });

  it('runs inspect_object: the nodes light up in path order, a reload mid-run loses no event, the run ends done and replays', async () => {
    const { context, page, errors } = await openContext(browser);
    await recordLitNodes(page);
    const editor = new EditorPage(page, server.url);
    const tryPanel = new TryPanel(page);
    const run = new RunPage(page);
    await editor.open('inspect_object');
    await tryPanel.open();
    await tryPanel.plan({ object: 'EdelGold B-' }, 'fleet');
    expect(await tryPanel.result().getAttribute('data-ok')).toBe('true');
    await page.getByTestId('try.run').click();
    await run.waitLoaded();
    const id = (await run.id())!;

    // Pause once the first robot action is under way; the action in flight still finishes.
    await run.waitNode('to_station', 'running');
    await run.button('pause').click();
    await run.button('resume').waitFor();

    // Reload while paused: the page takes the run's history from the server and goes on live.
    await page.reload();
    await run.waitLoaded();
    await run.waitNode('to_station', 'running');
    await run.button('resume').click();
    await run.waitState('done');
    for (const n of PATH) await run.waitNode(n, 'done');
    expect(await run.nodeState('note_defect')).toBeNull();
    expect(await run.nodeState('not_inspectable')).toBeNull();

    // Every event of the run, none twice, in order: the timeline is the server's event list.
    const stored: number[] = [];
    for (let after = 0; ; ) {
      const r = (await (await fetch(`${server.url}/api/tasks/${id}/events?after=${after}`)).json()) as {
        events: { seq: number }[];
        more?: boolean;
      };
      stored.push(...r.events.map((e) => e.seq));
      if (!r.more || !r.events.length) break;
      after = r.events.at(-1)!.seq;
    }
    await expect.poll(() => run.eventSeqs()).toEqual(stored);
    expect(new Set(stored).size).toBe(stored.length);
    // The timeline names nodes by their labels (a subtask's node after its call) and actions by their skill, not by keys.
    const grabbed = page.locator(
      '[data-testid="run.event"][data-type="node_state"][data-node="to_station:one_grab"][data-state="entered"]',
    );
    expect(await grabbed.locator('.x').textContent()).toBe('bring the object to B › one_grab entered');
    const finished = page
      .locator('[data-testid="run.event"][data-type="action_state"]')
      .filter({ hasText: 'finished' })
      .first();
    expect(await finished.locator('.x').textContent()).toMatch(/^MobiPick: (Move|Grab|Store) finished$/);

    // In path order: whenever the page showed a set of lit nodes, it was a beginning of the path.
    const snapshots = await litSnapshots(page);
    expect(snapshots.length).toBeGreaterThan(1);
    for (const lit of snapshots) {
      const set = new Set(lit);
      expect(
        PATH.slice(0, set.size).every((n) => set.has(n)),
        `lit ${lit.join(', ')}`,
      ).toBe(true);
    }

    // The run list has it, and opening it replays it: from nothing, through the middle, to the end.
    await page.getByTestId('run.back').click();
    const row = page.getByTestId(`runs.row.${id}`);
    await row.waitFor();
    expect(await row.getAttribute('data-state')).toBe('done');
    expect(await row.textContent()).toMatch(/inspect_object.*EdelGold B-.*editor/);
    await row.click();
    await run.waitLoaded();
    await run.button('toStart').click();
    await expect.poll(() => run.litNodes()).toEqual([]);
    // Scrub to the event where the inspection begins: the nodes before it are lit, the later ones not.
    const inspectEntered = page.locator(
      '[data-testid="run.event"][data-type="node_state"][data-node="inspect"][data-state="entered"]',
    );
    await inspectEntered.click();
    await run.waitNode('inspect', 'running');
    expect(await run.nodeState('hand_to_inspector')).toBe('done');
    expect(await run.nodeState('verdict')).toBeNull();
    await run.button('replay').click();
    await run.waitNode('done', 'done');
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe('a failed run in German', { timeout: 180_000 }, () => {
  let server: ScenarioServer;
  let browser: Browser;
  let fleet: SimFleet;
  beforeAll(async () => {
    [server, browser] = await Promise.all([startScenarioServer('mrk40', undefined, { data: true }), launchBrowser()]);
    // The drone does all of bring_object for the small cover glass; its first grab fails.
    fleet = await startSimRobots(server, 7, ['--speed', '20', '--fault', 'Mavic2:fail:grab']);
  }, 90_000);
  afterAll(async () => {
    await fleet?.stop();
    await browser?.close();
    await server?.stop();
  });

  it('the timeline says why in German with the robot’s display name; the robot’s own words stay aside', async () => {
    const { context, page, errors } = await openContext(browser);
    const editor = new EditorPage(page, server.url);
    const tryPanel = new TryPanel(page);
    const run = new RunPage(page);
    await editor.open('bring_object');
    await page.getByTestId('lang.de').click();
    await tryPanel.open();
    await tryPanel.plan({ object: 'Crystalclear 40mm' }, 'fleet');
    expect(await tryPanel.result().getAttribute('data-ok')).toBe('true');
    await page.getByTestId('try.run').click();
    await run.waitLoaded();
    await run.waitState('blocked');

    // The decision it waits for, in German: the drone by its name (not its id), the skill as a verb, the place by its name.
    const grabFailed = 'DJI Mavic 2 konnte Crystalclear 40mm am Ort Lager nicht greifen: Fehler';
    const blocked = run.eventsOf('transfer_of_control').first();
    await blocked.waitFor();
    expect(await run.sentence(blocked)).toMatch(new RegExp(`^Braucht eine Entscheidung bei .+: ${grabFailed}$`));
    // What the robot itself said (English, from the robot) is there, beside the sentence.
    expect(await run.detail(blocked)).toBe('injected fault: actionFailed');
    const said = run.eventsOf('speech').filter({ hasText: 'Problem:' });
    expect(await run.sentence(said)).toBe(`“Problem: ${grabFailed}. Die Aufgabe wartet auf eine Entscheidung.”`);
    // The choices on the canvas give the same reason.
    expect(await page.locator('[data-testid$=".choices"] .ov-reason').textContent()).toBe(grabFailed);

    // Aborted: the run fails on the drone's grab, said the same way in the timeline and the header.
    await page.getByTestId('run.resolve.abort').click();
    await run.waitState('failed');
    const failed = run.eventsOf('task_state', 'failed').first();
    await failed.waitFor();
    const aborted = 'abgebrochen: DJI Mavic 2 konnte am Ort Lager nicht greifen (Fehler)';
    expect(await run.sentence(failed)).toBe(`Aufgabe fehlgeschlagen — ${aborted}`);
    await page.getByTestId('run.reason').waitFor();
    expect(await run.reason()).toBe(aborted);
    // Nowhere in the timeline an id of the robot or the place, nor the executor's English.
    const timeline = (await page.getByTestId('run.events').textContent()) ?? '';
    for (const id of ['Mavic2', 'Storage', 'bring_object', 'could not', 'Starting']) expect(timeline).not.toContain(id);
    expect(timeline).toContain('Beginne: Crystalclear 40mm zu Ihrem Arbeitsplatz bringen.');
    expect(errors).toEqual([]);
    await context.close();
  });
});
