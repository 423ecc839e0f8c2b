/**
 * What the editor takes from core's node-kind registry, in one place: palette entries, handles,
 * fields, defaults and the skill catalogue are all generated from it; the editor writes no
 * per-kind code of its own.
 */
import {
  kindOf,
  readNodeField,
  type FieldDescriptor,
  type LocalizedText,
  type NodeBlock,
  type TaskDefinition,
  type TaskNode,
} from '@skillflow/core';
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

/**
 * The field a node says to a person through (an interaction's `say`, an exception's `message`):
 * the kind's `spoken` says what the text is, the field is the template field holding it. Undefined
 * for a node that says nothing (a log's message is written down, not spoken).
 */
export function spokenField(node: TaskNode): FieldDescriptor | undefined {
  const kind = kindOf(node);
  if (!kind.spoken) return undefined;
  const text = kind.spoken(node);
  return kind.fields(node).find((f) => f.type === 'template' && readNodeField(node, f.path) === text);
}

/** A node's spoken text as the model writes it (its source, in the task file's language). */
export interface SpokenNode {
  readonly node: TaskNode;
  readonly text: string;
}

/** The nodes of a task that speak to a person, in the task's node order. */
export function spokenNodes(task: TaskDefinition): SpokenNode[] {
  return task.nodes.flatMap((node) => {
    const text = kindOf(node).spoken?.(node);
    return text === undefined ? [] : [{ node, text }];
  });
}
