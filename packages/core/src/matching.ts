import { isLocationVariable, type LocationId, type LocationVariable, type RobotId } from './ids.ts';
import type { RobotRequirement, SimpleRequirement, TaskRequirement } from './requirements.ts';
import type { RobotCollection, Skill, Skillset } from './skills.ts';

/** Values already chosen for location variables. */
export type LocationBinding = ReadonlyMap<LocationVariable, LocationId>;

/**
 * For each still-unbound variable, the locations it may take. A variable that occurs in several
 * simple requirements must lie in the location set of each matching skill, so its domain is the
 * intersection of those sets; distinct variables are independent of each other.
 */
export type LocationDomains = ReadonlyMap<LocationVariable, ReadonlySet<LocationId>>;

const EMPTY_BINDING: LocationBinding = new Map();

/**
 * Definition 4: skill `s = (s, l_s)` satisfies requirement `r = (c, l_r)` iff `c = s ∧ l_r ⊆ l_s`.
 * A variable in `l_r` is read through `binding`; an unbound one is satisfiable when the skill has
 * at least one location for it.
 * @example satisfies(skill('grab', ['l1', 'l2']), simpleRequirement('grab', ['l2'])) // true
 */
export function satisfies(s: Skill, r: SimpleRequirement, binding: LocationBinding = EMPTY_BINDING): boolean {
  if (s.capability !== r.capability) return false;
  for (const term of r.locations) {
    if (isLocationVariable(term)) {
      const bound = binding.get(term);
      if (bound === undefined ? s.locations.size === 0 : !s.locations.has(bound)) return false;
    } else if (!s.locations.has(term)) return false;
  }
  return true;
}

/**
 * Definition 6 with variables: the domains of the unbound variables under which `sset` satisfies
 * every simple requirement of `rr`, or null when it cannot.
 */
export function robotRequirementDomains(
  sset: Skillset,
  rr: RobotRequirement,
  binding: LocationBinding = EMPTY_BINDING,
  domains: LocationDomains = new Map(),
): LocationDomains | null {
  let result: Map<LocationVariable, ReadonlySet<LocationId>> | null = null;
  for (const sr of rr) {
    const s = sset.get(sr.capability);
    if (!s) return null;
    for (const term of sr.locations) {
      if (!isLocationVariable(term)) {
        if (!s.locations.has(term)) return null;
        continue;
      }
      const bound = binding.get(term);
      if (bound !== undefined) {
        if (!s.locations.has(bound)) return null;
        continue;
      }
      const current = (result ?? domains).get(term);
      const next = current ? intersect(current, s.locations) : s.locations;
      if (next.size === 0) return null;
      if (next !== current) {
        result ??= new Map(domains);
        result.set(term, next);
      }
    }
  }
  return result ?? domains;
}

/**
 * Definition 6: a skillset satisfies a robot requirement iff every simple requirement is satisfied
 * by one of its skills (for some value of each unbound variable).
 */
export function skillsetSatisfies(
  sset: Skillset,
  rr: RobotRequirement,
  binding: LocationBinding = EMPTY_BINDING,
): boolean {
  return robotRequirementDomains(sset, rr, binding) !== null;
}

/** One way a collection satisfies a task requirement: which robot serves each robot requirement. */
export interface CollectionMatch {
  /** `assignment[i]` serves `tr[i]`. A robot may serve several robot requirements. */
  readonly assignment: readonly RobotId[];
  /** Remaining freedom of the location variables under this assignment (never empty). */
  readonly domains: LocationDomains;
}

/**
 * Every assignment of collection members to the robot requirements of `tr` under which each robot
 * requirement is satisfied (Definition 6) and every location variable keeps one common value.
 * Lazy: the caller may stop after the first match.
 */
export function* collectionMatches(
  robots: RobotCollection,
  tr: TaskRequirement,
  binding: LocationBinding = EMPTY_BINDING,
): Generator<CollectionMatch> {
  const assignment: RobotId[] = [];
  function* assign(i: number, domains: LocationDomains): Generator<CollectionMatch> {
    if (i === tr.length) {
      yield { assignment: [...assignment], domains };
      return;
    }
    for (const member of robots) {
      const next = robotRequirementDomains(member.skillset, tr[i]!, binding, domains);
      if (next === null) continue;
      assignment.push(member.robot);
      yield* assign(i + 1, next);
      assignment.pop();
    }
  }
  yield* assign(0, new Map());
}

/**
 * Definition 9: a robot collection satisfies a task requirement iff every robot requirement is
 * satisfied by at least one skillset of the collection. (The thesis's formula writes "satisfies tr";
 * its text and Definition 6 mean each robot requirement `rr`, which is what this checks.) Location
 * variables shared between robot requirements must take one common value.
 */
export function collectionSatisfies(
  robots: RobotCollection,
  tr: TaskRequirement,
  binding: LocationBinding = EMPTY_BINDING,
): CollectionMatch | null {
  for (const match of collectionMatches(robots, tr, binding)) return match;
  return null;
}

function intersect<T>(a: ReadonlySet<T>, b: ReadonlySet<T>): ReadonlySet<T> {
  const out = new Set<T>();
  for (const x of a) if (b.has(x)) out.add(x);
  return out;
}
