// Issue 11 on the study workshop (thesis ch. 8) in real Chromium: a participant builds the three
// construction plans by push-to-talk in the voice tab, once in English and once in German, on the
// simulated fleet; after each plan the floor view's drawing of the workpiece is checked against the
// server's KB, and the KB against the plan. The sentences are in workshopStudy.ts.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { parse } from 'yaml';
import { launchBrowser, openContext, REPO } from './harness.ts';
import { startFleetServer, type FleetServer } from './pages/fleet.ts';
import { installSpeechStandIns, VoicePage } from './pages/VoicePage.ts';
import { FloorPage } from './pages/FloorPage.ts';
import { planCells, sayRequest, THIRD_PARTICIPANT, type StudyRequest } from './workshopStudy.ts';

const TABLET = { width: 1024, height: 768 };

/** The workshop's display names per language, as the model gives them (the API's lists carry one). */
const MODEL_NAMES = new Map(
  Object.entries(
    parse(readFileSync(join(REPO, 'models/workshop/instances.yaml'), 'utf8')) as Record<
      string,
      { readonly name?: string | Readonly<Record<string, string>> }
    >,
  ).map(([id, v]) => [id, v.name]),
);
const nameIn = (id: string, lang: string) => {
  const n = MODEL_NAMES.get(id);
  return typeof n === 'string' ? n : (n?.[lang] ?? id);
};

interface Instance {
  readonly id: string;
  readonly concepts: readonly string[];
  readonly location: string | null;
  readonly properties: Readonly<Record<string, unknown>>;
}
interface Run {
  readonly task: string;
  readonly args: Readonly<Record<string, string>>;
  readonly state: string;
}

for (const lang of ['en', 'de'] as const) {
  describe(`the workshop by voice in ${lang === 'en' ? 'English' : 'German'}: three construction plans, each drawn on the floor view as the KB has it`, () => {
    let server: FleetServer;
    let browser: Browser;
    beforeAll(async () => {
      [server, browser] = await Promise.all([startFleetServer('workshop', { speed: 200 }), launchBrowser()]);
    }, 120_000);
    afterAll(async () => {
      await browser?.close();
      await server?.stop();
    });

    const instance = (id: string) => server.get<Instance>(`/api/kb/instances/${encodeURIComponent(id)}`);
    const all = async (concept: string) =>
      Promise.all(
        (await server.get<{ id: string }[]>(`/api/kb/instances?concept=${concept}`)).map((i) => instance(i.id)),
      );

    /** Says one request (workshopStudy.ts: `sayRequest`) and checks the run it started, once it is done. */
    async function request(page: Page, voice: VoicePage, req: StudyRequest): Promise<Run> {
      const runId = await sayRequest(page, voice, req, lang);
      const run = await server.get<Run>(`/api/tasks/${runId}`);
      // The task and every argument the sentence said, as meant.
      expect(
        { task: run.task, colour: run.args['colour'], direction: run.args['direction'], method: run.args['method'] },
        req.say,
      ).toEqual({
        task: req.task,
        colour: req.colour,
        direction: req.direction,
        method: req.method,
      });
      return run;
    }

    it(`builds ${THIRD_PARTICIPANT[lang].map((p) => p.name).join(', ')} by push-to-talk and ships each; the floor view draws each workpiece as the server's KB has it, and that is the plan`, async () => {
      const { context, page, errors } = await openContext(browser, TABLET);
      await page.addInitScript((l) => localStorage.setItem('skillflow.lang', l), lang);
      await installSpeechStandIns(page);
      const voice = new VoicePage(page, server.url);
      const floor = new FloorPage(page);
      await voice.open();

      for (const plan of THIRD_PARTICIPANT[lang]) {
        const benches = (await all('Workpiece')).filter((w) => w.location === 'Workbench');
        expect(
          benches.map((w) => w.properties['part_count'] ?? 0),
          `${plan.name}: one blank workpiece on the workbench`,
        ).toEqual([0]);
        const workpiece = benches[0]!.id;

        for (const req of plan.requests[lang]) {
          const run = await request(page, voice, req);
          if (lang !== 'de' || plan !== THIRD_PARTICIPANT.de[0]) continue;
          // The two German sentences, by the names on the parts.
          if (req.say === 'Lackiere Rechteck 1 grün.') {
            expect(run.args['part']).toBe('Rectangle 1');
            await voice.heard('Ich werde Rechteck 1 grün lackieren.');
            expect((await instance('Rectangle 1')).properties['colour']).toBe('green');
          }
          if (req.say === 'Befestige Kugel 2 links.') {
            // No method said: it asked "Kleber oder Schrauben?" with a button each (answered above).
            await voice.heard('Befestigung: Kleber oder Schrauben?');
            expect(run.args['part']).toBe('Ball 2');
            const ball = await instance('Ball 2');
            expect({ ...ball.properties, concepts: ball.concepts }).toMatchObject({
              attached_to: workpiece,
              neighbour: 'Rectangle 1',
              direction: 'left',
              method: 'glue',
              colour: 'blue',
              grid_x: -1,
              grid_y: 0,
              concepts: ['Ball'],
            });
          }
        }

        // The finished workpiece, as the server's KB has it…
        const wp = await instance(workpiece);
        expect(wp.location, `${plan.name}: ${workpiece} shipped`).toBe('Shipping');
        const parts = (await Promise.all([all('Ball'), all('Rectangle')]))
          .flat()
          .filter((p) => p.properties['attached_to'] === workpiece);
        const at = new Map(parts.map((p) => [`${p.properties['grid_x']},${p.properties['grid_y']}`, p]));
        // …is the plan: each part in its cell, shape, colour and method, attached to the one before.
        const cells = planCells(plan);
        expect(parts.length).toBe(plan.parts.length);
        let before: string | null = null;
        for (const p of plan.parts) {
          const [x, y] = cells.get(p.label)!;
          const got = at.get(`${x},${y}`);
          expect(
            got && {
              shape: got.concepts[0],
              colour: got.properties['colour'],
              method: got.properties['method'],
              neighbour: got.properties['neighbour'],
            },
            `${plan.name} ${p.label} at (${x}, ${y})`,
          ).toEqual({ shape: p.shape, colour: p.colour, method: p.method, neighbour: before });
          before = got!.id;
        }
        expect(wp.properties['last_part']).toBe(before);

        // …and the floor view draws exactly that, at the shipping station.
        await floor.show();
        await floor.objectAt(workpiece, 'Shipping');
        await floor
          .workpiece(workpiece)
          .and(page.locator(`[data-parts="${plan.parts.length}"]`))
          .waitFor();
        const drawn = await floor.parts(workpiece);
        const want = parts.map((p) => ({
          id: p.id,
          x: p.properties['grid_x'],
          y: p.properties['grid_y'],
          colour: p.properties['colour'],
          shape: String(p.concepts[0]).toLowerCase(),
        }));
        const order = (a: { id: string }, b: { id: string }) => a.id.localeCompare(b.id);
        expect([...drawn].sort(order)).toEqual([...want].sort(order));
        // On the map its parts ride on the workpiece's small grid, not drawn a second time beside it.
        for (const p of parts) expect(await floor.object(p.id).count(), `${p.id} drawn loose on the map`).toBe(0);
        // The snake's head is marked, and a screw head drawn at each screwed joint.
        expect(await floor.workpiece(workpiece).locator('.part.head').getAttribute('data-testid')).toBe(
          `floor.part.${before}`,
        );
        expect(await floor.workpiece(workpiece).locator('g.screw').count()).toBe(
          plan.parts.filter((p, i) => i > 0 && p.method === 'screw').length,
        );
        // The workpieces still blank are named in one line in the worker's language, not drawn.
        const blanks = (await all('Workpiece')).filter((w) => !Number(w.properties['part_count'] ?? 0));
        const blankLine = page.getByTestId('floor.workpieces.blank');
        for (const b of blanks) {
          expect(await floor.workpiece(b.id).count(), `${b.id} drawn`).toBe(0);
          expect(await blankLine.textContent()).toContain(nameIn(b.id, lang));
        }
        await page.getByTestId('nav.voice').click();
        await page.getByTestId('view.voice').waitFor();
      }

      // Every request was done, and the worker heard only their language.
      const spoken = await voice.spoken();
      expect(spoken.length).toBeGreaterThan(0);
      expect(spoken.filter((s) => !s.lang.startsWith(lang))).toEqual([]);
      if (lang === 'de')
        expect(
          spoken.filter((s) =>
            /\b(Ball|Rectangle|Workpiece) \d|\b(glue|screw|left|right|red|blue|green|yellow|white|black)\b/.test(
              s.text,
            ),
          ),
        ).toEqual([]);
      expect(errors).toEqual([]);
      await context.close();
    }, 300_000);
  });
}
