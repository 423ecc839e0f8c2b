// Test-only helpers: the only place of this package that touches the file system.
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { join } from 'node:path';
import {
  loadKnowledgeBase,
  loadTaskLibrary,
  type KnowledgeBase,
  type KnowledgeBaseSources,
  type SourceFile,
  type TaskLibrary,
} from '@skillflow/core';

export const REPO = fileURLToPath(new URL('../../../../', import.meta.url));
/**
 * Real format files the tests check against: Rasa's own schemas (Apache-2.0) and two public Mix
 * TRSX exports (MIT), vendored verbatim with their licences and sources in fixtures/formats, so
 * the tests run on any clone.
 */
export const SHARED = fileURLToPath(new URL('./fixtures/', import.meta.url));

export function readRepoFile(path: string): string {
  return readFileSync(join(REPO, path), 'utf8');
}

export function readSharedFile(path: string): string {
  return readFileSync(join(SHARED, path), 'utf8');
}

/**
 * A scenario folder of the repository through core's pure loaders (the package must not depend on
 * the server): the knowledge-base files that exist, and `tasks/*.yaml` in name order.
 */
export function loadScenario(name: string): { kb: KnowledgeBase; library: TaskLibrary } {
  const dir = join(REPO, 'models', name);
  const read = (file: string): SourceFile => ({
    path: `models/${name}/${file}`,
    text: readFileSync(join(dir, file), 'utf8'),
  });
  const sources: Record<string, SourceFile> = {};
  for (const kind of ['concepts', 'instances', 'locations', 'robots', 'vocabulary'])
    if (existsSync(join(dir, `${kind}.yaml`))) sources[kind] = read(`${kind}.yaml`);
  const kb = loadKnowledgeBase(sources as KnowledgeBaseSources);
  if (!kb.ok) throw new Error(`${name} does not load: ${JSON.stringify(kb.issues)}`);
  const tasks = readdirSync(join(dir, 'tasks'))
    .filter((f) => f.endsWith('.yaml'))
    .sort()
    .map((f) => read(`tasks/${f}`));
  const { library, issues } = loadTaskLibrary(tasks, kb.value);
  const errors = issues.filter((i) => i.severity !== 'warning');
  if (errors.length) throw new Error(`${name} tasks do not load: ${JSON.stringify(errors)}`);
  return { kb: kb.value, library };
}

let mrk40: { kb: KnowledgeBase; library: TaskLibrary } | undefined;
/** The bundled MRK4.0 scenario, loaded once. */
export function loadMrk40(): { kb: KnowledgeBase; library: TaskLibrary } {
  mrk40 ??= loadScenario('mrk40');
  return mrk40;
}

/** A small scenario from YAML texts; `tasks` maps task id → task file text. */
export function fixture(files: {
  concepts?: string;
  instances?: string;
  locations?: string;
  vocabulary?: string;
  tasks: Record<string, string>;
}): { kb: KnowledgeBase; library: TaskLibrary } {
  const kb = loadKnowledgeBase({
    ...(files.concepts !== undefined ? { concepts: { path: 'concepts.yaml', text: files.concepts } } : {}),
    ...(files.instances !== undefined ? { instances: { path: 'instances.yaml', text: files.instances } } : {}),
    ...(files.locations !== undefined ? { locations: { path: 'locations.yaml', text: files.locations } } : {}),
    ...(files.vocabulary !== undefined ? { vocabulary: { path: 'vocabulary.yaml', text: files.vocabulary } } : {}),
  });
  if (!kb.ok) throw new Error(`fixture KB does not load: ${JSON.stringify(kb.issues)}`);
  const { library, issues } = loadTaskLibrary(
    Object.entries(files.tasks).map(([id, text]) => ({ path: `tasks/${id}.yaml`, text })),
    kb.value,
  );
  const errors = issues.filter((i) => i.severity !== 'warning');
  if (errors.length) throw new Error(`fixture tasks do not load: ${JSON.stringify(errors)}`);
  return { kb: kb.value, library };
}

/**
 * A fixture whose names contain everything that breaks naive exporters: a trailing dash, umlauts,
 * `&`, both quote kinds, `#`, a colon, and parameters of every type.
 */
export const SPECIAL = {
  concepts: `
Part:
  parents: [Object, GraspableEntity, StorableEntity, PaintableEntity]
Housing:
  parents: [Part]
  synonyms: [Gehäuse]
Kit:
  parents: [Part]
Cable:
  parents: [Part]
  synonyms: [the one cable]
`,
  instances: `
EdelGold B-:
  concepts: [Housing]
  synonyms: [goldenes Gehäuse, "Gehäuse #1"]
Kühlkörper K2:
  concepts: [Part]
  name: Kühlkörper K2
  synonyms: [Kühlblech]
Nuts & Bolts Kit:
  concepts: [Kit]
  synonyms: [Schrauben & Muttern, "the \\"big\\" kit", "O'Brien's kit"]
"Cable: Type 3":
  concepts: [Cable]
`,
  locations: `
Storage:
  name: Storage
  synonyms: [Lager, storage shelf]
QA & Test:
  name: QA & Test
  synonyms: ["Prüf-Labor", lab]
`,
  tasks: {
    bring_part: `
id: bring_part
nodes:
  start:
    type: entry
    callable: true
    parameters:
      item: { type: object, concepts: [Part] }
    sentences:
      en: ["bring me the {item}", "I need {item} #now", "hand over the {item}, please: it's urgent"]
      de: ["bring mir {item}", "ich brauche „{item}“ & zwar schnell"]
    next: done
  done: { type: end }
`,
    move_part: `
id: move_part
nodes:
  start:
    type: entry
    callable: true
    parameters:
      item: { type: object, concepts: [Part] }
      target: { type: location }
    sentences:
      en: ["move the {item} to {target}", "take {item} to the {target}", "clear the table"]
      de: ["bring {item} ins {target}"]
    next: done
  done: { type: end }
`,
    paint_part: `
id: paint_part
nodes:
  start:
    type: entry
    callable: true
    parameters:
      item: { type: object, concepts: [Part] }
      colour: { type: enum, values: [red, blue, grün] }
      coats: { type: number }
      note: { type: string, values: [handle with care, "no rush"] }
    sentences:
      en: ["paint the {item} {colour}", "give {item} {coats} coats of {colour} paint, note: {note}", "paint {item} {colour} and {colour} again"]
      de: ["lackiere {item} {colour}"]
    next: done
  done: { type: end }
`,
  },
};
