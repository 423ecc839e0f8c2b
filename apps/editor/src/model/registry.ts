/**
 * What the editor takes from core's node-kind registry, in one place: palette entries, handles,
 * fields, defaults and the skill catalogue are all generated from it; the editor writes no
 * per-kind code of its own.
 */
import { kindOf, type LocalizedText, type NodeBlock, type TaskNode } from '@skillflow/core';
import type { Lang } from '../i18n/messages.ts';

export {
  NODE_KIND_LIST,
  NODE_CATEGORIES,
  kindOf,
  kindOfType,
  handlesOf,
  connectHandle,
  createNode,
  readNodeField,
  writeNodeField,
  skillCatalogue,
  skillInfo,
} from '@skillflow/core';
export type {
  NodeKind,
  NodeHandle,
  NodeCategory,
  FieldDescriptor,
  FieldSpec,
  LocalizedText,
  SkillInfo,
  SkillInput,
  TaskIssue,
} from '@skillflow/core';

/** The branch regions of a selector or parallel node; undefined for every other kind. */
export function blockOf(node: TaskNode): NodeBlock | undefined {
  const k = kindOf(node);
  return k.block ? k.block(node) : undefined;
}

/** A registry text in the UI language. */
export function say(text: LocalizedText, lang: Lang): string {
  return text[lang] ?? text.en;
}
