import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { launchBrowser, openContext } from './harness.ts';
import { startFleetServer, type FleetServer } from './pages/fleet.ts';
import { installSpeechStandIns, VoicePage } from './pages/VoicePage.ts';
import { FloorPage } from './pages/FloorPage.ts';

const PARTS_DESK = 'e2e/fixtures/parts-desk';

const TABLET = { width: 1024, height: 768 };

describe('the voice tab on the simulated MRK4.0 fleet (thesis §5.2, ch. 7)', () => {
  let server: FleetServer;
  let browser: Browser;
  beforeAll(async () => {
    [server, browser] = await Promise.all([startFleetServer('mrk40'), launchBrowser()]);
  }, 120_000);
  afterAll(async () => {
    await browser?.close();
    await server?.stop();
  });

  async function tab(viewport = TABLET) {
    const { context, page, errors } = await openContext(browser, viewport);
    await installSpeechStandIns(page);
    const voice = new VoicePage(page, server.url);
    await voice.open();
    return { context, page, errors, voice };
  }

  it('"bring me the EdelGold B-" by push-to-talk: the fleet brings it, the floor view shows it at the Workplace, the transcript holds the exchange', async () => {
    const { context, page, errors, voice } = await tab();
    await voice.speak('bring me the EdelGold B-');
    // §5.2.2: the microphone was open only while the button was held.
    expect(await voice.micOpen()).toBe(false);
    expect(await page.evaluate(() => (window as unknown as { __lastLang: string }).__lastLang)).toBe('en-US');
    const card = await voice.taskEnds('done');
    expect(await card.getByTestId('voice.task.steps').textContent()).toMatch(/^(\d+) of \1 steps$/);
    const housing = await server.get<{ location: string }>(`/api/kb/instances/${encodeURIComponent('EdelGold B-')}`);
    expect(housing.location).toBe('Workplace');

    const floor = new FloorPage(page);
    await floor.show();
    await floor.objectAt('EdelGold B-', 'Workplace');
    expect(await page.getByTestId('floor.robots').getByText('MobiPick').count()).toBe(1);
    await page.getByTestId('nav.voice').click();

    // The exchange, with what the NLU made of it on demand.
    await page.getByTestId('voice.details').click();
    const said = voice.workerLines().filter({ hasText: 'bring me the EdelGold B-' });
    expect(await said.getByTestId('voice.analysis.intent').textContent()).toBe('bring_object');
    expect(await said.getByTestId('voice.analysis.confidence').textContent()).toMatch(/^\d+ %/);
    expect(await said.getByTestId('voice.analysis.entities').textContent()).toContain('EdelGold B-');

    // Green after the task (Fig. 92): stored with the utterance, answered aloud.
    await card.getByTestId('voice.feedback.right').click();
    await voice.heard('Thank you for the feedback.');
    expect(await voice.spoken()).toContainEqual({ text: 'Thank you for the feedback.', lang: 'en-US' });
    const records =
      await server.get<{ text: string; outcome: string; feedback: boolean | null }[]>('/api/dialogue/utterances');
    expect(records.find((r) => r.text === 'bring me the EdelGold B-')).toMatchObject({
      outcome: 'started',
      feedback: true,
    });
    expect(await page.getByTestId('voice.chart.session').textContent()).toContain('100 % of 1');
    expect(errors).toEqual([]);
    await context.close();
  }, 120_000);

  it('a sentence missing a parameter brings the enquiry with one button per choice, and the choice starts the task', async () => {
    const { context, errors, voice, page } = await tab({ width: 768, height: 1024 });
    await voice.speak('hand me the screws');
    const question = await voice.heard('Which housing?');
    expect(await voice.answers().getAttribute('data-kind')).toBe('choice');
    expect(await voice.choices().allTextContents()).toEqual(['EdelGold B-', 'EdelSilver C', 'Berger Gold A1']);
    expect(await page.getByTestId('voice.light.waiting').getAttribute('data-on')).toBe('true');
    expect((await voice.spoken()).map((s) => s.text)).toContain(await question.locator('p').textContent());
    await voice.choices().filter({ hasText: 'EdelSilver C' }).click();
    await voice.workerLines().filter({ hasText: 'EdelSilver C' }).waitFor();
    // The screws depend on the clockwork too: the next question, with its own buttons.
    await voice.heard('Which clockwork? (Precise Clock A3 or Precise Clock B5)');
    expect(await voice.choices().allTextContents()).toEqual(['Precise Clock A3', 'Precise Clock B5']);
    await voice.choices().filter({ hasText: 'Precise Clock B5' }).click();
    await voice.heard("I'll bring the screws for EdelSilver C and Precise Clock B5.");
    // Progress while it runs: steps done of all, the robot at work, the time left.
    const running = voice.task(0);
    await running.getByTestId('voice.task.now').first().waitFor();
    expect(await running.getByTestId('voice.task.steps').textContent()).toMatch(/^\d+ of \d+ steps$/);
    await voice.taskEnds('done');
    expect(await voice.task(0).locator('b').textContent()).toBe('hand me the screws');
    // On a portrait tablet the transcript grows in its own box: the talk button stays on screen.
    const talk = await page.getByTestId('voice.talk').evaluate((b) => {
      const r = b.getBoundingClientRect();
      return { top: r.top, bottom: r.bottom, height: innerHeight };
    });
    expect(talk.top).toBeGreaterThanOrEqual(0);
    expect(talk.bottom).toBeLessThanOrEqual(talk.height);
    await voice.answers().waitFor({ state: 'detached' });
    expect(errors).toEqual([]);
    await context.close();
  }, 120_000);

  it('a low-confidence sentence brings yes/no; "no" drops it and counts as a failed request', async () => {
    const { context, errors, voice, page } = await tab();
    await voice.speak('screws please');
    await voice.heard(/^Shall I bring the screws for housing and clockwork\?$/);
    expect(await voice.answers().getAttribute('data-kind')).toBe('yes_no');
    await page.getByTestId('voice.no').click();
    await voice.heard('Okay, I will not do that.');
    await voice.answers().waitFor({ state: 'detached' });
    expect(await page.getByTestId('voice.chart.session').textContent()).toContain('0 % of 1');
    expect(await page.getByTestId('voice.task').count()).toBe(0);
    expect(errors).toEqual([]);
    await context.close();
  }, 60_000);

  it('the space bar is push-to-talk too, typing always works, and muting stops the speech', async () => {
    const { context, errors, voice, page } = await tab({ width: 1440, height: 900 });
    await page.getByTestId('voice.mute').click();
    await page.evaluate(
      () =>
        ((window as unknown as Record<string, unknown>)['__nextSpeech'] = {
          transcript: 'screws please',
          confidence: 0.9,
        }),
    );
    await page.keyboard.down('Space');
    await page.getByTestId('voice.partial').filter({ hasText: 'screws please' }).waitFor();
    expect(await voice.micOpen()).toBe(true);
    await page.keyboard.up('Space');
    await voice.heard(/^Shall I /);
    expect(await voice.micOpen()).toBe(false);
    expect(await voice.spoken()).toEqual([]);
    // A typed answer is an answer like a spoken one; space in the field is a space.
    await voice.type('no, not now');
    await voice.heard('Okay, I will not do that.');
    expect(await voice.micOpen()).toBe(false);
    expect(errors).toEqual([]);
    await context.close();
  }, 60_000);

  it('leaving the voice tab with the talk button held closes the microphone', async () => {
    const { context, errors, voice, page } = await tab({ width: 1440, height: 900 });
    await page.keyboard.down('Space');
    await expect.poll(() => voice.micOpen()).toBe(true);
    // Still held: another view opens (the talk button goes away with the voice tab).
    await page.getByTestId('nav.floor').click();
    await page.getByTestId('view.floor').waitFor();
    expect(await voice.micOpen()).toBe(false);
    await page.keyboard.up('Space');
    expect(errors).toEqual([]);
    await context.close();
  }, 60_000);
});

describe("the worker's own step on the parts desk (issue 11: interaction nodes run for real)", () => {
  let server: FleetServer;
  let browser: Browser;
  beforeAll(async () => {
    [server, browser] = await Promise.all([startFleetServer(PARTS_DESK), launchBrowser()]);
  }, 120_000);
  afterAll(async () => {
    await browser?.close();
    await server?.stop();
  });

  async function tab(lang: 'en' | 'de') {
    const { context, page, errors } = await openContext(browser, TABLET);
    await page.addInitScript((l) => localStorage.setItem('skillflow.lang', l), lang);
    await installSpeechStandIns(page);
    const voice = new VoicePage(page, server.url);
    await voice.open();
    return { context, page, errors, voice };
  }

  it('"unpack the front wheel": the step is spoken and shown with a done button, nothing moves before it, the courier brings the wheel after it', async () => {
    const { context, page, errors, voice } = await tab('en');
    await voice.speak('unpack the front wheel');
    await voice.heard("I'll have front wheel unpacked and brought to your workplace.");
    const step = page.getByTestId('voice.step.unpack');
    await step.waitFor();
    expect(await step.locator('p').first().textContent()).toBe('Please unpack the front wheel in the storage.');
    await voice.heard('Please unpack the front wheel in the storage. Say "done" when you have finished.');
    expect((await voice.spoken()).map((x) => x.text)).toContain(
      'Please unpack the front wheel in the storage. Say "done" when you have finished.',
    );
    expect(await page.getByTestId('voice.light.waiting').getAttribute('data-on')).toBe('true');
    // The run waits for the worker: the courier has not been sent anywhere.
    const run = await server.get<{ state: string; steps: { status: string }[] }>(
      `/api/tasks/${await voice.task(0).getAttribute('data-run')}`,
    );
    expect(run.steps.map((x) => x.status)).toEqual(['waiting', 'waiting', 'waiting', 'waiting']);
    await step.getByTestId('voice.step.done').click();
    await step.waitFor({ state: 'detached' });
    await voice.heard('Thank you, I will carry on.');
    const card = await voice.taskEnds('done');
    expect(await card.getByTestId('voice.task.steps').textContent()).toBe('4 of 4 steps');
    const wheel = await server.get<{ location: string }>('/api/kb/instances/part_17');
    expect(wheel.location).toBe('Workplace');
    // Display names, never ids, wherever the worker reads.
    expect(await page.getByTestId('view.voice').textContent()).not.toContain('part_17');
    const floor = new FloorPage(page);
    await floor.show();
    await floor.objectAt('part_17', 'Workplace');
    expect(await page.getByTestId('floor.objectItem.part_17').textContent()).toContain('front wheel');
    expect(errors).toEqual([]);
    await context.close();
  }, 120_000);

  it('a German session hears German texts with German display names, and its done button says "Fertig"', async () => {
    const { context, page, errors, voice } = await tab('de');
    await voice.speak('pack Hinterrad aus');
    expect(await page.evaluate(() => (window as unknown as { __lastLang: string }).__lastLang)).toBe('de-DE');
    await voice.heard('Ich werde Hinterrad auspacken lassen und an Ihren Arbeitsplatz bringen.');
    const step = page.getByTestId('voice.step.unpack');
    await step.waitFor();
    expect(await step.locator('p').first().textContent()).toBe('Bitte packen Sie Hinterrad im Lager aus.');
    // Spoken after the sentence before it ends: waited for, as the English test waits for it.
    await expect
      .poll(() => voice.spoken())
      .toContainEqual({
        text: expect.stringMatching(/^Bitte packen Sie Hinterrad im Lager aus\./),
        lang: 'de-DE',
      });
    const done = step.getByTestId('voice.step.done');
    expect((await done.textContent())?.trim()).toBe('Fertig');
    await done.click();
    await voice.taskEnds('done');
    expect(await voice.task(0).getByTestId('voice.task.state').textContent()).toBe('Erledigt');
    const text = (await page.getByTestId('view.voice').textContent()) ?? '';
    expect(text).not.toContain('part_18');
    expect(text).not.toMatch(/\b(rear wheel|Your step|steps|Done)\b/);
    expect(errors).toEqual([]);
    await context.close();
  }, 120_000);
});

describe('the study workshop in German (thesis ch. 8)', () => {
  let server: FleetServer;
  let browser: Browser;
  beforeAll(async () => {
    [server, browser] = await Promise.all([startFleetServer('workshop'), launchBrowser()]);
  }, 120_000);
  afterAll(async () => {
    await browser?.close();
    await server?.stop();
  });

  it('"klebe Kugel 1 an das Werkstück" is confirmed with Ja and the floor view draws the part on the workpiece; "lackiere Rechteck 1 grün" paints it', async () => {
    const { context, page, errors } = await openContext(browser, TABLET);
    await page.addInitScript(() => localStorage.setItem('skillflow.lang', 'de'));
    await installSpeechStandIns(page);
    const voice = new VoicePage(page, server.url);
    await voice.open();
    await voice.speak('klebe Kugel 1 an das Werkstück');
    await voice.heard('Soll ich Kugel 1 mit Kleber am Werkstück befestigen?');
    expect(await voice.answers().getAttribute('data-kind')).toBe('yes_no');
    await page.getByTestId('voice.yes').click();
    await voice.taskEnds('done');
    const floor = new FloorPage(page);
    await floor.show();
    await page.getByTestId('floor.part.Ball 1').waitFor();
    expect(await floor.parts('Workpiece 1')).toEqual([{ id: 'Ball 1', x: 0, y: 0, colour: 'black', shape: 'ball' }]);
    await page.getByTestId('nav.voice').click();
    await voice.speak('lackiere Rechteck 1 grün');
    await voice.heard('Ich werde Rechteck 1 grün lackieren.');
    await voice.heard('Rechteck 1 ist jetzt grün und liegt auf der Werkbank.');
    await voice.taskEnds('done');
    const rectangle = await server.get<{ properties: { colour: string } }>(
      `/api/kb/instances/${encodeURIComponent('Rectangle 1')}`,
    );
    expect(rectangle.properties.colour).toBe('green');
    expect(errors).toEqual([]);
    await context.close();
  }, 150_000);
});
