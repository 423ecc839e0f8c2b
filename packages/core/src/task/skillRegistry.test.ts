// Scenario knowledge lives in the skill registry, not in shared code: which limits a skill is
// checked against, the properties of capability concepts, protocol names of inputs.
import { describe, expect, it } from 'vitest';
import { CAPABILITIES } from '../capabilities.ts';
import { assessFromModel } from '../plan/feasibility.ts';
import { ROBOT_ACTION_SPECS, robotActionSpec } from './robotActions.ts';
import { kbOf } from './testing.ts';

const kb = kbOf({
  concepts:
    'Crate: { parents: [Object, GraspableEntity, PaintableEntity, StorableEntity] }\nWeak: { parents: [Robot, GrabSkill, PaintSkill, StoreSkill] }\n',
  locations: 'Bay: {}\n',
  instances: 'crate: { concepts: [Crate], properties: { location: Bay, weight_kg: 40, required_gripper: soft } }\n',
  robots: 'weak: { concepts: [Weak], location: Bay, locations: [Bay], properties: { payload_kg: 5, gripper: soft } }\n',
});

describe('the skill registry', () => {
  it('the feasibility check applies exactly the limits each skill declares', () => {
    const ask = (skill: string) =>
      assessFromModel(kb, { robot: 'weak', skill, location: 'Bay', inputs: { object: 'crate' } });
    expect(ask('grab')).toMatchObject({
      feasible: false,
      reason: 'crate weighs 40 kg, more than the 5 kg weak can carry',
    });
    expect(ask('store')).toMatchObject({ feasible: false });
    expect(ask('paint')).toMatchObject({ feasible: true });
    expect(ROBOT_ACTION_SPECS.filter((s) => s.limits.includes('payload')).map((s) => s.capability)).toEqual([
      'grab',
      'store',
      'place',
      'magnetize',
    ]);
    expect(ROBOT_ACTION_SPECS.filter((s) => s.limits.includes('gripper')).map((s) => s.capability)).toEqual(['grab']);
  });

  it('capability concepts get the properties their row declares (a PaintableEntity has a colour)', () => {
    expect(kb.getPropertyNames('crate')).toContain('colour');
    expect(
      CAPABILITIES.filter((c) => Object.keys(c.entityProperties).length).map((c) => [c.capability, c.entityProperties]),
    ).toEqual([['paint', { colour: null }]]);
  });

  it("an input's protocol name is declared with it (inspect's for is VDA 5050's criteria)", () => {
    expect(robotActionSpec('inspect')!.inputs['for']!.protocolName).toBe('criteria');
  });
});
