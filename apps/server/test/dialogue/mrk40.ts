import { join } from 'node:path';
import type { KnowledgeBase, TaskLibrary } from '@skillflow/core';
import { loadScenarioDir } from '../../src/scenario.ts';
import { REPO } from '../helpers.ts';

/** The bundled MRK4.0 scenario for the dialogue tests. */
export async function loadMrk40(): Promise<{ kb: KnowledgeBase; library: TaskLibrary }> {
  const r = loadScenarioDir(join(REPO, 'models/mrk40'));
  if (!r.ok) throw new Error(r.issues.map((i) => i.message).join('\n'));
  return { kb: r.value.kb, library: r.value.library };
}
