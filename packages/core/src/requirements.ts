import type { Capability, LocationTerm } from './ids.ts';

/**
 * Definition 3: a simple requirement asks for one capability at some locations; a location may be a
 * variable (`$location_B`) that matching binds later. A robot node yields one simple requirement.
 */
export interface SimpleRequirement {
  readonly capability: Capability;
  readonly locations: ReadonlySet<LocationTerm>;
}

/**
 * Definition 5: a robot requirement is what one robot must offer: simple requirements with pairwise
 * distinct capabilities. Built from a robot segment's simple requirements by {@link aggregate}.
 */
export type RobotRequirement = readonly SimpleRequirement[];

/**
 * Definition 7: a task requirement is a list of robot requirements, one per (possibly identical)
 * robot that takes part.
 */
export type TaskRequirement = readonly RobotRequirement[];

export function simpleRequirement(capability: string, locations: Iterable<string>): SimpleRequirement {
  return { capability: capability as Capability, locations: new Set(locations as Iterable<LocationTerm>) };
}

/**
 * Algorithm 1: merges simple requirements into a robot requirement, uniting the locations of
 * requirements with the same capability. Capabilities keep the order of their first occurrence.
 * @example
 * aggregate([sr('grab', ['green']), sr('store', ['green']), sr('move', ['purple']), sr('grab', ['purple'])])
 * // → [(grab, {green, purple}), (store, {green}), (move, {purple})]
 */
export function aggregate(requirements: Iterable<SimpleRequirement>): RobotRequirement {
  const merged = new Map<Capability, Set<LocationTerm>>();
  for (const { capability, locations } of requirements) {
    const existing = merged.get(capability);
    if (existing) for (const l of locations) existing.add(l);
    else merged.set(capability, new Set(locations));
  }
  return [...merged].map(([capability, locations]) => ({ capability, locations }));
}

/** Readable form used in messages and plan output: `{(move, {Storage, $location_B}), (grab, {Storage})}`. */
export function formatRobotRequirement(rr: RobotRequirement): string {
  return `{${rr.map((sr) => `(${sr.capability}, {${[...sr.locations].join(', ')}})`).join(', ')}}`;
}

export function formatTaskRequirement(tr: TaskRequirement): string {
  return `{${tr.map(formatRobotRequirement).join(', ')}}`;
}
