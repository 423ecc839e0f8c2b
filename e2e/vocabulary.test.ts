// A task's spoken texts in every language, in the browser: the Wörter tab writes a node's German
// text into vocabulary.yaml, the canvas shows it on the node's card, and a translation whose
// placeholders the node's own text lacks is flagged while it is typed and refused on save.
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import yaml from 'js-yaml';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { launchBrowser, openContext, startScenarioServer, type ScenarioServer } from './harness.ts';
import { KbPage } from './pages/KbPage.ts';
import { EditorPage } from './pages/EditorPage.ts';

type VocabularyFile = { tasks: Record<string, { say?: Record<string, Record<string, string>> }> };

describe("a task's spoken texts per language in the browser", { timeout: 120_000 }, () => {
  let server: ScenarioServer;
  let browser: Browser;
  beforeAll(async () => {
    // As a planner finds it: one of bring_object's texts has no German yet.
    const withoutAnnounce = (dir: string) => {
      const path = join(dir, 'vocabulary.yaml');
      const text = readFileSync(path, 'utf8');
      const line = '      announce: { de: "Ich bringe Ihnen {object}." }\n';
      if (!text.includes(line)) throw new Error('models/mrk40/vocabulary.yaml no longer has the announce line');
      writeFileSync(path, text.replace(line, ''));
    };
    [server, browser] = await Promise.all([startScenarioServer('mrk40', withoutAnnounce), launchBrowser()]);
  });
  afterAll(async () => {
    await browser?.close();
    await server?.stop();
  });
  const vocabulary = () => readFileSync(join(server.dir, 'vocabulary.yaml'), 'utf8');

  it('a German planner gives a node its German text: saved in vocabulary.yaml, and the card says it in German', async () => {
    const { context, page, errors } = await openContext(browser);
    const kb = new KbPage(page, server.url);
    await kb.open('vocabulary');
    await page.getByTestId('lang.de').click();
    const task = page.getByTestId('kb.texts.task.bring_object');
    // The task by what it does, in German; the one missing text counted.
    expect(await task.locator('h3').textContent()).toContain('Objekt zu Ihrem Arbeitsplatz bringen');
    expect(await page.getByTestId('kb.texts.task.bring_object.missing').textContent()).toBe(
      'Fehlende Übersetzungen: 1',
    );
    expect(await page.getByTestId('kb.texts.node.bring_object.announce.source').textContent()).toBe(
      'I am bringing you the {object}.',
    );
    const field = page.getByTestId('kb.texts.node.bring_object.announce.de');
    expect(await field.inputValue()).toBe('');
    const before = (yaml.load(vocabulary()) as VocabularyFile).tasks['bring_object']!.say;
    await field.fill('Ich bringe Ihnen {object}.');
    await field.press('Enter');
    await kb.waitUnsaved();
    await page.getByTestId('kb.texts.task.bring_object.missing').waitFor({ state: 'detached' });
    await kb.save();
    await kb.waitSaved();

    const text = vocabulary();
    // Written the comment-keeping way, beside the other texts of the task.
    expect(text).toContain('# How the dialogue speaks about each task ("I\'ll bring EdelGold B- to your workplace").');
    // The new text beside the task's others, which stay as they were.
    expect((yaml.load(text) as VocabularyFile).tasks['bring_object']!.say).toEqual({
      ...before,
      announce: { de: 'Ich bringe Ihnen {object}.' },
    });
    expect(Object.keys(before!)).toEqual(['tell_here', 'out_of_stock', 'arrived']);

    await page.reload();
    await page.getByTestId('kb.texts.task.bring_object').waitFor();
    expect(await page.getByTestId('kb.texts.node.bring_object.announce.de').inputValue()).toBe(
      'Ich bringe Ihnen {object}.',
    );
    // The node's link opens it in the editor, selected; its card says the German text, tagged.
    await page.getByTestId('kb.texts.node.bring_object.announce.open').click();
    await page.getByTestId('inspector.node.announce').waitFor();
    const editor = new EditorPage(page, server.url);
    await editor.waitReady('bring_object');
    const card = page.getByTestId('canvas.node.announce');
    await card.getByText('„Ich bringe Ihnen {object}.“').waitFor();
    expect(await page.getByTestId('canvas.node.announce.lang').textContent()).toBe('DE');
    // The inspector edits the source and shows the German beside it.
    expect(await page.getByTestId('inspector.field.say').inputValue()).toBe('I am bringing you the {object}.');
    expect(await page.getByTestId('inspector.translation.de').textContent()).toContain('„Ich bringe Ihnen {object}.“');
    // In English the card says the model's own text, untagged.
    await page.getByTestId('lang.en').click();
    await card.getByText('“I am bringing you the {object}.”').waitFor();
    expect(await page.getByTestId('canvas.node.announce.lang').count()).toBe(0);
    // The inspector's link leads back to the Wörter tab, at the node's German text.
    await page.getByTestId('inspector.translations.edit').click();
    await expect
      .poll(() => page.evaluate(() => document.activeElement?.getAttribute('data-testid')))
      .toBe('kb.texts.node.bring_object.announce.de');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('a node renamed in the inspector keeps its German text: the save moves it in vocabulary.yaml, the card still says it', async () => {
    const { context, page, errors } = await openContext(browser);
    const editor = new EditorPage(page, server.url);
    await editor.open('bring_object');
    await page.getByTestId('lang.de').click();
    const german = (yaml.load(vocabulary()) as VocabularyFile).tasks['bring_object']!.say!['arrived'];
    expect(german).toEqual({ de: expect.stringContaining('{object}') });
    const before = vocabulary();
    const rename = async (from: string, to: string) => {
      await editor.selectNode(from);
      const id = editor.field('id');
      await id.fill(to);
      await id.press('Enter');
      await page.getByTestId(`inspector.node.${to}`).waitFor();
      await editor.save();
      await editor.waitSaved();
    };
    await rename('arrived', 'arrived_here');
    // The planner is told, in German.
    await expect
      .poll(() => page.getByTestId('toast').textContent())
      .toBe('Gespeichert. Die Übersetzungen der umbenannten Knoten sind mitgezogen (1)');
    const say = (yaml.load(vocabulary()) as VocabularyFile).tasks['bring_object']!.say!;
    expect(say['arrived_here']).toEqual(german);
    expect(say['arrived']).toBeUndefined();
    // The renamed node's card says its German text, tagged, as before the rename.
    await page.getByTestId('canvas.node.arrived_here.lang').waitFor();
    expect(await editor.node('arrived_here').textContent()).toContain(german!['de']!.slice(0, 12));
    // Renamed back (the other tests use the node), the file is as it was.
    await rename('arrived_here', 'arrived');
    expect(vocabulary()).toBe(before);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('flags a placeholder the node does not have where it is typed, and the save is refused naming task, node and language', async () => {
    const { context, page, errors } = await openContext(browser);
    const kb = new KbPage(page, server.url);
    await kb.open('vocabulary');
    await page.getByTestId('lang.de').click();
    const before = vocabulary();
    const field = page.getByTestId('kb.texts.node.bring_object.arrived.de');
    await field.fill('{objekt} ist an Ihrem Arbeitsplatz.');
    // Flagged at once, in German, before the field is left.
    const flag = page.getByTestId('kb.texts.node.bring_object.arrived.de.error');
    expect(await flag.textContent()).toContain(
      '{objekt} steht nicht im eigenen Text des Knotens, dafür hat der Dialog keinen Wert',
    );
    expect(await flag.textContent()).toContain('Der Knoten hat: {object}');
    expect(await field.getAttribute('aria-invalid')).toBe('true');
    await field.press('Enter');
    await kb.waitUnsaved();
    await kb.save();
    const refused = page.getByTestId('kb.saveError');
    await refused.waitFor();
    expect(await refused.textContent()).toContain(
      "task 'bring_object', node 'arrived', de: '{objekt}' is not in the node's own text",
    );
    expect(vocabulary()).toBe(before);
    // Put right, the flag goes and the save goes through.
    await field.fill('{object} ist an Ihrem Arbeitsplatz angekommen.');
    // (Waited for: the page re-renders after the input event, not within it.)
    await flag.waitFor({ state: 'detached' });
    await field.press('Enter');
    await kb.save();
    await kb.waitSaved();
    expect((yaml.load(vocabulary()) as VocabularyFile).tasks['bring_object']!.say!['arrived']).toEqual({
      de: '{object} ist an Ihrem Arbeitsplatz angekommen.',
    });
    expect(errors).toEqual(['PUT /api/kb/files/vocabulary: 422']);
    await context.close();
  });
});
