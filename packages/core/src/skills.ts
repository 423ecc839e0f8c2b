import type { Capability, LocationId, RobotId } from './ids.ts';

/**
 * Definition 1: a skill is a capability together with the locations where the robot can use it.
 * @example skill('grab', ['Storage', 'Workplace'])
 */
export interface Skill {
  readonly capability: Capability;
  readonly locations: ReadonlySet<LocationId>;
}

/**
 * Definition 2: a skillset is a set of skills in which every capability occurs at most once
 * (several locations of one capability live in that skill's location set).
 */
export type Skillset = ReadonlyMap<Capability, Skill>;

/**
 * Definition 8: a robot collection is a list of skillsets. We keep which robot each skillset belongs
 * to, because the planner assigns robots, not skillsets; the same robot may appear only once.
 */
export interface CollectionMember {
  readonly robot: RobotId;
  readonly skillset: Skillset;
}
export type RobotCollection = readonly CollectionMember[];

export function skill(capability: string, locations: Iterable<string>): Skill {
  return { capability: capability as Capability, locations: new Set(locations as Iterable<LocationId>) };
}

/** Builds a skillset; a repeated capability is a programming error (Definition 2 forbids it). */
export function skillset(skills: Iterable<Skill>): Skillset {
  const result = new Map<Capability, Skill>();
  for (const s of skills) {
    if (result.has(s.capability)) throw new Error(`skillset: capability '${s.capability}' occurs twice (Definition 2)`);
    result.set(s.capability, s);
  }
  return result;
}
