import { conceptId, type ConceptId } from '../ids.ts';
import type { PropertyValue } from './values.ts';

/**
 * A concept of the TBox (thesis §4.1). `properties` declares slots, with a default value or `null`
 * for "no value yet"; `overrides` replaces the value of an inherited slot for this concept and
 * everything below it.
 */
export interface Concept {
  readonly id: ConceptId;
  readonly parents: readonly ConceptId[];
  readonly properties: Readonly<Record<string, PropertyValue>>;
  readonly overrides: Readonly<Record<string, PropertyValue>>;
  /** Words a worker may use for instances of this concept (NLU synonyms). */
  readonly synonyms: readonly string[];
  readonly description?: string;
  /** Provided by the system, not by the scenario's YAML. */
  readonly builtin: boolean;
}

/** An ancestor with its distance; the concept itself has distance 0. */
export interface Ancestor {
  readonly concept: ConceptId;
  readonly distance: number;
}

/**
 * The terminological box: concepts and their multiple inheritance. Immutable once built (the loader
 * has already rejected unknown parents and cycles), so linearisations can be cached forever.
 */
export class TBox {
  readonly #concepts: ReadonlyMap<ConceptId, Concept>;
  readonly #aliases: ReadonlyMap<string, ConceptId>;
  readonly #linear = new Map<string, readonly Ancestor[]>();
  readonly #ancestorSets = new Map<string, ReadonlySet<ConceptId>>();

  constructor(concepts: Iterable<Concept>, aliases: ReadonlyMap<string, ConceptId> = new Map()) {
    this.#concepts = new Map([...concepts].map((c) => [c.id, c]));
    this.#aliases = aliases;
  }

  /** Resolves a concept name, following aliases (`ObjectEntity` is `Object`). */
  resolve(name: string): ConceptId | undefined {
    const id = conceptId(name);
    if (this.#concepts.has(id)) return id;
    return this.#aliases.get(name);
  }

  getConcept(id: ConceptId): Concept | undefined {
    return this.#concepts.get(id);
  }

  getConcepts(): Iterable<Concept> {
    return this.#concepts.values();
  }

  getAliases(): ReadonlyMap<string, ConceptId> {
    return this.#aliases;
  }

  /**
   * Breadth-first linearisation of `roots` and all their ancestors: nearer ancestors first, and
   * among equally near ones the order in which parents were declared. This order is the lookup
   * order of inherited properties.
   */
  linearize(roots: readonly ConceptId[]): readonly Ancestor[] {
    const key = roots.join('\u0000');
    const cached = this.#linear.get(key);
    if (cached) return cached;
    const seen = new Set<ConceptId>();
    const out: Ancestor[] = [];
    let frontier: ConceptId[] = [...roots];
    for (let distance = 0; frontier.length; distance++) {
      const next: ConceptId[] = [];
      for (const c of frontier) {
        if (seen.has(c)) continue;
        seen.add(c);
        out.push({ concept: c, distance });
        next.push(...(this.#concepts.get(c)?.parents ?? []));
      }
      frontier = next;
    }
    this.#linear.set(key, out);
    return out;
  }

  /** All concepts `roots` are (themselves included), as a set for membership tests. */
  ancestorSet(roots: readonly ConceptId[]): ReadonlySet<ConceptId> {
    const key = roots.join('\u0000');
    let set = this.#ancestorSets.get(key);
    if (!set) {
      set = new Set(this.linearize(roots).map((a) => a.concept));
      this.#ancestorSets.set(key, set);
    }
    return set;
  }

  /** Whether `concept` is `ancestor` or inherits from it, transitively. */
  isSubconceptOf(concept: ConceptId, ancestor: string): boolean {
    const target = this.resolve(ancestor);
    return target !== undefined && this.ancestorSet([concept]).has(target);
  }

  /** Direct and indirect subconcepts of `id`, itself included. */
  subconceptsOf(id: ConceptId): ConceptId[] {
    return [...this.#concepts.keys()].filter((c) => this.ancestorSet([c]).has(id));
  }
}
