import type { CoreIssue } from '../issues.ts';
import type { KnowledgeBase } from '../kb/knowledgeBase.ts';
import type { SourceFile } from '../model/yamlSource.ts';
import { TaskLibrary } from './library.ts';
import { loadTaskFile, type LoadedTask } from './taskFile.ts';
import { validateLibrary } from './validate.ts';

/**
 * Loads every task file and validates the whole library against the KB: every problem of every
 * file at once. `errors` empty means the library can be used; warnings do not block.
 */
export function loadTaskLibrary(
  files: readonly SourceFile[],
  kb: KnowledgeBase,
): { library: TaskLibrary; issues: CoreIssue[] } {
  const issues: CoreIssue[] = [];
  const loaded: LoadedTask[] = [];
  const seen = new Map<string, string>();
  const unreadable: string[] = [];
  for (const file of files) {
    const r = loadTaskFile(file);
    if (!r.ok) {
      issues.push(...r.issues);
      unreadable.push(file.path.replace(/^.*[\\/]/, '').replace(/\.ya?ml$/, ''));
      continue;
    }
    const prior = seen.get(r.value.task.id);
    if (prior) {
      issues.push({
        code: 'duplicate_task',
        file: file.path,
        line: 1,
        message: `task id '${r.value.task.id}' is already used by ${prior}`,
        severity: 'error',
      });
      continue;
    }
    const expected = file.path.replace(/^.*[\\/]/, '').replace(/\.ya?ml$/, '');
    if (expected !== r.value.task.id) {
      issues.push({
        code: 'task_id_mismatch',
        file: file.path,
        line: 1,
        message: `task id '${r.value.task.id}' differs from its file name '${expected}'`,
        severity: 'error',
      });
    }
    seen.set(r.value.task.id, file.path);
    loaded.push(r.value);
  }
  const library = new TaskLibrary(loaded, unreadable);
  issues.push(...validateLibrary(library, kb));
  return { library, issues };
}
