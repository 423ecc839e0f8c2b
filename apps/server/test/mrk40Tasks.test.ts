// The MRK4.0 tasks against thesis §7.3.3 and §7.4.
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import {
  classifyTask,
  formatRobotRequirement,
  initializeTask,
  loadTaskFile,
  saveTaskFile,
  simulateAll,
  type ExecutionVariant,
  type TaskRequirement,
} from '@skillflow/core';
import { loadScenarioDir } from '../src/scenario.ts';
import { REPO } from './helpers.ts';

const r = loadScenarioDir(join(REPO, 'models/mrk40'));
if (!r.ok) throw new Error(JSON.stringify(r.issues, null, 2));
const { kb, library } = r.value;
// §7.4: the worker inspects the EdelGold B- housing after it was brought to the Workplace.
const atWorkplace = kb.fork();
atWorkplace.setProperty('EdelGold B-', 'location', 'Workplace');

/** Task requirement as sets: each robot requirement with sorted capabilities and locations. */
const sets = (tr: TaskRequirement): string[] =>
  tr.map((rr) =>
    formatRobotRequirement(
      [...rr]
        .sort((a, b) => a.capability.localeCompare(b.capability))
        .map((sr) => ({ ...sr, locations: new Set([...sr.locations].sort()) })),
    ),
  );

function variantsOf(task: string, args: Record<string, string>, k = atWorkplace): ExecutionVariant[] {
  const init = initializeTask(library, k, { task, args });
  if (!init.ok) throw new Error(JSON.stringify(init.issues));
  const { variants, problems } = simulateAll(library, k, init.value);
  expect(problems).toEqual([]);
  return variants;
}

const W = 'Workplace';
const B = '$location_B';
// The five variants of "move object to B" (§7.4), W = Workspace.
const thesisVariants = (b: string) => [
  [`{(grab, {${[W, b].sort().join(', ')}}), (move, {${[W, b].sort().join(', ')}}), (store, {${W}})}`],
  [`{(grab, {${W}})}`, `{(move, {${[W, b].sort().join(', ')}}), (store, {${W}})}`, `{(grab, {${b}})}`],
  [`{(grab, {${W}})}`, `{(move, {${[W, b].sort().join(', ')}}), (store, {${W}})}`, `{(grab, {${b}}), (move, {${b}})}`],
  [`{(grab, {${W}}), (move, {${W}})}`, `{(move, {${[W, b].sort().join(', ')}}), (store, {${W}})}`, `{(grab, {${b}})}`],
  [
    `{(grab, {${W}}), (move, {${W}})}`,
    `{(move, {${[W, b].sort().join(', ')}}), (store, {${W}})}`,
    `{(grab, {${b}}), (move, {${b}})}`,
  ],
];

describe('move_object (Fig. 87, §7.4)', () => {
  it('has exactly the five ways of §7.4, in the thesis order, followed by the two parallel ones', () => {
    const vs = variantsOf('move_object', { object: 'EdelGold B-', target: 'YuMiCell' }).map((v) => sets(v.requirement));
    expect(vs.slice(0, 5)).toEqual(thesisVariants('YuMiCell'));
    // The improvement: mobile grabber and transporter drive to A at the same time; the
    // transporter's approach is its own robot requirement, run in parallel with the grabber's.
    expect(vs.slice(5)).toEqual([
      [
        `{(grab, {${W}}), (move, {${W}})}`,
        `{(move, {${W}})}`,
        `{(move, {${W}, YuMiCell}), (store, {${W}})}`,
        '{(grab, {YuMiCell})}',
      ],
      [
        `{(grab, {${W}}), (move, {${W}})}`,
        `{(move, {${W}})}`,
        `{(move, {${W}, YuMiCell}), (store, {${W}})}`,
        '{(grab, {YuMiCell}), (move, {YuMiCell})}',
      ],
    ]);
  });

  it('does nothing when the object is already there', () => {
    const vs = variantsOf('move_object', { object: 'EdelGold B-', target: 'Workplace' });
    expect(vs.map((v) => v.requirement)).toEqual([[]]);
  });

  it('moves the object in the simulated KB only', () => {
    const [v] = variantsOf('move_object', { object: 'EdelGold B-', target: 'YuMiCell' });
    expect(v!.finalKb.getProperty('EdelGold B-', 'location')).toBe('YuMiCell');
    expect(atWorkplace.getProperty('EdelGold B-', 'location')).toBe('Workplace');
  });
});

describe('inspect_object(EdelGold B-) at the Workplace (§7.4)', () => {
  const vs = variantsOf('inspect_object', { object: 'EdelGold B-' });
  const transports = vs.filter((v) => v.assumptions.includes(`${B} ≠ ${W}`));

  it("keeps location_B open and reproduces the thesis's Task Requirements 1", () => {
    expect(sets(transports[0]!.requirement)).toEqual([
      `{(grab, {${B}, ${W}}), (move, {${B}, ${W}}), (store, {${W}})}`,
      `{(inspect, {${B}})}`,
      `{(grab, {${B}, ${W}}), (move, {${B}, ${W}}), (store, {${B}})}`,
    ]);
  });

  it('combines the ways of both transports with the one inspection', () => {
    // The thesis lists five ways per transport but multiplies 4 × 1 × 4 = 16; by its own
    // definitions five ways give 5 × 1 × 5 = 25 (the sequential ways, counted here), and the
    // parallel approach of our move_object adds two ways per transport: 7 × 1 × 7 = 49.
    const sequential = transports.filter(
      (v) => !v.choices.some((c) => c.label.includes('load_mobile') && c.branch === 1),
    );
    expect(sequential).toHaveLength(25);
    expect(transports).toHaveLength(49);
    for (const v of transports) expect(sets(v.requirement)).toContain(`{(inspect, {${B}})}`);
  });

  it('also considers inspecting where the object already is, which binds location_B to the Workplace', () => {
    const here = vs.filter((v) => v.assumptions.includes(`${B} = ${W}`));
    expect(here.map((v) => sets(v.requirement))).toEqual([['{(inspect, {Workplace})}']]);
    expect(here[0]!.constraints.bound.get('$location_B' as never)).toBe('Workplace');
    expect(vs).toHaveLength(50);
  });

  it('brings the housing back to A after the inspection', () => {
    expect(transports[0]!.finalKb.getProperty('EdelGold B-', 'location')).toBe('Workplace');
  });
});

describe('the callable MRK4.0 tasks', () => {
  it('ship_object inspects gold finishes first and moves the watch to Shipping', () => {
    const vs = variantsOf('ship_object', { x: 'Watch 0815' }, kb);
    const v = vs.find((x) => x.assumptions.some((a) => a.includes('≠')))!;
    expect(v.actions.some((a) => a.skill === 'inspect')).toBe(true);
    expect(v.finalKb.getProperty('Watch 0815', 'location')).toBe('Shipping');
  });

  it('ship_object refuses what is not a finished wristwatch', () => {
    const init = initializeTask(library, kb, { task: 'ship_object', args: { x: 'EdelGold B-' } });
    expect(init.ok ? [] : init.issues.map((i) => i.code)).toEqual(['constraint_violated']);
  });

  it('bring_matching_screws finds screws by thread and length', () => {
    const [v] = variantsOf('bring_matching_screws', { housing: 'EdelGold B-', clockwork: 'Precise Clock A3' }, kb);
    expect(v!.actions.find((a) => a.skill === 'grab')!.inputs['object']).toBe('Screw M1.0x4');
    expect(v!.messages.map((m) => m.text)).toContain('Here are Screw M1.0x4 screws for the EdelGold B-.');
  });

  it('bring_object says so when the object is already at the workplace', () => {
    const vs = variantsOf('bring_object', { object: 'EdelGold B-' });
    expect(vs.map((v) => v.messages.map((m) => m.text))).toEqual([['The EdelGold B- is already at your workplace.']]);
  });

  it('glue_objects gathers both parts at an open gluing station in parallel', () => {
    const vs = variantsOf('glue_objects', { part: 'Crystalclear 45mm', workpiece: 'EdelGold B-' });
    const open = vs.find((v) => v.assumptions.every((a) => a.includes('≠')))!;
    expect(sets(open.requirement)).toContain('{(glue, {$location_G})}');
    expect(open.actions.find((a) => a.skill === 'glue')!.dependsOn).toHaveLength(2);
  });

  it('classifies every task with iTax (§4.5.10)', () => {
    expect(Object.fromEntries(library.ids().map((id) => [id, classifyTask(library, id)]))).toEqual({
      bring_matching_screws: 'CD',
      bring_object: 'CD',
      glue_objects: 'CD',
      inspect_object: 'CD',
      move_object: 'CD',
      ship_object: 'CD',
    });
  });
});

describe('task files round-trip', () => {
  const dir = join(REPO, 'models/mrk40/tasks');
  for (const name of readdirSync(dir).filter((f) => f.endsWith('.yaml'))) {
    it(`${name}: load → save gives the same file`, () => {
      const text = readFileSync(join(dir, name), 'utf8');
      const loaded = loadTaskFile({ path: name, text });
      if (!loaded.ok) throw new Error(JSON.stringify(loaded.issues));
      expect(saveTaskFile(loaded.value.task)).toBe(text);
    });
  }
});
