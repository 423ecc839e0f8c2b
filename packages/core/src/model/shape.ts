import type { z } from 'zod';
import type { CoreIssue } from '../issues.ts';
import type { ParsedYaml } from './yamlSource.ts';

/** Validates data against a schema; issues carry the data path, the caller adds file and line. */
export function checkShape<T>(
  schema: z.ZodType<T>,
  data: unknown,
): { ok: true; value: T } | { ok: false; problems: { path: (string | number)[]; message: string }[] } {
  const r = schema.safeParse(data, { reportInput: true });
  if (r.success) return { ok: true, value: r.data };
  return {
    ok: false,
    problems: r.error.issues.flatMap((i) => {
      const path = i.path.filter((p): p is string | number => typeof p !== 'symbol');
      // Point at the offending key itself, so the reported line is the key's line.
      if (i.code === 'unrecognized_keys')
        return i.keys.map((k) => ({ path: [...path, k], message: `unknown key '${k}'` }));
      return [{ path, message: describeZodIssue(i, path) }];
    }),
  };
}

function describeZodIssue(i: z.core.$ZodIssue, path: readonly (string | number)[]): string {
  if (i.code === 'unrecognized_keys')
    return `unknown key${i.keys.length > 1 ? 's' : ''} ${i.keys.map((k) => `'${k}'`).join(', ')}`;
  // A schema's own message (a robot node's skill names the skills) says more than the generic one.
  if (i.code === 'invalid_type' && !i.message.startsWith('Invalid input')) return i.message;
  if (i.code === 'invalid_type' && i.expected === 'string' && 'input' in i) {
    const hint = quoteHint(i.input, path);
    if (hint) return `expected text, got ${describeValue(i.input)}${hint}`;
  }
  if (i.code === 'invalid_type')
    return `expected ${i.expected}${'input' in i ? `, got ${describeValue(i.input)}` : ''}`;
  return i.message;
}

/**
 * YAML reads unquoted `true`, `false`, numbers and `null` as such, not as text (a skill called
 * `true`, a location called `1`): the fix is quotes.
 */
export function quoteHint(input: unknown, path: readonly (string | number)[]): string {
  if (typeof input !== 'boolean' && typeof input !== 'number' && input !== null) return '';
  const key = path[path.length - 1];
  const text = JSON.stringify(String(input));
  return ` (YAML reads an unquoted ${String(input)} as a ${input === null ? 'null' : typeof input === 'boolean' ? 'boolean' : 'number'}; write ${typeof key === 'string' ? `${key}: ${text}` : text} for the text)`;
}

function describeValue(v: unknown): string {
  if (v === undefined) return 'nothing';
  if (v === null) return 'null';
  if (Array.isArray(v)) return 'a list';
  if (typeof v === 'object') return 'a mapping';
  if (typeof v === 'boolean') return `the YAML boolean ${v}`;
  return `${typeof v} ${JSON.stringify(v)}`;
}

/** Shape problems as issues with file and line; `prefix` may name the thing (a node) per path. */
export function shapeIssues(
  file: string,
  parsed: ParsedYaml,
  problems: readonly { path: (string | number)[]; message: string }[],
  prefix: (path: readonly (string | number)[]) => string = () => '',
): CoreIssue[] {
  return problems.map((p) => {
    const line = parsed.lineOf(p.path);
    return {
      code: 'invalid_shape',
      message: `${prefix(p.path)}${p.message}`,
      file,
      ...(line !== undefined ? { line } : {}),
      path: p.path,
      severity: 'error' as const,
    };
  });
}
