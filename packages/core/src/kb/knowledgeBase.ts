import type { Capability, ConceptId, InstanceId, LocationId, RobotId } from '../ids.ts';
import type { CollectionMember, Skillset } from '../skills.ts';
import { LayeredMap } from './layered.ts';
import type { TBox } from './tbox.ts';
import type { PropertyValue } from './values.ts';
import { EMPTY_VOCABULARY, type Vocabulary } from './vocabulary.ts';

/**
 * An instance of the ABox (thesis §4.1): of one or more concepts, with its own values. A key
 * `Concept.property` sets the value of one origin only, when two parents declare the same name.
 */
export interface Instance {
  readonly id: InstanceId;
  readonly concepts: readonly ConceptId[];
  readonly properties: Readonly<Record<string, PropertyValue>>;
  /** Display name for speech and NLU; the id when the model gives none (names.ts: per language). */
  readonly name: string;
  /** Every synonym, of every language. */
  readonly synonyms: readonly string[];
  /** Display name per language tag (`{en: Ball 1, de: Kugel 1}`). */
  readonly names?: Readonly<Record<string, string>>;
  /** Synonyms per language tag; the others in `synonyms` hold in every language. */
  readonly localSynonyms?: Readonly<Record<string, readonly string[]>>;
}

/** A location is a first-class instance of the built-in concept `Location` (thesis §4.4). */
export interface Location {
  readonly id: LocationId;
  readonly name: string;
  /** The number the thesis's map gives it (MRK4.0: 1 Storage … 5 Shipping). */
  readonly number?: number;
  /** Metres on the floor plan; used for "nearest" queries and travel estimates. */
  readonly position?: readonly [number, number];
  /** Named areas it belongs to (e.g. the drone's flight zone). */
  readonly zones: readonly string[];
  readonly synonyms: readonly string[];
  readonly names?: Readonly<Record<string, string>>;
  readonly localSynonyms?: Readonly<Record<string, readonly string[]>>;
}

/** A robot instance with its skillset: per capability the locations where it can use it (§4.3). */
export interface Robot {
  readonly id: RobotId;
  readonly skillset: Skillset;
}

/** Where a property's value comes from, one entry per origin (thesis §4.1: kept apart, not overwritten). */
export interface PropertyOrigin {
  /** The concept that declares the slot, or `instance` for a property no concept declares. */
  readonly origin: ConceptId | 'instance';
  readonly value: PropertyValue;
  /** What supplied the value: the instance itself, an override in `by`, or the declaring concept's default. */
  readonly source: 'instance' | 'override' | 'default';
  readonly by?: ConceptId;
}

/** A typed, reversible change of the live KB; simulation, execution and undo all speak it. */
export type KbChange =
  | {
      readonly type: 'property_set';
      readonly instance: InstanceId;
      readonly property: string;
      readonly before: PropertyValue | undefined;
      readonly after: PropertyValue | undefined;
    }
  | { readonly type: 'instance_add'; readonly instance: Instance }
  | { readonly type: 'instance_remove'; readonly instance: Instance };

/** Criteria of a "find instance" query (thesis §4.5.4). */
export interface InstanceQuery {
  /** Concepts the instance must all be (transitively). */
  readonly concepts?: readonly string[];
  /** Resolved property values the instance must have. */
  readonly properties?: Readonly<Record<string, PropertyValue>>;
}

/** Bound on `location` chains (object on a robot on …), so a bad model cannot loop forever. */
const MAX_LOCATION_HOPS = 16;

/**
 * The knowledge base: an immutable TBox, and an ABox that changes at run time (objects move, get
 * painted). `fork()` gives an independent copy in O(1) for simulation; the live KB never sees the
 * copy's writes and vice versa.
 */
const NO_ROBOTS: ReadonlyMap<RobotId, Robot> = new Map();

export class KnowledgeBase {
  readonly tbox: TBox;
  readonly #instances: LayeredMap<InstanceId, Instance>;
  readonly #locations: ReadonlyMap<LocationId, Location>;
  #robots: Map<RobotId, Robot>;
  /**
   * Whether `#robots` is this KB's alone. A fork shares its original's map until either side adds
   * a robot (simulation forks at every branch point; robots join only the live KB, at run time).
   */
  #ownRobots: boolean;
  /** The scenario's words per language (vocabulary.yaml); shared by every fork. */
  readonly vocabulary: Vocabulary;
  /** Set on a fork made by {@link recordReads} and on its forks: what they read of the original. */
  #reads: { readonly log: KbReadLog; readonly original: KnowledgeBase } | undefined;

  constructor(
    tbox: TBox,
    instances: LayeredMap<InstanceId, Instance> | Iterable<Instance>,
    locations: ReadonlyMap<LocationId, Location>,
    robots: ReadonlyMap<RobotId, Robot>,
    vocabulary: Vocabulary = EMPTY_VOCABULARY,
  ) {
    this.tbox = tbox;
    this.vocabulary = vocabulary;
    this.#instances =
      instances instanceof LayeredMap ? instances : LayeredMap.from([...instances].map((i) => [i.id, i] as const));
    this.#locations = locations;
    // Own copy: a robot joining one KB at run time does not appear in its forks or vice versa
    // (a fork passes NO_ROBOTS and then shares its original's map, see `fork`).
    this.#ownRobots = robots !== NO_ROBOTS;
    this.#robots = this.#ownRobots ? new Map(robots) : (robots as Map<RobotId, Robot>);
  }

  /** An independent copy that shares all unchanged data with this one. */
  fork(): KnowledgeBase {
    const copy = new KnowledgeBase(this.tbox, this.#instances.fork(), this.#locations, NO_ROBOTS, this.vocabulary);
    copy.#robots = this.#robots;
    copy.#ownRobots = false;
    this.#ownRobots = false;
    copy.#reads = this.#reads;
    return copy;
  }

  /**
   * A fork that records what is read through it (and through its own forks) of this KB as it is
   * now: every instance read, the instance set when one iterates over all, the robots. Whatever
   * a computation on that fork derives (a simulation) holds as long as
   * {@link KbReadLog.unchanged} says this KB still answers those reads alike. Writes to the fork
   * are its own, so reading them back is not a dependency.
   */
  recordReads(): { kb: KnowledgeBase; log: KbReadLog } {
    const log = new KbReadLog();
    const kb = this.fork();
    kb.#reads = { log, original: this };
    return { kb, log };
  }

  #noteInstance(id: string, seen: Instance | undefined): void {
    const r = this.#reads;
    // Instances are replaced, never changed in place: the same object means the same content.
    if (r && r.original.#instances.get(id as InstanceId) === seen) r.log.instances.set(id, seen);
  }

  #noteAllInstances(): void {
    const r = this.#reads;
    if (r && r.log.instanceCount === undefined) r.log.instanceCount = r.original.#instances.size;
  }

  #noteRobots(): void {
    const r = this.#reads;
    if (r && r.log.robots === undefined) r.log.robots = [...r.original.#robots.values()];
  }

  *#allInstances(): IterableIterator<Instance> {
    this.#noteAllInstances();
    for (const inst of this.#instances.values()) {
      if (this.#reads) this.#noteInstance(inst.id, inst);
      yield inst;
    }
  }

  // ── ABox ──────────────────────────────────────────────────────────────────────────────────────

  getInstance(id: string): Instance | undefined {
    const inst = this.#instances.get(id as InstanceId);
    if (this.#reads) this.#noteInstance(id, inst);
    return inst;
  }

  getInstances(): Iterable<Instance> {
    return this.#reads ? this.#allInstances() : this.#instances.values();
  }

  getInstanceCount(): number {
    this.#noteAllInstances();
    return this.#instances.size;
  }

  /**
   * Instances whose own value of `property` is `value` (a string), in model order. What it reads
   * is its answer: a recording fork logs which instances of the original answered, not every
   * instance looked at (binding an open location asks "who lies at `$location_B`?", which no
   * instance of the live KB ever does).
   */
  instancesWhere(property: string, value: string): Instance[] {
    const r = this.#reads;
    if (r) {
      const key = `${property}\u0000${value}`;
      if (!r.log.queries.has(key))
        r.log.queries.set(key, { property, value, ids: r.original.#idsWhere(property, value) });
    }
    const out: Instance[] = [];
    for (const inst of this.#instances.values()) if (inst.properties[property] === value) out.push(inst);
    return out;
  }

  #idsWhere(property: string, value: string): string[] {
    const ids: string[] = [];
    for (const inst of this.#instances.values()) if (inst.properties[property] === value) ids.push(inst.id);
    return ids;
  }

  /** Whether instance `id` is of `concept`, directly or through inheritance. */
  isA(id: string, concept: string): boolean {
    const inst = this.getInstance(id);
    const target = this.tbox.resolve(concept);
    return !!inst && target !== undefined && this.tbox.ancestorSet(inst.concepts).has(target);
  }

  /** Every instance of `concept`, transitively, in model order. */
  instancesOf(concept: string): Instance[] {
    const target = this.tbox.resolve(concept);
    if (target === undefined) return [];
    const out: Instance[] = [];
    for (const inst of this.getInstances()) if (this.tbox.ancestorSet(inst.concepts).has(target)) out.push(inst);
    return out;
  }

  /**
   * The resolved value of a property. Lookup rule: the instance's own value; else the nearest
   * override of that name among its concepts and their ancestors (breadth-first, parents in
   * declared order); else the nearest declaring concept with a default value. `null` means
   * declared without a value, `undefined` means nobody declares it.
   */
  getProperty(id: string, property: string): PropertyValue | undefined {
    const inst = this.getInstance(id);
    if (!inst) return undefined;
    if (Object.hasOwn(inst.properties, property)) return inst.properties[property]!;
    const lin = this.tbox.linearize(inst.concepts);
    for (const { concept } of lin) {
      const c = this.tbox.getConcept(concept);
      if (c && Object.hasOwn(c.overrides, property)) return c.overrides[property]!;
    }
    let declared = false;
    for (const { concept } of lin) {
      const c = this.tbox.getConcept(concept);
      if (!c || !Object.hasOwn(c.properties, property)) continue;
      declared = true;
      if (c.properties[property] !== null) return c.properties[property]!;
    }
    return declared ? null : undefined;
  }

  /**
   * The value of every slot named `property`, one per declaring concept (nearest first), plus the
   * instance's own property when no concept declares the name.
   */
  getPropertyOrigins(id: string, property: string): PropertyOrigin[] {
    const inst = this.getInstance(id);
    if (!inst) return [];
    const lin = this.tbox.linearize(inst.concepts);
    const out: PropertyOrigin[] = [];
    for (const { concept: origin } of lin) {
      const declaring = this.tbox.getConcept(origin);
      if (!declaring || !Object.hasOwn(declaring.properties, property)) continue;
      const qualified = `${origin}.${property}`;
      if (Object.hasOwn(inst.properties, qualified)) {
        out.push({ origin, value: inst.properties[qualified]!, source: 'instance' });
        continue;
      }
      if (Object.hasOwn(inst.properties, property)) {
        out.push({ origin, value: inst.properties[property]!, source: 'instance' });
        continue;
      }
      const override = this.#nearestOverride(lin, origin, property);
      out.push(override ?? { origin, value: declaring.properties[property]!, source: 'default' });
    }
    if (out.length === 0 && Object.hasOwn(inst.properties, property)) {
      out.push({ origin: 'instance', value: inst.properties[property]!, source: 'instance' });
    }
    return out;
  }

  /** Names of all properties the instance has: declared by its concepts or added by itself. */
  getPropertyNames(id: string): string[] {
    const inst = this.getInstance(id);
    if (!inst) return [];
    const names = new Set<string>();
    for (const { concept } of this.tbox.linearize(inst.concepts)) {
      for (const p of Object.keys(this.tbox.getConcept(concept)?.properties ?? {})) names.add(p);
    }
    for (const p of Object.keys(inst.properties)) if (!p.includes('.')) names.add(p);
    return [...names];
  }

  /** Sets an instance's own value (run time: paint changes colour, moves change location). */
  setProperty(id: string, property: string, value: PropertyValue | undefined): KbChange {
    const inst = this.getInstance(id);
    if (!inst) throw new Error(`setProperty: unknown instance '${id}'`);
    const change: KbChange = {
      type: 'property_set',
      instance: inst.id,
      property,
      before: Object.hasOwn(inst.properties, property) ? inst.properties[property] : undefined,
      after: value,
    };
    this.applyChange(change);
    return change;
  }

  applyChange(change: KbChange): void {
    switch (change.type) {
      case 'property_set': {
        const inst = this.getInstance(change.instance);
        if (!inst) throw new Error(`applyChange: unknown instance '${change.instance}'`);
        const properties = { ...inst.properties };
        if (change.after === undefined) delete properties[change.property];
        else properties[change.property] = change.after;
        this.#instances.set(inst.id, { ...inst, properties });
        return;
      }
      case 'instance_add':
        this.#instances.set(change.instance.id, change.instance);
        return;
      case 'instance_remove':
        this.#instances.delete(change.instance.id);
        return;
    }
  }

  applyChanges(changes: Iterable<KbChange>): void {
    for (const c of changes) this.applyChange(c);
  }

  // ── Locations ─────────────────────────────────────────────────────────────────────────────────

  getLocation(id: string): Location | undefined {
    return this.#locations.get(id as LocationId);
  }

  getLocations(): Iterable<Location> {
    return this.#locations.values();
  }

  /**
   * Where an instance physically is: its `location` property, followed through carriers (an object
   * stored on a robot is where the robot is).
   */
  locationOf(id: string): LocationId | undefined {
    let current: string = id;
    for (let hop = 0; hop < MAX_LOCATION_HOPS; hop++) {
      if (this.#locations.has(current as LocationId)) return current as LocationId;
      const value = this.getProperty(current, 'location');
      if (typeof value !== 'string') return undefined;
      current = value;
    }
    return undefined;
  }

  /** Floor distance in metres; 0 for the same place, Infinity when a position is unknown. */
  distance(a: string, b: string): number {
    if (a === b) return 0;
    const pa = this.getLocation(a)?.position;
    const pb = this.getLocation(b)?.position;
    if (!pa || !pb) return Infinity;
    return Math.hypot(pa[0] - pb[0], pa[1] - pb[1]);
  }

  /** All instances matching `query` (concepts transitively, properties by resolved value). */
  findInstances(query: InstanceQuery): Instance[] {
    const targets = (query.concepts ?? []).map((c) => this.tbox.resolve(c));
    if (targets.some((t) => t === undefined)) return [];
    const props = Object.entries(query.properties ?? {});
    const out: Instance[] = [];
    for (const inst of this.getInstances()) {
      const ancestors = this.tbox.ancestorSet(inst.concepts);
      if (!targets.every((t) => ancestors.has(t!))) continue;
      if (!props.every(([p, v]) => valueEquals(this.getProperty(inst.id, p), v))) continue;
      out.push(inst);
    }
    return out;
  }

  /**
   * The instance matching `query` nearest to location `from` (thesis §4.5.4: "find the nearest round
   * object"). Ties go to the instance that comes first in the model, so the answer is deterministic.
   */
  nearestInstance(query: InstanceQuery, from: string): Instance | undefined {
    let best: Instance | undefined;
    let bestDistance = Infinity;
    for (const inst of this.findInstances(query)) {
      const at = this.locationOf(inst.id);
      const d = at === undefined ? Infinity : this.distance(from, at);
      if (best === undefined || d < bestDistance) {
        best = inst;
        bestDistance = d;
      }
    }
    return best;
  }

  // ── Robots ────────────────────────────────────────────────────────────────────────────────────

  getRobot(id: string): Robot | undefined {
    this.#noteRobots();
    return this.#robots.get(id as RobotId);
  }

  getRobots(): Iterable<Robot> {
    this.#noteRobots();
    return this.#robots.values();
  }

  /**
   * A robot that joined at run time: its robot service announced itself with a factsheet that
   * declares its skills and where it can use them (thesis §6.4.2). Returns false if it was known.
   */
  addRobot(robot: Robot, instance: Instance): boolean {
    if (this.#robots.has(robot.id)) return false;
    if (!this.#ownRobots) {
      this.#robots = new Map(this.#robots);
      this.#ownRobots = true;
    }
    this.#robots.set(robot.id, robot);
    if (!this.getInstance(instance.id)) this.applyChange({ type: 'instance_add', instance });
    return true;
  }

  /** The fleet as a robot collection (Definition 8), e.g. for matching. */
  robotCollection(): CollectionMember[] {
    this.#noteRobots();
    return [...this.#robots.values()].map((r) => ({ robot: r.id, skillset: r.skillset }));
  }

  /** Capabilities the robot's concepts provide. */
  capabilitiesOf(id: string): Capability[] {
    return [...(this.getRobot(id)?.skillset.keys() ?? [])];
  }

  #nearestOverride(
    lin: readonly { concept: ConceptId }[],
    origin: ConceptId,
    property: string,
  ): PropertyOrigin | undefined {
    const qualified = `${origin}.${property}`;
    for (const { concept } of lin) {
      const c = this.tbox.getConcept(concept);
      if (!c || !this.tbox.ancestorSet([concept]).has(origin)) continue;
      if (Object.hasOwn(c.overrides, qualified))
        return { origin, value: c.overrides[qualified]!, source: 'override', by: concept };
      if (Object.hasOwn(c.overrides, property))
        return { origin, value: c.overrides[property]!, source: 'override', by: concept };
    }
    return undefined;
  }
}

/**
 * What a computation read of a KB (see {@link KnowledgeBase.recordReads}): the instances by id
 * (as they were, or absent), whether it depended on the whole instance set, and on the robots.
 */
export class KbReadLog {
  readonly instances = new Map<string, Instance | undefined>();
  /** instancesWhere questions and the ids that answered them. */
  readonly queries = new Map<
    string,
    { readonly property: string; readonly value: string; readonly ids: readonly string[] }
  >();
  instanceCount: number | undefined;
  robots: readonly Robot[] | undefined;

  /**
   * Whether `kb` still answers every recorded read as it did: each instance the same (the same
   * object, or one with equal content — a part that went away and came back), each question the
   * same answer, the same number of instances and the same robots where those were read.
   */
  unchanged(kb: KnowledgeBase): boolean {
    for (const [id, seen] of this.instances) if (!sameInstance(kb.getInstance(id), seen)) return false;
    for (const q of this.queries.values()) {
      const now = kb.instancesWhere(q.property, q.value);
      if (now.length !== q.ids.length || now.some((inst, i) => inst.id !== q.ids[i])) return false;
    }
    if (this.instanceCount !== undefined && kb.getInstanceCount() !== this.instanceCount) return false;
    if (this.robots !== undefined) {
      let i = 0;
      for (const r of kb.getRobots()) if (this.robots[i++] !== r) return false;
      if (i !== this.robots.length) return false;
    }
    return true;
  }
}

function sameInstance(a: Instance | undefined, b: Instance | undefined): boolean {
  if (a === b) return true;
  if (
    !a ||
    !b ||
    a.id !== b.id ||
    a.name !== b.name ||
    a.concepts.length !== b.concepts.length ||
    a.synonyms.length !== b.synonyms.length
  )
    return false;
  if (a.concepts.some((c, i) => c !== b.concepts[i]) || a.synonyms.some((x, i) => x !== b.synonyms[i])) return false;
  const ka = Object.keys(a.properties);
  if (ka.length !== Object.keys(b.properties).length) return false;
  return ka.every((k) => Object.hasOwn(b.properties, k) && valueEquals(a.properties[k], b.properties[k]));
}

/** Structural equality of property values (lists and maps compared element by element). */
export function valueEquals(a: PropertyValue | undefined, b: PropertyValue | undefined): boolean {
  if (a === b) return true;
  if (a === null || b === null || a === undefined || b === undefined) return false;
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, i) => valueEquals(x, b[i]));
  if (typeof a === 'object' && typeof b === 'object' && !Array.isArray(a) && !Array.isArray(b)) {
    const ka = Object.keys(a);
    const kb = Object.keys(b);
    return (
      ka.length === kb.length &&
      ka.every((k) => valueEquals((a as Record<string, PropertyValue>)[k], (b as Record<string, PropertyValue>)[k]))
    );
  }
  return false;
}

/** The change that undoes `change`. */
export function inverseChange(change: KbChange): KbChange {
  switch (change.type) {
    case 'property_set':
      return { ...change, before: change.after, after: change.before };
    case 'instance_add':
      return { type: 'instance_remove', instance: change.instance };
    case 'instance_remove':
      return { type: 'instance_add', instance: change.instance };
  }
}
