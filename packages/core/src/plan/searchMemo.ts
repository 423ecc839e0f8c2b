import { isLocationVariable, type LocationId, type LocationVariable } from '../ids.ts';
import { robotRequirementDomains, type LocationDomains } from '../matching.ts';
import type { ExecutionVariant, RobotSegment } from '../task/simulate.ts';
import { actionKey } from './answers.ts';
import type { FleetRobot } from './cost.ts';

/** A robot that has the skills for a segment under the variant's start domains (Definition 6). */
export interface SkillOption {
  /** Index in the fleet. */
  readonly i: number;
  /** The start domains, narrowed to where the robot has the segment's skills. */
  readonly skill: LocationDomains;
}

/**
 * What the search works out from skills alone — which robots can serve a segment, the start
 * domains of a variant's open variables — per fleet (robots and their skillsets). It depends
 * on nothing the robots answer, so it is kept across plans: variants that come from the
 * simulation cache are the same objects each time, and so is their analysis.
 */
export class SearchMemo {
  readonly #fleets = new Map<string, FleetMemo>();

  forFleet(fleet: readonly FleetRobot[]): FleetMemo {
    const key = fleet.map((r) => `${r.id}:${skillsKey(r)}`).join('\n');
    let m = this.#fleets.get(key);
    if (!m) {
      // A handful of fleets in use at once (all robots, the ones online); drop the oldest beyond that.
      if (this.#fleets.size >= 8) this.#fleets.delete(this.#fleets.keys().next().value!);
      m = new FleetMemo(fleet);
      this.#fleets.set(key, m);
    }
    return m;
  }
}

const skillKeys = new WeakMap<FleetRobot['robot'], string>();
function skillsKey(r: FleetRobot): string {
  let k = skillKeys.get(r.robot);
  if (k === undefined) {
    k = [...r.robot.skillset.values()].map((s) => `${s.capability}@${[...s.locations].join(',')}`).join(';');
    skillKeys.set(r.robot, k);
  }
  return k;
}

export class FleetMemo {
  readonly #fleet: readonly FleetRobot[];
  readonly #start = new WeakMap<ExecutionVariant, LocationDomains | null>();
  readonly #useful = new WeakMap<ExecutionVariant, number>();
  readonly #variantSkills = new WeakMap<ExecutionVariant, readonly (readonly SkillOption[])[]>();
  readonly #variantKeys = new WeakMap<ExecutionVariant, readonly string[]>();
  readonly #fromEarlier = new WeakMap<ExecutionVariant, Float64Array>();
  readonly #usefulByCaps = new Map<string, number>();
  /**
   * Start domains by what they are computed from (the variant's requirements as text and its
   * exclusions): most variants of a task share them, and so do calls with other objects, since a
   * requirement names skills and places, not objects. Equal domains are then one object, which
   * keys what is worked out under them.
   */
  readonly #startByShape = new Map<string, LocationDomains | null>();
  readonly #domainsByContent = new Map<string, LocationDomains>();
  /** Under one start-domains object, per requirement (as text): the robots with its skills. */
  readonly #skill = new WeakMap<LocationDomains, Map<string, readonly SkillOption[]>>();
  /** Under one start-domains object, per segment: its {@link segmentKey}. */
  readonly #segmentKeys = new WeakMap<LocationDomains, WeakMap<RobotSegment, string>>();
  readonly #keys = new WeakMap<RobotSegment, string>();
  readonly #vars = new WeakMap<RobotSegment, readonly LocationVariable[]>();
  /** By requirement (as text), then by the domains of its variables (as text): two short keys, not one long one. */
  readonly #union = new Map<string, Map<string, { any: boolean; union: Map<LocationVariable, Set<LocationId>> }>>();
  #unions = 0;

  constructor(fleet: readonly FleetRobot[]) {
    this.#fleet = fleet;
  }

  /** Robots that offer at least one of the variant's skills. */
  usefulCount(v: ExecutionVariant): number {
    let n = this.#useful.get(v);
    if (n === undefined) {
      const key = variantShape(v);
      n = this.#usefulByCaps.get(key);
      if (n === undefined) {
        const needed = new Set<string>();
        for (const rr of v.requirement) for (const sr of rr) needed.add(sr.capability);
        n = this.#fleet.filter((r) => [...r.robot.skillset.keys()].some((c) => needed.has(c))).length;
        if (this.#usefulByCaps.size >= MAX_SHAPES) this.#usefulByCaps.clear();
        this.#usefulByCaps.set(key, n);
      }
      this.#useful.set(v, n);
    }
    return n;
  }

  /**
   * Domains of the variant's open variables after arc consistency over its segments: a variable
   * can only take a location that, for every segment using it, some robot can serve (`$location_G`
   * of the glue task becomes YuMi's cell before any robot is tried). Null when a segment has no
   * robot at all or a variable no place.
   */
  startDomains(v: ExecutionVariant): LocationDomains | null {
    let d = this.#start.get(v);
    if (d === undefined) {
      const key = `${variantShape(v)}\u0004${exclusionsKey(v.constraints.excluded)}`;
      d = this.#startByShape.get(key);
      if (d === undefined) {
        d = this.#propagate(v);
        if (d) d = this.#interned(d);
        if (this.#startByShape.size >= MAX_SHAPES) this.#startByShape.clear();
        this.#startByShape.set(key, d);
      }
      this.#start.set(v, d);
    }
    return d;
  }

  /** Per segment of the variant, the robots with its skills (kept per variant). */
  variantSkills(v: ExecutionVariant, start: LocationDomains): readonly (readonly SkillOption[])[] {
    let k = this.#variantSkills.get(v);
    if (!k) {
      k = v.segments.map((s) => this.skillOptions(s, start));
      this.#variantSkills.set(v, k);
    }
    return k;
  }

  /** Per segment of the variant, the least travel from an earlier one (geometry; kept per variant). */
  fromEarlier(v: ExecutionVariant, compute: () => Float64Array): Float64Array {
    let m = this.#fromEarlier.get(v);
    if (!m) {
      m = compute();
      this.#fromEarlier.set(v, m);
    }
    return m;
  }

  /** Per segment of the variant, its {@link segmentKey} (kept per variant). */
  variantKeys(v: ExecutionVariant, start: LocationDomains): readonly string[] {
    let k = this.#variantKeys.get(v);
    if (!k) {
      k = v.segments.map((s) => this.segmentKey(s, start));
      this.#variantKeys.set(v, k);
    }
    return k;
  }

  /** The robots with the skills for segment `s` under `start` (its variant's start domains). */
  skillOptions(s: RobotSegment, start: LocationDomains): readonly SkillOption[] {
    // What a segment offers depends on its requirement and the domains of its variables there:
    // segments of other variants, and of other calls, with the same requirement share it.
    let byRequirement = this.#skill.get(start);
    if (!byRequirement) {
      byRequirement = new Map();
      this.#skill.set(start, byRequirement);
    }
    const k = requirementKey(s.requirement).key;
    let o = byRequirement.get(k);
    if (!o) {
      const out: SkillOption[] = [];
      this.#fleet.forEach((r, i) => {
        const skill = robotRequirementDomains(r.robot.skillset, s.requirement, new Map(), start);
        if (skill) out.push({ i, skill });
      });
      o = out;
      if (byRequirement.size >= MAX_SHAPES) byRequirement.clear();
      byRequirement.set(k, o);
    }
    return o;
  }

  /**
   * Segments of different variants that do the same actions under the same domains are one
   * segment for the search (most of a task's hundreds of variants share a few segments).
   */
  segmentKey(s: RobotSegment, start: LocationDomains): string {
    let underStart = this.#segmentKeys.get(start);
    if (!underStart) {
      underStart = new WeakMap();
      this.#segmentKeys.set(start, underStart);
    }
    let key = underStart.get(s);
    if (key === undefined) {
      let k = this.#keys.get(s);
      if (k === undefined) {
        k = s.actions.map((a) => `${a.location}\u0001${actionKey(a)}`).join('\u0002');
        this.#keys.set(s, k);
      }
      key = `${k}\u0003${this.#varsKey(s, start)}`;
      underStart.set(s, key);
    }
    return key;
  }

  /** The segment's open variables with their domains, as text. */
  #varsKey(s: RobotSegment, start: LocationDomains): string {
    let vars = this.#vars.get(s);
    if (!vars) {
      vars = [...new Set(s.actions.map((a) => a.location).filter(isLocationVariable))].sort();
      this.#vars.set(s, vars);
    }
    if (vars.length === 0) return '';
    return vars.map((v) => `${v}=${domainKey(start.get(v))}`).join(';');
  }

  /**
   * Variants of other shapes mostly end up with equal domains (glue_objects: every variant has
   * `$location_G` ∈ {YuMiCell}); as one object, what is keyed by it (skill options, segment keys)
   * is worked out once for all of them.
   */
  #interned(d: LocationDomains): LocationDomains {
    let key = '';
    for (const x of [...d.keys()].sort()) key += `${x}=${domainKey(d.get(x))};`;
    const known = this.#domainsByContent.get(key);
    if (known) return known;
    if (this.#domainsByContent.size >= MAX_SHAPES) this.#domainsByContent.clear();
    this.#domainsByContent.set(key, d);
    return d;
  }

  #propagate(v: ExecutionVariant): LocationDomains | null {
    const excluded = v.constraints.excluded;
    let domains = new Map<LocationVariable, ReadonlySet<LocationId>>();
    for (let round = 0; round < 4; round++) {
      let changed = false;
      for (const rr of v.requirement) {
        const u = this.#unionFor(rr, domains);
        if (!u.any) return null;
        for (const [variable, set] of u.union) {
          const ex = excluded.get(variable);
          const next = ex ? new Set([...set].filter((l) => !ex.has(l))) : set;
          const prev = domains.get(variable);
          if (next.size === 0) return null;
          if (!prev || prev.size !== next.size) {
            domains = new Map(domains).set(variable, next);
            changed = true;
          }
        }
      }
      if (!changed) break;
    }
    return domains;
  }

  /** Per variable of `rr`, the places some robot with its skills could give it under `domains` (memoized). */
  #unionFor(
    rr: ExecutionVariant['requirement'][number],
    domains: LocationDomains,
  ): { any: boolean; union: Map<LocationVariable, Set<LocationId>> } {
    const { key: rk, vars } = requirementKey(rr);
    let key = '';
    for (const x of vars) key += `|${x}=${domains.has(x) ? domainKey(domains.get(x)) : '*'}`;
    let byDomains = this.#union.get(rk);
    if (!byDomains) {
      byDomains = new Map();
      this.#union.set(rk, byDomains);
    }
    let u = byDomains.get(key);
    if (!u) {
      const union = new Map<LocationVariable, Set<LocationId>>();
      let any = false;
      for (const r of this.#fleet) {
        const d = robotRequirementDomains(r.robot.skillset, rr, new Map(), domains);
        if (d === null) continue;
        any = true;
        for (const x of vars) {
          const set = union.get(x) ?? new Set<LocationId>();
          for (const l of d.get(x) ?? []) set.add(l);
          union.set(x, set);
        }
      }
      if (++this.#unions > 50_000) {
        this.#union.clear();
        this.#unions = 0;
      }
      u = { any, union };
      byDomains.set(key, u);
    }
    return u;
  }
}

const requirementKeys = new WeakMap<
  ExecutionVariant['requirement'][number],
  { key: string; id: number; vars: readonly LocationVariable[] }
>();
/** A robot requirement as text, its number, and its open variables (kept per requirement object). */
function requirementKey(rr: ExecutionVariant['requirement'][number]): {
  key: string;
  id: number;
  vars: readonly LocationVariable[];
} {
  let k = requirementKeys.get(rr);
  if (!k) {
    const vars = new Set<LocationVariable>();
    for (const sr of rr) for (const t of sr.locations) if (isLocationVariable(t)) vars.add(t);
    const key = rr.map((sr) => `${sr.capability}@${[...sr.locations].join(',')}`).join(';');
    let id = requirementIds.get(key);
    if (id === undefined) {
      // Numbers are never reused: when the table is full it starts over with fresh numbers, and
      // shapes made of old numbers simply stop matching.
      if (requirementIds.size >= MAX_SHAPES) requirementIds.clear();
      id = nextRequirementId++;
      requirementIds.set(key, id);
    }
    k = { key, id, vars: [...vars] };
    requirementKeys.set(rr, k);
  }
  return k;
}
let nextRequirementId = 0;

/** Shape-keyed memos are cleared beyond this many entries (a server sees task edit after edit). */
const MAX_SHAPES = 20_000;

const shapes = new WeakMap<ExecutionVariant, string>();
/** The variant's robot requirements as text, in segment order (kept per variant). */
function variantShape(v: ExecutionVariant): string {
  let k = shapes.get(v);
  if (k === undefined) {
    k = '';
    for (const rr of v.requirement) k += `${requirementKey(rr).id},`;
    shapes.set(v, k);
  }
  return k;
}

/** Requirements as text, numbered: a variant's shape is then a short list of numbers. */
const requirementIds = new Map<string, number>();

/** A variant's excluded locations as text (sorted). */
function exclusionsKey(excluded: ExecutionVariant['constraints']['excluded']): string {
  if (excluded.size === 0) return '';
  return [...excluded]
    .map(([v, ls]) => `${v}=${domainKey(ls)}`)
    .sort()
    .join(';');
}

const domainKeys = new WeakMap<ReadonlySet<string>, string>();
/** A domain as text (sorted), kept per domain set. */
function domainKey(d: ReadonlySet<string> | undefined): string {
  if (!d) return '*';
  let k = domainKeys.get(d);
  if (k === undefined) {
    k = [...d].sort().join(',');
    domainKeys.set(d, k);
  }
  return k;
}
