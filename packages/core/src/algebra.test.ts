// Reproduces every worked example of thesis §4.2 (Definitions 1–9, Algorithm 1).
import { describe, expect, it } from 'vitest';
import { locationVariable, robotId } from './ids.ts';
import {
  collectionMatches,
  collectionSatisfies,
  robotRequirementDomains,
  satisfies,
  skillsetSatisfies,
} from './matching.ts';
import { aggregate, formatRobotRequirement, simpleRequirement as sr, type RobotRequirement } from './requirements.ts';
import { skill, skillset } from './skills.ts';

/** Compare robot requirements as sets of (capability, set of locations), as the definitions do. */
function asSets(rr: RobotRequirement): Record<string, string[]> {
  return Object.fromEntries(rr.map((r) => [r.capability, [...r.locations].sort()]));
}

describe('Definition 4: skill satisfies simple requirement (the r1–r3 × s1–s5 table)', () => {
  const r = {
    r1: sr('grab', ['location1']),
    r2: sr('grab', ['location2']),
    r3: sr('move', ['location1', 'location2']),
  };
  const s = {
    s1: skill('grab', ['location1']),
    s2: skill('grab', ['location1', 'location2']),
    s3: skill('grab', ['location3']),
    s4: skill('move', ['location1', 'location2', 'location3']),
    s5: skill('move', ['location1', 'location3']),
  };
  const expected: Record<string, string[]> = { r1: ['s1', 's2'], r2: ['s2'], r3: ['s4'] };
  for (const [rName, req] of Object.entries(r)) {
    it(`${rName} is satisfied by exactly ${expected[rName]!.join(', ')}`, () => {
      const satisfied = Object.entries(s)
        .filter(([, sk]) => satisfies(sk, req))
        .map(([n]) => n);
      expect(satisfied).toEqual(expected[rName]);
    });
  }
});

describe('Algorithm 1 and Definition 5: aggregate', () => {
  it('merges the four atomic steps of "move an object from A to B" (Fig. 45)', () => {
    const rr = aggregate([
      sr('grab', ['$green']),
      sr('store', ['$green']),
      sr('move', ['$purple']),
      sr('grab', ['$purple']),
    ]);
    expect(asSets(rr)).toEqual({ move: ['$purple'], grab: ['$green', '$purple'], store: ['$green'] });
    // Definition 5: every capability at most once.
    expect(new Set(rr.map((x) => x.capability)).size).toBe(rr.length);
  });

  it('does not repeat a location that two requirements share', () => {
    const rr = aggregate([sr('grab', ['A']), sr('grab', ['A', 'B'])]);
    expect(formatRobotRequirement(rr)).toBe('{(grab, {A, B})}');
  });

  it('is idempotent: aggregating an aggregate changes nothing', () => {
    const once = aggregate([sr('move', ['A']), sr('grab', ['B']), sr('move', ['C'])]);
    expect(asSets(aggregate(once))).toEqual(asSets(once));
  });
});

// The workshop of Fig. 44 with its three robots.
const paintRobo = skillset([skill('paint', ['location1']), skill('grab', ['location1'])]);
const mobiPick = skillset([
  skill('grab', ['location1', 'location2', 'location3']),
  skill('store', ['location1', 'location2', 'location3']),
  skill('move', ['location1', 'location2', 'location3']),
]);
const baxter = skillset([skill('inspect', ['location3']), skill('screw', ['location3'])]);
const workshop = [
  { robot: robotId('PaintRobo'), skillset: paintRobo },
  { robot: robotId('MobiPick'), skillset: mobiPick },
  { robot: robotId('Baxter'), skillset: baxter },
];

describe('Definition 2: skillset', () => {
  it('rejects a capability that occurs twice', () => {
    expect(() => skillset([skill('grab', ['a']), skill('grab', ['b'])])).toThrow(/occurs twice/);
  });
});

describe('Definition 6: skillset satisfies robot requirement', () => {
  const moveAtoB = aggregate([
    sr('grab', ['location2']),
    sr('store', ['location2']),
    sr('move', ['location3']),
    sr('grab', ['location3']),
  ]);
  it('MobiPick can move an object from 2 to 3 alone', () => {
    expect(skillsetSatisfies(mobiPick, moveAtoB)).toBe(true);
  });
  it('PaintRobo and Baxter cannot', () => {
    expect(skillsetSatisfies(paintRobo, moveAtoB)).toBe(false);
    expect(skillsetSatisfies(baxter, moveAtoB)).toBe(false);
  });
  it('narrows a location variable to the locations where all its requirements can be met', () => {
    const rr = aggregate([sr('grab', ['$x']), sr('paint', ['$x'])]);
    const domains = robotRequirementDomains(paintRobo, rr);
    expect(domains && [...domains.get(locationVariable('x'))!]).toEqual(['location1']);
    expect(robotRequirementDomains(baxter, rr)).toBeNull();
  });
  it('honours a binding that was already made', () => {
    const rr = [sr('inspect', ['$B'])];
    expect(skillsetSatisfies(baxter, rr, new Map([[locationVariable('B'), 'location3' as never]]))).toBe(true);
    expect(skillsetSatisfies(baxter, rr, new Map([[locationVariable('B'), 'location1' as never]]))).toBe(false);
  });
});

describe('Definitions 7–9: bring_blue_object (Fig. 46)', () => {
  // green = warehouse, purple = painting station, blue = the worker's bench.
  const takeObject = aggregate([
    sr('move', ['$green']),
    sr('grab', ['$green']),
    sr('store', ['$green']),
    sr('move', ['$purple']),
    sr('grab', ['$purple']),
  ]);
  const paintObject = aggregate([sr('paint', ['$purple'])]);
  const bringObject = aggregate([
    sr('move', ['$purple']),
    sr('grab', ['$purple']),
    sr('store', ['$purple']),
    sr('move', ['$blue']),
    sr('grab', ['$blue']),
  ]);
  const tr = [takeObject, paintObject, bringObject];

  it('has the robot requirements the thesis states', () => {
    expect(asSets(takeObject)).toEqual({ move: ['$green', '$purple'], grab: ['$green', '$purple'], store: ['$green'] });
    expect(asSets(paintObject)).toEqual({ paint: ['$purple'] });
    expect(asSets(bringObject)).toEqual({ move: ['$blue', '$purple'], grab: ['$blue', '$purple'], store: ['$purple'] });
  });

  it('is satisfied by {MobiPick, PaintRobo, MobiPick}: one robot may serve several robot requirements', () => {
    const match = collectionSatisfies(workshop, tr);
    expect(match?.assignment).toEqual(['MobiPick', 'PaintRobo', 'MobiPick']);
    // Only PaintRobo paints, and only at location1: the painting station is bound by the skills.
    expect([...match!.domains.get(locationVariable('purple'))!]).toEqual(['location1']);
    expect([...match!.domains.get(locationVariable('green'))!].sort()).toEqual(['location1', 'location2', 'location3']);
  });

  it('is not satisfied without a painter', () => {
    expect(
      collectionSatisfies(
        workshop.filter((m) => m.robot !== 'PaintRobo'),
        tr,
      ),
    ).toBeNull();
  });

  it('is not satisfied when the painting station is bound to a place without a painter', () => {
    expect(collectionSatisfies(workshop, tr, new Map([[locationVariable('purple'), 'location2' as never]]))).toBeNull();
  });

  it('enumerates exactly the valid assignments', () => {
    const all = [...collectionMatches(workshop, tr)].map((m) => m.assignment.join('+'));
    expect(all).toEqual(['MobiPick+PaintRobo+MobiPick']);
  });

  it('keeps shared variables consistent across robots', () => {
    // Robot 1 must inspect at $B (only location3), robot 2 must grab at $B: PaintRobo grabs only at
    // location1, so only MobiPick can be the second robot.
    const shared = [[sr('inspect', ['$B'])], [sr('grab', ['$B'])]];
    const matches = [...collectionMatches(workshop, shared)].map((m) => m.assignment.join('+'));
    expect(matches).toEqual(['Baxter+MobiPick']);
  });
});
