/**
 * Checks of the vocabulary's `tasks:` words against the task library (the dialogue speaks them):
 * every task and node named exists, `will`/`done` phrases use only the task's parameters, and a
 * node's text in another language uses only the placeholders of the node's own text (the dialogue
 * reads those values back out of what the executor says). Pure; the scenario loader reports them.
 */
import type { CoreIssue } from '../issues.ts';
import { parseTemplate } from '../expr/template.ts';
import type { Vocabulary } from '../kb/vocabulary.ts';
import { entryOf } from '../task/kinds/index.ts';
import type { TaskLibrary } from '../task/library.ts';
import { spokenTextOf } from '../task/kinds/index.ts';

const placeholders = (text: string): string[] => {
  const t = parseTemplate(text);
  return t.ok ? t.template.segments.flatMap((s) => (s.kind === 'expression' ? [s.source.trim()] : [])) : [];
};

export function taskWordIssues(
  vocabulary: Vocabulary,
  library: TaskLibrary,
  file?: string,
  lineOf?: (path: readonly (string | number)[]) => number | undefined,
): CoreIssue[] {
  const issues: CoreIssue[] = [];
  const at = (path: (string | number)[], code: string, message: string): void => {
    const line = lineOf?.(['tasks', ...path]);
    issues.push({
      code,
      message,
      path: ['tasks', ...path],
      // A warning, not an error: task words that no longer fit (a node renamed or removed in the
      // editor, a placeholder taken out of its text) are not spoken, the node's own text is, and
      // the server still starts. Saving such words in the KB page is refused (kbFiles.ts).
      severity: 'warning',
      ...(file !== undefined ? { file } : {}),
      ...(line !== undefined ? { line } : {}),
    });
  };
  for (const [taskId, words] of vocabulary.tasks) {
    const task = library.get(taskId);
    if (!task) {
      at([taskId], 'unknown_task', `there is no task '${taskId}'`);
      continue;
    }
    const params = new Set(entryOf(task)?.parameters.map((p) => p.name) ?? []);
    for (const which of ['will', 'done'] as const) {
      for (const [lang, phrases] of Object.entries(words[which])) {
        phrases.forEach((phrase, i) => {
          for (const name of [...phrase.matchAll(/\{([^}]*)\}/g)].map((m) => m[1]!.trim())) {
            if (!params.has(name))
              at(
                [taskId, which, lang, i],
                'unknown_parameter',
                `'{${name}}' is no parameter of '${taskId}' (${[...params].join(', ') || 'it has none'})`,
              );
          }
        });
      }
    }
    for (const [nodeId, perLang] of words.say) {
      const node = task.nodes.find((n) => n.id === nodeId);
      const own = node ? spokenTextOf(node) : undefined;
      if (own === undefined) {
        at([taskId, 'say', nodeId], 'unknown_node', `'${taskId}' has no interaction or exception node '${nodeId}'`);
        continue;
      }
      const known = new Set(placeholders(own));
      for (const [lang, text] of Object.entries(perLang)) {
        // A text that is no template at all (an unmatched brace) is never spoken: said here, not
        // silently dropped (its placeholders read as none).
        const parsed = parseTemplate(text);
        if (!parsed.ok) {
          const first = parsed.issues[0];
          at(
            [taskId, 'say', nodeId, lang],
            'invalid_template',
            `"${text}" is not a text with {placeholders}${first ? `: ${first.message} (column ${first.column})` : ''}`,
          );
          continue;
        }
        for (const p of placeholders(text)) {
          if (!known.has(p))
            at([taskId, 'say', nodeId, lang], 'unknown_placeholder', `'{${p}}' is not in the node's own text "${own}"`);
        }
      }
    }
  }
  return issues;
}
