/**
 * Screenshots of the editor in real Chromium against the real server on a copy of models/mrk40:
 * `npm run screenshots` writes the README's `docs/img/editor.png` (and, issue 16, `plan.png`,
 * `run.png`, `kb.png`: the live run on `skillflow sim-robots`); `-- --out DIR` writes every
 * view at 1440×900 and 1024×768 into DIR instead, for looking at the UI while building it.
 */
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { parseArgs } from 'node:util';
import { launchBrowser, openContext, REPO, startScenarioServer } from './harness.ts';
import { EditorPage } from './pages/EditorPage.ts';
import { TryPanel } from './pages/TryPanel.ts';
import { RunPage } from './pages/RunPage.ts';
import { KbPage } from './pages/KbPage.ts';
import { VoicePage } from './pages/VoicePage.ts';
import { startSimRobots, type SimFleet } from './fleet.ts';

/** Shots the README shows, by name (the editor's own first). */
const README: Readonly<Record<string, string>> = {
  inspect_object: 'editor.png',
  plan: 'plan.png',
  run: 'run.png',
  'kb-robots': 'kb.png',
  voice: 'voice.png',
  floor: 'floor.png',
};

const USAGE = `usage: npx tsx e2e/screenshots.ts [--out DIR] [--only NAME,…]
  (no --out)  rewrites the README's images in docs/img
  --out DIR   writes every view at 1440×900 and 1024×768 as DIR/<name>-<width>.png
  --only      just these views; an unknown name is reported with the list of known ones
              (German views are named de-<name>; workshop-floor is the study workshop's floor)
`;
let parsed: ReturnType<typeof parseArgs<{ options: typeof OPTIONS }>>;
const OPTIONS = { out: { type: 'string' }, only: { type: 'string' }, help: { type: 'boolean' } } as const;
try {
  parsed = parseArgs({ options: OPTIONS });
} catch (err) {
  process.stderr.write(`screenshots: ${(err as Error).message}\n${USAGE}`);
  process.exit(2);
}
const { values } = parsed;
if (values.help) {
  process.stdout.write(USAGE);
  process.exit(0);
}
/** Every view's name, to tell which of --only matched nothing. */
const known = new Set<string>(['workshop-floor']);
// A data folder, so that the simulated fleet finds the broker logins serve writes there.
const server = await startScenarioServer('mrk40', undefined, { data: true });
let fleet: SimFleet | undefined;
const browser = await launchBrowser();
try {
  const sizes = values.out
    ? [
        { width: 1440, height: 900 },
        { width: 1024, height: 768 },
      ]
    : [{ width: 1440, height: 900 }];
  // The failed-run shots need the drone's grab to fail once each (the faults are used up in order).
  // They are taken at the first size only: after the first pass's runs the objects lie elsewhere
  // and the plan for the second may not give the grab to the drone at all.
  const failedShots = ['run-failed', 'de-run-failed'].filter((n) => !values.only || values.only.split(',').includes(n));
  const faults = Array.from({ length: failedShots.length }, () => ['--fault', 'Mavic2:fail:grab']).flat();
  const fleetUp = () => startSimRobots(server, 7, ['--speed', '4', ...faults]);
  for (const viewport of sizes) {
    const { context, page, errors } = await openContext(browser, viewport);
    const editor = new EditorPage(page, server.url);
    /** The views of issue 16 in one language (German shots are named `de-…`). */
    const studioShots = (lang: 'en' | 'de'): [string, () => Promise<void>][] => {
      const named = (name: string) => (lang === 'en' ? name : `de-${name}`);
      const object = lang === 'en' ? 'gold housing' : 'goldenes Gehäuse';
      // The language is the page's own setting (kept in localStorage): set it on every view.
      const speak = () => page.getByTestId(`lang.${lang}`).click();
      return [
        [
          named('plan'),
          async () => {
            await editor.open('inspect_object');
            await speak();
            const tryPanel = new TryPanel(page);
            await tryPanel.open();
            await tryPanel.plan({ object });
            await page.getByTestId('gantt.row.Kuka').waitFor();
            // As a planner reads the plan: the inspection's bar clicked brings its node up readable, with its neighbours.
            await page.getByTestId('gantt.step.inspect').click();
            await page.getByTestId('canvas.node.inspect.plan').waitFor();
          },
        ],
        [
          named('plan-infeasible'),
          async () => {
            await editor.open('inspect_object');
            await speak();
            await editor.selectNode('hand_to_inspector');
            await editor.shortcut('Delete');
            await editor.selectNode('to_station');
            await page.getByTestId('inspector.transition.next').selectOption('inspect');
            const tryPanel = new TryPanel(page);
            await tryPanel.open();
            await tryPanel.plan({ object });
            await page.getByTestId('try.unmatched').waitFor();
          },
        ],
        [
          named('run'),
          async () => {
            // Leave the task as it was before the infeasible shot's edit.
            await page.evaluate(() => {
              for (const k of Object.keys(localStorage)) if (!k.includes('lang')) localStorage.removeItem(k);
            });
            fleet ??= await fleetUp();
            await editor.open('inspect_object');
            await speak();
            const tryPanel = new TryPanel(page);
            await tryPanel.open();
            await tryPanel.plan({ object }, 'fleet');
            await page.getByTestId('try.run').click();
            const run = new RunPage(page);
            await run.waitLoaded();
            await run.waitNode('inspect', 'running');
          },
        ],
        [
          named('replay'),
          async () => {
            const run = new RunPage(page);
            await run.waitState('done');
            await page
              .locator('[data-testid="run.event"][data-type="node_state"][data-node="hand_back"][data-state="entered"]')
              .click();
            await run.waitNode('hand_back', 'running');
          },
        ],
        [
          named('run-failed'),
          async () => {
            // The drone's grab fails; the planner aborts: the run view says why in the planner's language.
            fleet ??= await fleetUp();
            await editor.open('bring_object');
            await speak();
            const tryPanel = new TryPanel(page);
            await tryPanel.open();
            await tryPanel.plan({ object: 'Crystalclear 40mm' }, 'fleet');
            await page.getByTestId('try.run').click();
            const run = new RunPage(page);
            await run.waitLoaded();
            await run.waitState('blocked');
            await page.getByTestId('run.resolve.abort').click();
            await run.waitState('failed');
            await page.getByTestId('run.reason').waitFor();
          },
        ],
        [
          named('runs'),
          async () => {
            await page.goto(`${server.url}/runs`);
            await speak();
            await page.getByTestId('runs.table').waitFor();
          },
        ],
        [
          named('kb-concepts'),
          async () => {
            await new KbPage(page, server.url).open('concepts');
            await speak();
            await page.getByTestId('kb.concept.MobiPick').first().click();
          },
        ],
        [
          named('kb-instances'),
          async () => {
            await new KbPage(page, server.url).open('instances');
            await speak();
            await page.getByTestId('kb.instance.EdelGold B-').click();
            await page.getByTestId('kb.resolved.manufacturer').waitFor();
          },
        ],
        [
          named('kb-locations'),
          async () => {
            await new KbPage(page, server.url).open('locations');
            await speak();
            await page.getByTestId('kb.floorPlan.loc.KukaCell').click();
          },
        ],
        [
          named('kb-robots'),
          async () => {
            await new KbPage(page, server.url).open('robots');
            await speak();
            await page.getByTestId('kb.robot.Mavic2').click();
          },
        ],
        [
          named('kb-vocabulary'),
          async () => {
            await new KbPage(page, server.url).open('vocabulary');
            await speak();
          },
        ],
        [
          named('kb-texts'),
          async () => {
            // The tasks' texts: a node without its German text (as a planner finds it) and one with a
            // placeholder the node's own text lacks, flagged where it is typed.
            const kb = new KbPage(page, server.url);
            await kb.open('vocabulary');
            await speak();
            const announce = page.getByTestId('kb.texts.node.bring_object.announce.de');
            await announce.fill('');
            await announce.press('Enter');
            await page.getByTestId('kb.texts.node.bring_object.arrived.de').fill('{objekt} ist an Ihrem Arbeitsplatz.');
            await page.getByTestId('kb.texts.node.bring_object.arrived.de.error').waitFor();
            await page.getByTestId('kb.texts.task.bring_object').evaluate((e) => e.scrollIntoView({ block: 'start' }));
          },
        ],
        [
          named('texts-canvas'),
          async () => {
            // A spoken node's card says the text in the UI language (tagged), the inspector edits the source.
            await editor.open('bring_object');
            await speak();
            await editor.find('announce');
            await editor.selectNode('announce');
            await page.getByTestId('inspector.translations').waitFor();
          },
        ],
        [
          named('export'),
          async () => {
            await page.goto(`${server.url}/export`);
            await speak();
            await page.getByTestId('export.intents').waitFor();
            await page.getByTestId('export.intent.inspect_object').click();
          },
        ],
      ];
    };
    const shots: [string, () => Promise<void>][] = [
      [
        'scenario',
        async () => {
          await page.goto(`${server.url}/scenario`);
          await page.getByTestId('view.scenario').waitFor();
        },
      ],
      [
        'empty',
        async () => {
          await page.goto(`${server.url}/tasks`);
          await page.getByTestId('tasks').waitFor();
        },
      ],
      [
        'inspect_object',
        async () => {
          await editor.open('inspect_object');
          await editor.selectNode('inspect');
        },
      ],
      [
        'bring_object',
        async () => {
          await editor.open('bring_object');
        },
      ],
      [
        'de',
        async () => {
          await editor.open('inspect_object');
          await page.getByTestId('lang.de').click();
          await editor.selectNode('start');
        },
      ],
      [
        'problems',
        async () => {
          await page.getByTestId('lang.en').click();
          await editor.open('bring_object');
          await editor.drop('robot.inspect', { x: 120, y: 40 });
          await editor.setField('location', 'Storage');
          await page.getByTestId('problems.item.fleet_cannot').waitFor();
        },
      ],
      // Issue 16: try, run, replay, the knowledge base, export — in English, then all of it in German.
      ...(['en', 'de'] as const).flatMap((lang) => studioShots(lang)),
      // Issue 11: the worker's voice tab after a request that asked back, on the simulated fleet, then
      // the floor. Once, at the first size: the requests start real runs on the shared fleet.
      ...(viewport !== sizes[0] ? [] : (['en', 'de'] as const)).flatMap((lang): [string, () => Promise<void>][] => [
        [
          lang === 'en' ? 'voice' : 'de-voice',
          async () => {
            fleet ??= await fleetUp();
            const voice = new VoicePage(page, server.url);
            await voice.open();
            await page.getByTestId(`lang.${lang}`).click();
            // Different parts per shot: a second request for screws that are still on their way cannot be planned.
            await voice.type(lang === 'en' ? 'bring me the screws for my housing' : 'bring mir bitte ein Gehäuse');
            // It asks which housing, then which clockwork: the first choice each time, until the task runs.
            for (let asked = 0; asked < 3; asked++) {
              const yes = page.getByTestId('voice.yes');
              await voice.task(0).or(voice.choices().first()).or(yes).waitFor();
              if (await voice.task(0).isVisible()) break;
              const questions = await voice.systemLines().count();
              await ((await yes.isVisible()) ? yes : voice.choices().first()).click();
              await voice.systemLines().nth(questions).waitFor();
            }
            await voice.task(0).waitFor();
          },
        ],
        [
          lang === 'en' ? 'floor' : 'de-floor',
          async () => {
            await page.goto(`${server.url}/floor`);
            await page.getByTestId(`lang.${lang}`).click();
            await page.getByTestId('view.floor').waitFor();
          },
        ],
      ]),
    ];
    for (const [name, show] of shots) {
      known.add(name);
      if (values.only && !values.only.split(',').includes(name)) continue;
      if (failedShots.includes(name) && viewport !== sizes[0]) continue;
      await show();
      if (values.out) {
        mkdirSync(values.out, { recursive: true });
        await page.screenshot({ path: join(values.out, `${name}-${viewport.width}.png`) });
      } else if (README[name]) {
        mkdirSync(join(REPO, 'docs/img'), { recursive: true });
        await page.screenshot({ path: join(REPO, 'docs/img', README[name]) });
      }
    }
    if (errors.length) console.error(`page errors at ${viewport.width}×${viewport.height}:\n  ${errors.join('\n  ')}`);
    await context.close();
  }
} finally {
  await browser.close();
  await fleet?.stop();
  await server.stop();
}

// Issue 11 on the study workshop (thesis ch. 8): the floor view with a finished workpiece, the
// "hook" plan built by push-to-talk in the voice tab on the simulated fleet (workshopStudy.ts).
if (!values.only || values.only.split(',').includes('workshop-floor')) {
  const { startFleetServer } = await import('./pages/fleet.ts');
  const { sayRequest, THIRD_PARTICIPANT } = await import('./workshopStudy.ts');
  const [workshop, shopBrowser] = await Promise.all([startFleetServer('workshop', { speed: 200 }), launchBrowser()]);
  try {
    const viewport = { width: 1440, height: 900 };
    const { page, errors } = await openContext(shopBrowser, viewport);
    const voice = new VoicePage(page, workshop.url);
    await voice.open();
    const hook = THIRD_PARTICIPANT.en[0]!;
    // Every part attached; not shipped, so the workpiece stays on the workbench between the arms.
    // Typed: under tsx the speech stand-in's page script does not run (its transpiled source calls a
    // helper the page lacks), and the shot is of the floor, not of push-to-talk.
    for (const req of hook.requests.en.filter((r) => r.task !== 'ship_workpiece'))
      await sayRequest(page, voice, req, 'en', 'type');
    await page.getByTestId('nav.floor').click();
    await page.locator(`[data-testid="floor.workpiece.Workpiece 1"][data-parts="${hook.parts.length}"]`).waitFor();
    const path = values.out
      ? join(values.out, `workshop-floor-${viewport.width}.png`)
      : join(REPO, 'docs/img/workshop-floor.png');
    mkdirSync(join(path, '..'), { recursive: true });
    await page.screenshot({ path });
    if (errors.length) console.error(`page errors on the workshop floor:\n  ${errors.join('\n  ')}`);
  } finally {
    await shopBrowser.close();
    await workshop.stop();
  }
}

const unknown = (values.only?.split(',') ?? []).filter((n) => !known.has(n));
if (unknown.length) {
  process.stderr.write(`screenshots: no view named ${unknown.join(', ')}; the views are: ${[...known].join(', ')}\n`);
  process.exitCode = 2;
}
