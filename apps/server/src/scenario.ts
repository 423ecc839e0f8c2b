import { existsSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { loadKnowledgeBase, type CoreIssue, type KnowledgeBase, type KnowledgeBaseSources, type Result, type SourceFile } from '@skillflow/core';

/** The files of a scenario folder (`models/<scenario>/`) that hold its knowledge base. */
export const KB_FILES = ['concepts', 'instances', 'locations', 'robots'] as const;

export interface Scenario {
  readonly dir: string;
  readonly kb: KnowledgeBase;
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
  return kb.ok ? { ok: true, value: { dir, kb: kb.value } } : kb;
}

/** Paths in messages are relative to the working directory, so terminals can link them. */
function displayPath(file: string): string {
  const rel = relative(process.cwd(), file);
  return rel.startsWith('..') ? file : rel;
}
