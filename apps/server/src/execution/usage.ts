import type { PlannerConfig } from '@skillflow/core';

/** Where learned usage is kept (the execution store). */
export interface UsageStore {
  loadUsage(): Record<string, number>;
  addUsage(capability: string): void;
}

/**
 * How often each skill is used, learned from the actions robots finish (thesis §6.3.2: "highly
 * used skills … can only be determined automatically in the course of time"; config.ts: usage is
 * "learned from executed tasks and seedable per capability"). The planner's usage is the seed of
 * `planner.yaml` — read as that many executed actions — plus every finished action of that skill
 * since, kept in the store so that a restart does not forget it.
 */
export class UsageLedger {
  readonly #counts: Map<string, number>;
  readonly #store: UsageStore | undefined;
  #config: { seed: PlannerConfig; merged: PlannerConfig } | undefined;

  constructor(store?: UsageStore) {
    this.#store = store;
    this.#counts = new Map(Object.entries(store?.loadUsage() ?? {}));
  }

  /** A robot finished an action of this skill. */
  record(capability: string): void {
    this.#counts.set(capability, (this.#counts.get(capability) ?? 0) + 1);
    this.#store?.addUsage(capability);
    this.#config = undefined;
  }

  /** Finished actions per skill since the seed. */
  counts(): Record<string, number> {
    return Object.fromEntries(this.#counts);
  }

  /** The planner config with usage = seed + learned. */
  config(seed: PlannerConfig): PlannerConfig {
    if (this.#config?.seed === seed) return this.#config.merged;
    const usage: Record<string, number> = { ...seed.usage };
    for (const [c, n] of this.#counts) usage[c] = (usage[c] ?? 0) + n;
    const merged = { ...seed, usage };
    this.#config = { seed, merged };
    return merged;
  }
}
