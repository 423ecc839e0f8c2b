import { instanceRef, locationRef, type Value } from '../expr/index.ts';
import type { KnowledgeBase } from '../kb/knowledgeBase.ts';
import { fail, ok, type Result } from '../issues.ts';
import type { TaskLibrary } from './library.ts';
import { entryOf } from './kinds/index.ts';
import type { Parameter, TaskDefinition } from './model.ts';
import type { ArgumentIssue } from './argumentIssue.ts';

/** An argument as the dialogue or an API client gives it: an instance/location id, a number or text. */
export type ArgumentValue = string | number;

export interface TaskCall {
  readonly task: string;
  readonly args: Readonly<Record<string, ArgumentValue>>;
}

/** A task ready to run: its definition (never modified) and the start variables, typed. */
export interface InitializedTask {
  readonly task: TaskDefinition;
  readonly variables: ReadonlyMap<string, Value>;
}

/**
 * Initialize (§6.2.1): checks each argument against its parameter's type and concept constraints
 * and turns it into a typed value. Every problem is reported, not just the first.
 */
export function initializeTask(
  library: TaskLibrary,
  kb: KnowledgeBase,
  call: TaskCall,
  options: { requireCallable?: boolean } = {},
): Result<InitializedTask, ArgumentIssue[]> {
  const task = library.get(call.task);
  if (!task) return fail([{ code: 'unknown_task', message: `there is no task '${call.task}'` }]);
  const entry = entryOf(task);
  if (!entry) return fail([{ code: 'unknown_task', message: `task '${call.task}' has no entry node` }]);
  if (options.requireCallable && !entry.callable)
    return fail([{ code: 'not_callable', message: `task '${call.task}' cannot be requested directly` }]);
  const r = bindArguments(entry.parameters, call.args, kb);
  return r.ok ? ok({ task, variables: r.value }) : r;
}

/** Checks and converts arguments for `parameters`; shared by initialize and by subtask calls. */
export function bindArguments(
  parameters: readonly Parameter[],
  args: Readonly<Record<string, ArgumentValue | Value>>,
  kb: KnowledgeBase,
): Result<Map<string, Value>, ArgumentIssue[]> {
  const issues: ArgumentIssue[] = [];
  const variables = new Map<string, Value>();
  for (const name of Object.keys(args)) {
    if (!parameters.some((p) => p.name === name))
      issues.push({
        code: 'unknown_argument',
        parameter: name,
        message: `there is no parameter '${name}'`,
        given: String(args[name]),
      });
  }
  for (const p of parameters) {
    const given = args[p.name];
    if (given === undefined || given === null) {
      if (!p.optional)
        issues.push({
          code: 'missing_argument',
          parameter: p.name,
          label: p.label,
          expected: describeParameter(p),
          message: `the ${p.label} is missing`,
        });
      continue;
    }
    const r = checkArgument(p, given, kb);
    if (r.ok) variables.set(p.name, r.value);
    else issues.push(r.issues);
  }
  return issues.length ? fail(issues) : ok(variables);
}

function checkArgument(p: Parameter, given: ArgumentValue | Value, kb: KnowledgeBase): Result<Value, ArgumentIssue> {
  const shown = typeof given === 'object' && given !== null && 'id' in given ? given.id : String(given);
  const base = { parameter: p.name, label: p.label, expected: describeParameter(p), given: shown };
  const id =
    typeof given === 'string'
      ? given
      : typeof given === 'object' && given !== null && 'id' in given
        ? given.id
        : undefined;
  switch (p.type) {
    case 'object': {
      if (id === undefined || !kb.getInstance(id) || kb.getLocation(id))
        return fail({ ...base, code: 'unknown_instance', message: `I do not know any ${p.label} called '${shown}'` });
      const missing = p.concepts.filter((c) => !kb.isA(id, c));
      if (missing.length) {
        return fail({
          ...base,
          code: 'constraint_violated',
          message: `'${kb.getInstance(id)!.name}' cannot be used as the ${p.label}: it is not ${missing.map((c) => `a ${c}`).join(' and not ')}`,
        });
      }
      return ok(instanceRef(id));
    }
    case 'location':
      if (id === undefined || !kb.getLocation(id))
        return fail({ ...base, code: 'unknown_instance', message: `I do not know a location called '${shown}'` });
      return ok(locationRef(id));
    case 'number': {
      const n =
        typeof given === 'number' ? given : typeof given === 'string' && given.trim() !== '' ? Number(given) : NaN;
      if (!Number.isFinite(n))
        return fail({ ...base, code: 'wrong_type', message: `the ${p.label} must be a number, not '${shown}'` });
      return ok(n);
    }
    case 'enum':
      if (typeof given !== 'string' || !p.values?.includes(given)) {
        return fail({
          ...base,
          code: 'not_allowed_value',
          message: `the ${p.label} must be one of ${p.values?.join(', ')}, not '${shown}'`,
        });
      }
      return ok(given);
    case 'string':
      if (typeof given !== 'string')
        return fail({ ...base, code: 'wrong_type', message: `the ${p.label} must be text` });
      return ok(given);
  }
}

export function describeParameter(p: Parameter): string {
  if (p.type === 'enum') return `one of ${p.values?.join(', ')}`;
  if (p.type === 'object') return p.concepts.length ? `an object that is ${p.concepts.join(' and ')}` : 'an object';
  return `a ${p.type}`;
}
