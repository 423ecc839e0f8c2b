import { capability, conceptId, type Capability, type ConceptId } from './ids.ts';
import type { PropertyValue } from './kb/values.ts';
import { localized, type LocalizedText } from './localized.ts';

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
  /** Name of the skill for planners (palette, inspector). */
  readonly label: LocalizedText;
  /** `description` for planners, in their language. */
  readonly help: LocalizedText;
  /** Properties the capability concept declares (a `PaintableEntity` has a `colour`). */
  readonly entityProperties: Readonly<Record<string, PropertyValue>>;
}

const row = (
  c: string,
  skill: string,
  entity: string | null,
  description: string,
  label: [en: string, de: string],
  helpDe: string,
  entityProperties: Record<string, PropertyValue> = {},
): CapabilitySpec => ({
  capability: capability(c),
  skillConcept: conceptId(skill),
  entityConcept: entity === null ? null : conceptId(entity),
  description,
  label: localized(...label),
  help: localized(description, helpDe),
  entityProperties,
});

export const CAPABILITIES: readonly CapabilitySpec[] = [
  row('move', 'MoveSkill', null, 'drive or fly to a location', ['Move', 'Fahren'], 'zu einem Ort fahren oder fliegen'),
  row('grab', 'GrabSkill', 'GraspableEntity', 'pick up an object', ['Grab', 'Greifen'], 'ein Objekt aufnehmen'),
  row(
    'store',
    'StoreSkill',
    'StorableEntity',
    'carry an object on board',
    ['Store', 'Mitnehmen'],
    'ein Objekt an Bord mitnehmen',
  ),
  row(
    'place',
    'PlaceSkill',
    'PlaceableEntity',
    'put an object down at a location',
    ['Place', 'Ablegen'],
    'ein Objekt an einem Ort ablegen',
  ),
  row(
    'paint',
    'PaintSkill',
    'PaintableEntity',
    'paint an object in a colour',
    ['Paint', 'Lackieren'],
    'ein Objekt in einer Farbe lackieren',
    { colour: null },
  ),
  row('glue', 'GlueSkill', 'GlueableEntity', 'glue two parts together', ['Glue', 'Kleben'], 'zwei Teile verkleben'),
  row(
    'inspect',
    'InspectSkill',
    'InspectableEntity',
    'inspect an object for a property',
    ['Inspect', 'Prüfen'],
    'ein Objekt auf eine Eigenschaft prüfen',
  ),
  row(
    'magnetize',
    'MagnetizeSkill',
    'MagneticEntity',
    'lift an object by magnetism',
    ['Magnetize', 'Magnetisch heben'],
    'ein Objekt magnetisch anheben',
  ),
  row('press', 'PressSkill', 'PressableEntity', 'press parts together', ['Press', 'Pressen'], 'Teile zusammenpressen'),
  row('drill', 'DrillSkill', 'DrillableEntity', 'drill a hole', ['Drill', 'Bohren'], 'ein Loch bohren'),
  row('screw', 'ScrewSkill', 'ScrewableEntity', 'screw parts together', ['Screw', 'Schrauben'], 'Teile verschrauben'),
  row('cut', 'CutSkill', 'CuttableEntity', 'cut an object', ['Cut', 'Schneiden'], 'ein Objekt schneiden'),
  row(
    'engrave',
    'EngraveSkill',
    'EngravableEntity',
    'engrave an object',
    ['Engrave', 'Gravieren'],
    'ein Objekt gravieren',
  ),
];

const byCapability = new Map(CAPABILITIES.map((c) => [c.capability as string, c]));
const bySkillConcept = new Map(CAPABILITIES.map((c) => [c.skillConcept as string, c]));

export function capabilitySpec(c: string): CapabilitySpec | undefined {
  return byCapability.get(c);
}

export function capabilityOfSkillConcept(concept: ConceptId): Capability | undefined {
  return bySkillConcept.get(concept)?.capability;
}
