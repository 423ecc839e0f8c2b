import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import {
  loadScenario,
  type PlannerConfig,
  type CoreIssue,
  type KnowledgeBase,
  type Result,
  type ScenarioSources,
  type SourceFile,
  type TaskLibrary,
} from '@skillflow/core';

/** The scenario the commands use when no --models is given. */
export const DEFAULT_MODELS = 'models/mrk40';

/** The files of a scenario folder (`models/<scenario>/`) that hold its knowledge base. */
export const KB_FILES = ['concepts', 'instances', 'locations', 'robots', 'vocabulary'] as const;

export interface Scenario {
  readonly dir: string;
  readonly kb: KnowledgeBase;
  readonly library: TaskLibrary;
  readonly planner: PlannerConfig;
  /** Problems that do not block loading (e.g. a callable task without sentences). */
  readonly warnings: readonly CoreIssue[];
}

/** Reads a scenario folder from disk and hands the texts to core's pure loader (`loadScenario`). */
export function loadScenarioDir(dir: string): Result<Scenario> {
  if (!existsSync(dir) || !statSync(dir).isDirectory()) {
    return { ok: false, issues: [{ code: 'scenario_not_found', message: `scenario folder '${dir}' does not exist` }] };
  }
  const sources: { -readonly [K in keyof ScenarioSources]: ScenarioSources[K] } = {};
  const issues: CoreIssue[] = [];
  for (const name of KB_FILES) {
    const file = readSource(join(dir, `${name}.yaml`), issues);
    if (file) sources[name] = file;
  }
  if (!KB_FILES.some((name) => sources[name])) {
    issues.push({
      code: 'empty_scenario',
      message: `scenario folder '${dir}' has none of ${KB_FILES.map((f) => `${f}.yaml`).join(', ')}`,
    });
  }
  if (issues.length) return { ok: false, issues };
  sources.tasks = readTaskFiles(join(dir, 'tasks'), issues);
  const planner = readSource(join(dir, 'planner.yaml'), issues);
  if (planner) sources.planner = planner;
  const loaded = loadScenario(sources);
  const errors = loaded.issues.filter((i) => i.severity !== 'warning');
  // Without a KB the tasks were not checked: its problems first, then the files that could not be read.
  if (!loaded.kb || !loaded.library) return { ok: false, issues: [...errors, ...issues] };
  if (issues.length || !loaded.ok) return { ok: false, issues: [...issues, ...errors] };
  return {
    ok: true,
    value: {
      dir,
      kb: loaded.kb,
      library: loaded.library,
      planner: loaded.planner,
      warnings: loaded.issues.filter((i) => i.severity === 'warning'),
    },
  };
}

/** A file's text, or undefined when it does not exist; unreadable files become issues. */
function readSource(file: string, issues: CoreIssue[]): SourceFile | undefined {
  if (!existsSync(file)) return undefined;
  try {
    return { path: displayPath(file), text: readFileSync(file, 'utf8') };
  } catch (e) {
    issues.push({ code: 'file_unreadable', file: displayPath(file), message: `cannot read: ${(e as Error).message}` });
    return undefined;
  }
}

/** Task files are `tasks/<id>.yaml`, read in name order so that messages are stable. */
function readTaskFiles(dir: string, issues: CoreIssue[]): SourceFile[] {
  if (!existsSync(dir)) return [];
  const out: SourceFile[] = [];
  for (const name of readdirSync(dir)
    .filter((f) => /\.ya?ml$/.test(f))
    .sort()) {
    const file = readSource(join(dir, name), issues);
    if (file) out.push(file);
  }
  return out;
}

/** Paths in messages are relative to the working directory, so terminals can link them. */
export function displayPath(file: string): string {
  const rel = relative(process.cwd(), file);
  return rel.startsWith('..') ? file : rel;
}
