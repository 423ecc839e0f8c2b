import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { launchBrowser, openContext } from './harness.ts';
import { startFleetServer, type FleetServer } from './pages/fleet.ts';
import { installSpeechStandIns, VoicePage } from './pages/VoicePage.ts';
import { FloorPage } from './pages/FloorPage.ts';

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
    const records = await server.get<{ text: string; outcome: string; feedback: boolean | null }[]>('/api/dialogue/utterances');
    expect(records.find((r) => r.text === 'bring me the EdelGold B-')).toMatchObject({ outcome: 'started', feedback: true });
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
    await voice.taskEnds('done');
    expect(await voice.task(0).locator('b').textContent()).toBe('hand me the screws');
    await voice.answers().waitFor({ state: 'detached' });
    expect(errors).toEqual([]);
    await context.close();
  }, 120_000);

  it('a low-confidence sentence brings yes/no; "no" drops it and counts as a failed request', async () => {
    const { context, errors, voice, page } = await tab();
    await voice.speak('screws please');
    await voice.heard(/^I understood: .*Is that right\?$/);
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
    await page.evaluate(() => ((window as unknown as Record<string, unknown>)['__nextSpeech'] = { transcript: 'screws please', confidence: 0.9 }));
    await page.keyboard.down('Space');
    await page.getByTestId('voice.partial').filter({ hasText: 'screws please' }).waitFor();
    expect(await voice.micOpen()).toBe(true);
    await page.keyboard.up('Space');
    await voice.heard(/^I understood/);
    expect(await voice.micOpen()).toBe(false);
    expect(await voice.spoken()).toEqual([]);
    // A typed answer is an answer like a spoken one; space in the field is a space.
    await voice.type('no thanks');
    await voice.heard('Okay, I will not do that.');
    expect(await voice.micOpen()).toBe(false);
    expect(errors).toEqual([]);
    await context.close();
  }, 60_000);
});
