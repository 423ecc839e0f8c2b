import { CAPABILITIES } from '../capabilities.ts';
import { conceptId, type ConceptId } from '../ids.ts';
import type { Concept } from './tbox.ts';
import type { PropertyValue } from './values.ts';

const builtin = (
  id: string,
  parents: string[],
  properties: Record<string, PropertyValue> = {},
  description?: string,
): Concept => ({
  id: conceptId(id),
  parents: parents.map(conceptId),
  properties,
  overrides: {},
  synonyms: [],
  builtin: true,
  ...(description ? { description } : {}),
});

/**
 * Concepts the system provides (thesis §4.1, §4.3, §4.4), never written in a scenario's YAML.
 * Skill and capability concepts come from the CAPABILITIES table, so a new capability needs no
 * change here.
 */
export const BUILTIN_CONCEPTS: readonly Concept[] = [
  builtin('LocationEntity', [], { location: null }, 'Anything with a location; nearly every concept inherits it.'),
  builtin('Object', ['LocationEntity'], {}, 'A physical object robots can act on.'),
  builtin('Location', [], { position: null, zones: null, number: null }, 'A place on the floor plan.'),
  builtin('Robot', ['LocationEntity'], {}, 'A robot; its skills come from the skill concepts it inherits.'),
  builtin('RobotSkill', [], {}, 'The general concept of a robot skill.'),
  ...CAPABILITIES.map((c) => builtin(c.skillConcept, ['RobotSkill'], {}, `Robot skill: ${c.description}.`)),
  ...CAPABILITIES.filter((c) => c.entityConcept !== null).map((c) =>
    builtin(c.entityConcept!, [], { ...c.entityProperties }, `Objects a robot can ${c.capability}.`),
  ),
];

/**
 * The thesis names the object concept both `Object` (Fig. 43) and `ObjectEntity` (§7.3.3); they are
 * one concept.
 */
export const BUILTIN_ALIASES: ReadonlyMap<string, ConceptId> = new Map([['ObjectEntity', conceptId('Object')]]);

export const ROBOT_CONCEPT = conceptId('Robot');
export const LOCATION_CONCEPT = conceptId('Location');
