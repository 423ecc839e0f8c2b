import { capability, taskId } from '../ids.ts';
import type { CoreIssue } from '../issues.ts';
import { checkShape, shapeIssues } from '../model/shape.ts';
import { dumpYaml, parseYaml, type ParsedYaml, type SourceFile } from '../model/yamlSource.ts';
import { nodeId, type ComputationStep, type Parameter, type TaskDefinition, type TaskNode } from './model.ts';
import { taskFileSchema, type TaskFileNode } from './schema.ts';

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
  const shape = checkShape(taskFileSchema, parsed.parsed.data ?? {});
  if (!shape.ok) {
    return {
      ok: false,
      issues: shapeIssues(file.path, parsed.parsed, shape.problems, (path) => (path[0] === 'nodes' && typeof path[1] === 'string' ? `node '${path[1]}': ` : '')),
    };
  }
  const data = shape.value;
  const task: TaskDefinition = {
    id: taskId(data.id),
    ...(data.description !== undefined ? { description: data.description } : {}),
    nodes: Object.entries(data.nodes).map(([id, n]) => fromFile(id, n)),
  };
  return { ok: true, value: { task, file: file.path, lineOf: locator(parsed.parsed) } };
}

function locator(parsed: ParsedYaml) {
  return (node: string, ...field: (string | number)[]) => parsed.lineOf(['nodes', node, ...field]);
}

function fromFile(id: string, n: TaskFileNode): TaskNode {
  const base = {
    id: nodeId(id),
    ...(n.label !== undefined ? { label: n.label } : {}),
    ...(n.description !== undefined ? { description: n.description } : {}),
    ...(n.position !== undefined ? { position: n.position } : {}),
  };
  switch (n.type) {
    case 'entry':
      return {
        ...base,
        type: 'entry',
        callable: n.callable ?? false,
        parameters: Object.entries(n.parameters ?? {}).map(
          ([name, p]): Parameter => ({
            name,
            label: p.label ?? name,
            type: p.type,
            concepts: p.concepts ?? [],
            ...(p.values ? { values: p.values } : {}),
            ...(p.optional ? { optional: true } : {}),
          }),
        ),
        sentences: n.sentences ?? {},
        next: nodeId(n.next),
      };
    case 'end':
      return { ...base, type: 'end' };
    case 'robot':
      return {
        ...base,
        type: 'robot',
        skill: capability(n.skill),
        location: n.location,
        inputs: n.inputs ?? {},
        on: { success: nodeId(n.next), ...Object.fromEntries(Object.entries(n.on ?? {}).map(([k, v]) => [k, nodeId(v)])) },
        ...(n.retry !== undefined ? { retry: n.retry } : {}),
        ...(n.timeout !== undefined ? { timeout: n.timeout } : {}),
      };
    case 'turnover':
      return { ...base, type: 'turnover', next: nodeId(n.next) };
    case 'interaction':
      return { ...base, type: 'interaction', say: n.say, next: nodeId(n.next) };
    case 'computation':
      return {
        ...base,
        type: 'computation',
        steps: n.steps.map((s): ComputationStep => {
          if ('set' in s) return { op: 'set', variable: s.set, value: s.value };
          if ('increment' in s) return { op: 'increment', variable: s.increment, by: s.by ?? '1' };
          if ('find' in s) return { op: 'find', variable: s.find, concepts: s.concepts, where: s.where ?? {}, ...(s.nearest_to ? { nearestTo: s.nearest_to } : {}) };
          return { op: 'write', property: s.write, instance: s.of, value: s.value };
        }),
        next: nodeId(n.next),
        ...(n.not_found ? { notFound: nodeId(n.not_found) } : {}),
      };
    case 'if':
      return { ...base, type: 'if', condition: n.condition, then: nodeId(n.then), else: nodeId(n.else) };
    case 'selector':
    case 'parallel':
      return { ...base, type: n.type, branches: n.branches.map(nodeId), next: nodeId(n.next) };
    case 'call':
      return {
        ...base,
        type: 'call',
        task: taskId(n.task),
        args: n.args ?? {},
        next: nodeId(n.next),
        ...(n.on_error ? { onError: nodeId(n.on_error) } : {}),
      };
    case 'exception':
      return { ...base, type: 'exception', message: n.message };
    case 'log':
      return { ...base, type: 'log', message: n.message, level: n.level ?? 'info', next: nodeId(n.next) };
  }
}

/**
 * The canonical text of a task: fixed key order, defaults left out. `saveTaskFile(load(text))`
 * equals `text` for every file in canonical form, so saving from the editor never churns diffs.
 */
export function saveTaskFile(task: TaskDefinition): string {
  const nodes: Record<string, unknown> = {};
  for (const n of task.nodes) nodes[n.id] = toFile(n);
  return TASK_FILE_HEADER + dumpYaml({ id: task.id, ...(task.description !== undefined ? { description: task.description } : {}), nodes });
}

/** Lets editors with the YAML language server validate task files as they are typed. */
export const TASK_FILE_HEADER = '# yaml-language-server: $schema=../../schema/task.schema.json\n';

function toFile(n: TaskNode): Record<string, unknown> {
  const head: Record<string, unknown> = { type: n.type };
  if (n.label !== undefined) head['label'] = n.label;
  if (n.description !== undefined) head['description'] = n.description;
  const tail: Record<string, unknown> = {};
  if (n.position !== undefined) tail['position'] = { x: n.position.x, y: n.position.y };
  switch (n.type) {
    case 'entry': {
      const body: Record<string, unknown> = {};
      if (n.callable) body['callable'] = true;
      if (n.parameters.length) {
        body['parameters'] = Object.fromEntries(
          n.parameters.map((p) => [
            p.name,
            {
              ...(p.label !== p.name ? { label: p.label } : {}),
              type: p.type,
              ...(p.concepts.length ? { concepts: [...p.concepts] } : {}),
              ...(p.values ? { values: [...p.values] } : {}),
              ...(p.optional ? { optional: true } : {}),
            },
          ]),
        );
      }
      if (Object.keys(n.sentences).length) body['sentences'] = Object.fromEntries(Object.entries(n.sentences).map(([l, s]) => [l, [...s]]));
      return { ...head, ...body, next: n.next, ...tail };
    }
    case 'end':
    case 'exception':
      return { ...head, ...(n.type === 'exception' ? { message: n.message } : {}), ...tail };
    case 'robot': {
      const { success, ...others } = n.on;
      return {
        ...head,
        skill: n.skill,
        location: n.location,
        ...(Object.keys(n.inputs).length ? { inputs: { ...n.inputs } } : {}),
        next: success,
        ...(Object.keys(others).length ? { on: { ...others } } : {}),
        ...(n.retry !== undefined ? { retry: n.retry } : {}),
        ...(n.timeout !== undefined ? { timeout: n.timeout } : {}),
        ...tail,
      };
    }
    case 'turnover':
      return { ...head, next: n.next, ...tail };
    case 'interaction':
      return { ...head, say: n.say, next: n.next, ...tail };
    case 'log':
      return { ...head, message: n.message, ...(n.level !== 'info' ? { level: n.level } : {}), next: n.next, ...tail };
    case 'computation':
      return {
        ...head,
        steps: n.steps.map((s) => {
          switch (s.op) {
            case 'set':
              return { set: s.variable, value: s.value };
            case 'increment':
              return { increment: s.variable, ...(s.by !== '1' ? { by: s.by } : {}) };
            case 'find':
              return { find: s.variable, concepts: [...s.concepts], ...(Object.keys(s.where).length ? { where: { ...s.where } } : {}), ...(s.nearestTo ? { nearest_to: s.nearestTo } : {}) };
            case 'write':
              return { write: s.property, of: s.instance, value: s.value };
          }
        }),
        next: n.next,
        ...(n.notFound ? { not_found: n.notFound } : {}),
        ...tail,
      };
    case 'if':
      return { ...head, condition: n.condition, then: n.then, else: n.else, ...tail };
    case 'selector':
    case 'parallel':
      return { ...head, branches: [...n.branches], next: n.next, ...tail };
    case 'call':
      return { ...head, task: n.task, ...(Object.keys(n.args).length ? { args: { ...n.args } } : {}), next: n.next, ...(n.onError ? { on_error: n.onError } : {}), ...tail };
  }
}
