/**
 * Display names a run's views use beyond the KB's instances and locations: an argument value (an
 * enum value in the scenario's words), a task parameter by its label, and the task itself by the
 * vocabulary's phrase for it with the run's arguments ("Uhr 0815 prüfen"), so that nothing a
 * planner reads about a run is an id where the model names the thing.
 */
import {
  entryOf,
  spokenLabelOf,
  spokenValue,
  taskPhrases,
  type KnowledgeBase,
  type TaskDefinition,
} from '@skillflow/core';
import { nameOf } from '../kb/kbModel.ts';
import type { Lang } from '../i18n/messages.ts';

/** A value as people say it: an instance's, robot's or location's display name, an enum value's word, else itself. */
export function valueName(kb: KnowledgeBase | null, value: string, lang: Lang): string {
  if (!kb) return value;
  if (kb.getInstance(value) || kb.getLocation(value)) return nameOf(kb, value, lang);
  return spokenValue(kb.vocabulary, value, lang);
}

/** A parameter of a task by its label (the task's own, else its name) in the scenario's words for `lang`. */
export function parameterName(
  kb: KnowledgeBase | null,
  task: TaskDefinition | null | undefined,
  name: string,
  lang: Lang,
): string {
  const p = task ? entryOf(task)?.parameters.find((x) => x.name === name) : undefined;
  const label = p?.label ?? name;
  return (kb ? spokenLabelOf(kb.vocabulary, label, lang) : undefined) ?? label;
}

/**
 * The task as the vocabulary says what it does (`will`), the first phrase whose placeholders the
 * arguments all fill; without one, the id in words (`inspect_object` → "inspect object").
 */
export function taskName(
  kb: KnowledgeBase | null,
  task: string,
  args: Readonly<Record<string, unknown>>,
  lang: Lang,
): string {
  const phrases = kb ? taskPhrases(kb.vocabulary, task, 'will', lang) : [];
  const filled = phrases.find((p) => [...p.matchAll(/\{(\w+)\}/g)].every((m) => args[m[1]!] !== undefined));
  if (filled === undefined) return task.replaceAll('_', ' ');
  return filled.replace(/\{(\w+)\}/g, (_, k: string) => {
    const v = args[k];
    return typeof v === 'string' ? valueName(kb, v, lang) : String(v);
  });
}
