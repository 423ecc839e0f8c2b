// The bundled scenarios with their second held-out sets (models/<scenario>/nlu/paraphrases.yaml), for
// the tests, `npm run bench` and `npm run bench:rasa`: one loader, so all three score the same data.
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { buildCorpora, parseHeldOutRequests, type HeldOutRequestSet } from '@skillflow/nlu-export';
import type { KnowledgeBase, TaskLibrary, TrainingCorpus } from '@skillflow/core';
import { loadScenarioDir } from '../scenario.ts';

export const BUNDLED_SCENARIOS = ['mrk40', 'workshop'] as const;

export interface HeldOutScenario {
  readonly name: string;
  readonly dir: string;
  readonly kb: KnowledgeBase;
  readonly library: TaskLibrary;
  readonly corpora: readonly TrainingCorpus[];
  readonly set: HeldOutRequestSet;
  /**
   * Further held-out sets in the same format (models/<scenario>/nlu/unseen*.yaml), each written
   * before an engine change and before the engine was run on it: the check that a change carries
   * over to phrasings it was not made for. By file name.
   */
  readonly checks: readonly { readonly name: string; readonly set: HeldOutRequestSet }[];
}

function readRequestSet(file: string): HeldOutRequestSet {
  const { set, problems } = parseHeldOutRequests(readFileSync(file, 'utf8'));
  if (problems.length) throw new Error(`${file}: ${problems.join('; ')}`);
  return set;
}

/** A scenario folder with its paraphrase sets; throws with the problems when one does not load. */
export function loadHeldOutScenario(dir: string, name = dir.split('/').filter(Boolean).at(-1)!): HeldOutScenario {
  const scenario = loadScenarioDir(dir);
  if (!scenario.ok) throw new Error(`${dir} does not load: ${scenario.issues.map((i) => i.message).join('; ')}`);
  const set = readRequestSet(join(dir, 'nlu', 'paraphrases.yaml'));
  const checks = readdirSync(join(dir, 'nlu'))
    .filter((f) => /^unseen.*\.yaml$/.test(f))
    .sort()
    .map((f) => ({ name: f.replace(/\.yaml$/, ''), set: readRequestSet(join(dir, 'nlu', f)) }));
  const { kb, library } = scenario.value;
  return { name, dir, kb, library, corpora: buildCorpora(kb, library), set, checks };
}

/** Both bundled scenarios, from the repository's models folder. */
export function bundledHeldOutScenarios(
  modelsDir = new URL('../../../../models/', import.meta.url).pathname,
): HeldOutScenario[] {
  return BUNDLED_SCENARIOS.map((name) => loadHeldOutScenario(join(modelsDir, name), name));
}

/**
 * All overfitting checks of a scenario as one set (they share the scenario's worker location): the
 * pooled figure per language, where one miss weighs 1/n of all the checks' requests, not 1/20.
 */
export function pooledChecks(s: HeldOutScenario): HeldOutRequestSet {
  const located = s.checks.find((c) => c.set.workerLocation !== undefined)?.set.workerLocation;
  return {
    ...(located !== undefined ? { workerLocation: located } : {}),
    utterances: s.checks.flatMap((c) => c.set.utterances),
  };
}
