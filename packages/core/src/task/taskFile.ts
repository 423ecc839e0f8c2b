import { taskId } from '../ids.ts';
import type { CoreIssue, Result } from '../issues.ts';
import { checkShape } from '../model/shape.ts';
import { dumpYaml, parseYaml, type ParsedYaml, type SourceFile } from '../model/yamlSource.ts';
import { suggest } from '../model/loadKnowledgeBase.ts';
import { kindOf, kindOfType, NODE_TYPES } from './kinds/index.ts';
import type { NodeBaseFields } from './kinds/types.ts';
import { nodeId, type TaskDefinition, type TaskNode } from './model.ts';
import { taskFileSchema, type TaskFile, type TaskFileNode } from './schema.ts';
import type { TaskIssue } from './taskIssue.ts';

/** A task read from its file, with a way back from nodes to lines for later messages. */
export interface LoadedTask {
  readonly task: TaskDefinition;
  readonly file: string;
  /** 1-based line of a node (or of one of its fields). */
  lineOf(node: string, ...field: (string | number)[]): number | undefined;
}

/** Parses one task file. Issues name the file, line and node. Never throws. */
export function loadTaskFile(file: SourceFile): { ok: true; value: LoadedTask } | { ok: false; issues: CoreIssue[] } {
  const parsed = parseYaml(file);
  if (!parsed.ok) return { ok: false, issues: [parsed.issue] };
  const r = taskFromFileData(parsed.parsed.data ?? {});
  if (!r.ok) {
    return {
      ok: false,
      issues: r.issues.map((i) => {
        const line = i.path ? parsed.parsed.lineOf(i.path) : undefined;
        return {
          code: i.code,
          message: i.message,
          file: file.path,
          ...(line !== undefined ? { line } : {}),
          ...(i.path ? { path: i.path } : {}),
          ...(i.severity ? { severity: i.severity } : {}),
          ...(i.node !== undefined ? { node: i.node } : {}),
        };
      }),
    };
  }
  return { ok: true, value: { task: r.value, file: file.path, lineOf: locator(parsed.parsed) } };
}

function locator(parsed: ParsedYaml) {
  return (node: string, ...field: (string | number)[]) => parsed.lineOf(['nodes', node, ...field]);
}

/**
 * A task from its file data (parsed YAML, or JSON from the editor), checked against the task
 * schema. Issues carry the path into the data and the node id; never throws.
 */
export function taskFromFileData(data: unknown): Result<TaskDefinition, TaskIssue[]> {
  const shape = checkShape(taskFileSchema, data);
  if (!shape.ok) {
    return {
      ok: false,
      issues: shape.problems.map((p): TaskIssue => {
        const node = p.path[0] === 'nodes' && typeof p.path[1] === 'string' ? p.path[1] : undefined;
        const message =
          node !== undefined && p.path.length === 3 && p.path[2] === 'type' ? unknownType(data, node) : p.message;
        return {
          code: 'invalid_shape',
          message: `${node !== undefined ? `node '${node}': ` : ''}${message}`,
          path: p.path,
          severity: 'error',
          ...(node !== undefined ? { node } : {}),
        };
      }),
    };
  }
  const file = shape.value as TaskFile;
  return {
    ok: true,
    value: {
      id: taskId(file.id),
      ...(file.description !== undefined ? { description: file.description } : {}),
      nodes: Object.entries(file.nodes).map(([id, n]) => nodeFromFile(id, n)),
    },
  };
}

/** What a planner reads for a node `type` that is no node kind. */
function unknownType(data: unknown, node: string): string {
  const type = (data as { nodes: Record<string, { type?: unknown }> }).nodes[node]?.type;
  if (typeof type !== 'string') return `needs a type (one of ${NODE_TYPES.join(', ')})`;
  return `unknown node type '${type}'${suggest(type, NODE_TYPES)} (one of ${NODE_TYPES.join(', ')})`;
}

function nodeFromFile(id: string, n: TaskFileNode): TaskNode {
  const base: NodeBaseFields = {
    id: nodeId(id),
    ...(n.label !== undefined ? { label: n.label } : {}),
    ...(n.description !== undefined ? { description: n.description } : {}),
    ...(n.position !== undefined ? { position: n.position } : {}),
  };
  return kindOfType(n.type)!.fromFile(n as never, base);
}

/** A task's file data in canonical form: fixed key order, defaults left out (what `saveTaskFile` writes). */
export function taskToFileData(task: TaskDefinition): TaskFile {
  const nodes: Record<string, TaskFileNode> = {};
  for (const n of task.nodes) nodes[n.id] = nodeToFile(n);
  return { id: task.id, ...(task.description !== undefined ? { description: task.description } : {}), nodes };
}

/**
 * The canonical text of a task: fixed key order, defaults left out. `saveTaskFile(load(text))`
 * equals `text` for every file in canonical form, so saving from the editor never churns diffs.
 */
export function saveTaskFile(task: TaskDefinition): string {
  return TASK_FILE_HEADER + dumpYaml(taskToFileData(task));
}

/** Lets editors with the YAML language server validate task files as they are typed. */
export const TASK_FILE_HEADER = '# yaml-language-server: $schema=../../schema/task.schema.json\n';

function nodeToFile(n: TaskNode): TaskFileNode {
  const head: Record<string, unknown> = { type: n.type };
  if (n.label !== undefined) head['label'] = n.label;
  if (n.description !== undefined) head['description'] = n.description;
  const tail: Record<string, unknown> = {};
  if (n.position !== undefined) tail['position'] = { x: n.position.x, y: n.position.y };
  return { ...head, ...kindOf(n).toFile(n), ...tail } as TaskFileNode;
}
