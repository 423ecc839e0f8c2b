import { capability, conceptId, type Capability, type ConceptId } from './ids.ts';

/**
 * The capabilities the system knows (thesis §4.3). Each has a skill concept that robot concepts
 * inherit, and — where the skill manipulates an object — a capability concept the object must
 * inherit for the skill to apply to it (thesis §4.4: only a `ScrewableEntity` can be screwed).
 * This table is the one place to extend: a new row adds both built-in concepts.
 */
export interface CapabilitySpec {
  readonly capability: Capability;
  readonly skillConcept: ConceptId;
  /** Concept an object needs for this skill, or null when the skill acts on the robot itself. */
  readonly entityConcept: ConceptId | null;
  readonly description: string;
}

const row = (c: string, skill: string, entity: string | null, description: string): CapabilitySpec => ({
  capability: capability(c),
  skillConcept: conceptId(skill),
  entityConcept: entity === null ? null : conceptId(entity),
  description,
});

export const CAPABILITIES: readonly CapabilitySpec[] = [
  row('move', 'MoveSkill', null, 'drive or fly to a location'),
  row('grab', 'GrabSkill', 'GraspableEntity', 'pick up an object'),
  row('store', 'StoreSkill', 'StorableEntity', 'carry an object on board'),
  row('place', 'PlaceSkill', 'PlaceableEntity', 'put an object down at a location'),
  row('paint', 'PaintSkill', 'PaintableEntity', 'paint an object in a colour'),
  row('glue', 'GlueSkill', 'GlueableEntity', 'glue two parts together'),
  row('inspect', 'InspectSkill', 'InspectableEntity', 'inspect an object for a property'),
  row('magnetize', 'MagnetizeSkill', 'MagneticEntity', 'lift an object by magnetism'),
  row('press', 'PressSkill', 'PressableEntity', 'press parts together'),
  row('drill', 'DrillSkill', 'DrillableEntity', 'drill a hole'),
  row('screw', 'ScrewSkill', 'ScrewableEntity', 'screw parts together'),
  row('cut', 'CutSkill', 'CuttableEntity', 'cut an object'),
  row('engrave', 'EngraveSkill', 'EngravableEntity', 'engrave an object'),
];

const byCapability = new Map(CAPABILITIES.map((c) => [c.capability as string, c]));
const bySkillConcept = new Map(CAPABILITIES.map((c) => [c.skillConcept as string, c]));

export function capabilitySpec(c: string): CapabilitySpec | undefined {
  return byCapability.get(c);
}

export function capabilityOfSkillConcept(concept: ConceptId): Capability | undefined {
  return bySkillConcept.get(concept)?.capability;
}
