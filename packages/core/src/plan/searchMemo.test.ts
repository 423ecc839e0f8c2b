// What the search keeps across plans must be exactly what it would compute afresh: shared where
// the inputs are equal (another call with other objects), never where they differ (another fleet,
// other exclusions).
import { describe, expect, it } from 'vitest';
import type { LocationId, LocationVariable } from '../ids.ts';
import { initializeTask } from '../task/initialize.ts';
import { simulateAll } from '../task/simulate.ts';
import { kbOf, libraryOf } from '../task/testing.ts';
import { DEFAULT_PLANNER_CONFIG } from './config.ts';
import { buildFleet } from './cost.ts';
import { SearchMemo } from './searchMemo.ts';

const concepts = `Box: { parents: [Object, GraspableEntity, StorableEntity, PressableEntity] }
Mover: { parents: [Robot, MoveSkill, GrabSkill] }
Press: { parents: [Robot, PressSkill] }`;
const locations = `L0: { position: [0, 0] }
L1: { position: [5, 0] }
L2: { position: [0, 5] }`;
const instances = `a: { concepts: [Box], properties: { location: L0, weight_kg: 1 } }
b: { concepts: [Box], properties: { location: L0, weight_kg: 1 } }`;
// Drive to the box or press it where it lies (no robot can do that and grab too), grab it, then drive to an open place $P.
const task = `id: fetch
nodes:
  start:
    type: entry
    parameters: { box: { type: object, concepts: [Box] } }
    next: way
  way: { type: selector, branches: [drive_first, press_first], next: grab }
  press_first: { type: robot, skill: press, location: L0, inputs: { object: box }, next: grab }
  drive_first: { type: robot, skill: move, location: L0, next: grab }
  grab: { type: robot, skill: grab, location: L0, inputs: { object: box }, next: hand }
  hand: { type: turnover, next: drive }
  drive: { type: robot, skill: move, location: $P, next: done }
  done: { type: end }
`;

function variantsOf(robots: string, box: string) {
  const kb = kbOf({ concepts, locations, instances, robots });
  const library = libraryOf(kb, { fetch: task });
  const init = initializeTask(library, kb, { task: 'fetch', args: { box } });
  if (!init.ok) throw new Error(JSON.stringify(init.issues));
  const { variants } = simulateAll(library, kb, init.value);
  return { kb, variants };
}

const P = '$P' as LocationVariable;

const twoPlaces = `mover: { concepts: [Mover], location: L0, locations: [L0, L1, L2] }
press: { concepts: [Press], location: L0, locations: [L0] }`;
const onePlace = `mover: { concepts: [Mover], location: L0, locations: [L0, L1] }
press: { concepts: [Press], location: L0, locations: [L0] }`;

describe('simulation shares what its paths do alike', () => {
  it('the drive after either way is one action and one segment in both variants', () => {
    const { variants } = variantsOf(twoPlaces, 'a');
    expect(variants).toHaveLength(2);
    const [x, y] = variants as [(typeof variants)[0], (typeof variants)[0]];
    const driveX = x.segments.at(-1)!;
    const driveY = y.segments.at(-1)!;
    expect(driveX.actions.map((a) => a.skill)).toEqual(['move']);
    expect(driveX).toBe(driveY);
    expect(driveX.actions[0]).toBe(driveY.actions[0]);
    // … while what differs stays apart.
    expect(x.segments[0]).not.toBe(y.segments[0]);
  });
});

describe('SearchMemo', () => {
  it('shares start domains and skill options between variants and calls with other objects', () => {
    const memo = new SearchMemo();
    const first = variantsOf(twoPlaces, 'a');
    const second = variantsOf(twoPlaces, 'b');
    const fleet = buildFleet(first.kb, DEFAULT_PLANNER_CONFIG);
    const m = memo.forFleet(fleet);
    const start = m.startDomains(first.variants[0]!)!;
    expect([...start.get(P)!].sort()).toEqual(['L0', 'L1', 'L2']);
    // Another call (box b): new variant objects, the same requirements, the same analysis.
    expect(memo.forFleet(buildFleet(second.kb, DEFAULT_PLANNER_CONFIG))).toBe(m);
    expect(m.startDomains(second.variants[0]!)).toBe(start);
    const drive = (v: (typeof first.variants)[0]) => v.segments.at(-1)!;
    expect(m.skillOptions(drive(second.variants[0]!), start)).toBe(m.skillOptions(drive(first.variants[0]!), start));
  });

  it('a fleet whose skills changed is analysed anew, not served what the old fleet could', () => {
    const memo = new SearchMemo();
    const before = variantsOf(twoPlaces, 'a');
    const startBefore = memo.forFleet(buildFleet(before.kb, DEFAULT_PLANNER_CONFIG)).startDomains(before.variants[0]!)!;
    // The mover no longer reaches L2: same requirements, other robots' skills.
    const after = variantsOf(onePlace, 'a');
    const m = memo.forFleet(buildFleet(after.kb, DEFAULT_PLANNER_CONFIG));
    const startAfter = m.startDomains(after.variants[0]!)!;
    expect([...startBefore.get(P)!].sort()).toEqual(['L0', 'L1', 'L2']);
    expect([...startAfter.get(P)!].sort()).toEqual(['L0', 'L1']);
    const options = m.skillOptions(after.variants[0]!.segments.at(-1)!, startAfter);
    expect(options.map((o) => [...o.skill.get(P)!].sort())).toEqual([['L0', 'L1']]);
  });

  it('variants with other exclusions get their own start domains', () => {
    const memo = new SearchMemo();
    const { kb, variants } = variantsOf(twoPlaces, 'a');
    const m = memo.forFleet(buildFleet(kb, DEFAULT_PLANNER_CONFIG));
    const v = variants[0]!;
    const excluded = {
      ...v,
      constraints: {
        bound: new Map<LocationVariable, LocationId>(),
        excluded: new Map<LocationVariable, ReadonlySet<LocationId>>([[P, new Set(['L1' as LocationId])]]),
      },
    };
    const start = m.startDomains(v)!;
    const startExcluded = m.startDomains(excluded)!;
    expect(startExcluded).not.toBe(start);
    expect([...startExcluded.get(P)!].sort()).toEqual(['L0', 'L2']);
  });
});
