// The virtual workshop of the voice study (thesis ch. 8, issue 17), end to end: a participant builds
// three workpieces by voice through the HTTP dialogue API, in English and in German, on the simulated
// fleet over MQTT; the finished workpieces are read back from the server's live KB. The plans and the
// sentences are in test/dialogue/study.ts. Below, the Snake logic of the task model on its own.
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { initializeTask, simulateAll, type KnowledgeBase } from '@skillflow/core';
import { trainingSentencesMatching } from '@skillflow/nlu-export';
import { loadScenarioDir } from '../src/scenario.ts';
import { REPO } from './helpers.ts';
import {
  firstTryRate,
  planCells,
  playStudy,
  STUDY_PLANS,
  studySentences,
  type Lang,
  type StudyOutcome,
} from './dialogue/study.ts';
import { inProcessServerWithFleet } from './runHelpers.ts';

const MODELS = join(REPO, 'models/workshop');

describe('the study sentences are held out', () => {
  const loaded = loadScenarioDir(MODELS);
  if (!loaded.ok) throw new Error(JSON.stringify(loaded.issues));
  for (const lang of ['en', 'de'] as const) {
    it(`${lang}: none has the shape of a training sentence`, () => {
      for (const text of studySentences(lang))
        expect(trainingSentencesMatching(loaded.value.kb, loaded.value.library, text, lang), text).toEqual([]);
    });
  }
});

for (const lang of ['en', 'de'] as const satisfies readonly Lang[]) {
  describe(`the voice study in ${lang === 'en' ? 'English' : 'German'}: three workpieces by voice`, () => {
    // A fresh server per language: a full warehouse and a blank workpiece on the workbench.
    const server = inProcessServerWithFleet(MODELS, 400);
    let outcome: StudyOutcome;

    beforeAll(async () => {
      // The study is played once, here: every test below reads its outcome, whichever runs first.
      outcome = await playStudy(server.url, lang, `study-${lang}`);
    }, 240_000);

    it('builds and ships the three plans; each finished workpiece matches its plan in the KB', () => {
      expect(outcome.workpieces.map((w) => w.id)).toEqual(['Workpiece 1', 'Workpiece 2', 'Workpiece 3']);
    });

    it('does at least 90 % of the requests as meant on the first try (a yes/no confirmation allowed)', () => {
      const misses = outcome.results.filter((r) => !r.firstTry).map((r) => `${r.say} → ${r.heard}`);
      expect(firstTryRate(outcome.results), misses.join('\n')).toBeGreaterThanOrEqual(0.9);
    });

    it(`speaks ${lang === 'en' ? 'English' : 'German'} throughout, with display names, and says what it does`, () => {
      expect(outcome.heard.filter((r) => r.lang !== lang)).toEqual([]);
      if (lang === 'de')
        expect(
          outcome.heard.filter((r) =>
            /\b(Ball|Rectangle|Workpiece) \d|\b(glue|screw|left|right|top|bottom|red|blue|green|yellow|white|black)\b/.test(
              r.text,
            ),
          ),
        ).toEqual([]);
      // Every started task is announced ("I'll paint Ball 1 red") and reported done.
      expect(outcome.heard.filter((r) => r.key === 'task_will').length).toBe(
        outcome.heard.filter((r) => r.key === 'task_done').length,
      );
      expect(outcome.heard.some((r) => r.key === 'task_will_request')).toBe(false);
    });
  });
}

// The Snake logic of attach_part itself, on the planner's simulation (where computation writes do
// apply): each plan's calls chained, each starting from the KB the previous one left behind.
describe('the study plans in the task model (simulation)', () => {
  const loaded = loadScenarioDir(MODELS);
  if (!loaded.ok) throw new Error(JSON.stringify(loaded.issues));
  const { library } = loaded.value;

  function run(kb: KnowledgeBase, task: string, args: Record<string, string>) {
    const init = initializeTask(library, kb, { task, args } as never);
    if (!init.ok) throw new Error(JSON.stringify(init.issues));
    return simulateAll(library, kb, init.value);
  }
  function step(kb: KnowledgeBase, task: string, args: Record<string, string>): KnowledgeBase {
    const r = run(kb, task, args);
    expect(
      r.problems.map((p) => p.message),
      `${task} ${JSON.stringify(args)}`,
    ).toEqual([]);
    return r.variants[0]!.finalKb;
  }

  // The study plans with fixed parts, one after the other on the workpieces the scenario provides.
  const partsOf = (kb: KnowledgeBase, plan: (typeof STUDY_PLANS)[number], taken: Set<string>) =>
    new Map(
      plan.parts.map((p) => {
        const id = kb
          .instancesOf(p.shape)
          .map((i) => i.id)
          .find((x) => !taken.has(x))!;
        taken.add(id);
        return [p.label, id] as const;
      }),
    );

  it('builds the three study plans one after the other: each on its own workpiece, with grid cell, neighbour, direction and method', () => {
    let kb = loaded.value.kb;
    const taken = new Set<string>();
    for (const [n, plan] of STUDY_PLANS.entries()) {
      const wp = `Workpiece ${n + 1}`;
      expect(kb.getProperty(wp, 'location'), `${plan.name} starts on a blank ${wp}`).toBe('Workbench');
      const ids = partsOf(kb, plan, taken);
      for (const p of plan.parts) {
        if (p.colour !== 'black') kb = step(kb, 'paint_part', { part: ids.get(p.label)!, colour: p.colour });
        kb = step(kb, 'attach_part', {
          part: ids.get(p.label)!,
          method: p.method,
          ...(p.direction ? { direction: p.direction } : {}),
        });
      }
      kb = step(kb, 'ship_workpiece', { workpiece: wp });
      const grid = planCells(plan);
      expect(kb.getProperty(wp, 'part_count')).toBe(plan.parts.length);
      expect(kb.locationOf(wp)).toBe('Shipping');
      for (const [i, p] of plan.parts.entries()) {
        const id = ids.get(p.label)!;
        const got = Object.fromEntries(
          ['colour', 'attached_to', 'neighbour', 'direction', 'method', 'grid_x', 'grid_y', 'location'].map((k) => [
            k,
            kb.getProperty(id, k),
          ]),
        );
        expect(got, `${plan.name} ${p.label}`).toEqual({
          colour: p.colour,
          attached_to: wp,
          neighbour: i === 0 ? null : ids.get(plan.parts[i - 1]!.label)!,
          direction: i === 0 ? null : p.direction,
          method: p.method,
          grid_x: grid.get(p.label)![0],
          grid_y: grid.get(p.label)![1],
          location: wp,
        });
        expect(kb.locationOf(id)).toBe('Shipping');
      }
    }
    // Three shipped, the last blank one is on the workbench for the next construction.
    expect(kb.getProperty('Workpiece 4', 'location')).toBe('Workbench');
  });

  it('needs no direction for the first part, and a direction for every later one (modelled: the later path reads it)', () => {
    let kb = loaded.value.kb;
    kb = step(kb, 'attach_part', { part: 'Ball 1', method: 'glue' });
    const without = run(kb, 'attach_part', { part: 'Ball 2', method: 'glue' });
    expect(without.variants).toEqual([]);
    expect(without.problems[0]).toMatchObject({ code: 'evaluation_failed', node: 'left' });
    expect(run(kb, 'attach_part', { part: 'Ball 2', method: 'glue', direction: 'left' }).problems).toEqual([]);
  });

  it('refuses a cell the snake already occupies, an attached part, and shipping an empty workpiece', () => {
    let kb = loaded.value.kb;
    expect(run(kb, 'ship_workpiece', { workpiece: 'Workpiece 1' }).problems.map((p) => p.message)).toEqual([
      'The Workpiece 1 has no parts yet, there is nothing to ship.',
    ]);
    for (const [part, direction] of [
      ['Ball 1', undefined],
      ['Ball 2', 'right'],
      ['Ball 3', 'top'],
      ['Ball 4', 'left'],
    ] as const)
      kb = step(kb, 'attach_part', { part, method: 'glue', ...(direction ? { direction } : {}) });
    // The head is at (0,1); going bottom would land on Ball 1 at (0,0).
    const clash = run(kb, 'attach_part', { part: 'Ball 5', direction: 'bottom', method: 'screw' });
    expect(clash.variants).toEqual([]);
    expect(clash.problems.map((p) => p.message).join(' ')).toMatch(/already a part bottom of Ball 4 \(cell 0, 0\)/);
    const again = run(kb, 'attach_part', { part: 'Ball 2', direction: 'top', method: 'screw' });
    expect(again.problems.map((p) => p.message).join(' ')).toMatch(/Ball 2 is already attached to Workpiece 1/);
  });
});
