import { cpSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { parse, stringify } from 'yaml';
import type { KnowledgeBase, TaskLibrary } from '@skillflow/core';
import { loadScenarioDir } from '../../src/scenario.ts';
import { REPO } from '../helpers.ts';

/** The bundled MRK4.0 scenario for the dialogue tests. */
export async function loadMrk40(): Promise<{ kb: KnowledgeBase; library: TaskLibrary }> {
  return load(join(REPO, 'models/mrk40'));
}

/** MRK4.0 as if its vocabulary said nothing about the tasks (a scenario that never wrote `tasks:`). */
export async function loadMrk40WithoutTaskWords(): Promise<{ kb: KnowledgeBase; library: TaskLibrary }> {
  const dir = mkdtempSync(join(tmpdir(), 'mrk40-'));
  cpSync(join(REPO, 'models/mrk40'), dir, { recursive: true });
  const file = join(dir, 'vocabulary.yaml');
  const { tasks: _tasks, ...rest } = parse(readFileSync(file, 'utf8')) as Record<string, unknown>;
  void _tasks;
  writeFileSync(file, stringify(rest));
  return load(dir);
}

function load(dir: string): { kb: KnowledgeBase; library: TaskLibrary } {
  const r = loadScenarioDir(dir);
  if (!r.ok) throw new Error(r.issues.map((i) => i.message).join('\n'));
  return { kb: r.value.kb, library: r.value.library };
}
