import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import yaml from 'js-yaml';
import JSZip from 'jszip';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Download } from 'playwright-core';
import {
  compilePykwalifySchema,
  parseTrsx,
  validatePykwalify,
  validateRasaConfig,
  validateRasaDomain,
  validateRasaNlu,
  validateTrsx,
} from '@skillflow/nlu-export';
import { launchBrowser, openContext, REPO, startScenarioServer, type ScenarioServer } from './harness.ts';
import { ExportPage } from './pages/ExportPage.ts';

/** The real format files the repo vendors from `../shared/formats/` (Rasa's own schemas, two Mix exports). */
const FORMATS = join(REPO, 'packages/nlu-export/src/test/fixtures/formats');
const format = (path: string) => readFileSync(join(FORMATS, path), 'utf8');

async function unzip(download: Download): Promise<Map<string, string>> {
  const path = await download.path();
  const zip = await JSZip.loadAsync(readFileSync(path!));
  const files = new Map<string, string>();
  for (const f of Object.values(zip.files)) if (!f.dir) files.set(f.name, await f.async('string'));
  return files;
}

/** Validates a YAML file against one of Rasa's pykwalify schemas as vendored (responses merged in, as Rasa does). */
function schemaProblems(text: string, schemaFile: string) {
  const schema = compilePykwalifySchema(
    yaml.load(format(`rasa/${schemaFile}`)),
    yaml.load(format('rasa/responses.yml')),
  );
  return validatePykwalify(yaml.load(text), schema);
}

describe('exporting the training data by button', { timeout: 120_000 }, () => {
  let server: ScenarioServer;
  let browser: Browser;
  beforeAll(async () => {
    [server, browser] = await Promise.all([startScenarioServer(), launchBrowser()]);
  });
  afterAll(async () => {
    await browser?.close();
    await server?.stop();
  });

  it('previews the examples per task and language with their problems and overlaps, then downloads a Rasa project and the Mix files that validate', async () => {
    const { context, page, errors } = await openContext(browser);
    const view = new ExportPage(page, server.url);
    await view.open();
    // Every callable task has examples in both languages.
    for (const task of ['inspect_object', 'ship_object', 'bring_object']) {
      for (const lang of ['en', 'de']) expect(Number(await view.count(task, lang).textContent())).toBeGreaterThan(0);
    }
    await page.getByTestId('export.intent.inspect_object').click();
    const german = page.getByTestId('export.samples.inspect_object.de');
    await german.waitFor();
    // Training text uses the names in the sentence's language, never ids.
    expect(await german.textContent()).toMatch(/prüf/);
    await page.getByTestId('export.problems.none').waitFor();

    // A Rasa project per language, as the CLI's export lays it out.
    const rasa = await unzip(await view.download('rasa'));
    await page.getByTestId('export.rasa.done').waitFor();
    expect([...rasa.keys()].sort()).toEqual([
      'de/config.yml',
      'de/data/nlu.yml',
      'de/domain.yml',
      'en/config.yml',
      'en/data/nlu.yml',
      'en/domain.yml',
    ]);
    for (const lang of ['en', 'de']) {
      const nlu = rasa.get(`${lang}/data/nlu.yml`)!;
      expect(validateRasaNlu(nlu), lang).toEqual([]);
      expect(schemaProblems(nlu, 'nlu.yml'), lang).toEqual([]);
      expect(validateRasaDomain(rasa.get(`${lang}/domain.yml`)!), lang).toEqual([]);
      expect(schemaProblems(rasa.get(`${lang}/domain.yml`)!, 'domain.yml'), lang).toEqual([]);
      expect(validateRasaConfig(rasa.get(`${lang}/config.yml`)!), lang).toEqual([]);
      expect(schemaProblems(rasa.get(`${lang}/config.yml`)!, 'model_config.yml'), lang).toEqual([]);
    }
    // The German examples name things in German.
    expect(rasa.get('de/data/nlu.yml')).toContain('goldenes Gehäuse');

    const mix = await unzip(await view.download('mix'));
    await page.getByTestId('export.mix.done').waitFor();
    const trsx = [...mix.keys()].filter((f) => f.endsWith('.trsx'));
    expect(trsx.length).toBe(2);
    // The same TRSX dialect as the real Mix exports: namespace and version of the project element.
    const real = parseTrsx(format('trsx/nuance-quickstart-travel-ivr-digital.en-US.trsx'));
    const rootOf = (xml: string) => /<project [^>]*>/.exec(xml)![0];
    const attr = (el: string, name: string) => new RegExp(`${name}="([^"]*)"`).exec(el)?.[1];
    const realRoot = rootOf(format('trsx/nuance-quickstart-travel-ivr-digital.en-US.trsx'));
    for (const f of trsx) {
      const xml = mix.get(f)!;
      expect(validateTrsx(xml), f).toEqual([]);
      expect(attr(rootOf(xml), 'xmlns:nuance')).toBe(attr(realRoot, 'xmlns:nuance'));
      expect(attr(rootOf(xml), 'nuance:version')).toBe(attr(realRoot, 'nuance:version'));
      const doc = parseTrsx(xml);
      expect(doc.intents.length).toBeGreaterThan(0);
      expect(doc.samples.length).toBeGreaterThan(0);
    }
    expect(real.intents.length).toBeGreaterThan(0);

    // One language alone: the German TRSX file, as the card lists it, the same as in the zip.
    const germanFile = trsx.find((f) => f.includes('deu'))!;
    const one = await view.downloadMixFile(germanFile);
    expect(one.suggestedFilename()).toBe(germanFile);
    const xml = readFileSync((await one.path())!, 'utf8');
    expect(validateTrsx(xml)).toEqual([]);
    expect(attr(rootOf(xml), 'xml:lang')).toBe('deu-DEU');
    expect(xml).toBe(mix.get(germanFile));
    expect(await page.getByTestId('export.mix.done').textContent()).toContain(germanFile);
    expect(errors).toEqual([]);
    await context.close();
  });
});
