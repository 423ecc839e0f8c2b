const DELETED = Symbol('deleted');
type Slot<V> = V | typeof DELETED;

/** Above this many layers a read walks too far; the map then flattens itself once. */
export const MAX_DEPTH = 12;

/**
 * A map with O(1) copies by structural sharing: a copy shares the frozen lower layers and writes
 * into a fresh top layer of its own. After `fork()` neither side can see the other's writes. This
 * is what lets simulation run on a copy of a 10,000-instance knowledge base without a deep clone.
 */
export class LayeredMap<K, V> {
  #layers: Map<K, Slot<V>>[];
  #size: number;

  private constructor(layers: Map<K, Slot<V>>[], size: number) {
    this.#layers = layers;
    this.#size = size;
  }

  static from<K, V>(entries: Iterable<readonly [K, V]>): LayeredMap<K, V> {
    const base = new Map<K, Slot<V>>(entries);
    return new LayeredMap([base, new Map()], base.size);
  }

  get size(): number {
    return this.#size;
  }

  get(key: K): V | undefined {
    // One lookup per layer: a slot is a value or DELETED, never undefined.
    for (let i = this.#layers.length - 1; i >= 0; i--) {
      const v = this.#layers[i]!.get(key);
      if (v !== undefined) return v === DELETED ? undefined : v;
    }
    return undefined;
  }

  has(key: K): boolean {
    return this.get(key) !== undefined;
  }

  set(key: K, value: V): void {
    if (!this.has(key)) this.#size++;
    this.#top().set(key, value);
  }

  delete(key: K): boolean {
    if (!this.has(key)) return false;
    this.#size--;
    this.#top().set(key, DELETED);
    return true;
  }

  /** O(1): both this map and the copy continue on new top layers over the shared, frozen ones. */
  fork(): LayeredMap<K, V> {
    // An empty top layer (nothing written since the last fork) need not be frozen: this map keeps
    // it as its own and the copy starts a new one over the same layers below. Simulation forks at
    // every branch point, mostly right after the last fork, and the layers no longer pile up.
    if (this.#top().size === 0) {
      const copy = new LayeredMap<K, V>([...this.#layers.slice(0, -1), new Map()], this.#size);
      return copy;
    }
    const shared = this.#layers;
    this.#layers = [...shared, new Map()];
    const copy = new LayeredMap<K, V>([...shared, new Map()], this.#size);
    this.#compact();
    copy.#compact();
    return copy;
  }

  /** Entries in first-insertion order, each with its newest value. */
  *entries(): IterableIterator<[K, V]> {
    const seen = new Set<K>();
    for (const layer of this.#layers) {
      for (const k of layer.keys()) {
        if (seen.has(k)) continue;
        seen.add(k);
        const v = this.get(k);
        if (v !== undefined) yield [k, v];
      }
    }
  }

  *values(): IterableIterator<V> {
    for (const [, v] of this.entries()) yield v;
  }

  /** Number of layers a read may walk; exposed for tests of the sharing itself. */
  depth(): number {
    return this.#layers.length;
  }

  #top(): Map<K, Slot<V>> {
    return this.#layers[this.#layers.length - 1]!;
  }

  #compact(): void {
    if (this.#layers.length <= MAX_DEPTH) return;
    const flat = new Map<K, Slot<V>>(this.entries());
    this.#layers = [flat, new Map()];
  }
}
