import type { KnowledgeBase } from '../kb/knowledgeBase.ts';

/**
 * Where a robot is or will be, as far as the planner knows: one location, the locations an open
 * variable may still take, or unknown. Bounds use the nearest member of a set, so they stay lower
 * bounds however the set narrows.
 */
export type Place = string | ReadonlySet<string> | undefined;

/**
 * The floor plan as the planner reads it, computed once per plan: the metres between every two
 * locations (a matrix instead of two map lookups and a square root per question), with a distance
 * nobody knows (a location without position) counted as 0 m of travel, as the cost model does.
 */
export class Floor {
  readonly #index = new Map<string, number>();
  readonly #metres: Float64Array;
  readonly #n: number;
  /** The longest known distance between two locations (normalises the location term of the robot cost). */
  readonly maxMetres: number;

  constructor(kb: KnowledgeBase) {
    const ids = [...kb.getLocations()].map((l) => l.id as string);
    ids.forEach((id, i) => {
      this.#index.set(id, i);
    });
    this.#n = ids.length;
    this.#metres = new Float64Array(this.#n * this.#n);
    let max = 0;
    for (let i = 0; i < this.#n; i++) {
      for (let j = 0; j < this.#n; j++) {
        const d = kb.distance(ids[i]!, ids[j]!);
        this.#metres[i * this.#n + j] = d;
        if (Number.isFinite(d) && d > max) max = d;
      }
    }
    this.maxMetres = max;
  }

  /** Known metres from a to b; 0 for the same place and for places without a position. */
  metres(a: string, b: string): number {
    if (a === b) return 0;
    const i = this.#index.get(a);
    const j = this.#index.get(b);
    if (i === undefined || j === undefined) return 0;
    const d = this.#metres[i * this.#n + j]!;
    return d === Infinity ? 0 : d;
  }

  /**
   * How far a is from b relative to the longest distance of the floor, 0…1 (the location term of
   * the robot cost, thesis §6.3.2); a distance nobody knows counts as far.
   */
  remoteness(a: string, b: string): number {
    if (a === b || this.maxMetres === 0) return 0;
    const i = this.#index.get(a);
    const j = this.#index.get(b);
    const d = i === undefined || j === undefined ? Infinity : this.#metres[i * this.#n + j]!;
    return d === Infinity ? 1 : Math.min(1, d / this.maxMetres);
  }

  /** The fewest metres between two places: exact for two locations, the nearest pair for sets, 0 when one is unknown. */
  fewestMetres(a: Place, b: Place): number {
    if (a === undefined || b === undefined) return 0;
    if (typeof a === 'string' && typeof b === 'string') return this.metres(a, b);
    let best = Infinity;
    for (const x of typeof a === 'string' ? [a] : a) {
      for (const y of typeof b === 'string' ? [b] : b) {
        const d = this.metres(x, y);
        if (d < best) best = d;
        if (best === 0) return 0;
      }
    }
    return best === Infinity ? 0 : best;
  }
}

const floors = new WeakMap<object, Floor>();

/**
 * The floor of a KB. Locations never change at run time and every fork of a KB shares them, so
 * one floor serves the scenario's KB and all its forks (keyed by its first location).
 */
export function floorOf(kb: KnowledgeBase): Floor {
  const first = kb.getLocations()[Symbol.iterator]().next().value;
  if (!first) return new Floor(kb);
  let f = floors.get(first);
  if (!f) {
    f = new Floor(kb);
    floors.set(first, f);
  }
  return f;
}
