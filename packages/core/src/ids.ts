/**
 * Branded identifiers: mixing a concept id with an instance id fails to compile. Ids are the
 * human-readable names planners write in the YAML (`Wood_screw`, `EdelGold B-`, `Storage`).
 */
export type ConceptId = string & { readonly __brand: 'ConceptId' };
export type InstanceId = string & { readonly __brand: 'InstanceId' };
export type LocationId = InstanceId & { readonly __location: true };
export type RobotId = InstanceId & { readonly __robot: true };
export type Capability = string & { readonly __brand: 'Capability' };
export type TaskId = string & { readonly __brand: 'TaskId' };

/**
 * A location that a later step binds, written `$name` (thesis §7.4: `location_B` is bound to the
 * station of the robot chosen for the inspection).
 */
export type LocationVariable = `$${string}` & { readonly __brand: 'LocationVariable' };

/** A location in a requirement: concrete or still a variable. */
export type LocationTerm = LocationId | LocationVariable;

export const conceptId = (s: string): ConceptId => s as ConceptId;
export const instanceId = (s: string): InstanceId => s as InstanceId;
export const locationId = (s: string): LocationId => s as LocationId;
export const robotId = (s: string): RobotId => s as RobotId;
export const capability = (s: string): Capability => s as Capability;
export const taskId = (s: string): TaskId => s as TaskId;

export function locationVariable(name: string): LocationVariable {
  return (name.startsWith('$') ? name : `$${name}`) as LocationVariable;
}

export function isLocationVariable(term: string): term is LocationVariable {
  return term.startsWith('$');
}
