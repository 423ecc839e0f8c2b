import { describe, expect, it } from 'vitest';
import { kbOf, libraryOf } from '../task/testing.ts';
import { memoizedOracle, refusalsOf, withDisplayNames } from './explain.ts';
import { modelOracle, type FeasibilityOracle } from './feasibility.ts';
import { planTask } from './plan.ts';
import { preflightTask } from './preflight.ts';

const kb = kbOf({
  concepts:
    'Crate:\n  parents: [Object, GraspableEntity, StorableEntity]\nRover:\n  parents: [Robot, MoveSkill, GrabSkill, StoreSkill]\nCrane:\n  parents: [Robot, GrabSkill]\n',
  locations:
    'Dock:\n  name: { en: Loading dock, de: Laderampe }\n  position: [0, 0]\nHall:\n  name: Assembly hall\n  position: [30, 40]\n',
  instances:
    'crate_7:\n  concepts: [Crate]\n  name: { en: crate 7, de: Kiste 7 }\n  properties: { location: Dock, weight_kg: 12 }\n',
  robots:
    'rover_1:\n  concepts: [Rover]\n  name: Rover One\n  location: Hall\n  locations: ["*"]\n  properties: { payload_kg: 20, durations: { grab: 5, store: 5, move_per_m: 0.5 } }\n' +
    'crane_1:\n  concepts: [Crane]\n  name: Dock crane\n  location: Dock\n  locations: [Dock]\n  properties: { payload_kg: 5, durations: { grab: 2 } }\n',
});
const library = libraryOf(kb, {
  fetch: `id: fetch
nodes:
  start: { type: entry, callable: true, parameters: { object: { type: object, concepts: [Crate] } }, next: go }
  go: { type: robot, skill: move, location: Dock, next: grab }
  grab: { type: robot, skill: grab, location: Dock, inputs: { object: object }, next: store }
  store: { type: robot, skill: store, location: Dock, inputs: { object: object }, next: drive }
  drive: { type: robot, skill: move, location: Hall, next: done }
  done: { type: end }
`,
});
const robots = ['rover_1', 'crane_1'];

describe('Try: what a plan rests on, in words (issue 16)', () => {
  it('lists travel as its own entries, at the start of the step it is for, and leaves the rest of the plan as it was', async () => {
    const r = await planTask({ kb, library, oracle: modelOracle(kb) }, { task: 'fetch', args: { object: 'crate_7' } });
    if (!r.ok) throw new Error(r.issue.message);
    const p = r.plan;
    expect(p.travel.map((t) => [t.robot, t.from, t.to, t.distanceM, t.beforeStep])).toEqual([
      ['rover_1', 'Hall', 'Dock', 50, 'go'],
      ['rover_1', 'Dock', 'Hall', 50, 'drive'],
    ]);
    const go = p.steps.find((s) => s.key === 'go')!;
    expect(p.travel[0]).toMatchObject({ startS: go.startS, endS: go.startS + 25 });
    expect(go.endS).toBeGreaterThan(p.travel[0]!.endS);
    // Steps at the same place have no travel.
    expect(p.travel.some((t) => t.beforeStep === 'grab' || t.beforeStep === 'store')).toBe(false);
  });

  it('puts every refusal on its node, in display names, asking each question once', async () => {
    let questions = 0;
    const counting: FeasibilityOracle = {
      assess: (q) => {
        questions++;
        return modelOracle(kb).assess(q);
      },
    };
    const oracle = memoizedOracle(counting);
    const r = await planTask({ kb, library, oracle }, { task: 'fetch', args: { object: 'crate_7' } });
    if (!r.ok) throw new Error(r.issue.message);
    const asked = questions;
    const refusals = await refusalsOf({ kb, library, oracle, robots, lang: 'de' }, r.plan);
    // The crane may grab at the dock by its skills, but the crate is too heavy for it.
    expect(refusals).toEqual([
      {
        key: 'grab',
        nodeId: 'grab',
        taskId: 'fetch',
        robot: 'crane_1',
        location: 'Dock',
        reason: 'Kiste 7 weighs 12 kg, more than the 5 kg Dock crane can carry',
        // The same as data (ids), for a reader in another language.
        refusal: { code: 'too_heavy', object: 'crate_7', weightKg: 12, payloadKg: 5 },
      },
    ]);
    // The crane was never a candidate of the search (it cannot drive): one new question; asking
    // again asks nothing.
    expect(questions).toBe(asked + 1);
    await refusalsOf({ kb, library, oracle, robots }, r.plan);
    expect(questions).toBe(asked + 1);
  });

  it('replaces ids standing as words, longest first and once', () => {
    const names = { Kuka: 'Kuka robot', KukaCell: 'Kuka cell', 'EdelGold B-': 'EdelGold B-', 'a.b': 'A dot B' };
    expect(withDisplayNames('Kuka inspects at KukaCell, not Kukas or KukaCell2', names)).toBe(
      'Kuka robot inspects at Kuka cell, not Kukas or KukaCell2',
    );
    expect(withDisplayNames('a.b and axb', names)).toBe('A dot B and axb');
  });

  it('pre-flight: every path with the KB changes by name, the requirement and the nodes in order', () => {
    const r = preflightTask(library, kb, { task: 'fetch', args: { object: 'crate_7' } }, { lang: 'de' });
    if (!r.ok) throw new Error(r.issue.message);
    expect(r.value.truncated).toBe(false);
    const [only] = r.value.paths;
    expect(r.value.paths).toHaveLength(1);
    expect(only).toMatchObject({
      index: 0,
      ok: true,
      requirement: '{{(move, {Dock, Hall}), (grab, {Dock}), (store, {Dock})}}',
      nodes: ['go', 'grab', 'store', 'drive'],
    });
    expect(only!.kbChanges).toContainEqual({
      instance: 'crate_7',
      name: 'Kiste 7',
      property: 'location',
      from: 'Dock',
      to: expect.stringMatching(/robot of segment 0/),
    });
    expect(only!.actions.map((a) => a.key)).toEqual(['go', 'grab', 'store', 'drive']);
    const capped = preflightTask(library, kb, { task: 'fetch', args: { object: 'crate_7' } }, { maxPaths: 0 });
    expect(capped.ok && capped.value.truncated).toBe(true);
    expect(preflightTask(library, kb, { task: 'fetch', args: {} }, {}).ok).toBe(false);
  });
});
