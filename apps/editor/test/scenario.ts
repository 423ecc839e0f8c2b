// Test helpers: the bundled MRK4.0 scenario as the browser gets it, read from the repository.
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { loadScenario, loadTaskFile, type TaskDefinition } from '@skillflow/core';
import type { LocationView, RobotView } from '../src/api/client.ts';

const DIR = fileURLToPath(new URL('../../../models/mrk40/', import.meta.url));
const file = (name: string) => ({ path: name, text: readFileSync(join(DIR, name), 'utf8') });

export function mrk40() {
  const tasks = readdirSync(join(DIR, 'tasks')).map((f) => file(`tasks/${f}`));
  const r = loadScenario({
    concepts: file('concepts.yaml'),
    instances: file('instances.yaml'),
    locations: file('locations.yaml'),
    robots: file('robots.yaml'),
    tasks,
  });
  if (!r.kb || !r.library) throw new Error(r.issues.map((i) => i.message).join('\n'));
  const kb = r.kb;
  // What GET /api/robots and /api/locations answer for this KB.
  const robots: RobotView[] = [...kb.getRobots()].map((rb) => ({
    id: rb.id,
    online: false,
    location: kb.getProperty(rb.id, 'location'),
    currentAction: null,
    skills: Object.fromEntries([...rb.skillset.values()].map((s) => [s.capability, [...s.locations]])),
  }));
  const locations: LocationView[] = [...kb.getLocations()].map((l) => ({ ...l }));
  return { kb, library: r.library, robots, locations };
}

export function task(id: string): TaskDefinition {
  const r = loadTaskFile(file(`tasks/${id}.yaml`));
  if (!r.ok) throw new Error(r.issues.map((i) => i.message).join('\n'));
  return r.value.task;
}
