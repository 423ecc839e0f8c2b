import { describe, expect, it } from 'vitest';
import { kbOf } from '../task/testing.ts';
import { assessFromModel, refusalText, robotConceptRefusal } from './feasibility.ts';

// A heavy crate, a crate only a textile gripper may touch, and two robots: the rover's gripper is
// metal, the crane has none and carries 5 kg.
const kb = kbOf({
  concepts:
    'Crate:\n  parents: [Object, GraspableEntity]\nRover:\n  parents: [Robot, MoveSkill, GrabSkill]\nCrane:\n  parents: [Robot, GrabSkill]\n',
  locations: 'Dock:\n  position: [0, 0]\n',
  instances:
    'crate_7:\n  concepts: [Crate]\n  properties: { location: Dock, weight_kg: 12 }\n' +
    'glass_1:\n  concepts: [Crate]\n  properties: { location: Dock, weight_kg: 1, required_gripper: textile }\n',
  robots:
    'rover_1:\n  concepts: [Rover]\n  location: Dock\n  locations: [Dock]\n  properties: { payload_kg: 20, gripper: metal }\n' +
    'crane_1:\n  concepts: [Crane]\n  location: Dock\n  locations: [Dock]\n  properties: { payload_kg: 5 }\n',
});
const grab = (robot: string, object: string) => ({ robot, skill: 'grab', location: 'Dock', inputs: { object } });

describe('why a robot cannot: the reason as data and as words (one source for both)', () => {
  it('too heavy: the object, its weight and what the robot may carry', () => {
    const a = assessFromModel(kb, grab('crane_1', 'crate_7'));
    expect(a.feasible).toBe(false);
    expect(a.refusal).toEqual({ code: 'too_heavy', object: 'crate_7', weightKg: 12, payloadKg: 5 });
    expect(a.reason).toBe('crate_7 weighs 12 kg, more than the 5 kg crane_1 can carry');
    expect(a.reason).toBe(refusalText('crane_1', a.refusal!));
  });

  it('the wrong gripper, and no gripper at all', () => {
    const metal = assessFromModel(kb, grab('rover_1', 'glass_1'));
    expect(metal.refusal).toEqual({ code: 'wrong_gripper', object: 'glass_1', needed: 'textile', has: 'metal' });
    expect(metal.reason).toBe('glass_1 may only be touched with a textile gripper; rover_1 has a metal one');
    const none = assessFromModel(kb, grab('crane_1', 'glass_1'));
    expect(none.refusal).toEqual({ code: 'wrong_gripper', object: 'glass_1', needed: 'textile' });
    expect(none.reason).toBe('glass_1 may only be touched with a textile gripper; crane_1 has none');
  });

  it('a robot the task does not allow on the node', () => {
    const a = robotConceptRefusal(kb, { ...grab('crane_1', 'glass_1'), robots: ['Rover'] });
    expect(a).toEqual({
      feasible: false,
      reason: 'the task allows only Rover here, and crane_1 is none',
      refusal: { code: 'robot_not_allowed', allowed: ['Rover'] },
    });
    expect(robotConceptRefusal(kb, { ...grab('rover_1', 'glass_1'), robots: ['Rover'] })).toBeUndefined();
  });

  it('a yes carries no refusal', () => {
    const a = assessFromModel(kb, grab('rover_1', 'crate_7'));
    expect(a.feasible).toBe(true);
    expect(a.refusal).toBeUndefined();
  });
});
