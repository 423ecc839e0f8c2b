// Test fixtures shared by the task tests: build a KB and a task library from YAML texts.
import { loadKnowledgeBase } from '../model/loadKnowledgeBase.ts';
import type { KnowledgeBase } from '../kb/knowledgeBase.ts';
import { formatIssue } from '../issues.ts';
import { formatRobotRequirement, type TaskRequirement } from '../requirements.ts';
import { initializeTask, type ArgumentValue } from './initialize.ts';
import type { TaskLibrary } from './library.ts';
import { loadTaskLibrary } from './loadTaskLibrary.ts';
import { simulateAll, type SimulationOptions } from './simulate.ts';

export function kbOf(files: {
  concepts?: string;
  instances?: string;
  locations?: string;
  robots?: string;
}): KnowledgeBase {
  const sources: Record<string, { path: string; text: string }> = {};
  for (const [k, text] of Object.entries(files)) sources[k] = { path: `${k}.yaml`, text };
  const r = loadKnowledgeBase(sources);
  if (!r.ok) throw new Error(r.issues.map(formatIssue).join('\n'));
  return r.value;
}

export function libraryOf(kb: KnowledgeBase, tasks: Record<string, string>, allowIssues = false): TaskLibrary {
  const { library, issues } = loadTaskLibrary(
    Object.entries(tasks).map(([id, text]) => ({ path: `tasks/${id}.yaml`, text })),
    kb,
  );
  const errors = issues.filter((i) => i.severity !== 'warning');
  if (errors.length && !allowIssues) throw new Error(errors.map(formatIssue).join('\n'));
  return library;
}

/** Sorted, readable task requirements of every variant: compare against the thesis's sets. */
export function requirementsOf(
  kb: KnowledgeBase,
  library: TaskLibrary,
  task: string,
  args: Record<string, ArgumentValue>,
  options?: SimulationOptions,
): string[][] {
  const init = initializeTask(library, kb, { task, args });
  if (!init.ok) throw new Error(JSON.stringify(init.issues));
  const { variants, problems } = simulateAll(library, kb, init.value, options);
  if (problems.length) throw new Error(problems.map((p) => `${p.node}: ${p.message}`).join('\n'));
  return variants.map((v) => canonical(v.requirement));
}

/** A robot requirement as text with capabilities and locations sorted (they are sets). */
export function canonical(tr: TaskRequirement): string[] {
  return tr.map((rr) =>
    formatRobotRequirement(
      [...rr]
        .sort((a, b) => a.capability.localeCompare(b.capability))
        .map((sr) => ({ ...sr, locations: new Set([...sr.locations].sort()) })),
    ),
  );
}
