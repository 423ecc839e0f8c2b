import { capabilityOfSkillConcept } from '../capabilities.ts';
import {
  conceptId,
  instanceId,
  locationId,
  robotId,
  type Capability,
  type ConceptId,
  type LocationId,
  type RobotId,
} from '../ids.ts';
import { fail, ok, type CoreIssue, type Result } from '../issues.ts';
import { BUILTIN_ALIASES, BUILTIN_CONCEPTS, LOCATION_CONCEPT, ROBOT_CONCEPT } from '../kb/builtins.ts';
import { KnowledgeBase, type Instance, type Location, type Robot } from '../kb/knowledgeBase.ts';
import { TBox, type Concept } from '../kb/tbox.ts';
import type { PropertyValue } from '../kb/values.ts';
import { skill, skillset, type Skill } from '../skills.ts';
import { editDistance } from '../editDistance.ts';
import { checkShape } from './shape.ts';
import { EMPTY_VOCABULARY } from '../kb/vocabulary.ts';
import { buildVocabulary } from './loadVocabulary.ts';
import {
  conceptsFileSchema,
  instancesFileSchema,
  locationsFileSchema,
  robotsFileSchema,
  vocabularyFileSchema,
} from './schemas.ts';
import { parseYaml, type ParsedYaml, type SourceFile } from './yamlSource.ts';
import type { z } from 'zod';

/** The knowledge-base files of a scenario folder; each is optional (an empty scenario is valid). */
export interface KnowledgeBaseSources {
  readonly concepts?: SourceFile;
  readonly instances?: SourceFile;
  readonly locations?: SourceFile;
  readonly robots?: SourceFile;
  /** The scenario's words per language (enum values, labels). */
  readonly vocabulary?: SourceFile;
}

type Reporter = (code: string, message: string, path: readonly (string | number)[]) => void;

interface Parsed<T> {
  readonly value: T;
  readonly report: Reporter;
}

/**
 * Loads and checks a scenario's knowledge base (thesis §4.1, §4.3, §4.4). Every problem of every
 * file is reported at once, each naming its file and line; when there is any, nothing is returned,
 * so a half-loaded KB is never used.
 */
export function loadKnowledgeBase(sources: KnowledgeBaseSources): Result<KnowledgeBase> {
  const issues: CoreIssue[] = [];
  const concepts = parseFile(sources.concepts, conceptsFileSchema, issues);
  const instances = parseFile(sources.instances, instancesFileSchema, issues);
  const locations = parseFile(sources.locations, locationsFileSchema, issues);
  const robots = parseFile(sources.robots, robotsFileSchema, issues);
  const vocabularyFile = parseFile(sources.vocabulary, vocabularyFileSchema, issues);
  const vocabulary = vocabularyFile ? buildVocabulary(vocabularyFile.value, vocabularyFile.report) : EMPTY_VOCABULARY;
  // A file that failed to parse is skipped below, but the other files are still checked so that
  // the planner sees every problem in one go.
  const tbox = buildTBox(concepts, issues);
  const locationMap = buildLocations(locations);
  const ids = new Map<string, { kind: string; report: Reporter; path: string[] }>();
  const claim = (id: string, kind: string, parsed: Parsed<unknown>): boolean => {
    const prior = ids.get(id);
    if (prior) {
      parsed.report(
        'duplicate_id',
        `'${id}' is already defined as a ${prior.kind}; instance, location and robot ids share one namespace`,
        [id],
      );
      return false;
    }
    ids.set(id, { kind, report: parsed.report, path: [id] });
    return true;
  };
  if (locations) for (const id of Object.keys(locations.value)) claim(id, 'location', locations);
  const instanceList: Instance[] = [];
  if (instances) {
    for (const [id, def] of Object.entries(instances.value)) {
      if (!claim(id, 'instance', instances)) continue;
      instanceList.push(checkInstance(id, def.concepts, def.properties ?? {}, def, tbox, instances.report, [id]));
    }
  }
  const robotMap = new Map<RobotId, Robot>();
  if (robots) {
    for (const [id, def] of Object.entries(robots.value)) {
      if (!claim(id, 'robot', robots)) continue;
      const inst = checkInstance(
        id,
        def.concepts,
        { ...(def.properties ?? {}), location: def.location },
        def,
        tbox,
        robots.report,
        [id],
      );
      instanceList.push(inst);
      const robot = checkRobot(id, def, tbox, locationMap, robots.report);
      if (robot) robotMap.set(robot.id, robot);
    }
  }
  // Locations are instances too, so tasks can query them like anything else.
  for (const loc of locationMap.values()) {
    instanceList.push({
      id: loc.id,
      concepts: [LOCATION_CONCEPT],
      properties: {
        ...(loc.position ? { position: [...loc.position] } : {}),
        zones: [...loc.zones],
        ...(loc.number !== undefined ? { number: loc.number } : {}),
      },
      name: loc.name,
      synonyms: loc.synonyms,
      ...(loc.names ? { names: loc.names } : {}),
      ...(loc.localSynonyms ? { localSynonyms: loc.localSynonyms } : {}),
    });
  }
  checkLocationValues(instanceList, ids, locationMap);
  // A file that could not be read is reported once, at its cause: what the other files say about
  // its contents (every location a robot names, when a tab broke locations.yaml) is not checked
  // against nothing.
  const unread = (f: keyof KnowledgeBaseSources, parsed: unknown) => sources[f] !== undefined && parsed === undefined;
  const knockOn = new Set([
    ...(unread('locations', locations) ? ['unknown_location', 'unknown_zone'] : []),
    ...(unread('concepts', concepts)
      ? ['unknown_concept', 'not_a_robot', 'skill_not_provided', 'skill_without_locations', 'unknown_origin']
      : []),
  ]);
  if (knockOn.size) issues.splice(0, issues.length, ...issues.filter((i) => !knockOn.has(i.code)));
  if (issues.length) return fail(issues);
  return ok(new KnowledgeBase(tbox, instanceList, locationMap, robotMap, vocabulary));

  function parseFile<T>(file: SourceFile | undefined, schema: z.ZodType<T>, sink: CoreIssue[]): Parsed<T> | undefined {
    if (!file) return undefined;
    const parsed = parseYaml(file);
    if (!parsed.ok) {
      sink.push(parsed.issue);
      return undefined;
    }
    const report = reporter(file, parsed.parsed, sink);
    const shape = checkShape(schema, parsed.parsed.data ?? {});
    if (!shape.ok) {
      for (const p of shape.problems) report('invalid_shape', p.message, p.path);
      return undefined;
    }
    return { value: shape.value, report };
  }

  function buildTBox(parsed: Parsed<z.infer<typeof conceptsFileSchema>> | undefined, sink: CoreIssue[]): TBox {
    const builtinIds = new Set<string>(BUILTIN_CONCEPTS.map((c) => c.id));
    const all = new Map<ConceptId, Concept>(BUILTIN_CONCEPTS.map((c) => [c.id, c]));
    const userIds: ConceptId[] = [];
    if (parsed) {
      for (const [name, def] of Object.entries(parsed.value)) {
        if (builtinIds.has(name) || BUILTIN_ALIASES.has(name)) {
          parsed.report('builtin_redefined', `concept '${name}' is provided by the system and cannot be redefined`, [
            name,
          ]);
          continue;
        }
        const id = conceptId(name);
        userIds.push(id);
        all.set(id, {
          id,
          parents: (def?.parents ?? []).map((p) => BUILTIN_ALIASES.get(p) ?? conceptId(p)),
          properties: def?.properties ?? {},
          overrides: def?.override ?? {},
          synonyms: def?.synonyms ?? [],
          builtin: false,
          ...(def?.description ? { description: def.description } : {}),
        });
      }
      for (const id of userIds) {
        const c = all.get(id)!;
        c.parents.forEach((p, i) => {
          if (!all.has(p))
            parsed.report('unknown_parent', `concept '${id}': unknown parent concept '${p}'${suggest(p, all.keys())}`, [
              id,
              'parents',
              i,
            ]);
          if (p === id) parsed.report('inheritance_cycle', `concept '${id}' inherits from itself`, [id, 'parents', i]);
        });
      }
      for (const cycle of findCycles(userIds, all)) {
        parsed.report('inheritance_cycle', `inheritance cycle: ${cycle.join(' → ')}`, [cycle[0]!, 'parents']);
      }
    }
    const tbox = new TBox(all.values(), BUILTIN_ALIASES);
    if (parsed && !sink.some((i) => i.code === 'inheritance_cycle')) {
      for (const id of userIds) {
        const c = all.get(id)!;
        for (const key of Object.keys(c.overrides)) {
          const [origin, prop] = splitQualified(key);
          const lin = tbox.linearize(c.parents);
          const declared = lin.some(
            ({ concept }) =>
              (origin === undefined || concept === origin) && Object.hasOwn(all.get(concept)?.properties ?? {}, prop),
          );
          if (!declared) {
            parsed.report(
              'override_undeclared',
              `concept '${id}' overrides '${key}', which none of its ancestors declares`,
              [id, 'override', key],
            );
          }
        }
      }
    }
    return tbox;
  }

  function buildLocations(parsed: Parsed<z.infer<typeof locationsFileSchema>> | undefined): Map<LocationId, Location> {
    const out = new Map<LocationId, Location>();
    if (!parsed) return out;
    for (const [id, def] of Object.entries(parsed.value)) {
      out.set(locationId(id), {
        id: locationId(id),
        ...localizedNames(id, def),
        ...(def.number !== undefined ? { number: def.number } : {}),
        ...(def.position ? { position: def.position } : {}),
        zones: def.zones ?? [],
      });
    }
    return out;
  }

  function checkInstance(
    id: string,
    conceptNames: readonly string[],
    properties: Record<string, PropertyValue>,
    def: NamesDef,
    tbox: TBox,
    report: Reporter,
    path: (string | number)[],
  ): Instance {
    const concepts: ConceptId[] = [];
    conceptNames.forEach((name, i) => {
      const c = tbox.resolve(name);
      if (c === undefined)
        report(
          'unknown_concept',
          `'${id}': unknown concept '${name}'${suggest(
            name,
            [...tbox.getConcepts()].map((x) => x.id),
          )}`,
          [...path, 'concepts', i],
        );
      else concepts.push(c);
    });
    if (concepts.length === conceptNames.length) {
      const lin = tbox.linearize(concepts);
      for (const key of Object.keys(properties)) {
        const [origin, prop] = splitQualified(key);
        if (origin === undefined) continue;
        if (
          !lin.some((a) => a.concept === origin && Object.hasOwn(tbox.getConcept(a.concept)?.properties ?? {}, prop))
        ) {
          report(
            'unknown_origin',
            `'${id}': property '${key}' names '${origin}', which is not a concept of '${id}' that declares '${prop}'`,
            [...path, 'properties', key],
          );
        }
      }
    }
    return { id: instanceId(id), concepts, properties, ...localizedNames(id, def) };
  }

  function checkRobot(
    id: string,
    def: z.infer<typeof robotsFileSchema>[string],
    tbox: TBox,
    locs: ReadonlyMap<LocationId, Location>,
    report: Reporter,
  ): Robot | undefined {
    const concepts = def.concepts.map((c) => tbox.resolve(c)).filter((c): c is ConceptId => c !== undefined);
    if (concepts.length !== def.concepts.length) return undefined;
    if (!tbox.ancestorSet(concepts).has(ROBOT_CONCEPT)) {
      report('not_a_robot', `robot '${id}': its concepts (${def.concepts.join(', ')}) do not inherit from Robot`, [
        id,
        'concepts',
      ]);
      return undefined;
    }
    const provided = new Set<Capability>();
    for (const { concept } of tbox.linearize(concepts)) {
      const cap = capabilityOfSkillConcept(concept);
      if (cap) provided.add(cap);
    }
    let good = true;
    const expand = (list: readonly string[], path: (string | number)[]): LocationId[] => {
      const out: LocationId[] = [];
      list.forEach((entry, i) => {
        if (entry === '*') out.push(...locs.keys());
        else if (entry.startsWith('@')) {
          const zone = entry.slice(1);
          const inZone = [...locs.values()].filter((l) => l.zones.includes(zone)).map((l) => l.id);
          if (!inZone.length) {
            report('unknown_zone', `robot '${id}': no location belongs to zone '${zone}'`, [...path, i]);
            good = false;
          }
          out.push(...inZone);
        } else if (!locs.has(locationId(entry))) {
          report('unknown_location', `robot '${id}': unknown location '${entry}'${suggest(entry, locs.keys())}`, [
            ...path,
            i,
          ]);
          good = false;
        } else out.push(locationId(entry));
      });
      return [...new Set(out)];
    };
    const skills: Skill[] = [];
    for (const cap of Object.keys(def.skills ?? {})) {
      if (!provided.has(cap as Capability)) {
        report(
          'skill_not_provided',
          `robot '${id}': lists skill '${cap}', but its concepts provide only ${[...provided].join(', ') || 'no skills'}`,
          [id, 'skills', cap],
        );
        good = false;
      }
    }
    const fallback = def.locations ? expand(def.locations, [id, 'locations']) : undefined;
    for (const cap of provided) {
      const explicit = def.skills?.[cap];
      const locations = explicit ? expand(explicit, [id, 'skills', cap]) : fallback;
      if (!locations) {
        report(
          'skill_without_locations',
          `robot '${id}': skill '${cap}' has no locations (give 'skills.${cap}' or 'locations')`,
          [id],
        );
        good = false;
        continue;
      }
      skills.push(skill(cap, locations));
    }
    if (!locs.has(locationId(def.location))) {
      report(
        'unknown_location',
        `robot '${id}': current location '${def.location}' is not a known location${suggest(def.location, locs.keys())}`,
        [id, 'location'],
      );
      good = false;
    }
    return good ? { id: robotId(id), skillset: skillset(skills) } : undefined;
  }

  /** A `location` value must name a location or a carrier instance (an object stored on a robot). */
  function checkLocationValues(
    list: Instance[],
    known: Map<string, { kind: string; report: Reporter; path: string[] }>,
    locs: ReadonlyMap<LocationId, Location>,
  ): void {
    for (const inst of list) {
      const value = inst.properties['location'];
      if (value === undefined || value === null || locs.has(inst.id as LocationId)) continue;
      const where = known.get(inst.id);
      // A robot's current location is checked with its skillset.
      if (!where || where.kind === 'robot') continue;
      const path = where.kind === 'robot' ? [...where.path, 'location'] : [...where.path, 'properties', 'location'];
      if (typeof value !== 'string')
        where.report(
          'invalid_location',
          `'${inst.id}': location must be a location id, got ${JSON.stringify(value)}`,
          path,
        );
      else if (value === inst.id)
        where.report('invalid_location', `'${inst.id}': an instance cannot be located at itself`, path);
      else if (!locs.has(value as LocationId) && !known.has(value)) {
        where.report(
          'unknown_location',
          `'${inst.id}': unknown location '${value}'${suggest(value, locs.keys())}`,
          path,
        );
      }
    }
  }
}

interface NamesDef {
  readonly name?: string | Readonly<Record<string, string>> | undefined;
  readonly synonyms?: readonly string[] | Readonly<Record<string, readonly string[]>> | undefined;
}

/**
 * `name` and `synonyms` in either form (names.ts): the default name is the English one, else the
 * first given, else the id; `synonyms` holds every language's, `localSynonyms` says whose they are.
 */
function localizedNames(
  id: string,
  def: NamesDef,
): { name: string; synonyms: string[]; names?: Record<string, string>; localSynonyms?: Record<string, string[]> } {
  const n = def.name;
  const s = def.synonyms;
  const names = n !== undefined && typeof n !== 'string' ? { ...n } : undefined;
  const name = n === undefined ? id : typeof n === 'string' ? n : (names!['en'] ?? Object.values(names!)[0] ?? id);
  const localSynonyms =
    s !== undefined && !Array.isArray(s)
      ? Object.fromEntries(Object.entries(s as Record<string, readonly string[]>).map(([l, list]) => [l, [...list]]))
      : undefined;
  const synonyms =
    s === undefined
      ? []
      : Array.isArray(s)
        ? [...(s as readonly string[])]
        : [...new Set(Object.values(localSynonyms!).flat())];
  return { name, synonyms, ...(names ? { names } : {}), ...(localSynonyms ? { localSynonyms } : {}) };
}

function reporter(file: SourceFile, parsed: ParsedYaml, sink: CoreIssue[]): Reporter {
  return (code, message, path) => {
    const line = parsed.lineOf(path);
    sink.push({
      code,
      message,
      file: file.path,
      ...(line !== undefined ? { line } : {}),
      path: [...path],
      severity: 'error',
    });
  };
}

function splitQualified(key: string): [ConceptId | undefined, string] {
  const dot = key.indexOf('.');
  return dot < 0 ? [undefined, key] : [conceptId(key.slice(0, dot)), key.slice(dot + 1)];
}

/** Each inheritance cycle once, as the list of concepts around it (first repeated at the end). */
function findCycles(roots: readonly ConceptId[], all: ReadonlyMap<ConceptId, Concept>): ConceptId[][] {
  const state = new Map<ConceptId, 'visiting' | 'done'>();
  const stack: ConceptId[] = [];
  const cycles: ConceptId[][] = [];
  const visit = (c: ConceptId): void => {
    state.set(c, 'visiting');
    stack.push(c);
    for (const p of all.get(c)?.parents ?? []) {
      if (p === c) continue; // reported separately as self-inheritance
      const s = state.get(p);
      if (s === 'visiting') cycles.push([...stack.slice(stack.indexOf(p)), p]);
      else if (s === undefined && all.has(p)) visit(p);
    }
    stack.pop();
    state.set(c, 'done');
  };
  for (const r of roots) if (!state.has(r)) visit(r);
  return cycles;
}

/** "did you mean …?" for a misspelt name, by edit distance. */
export function suggest(name: string, candidates: Iterable<string>): string {
  let best: string | undefined;
  let bestDistance = Math.max(2, Math.floor(name.length / 3)) + 1;
  for (const c of candidates) {
    const d = editDistance(name.toLowerCase(), c.toLowerCase());
    if (d < bestDistance) {
      best = c;
      bestDistance = d;
    }
  }
  return best === undefined ? '' : ` (did you mean '${best}'?)`;
}
