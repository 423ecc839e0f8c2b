import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { DEFAULT_PLANNER_CONFIG, loadKnowledgeBase, loadPlannerConfig, loadTaskLibrary, type PlannerConfig, type CoreIssue, type KnowledgeBase, type KnowledgeBaseSources, type Result, type SourceFile, type TaskLibrary } from '@skillflow/core';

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

/** Reads a scenario folder from disk and hands the texts to core's pure loader. */
export function loadScenarioDir(dir: string): Result<Scenario> {
  if (!existsSync(dir) || !statSync(dir).isDirectory()) {
    return { ok: false, issues: [{ code: 'scenario_not_found', message: `scenario folder '${dir}' does not exist` }] };
  }
  const sources: Record<string, SourceFile> = {};
  const issues: CoreIssue[] = [];
  for (const name of KB_FILES) {
    const file = join(dir, `${name}.yaml`);
    if (!existsSync(file)) continue;
    try {
      sources[name] = { path: displayPath(file), text: readFileSync(file, 'utf8') };
    } catch (e) {
      issues.push({ code: 'file_unreadable', file: displayPath(file), message: `cannot read: ${(e as Error).message}` });
    }
  }
  if (Object.keys(sources).length === 0) {
    issues.push({ code: 'empty_scenario', message: `scenario folder '${dir}' has none of ${KB_FILES.map((f) => `${f}.yaml`).join(', ')}` });
  }
  if (issues.length) return { ok: false, issues };
  const kb = loadKnowledgeBase(sources as KnowledgeBaseSources);
  const taskFiles = readTaskFiles(join(dir, 'tasks'), issues);
  if (!kb.ok) {
    // Tasks cannot be checked without a KB; report the KB's problems (and unreadable task files).
    return { ok: false, issues: [...kb.issues, ...issues] };
  }
  const tasks = loadTaskLibrary(taskFiles, kb.value);
  const plannerFile = join(dir, 'planner.yaml');
  const planner = existsSync(plannerFile) ? loadPlannerConfig({ path: displayPath(plannerFile), text: readFileSync(plannerFile, 'utf8') }) : { ok: true as const, value: DEFAULT_PLANNER_CONFIG };
  const errors = [...issues, ...tasks.issues.filter((i) => i.severity !== 'warning'), ...(planner.ok ? [] : planner.issues)];
  if (errors.length || !planner.ok) return { ok: false, issues: errors };
  return { ok: true, value: { dir, kb: kb.value, library: tasks.library, planner: planner.value, warnings: tasks.issues.filter((i) => i.severity === 'warning') } };
}

/** Task files are `tasks/<id>.yaml`, read in name order so that messages are stable. */
function readTaskFiles(dir: string, issues: CoreIssue[]): SourceFile[] {
  if (!existsSync(dir)) return [];
  const out: SourceFile[] = [];
  for (const name of readdirSync(dir).filter((f) => /\.ya?ml$/.test(f)).sort()) {
    const file = join(dir, name);
    try {
      out.push({ path: displayPath(file), text: readFileSync(file, 'utf8') });
    } catch (e) {
      issues.push({ code: 'file_unreadable', file: displayPath(file), message: `cannot read: ${(e as Error).message}` });
    }
  }
  return out;
}

/** Paths in messages are relative to the working directory, so terminals can link them. */
function displayPath(file: string): string {
  const rel = relative(process.cwd(), file);
  return rel.startsWith('..') ? file : rel;
}
