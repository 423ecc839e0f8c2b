import type { z } from 'zod';
import type { CoreIssue } from '../issues.ts';
import type { ParsedYaml } from './yamlSource.ts';

/** Validates data against a schema; issues carry the data path, the caller adds file and line. */
export function checkShape<T>(schema: z.ZodType<T>, data: unknown): { ok: true; value: T } | { ok: false; problems: { path: (string | number)[]; message: string }[] } {
  const r = schema.safeParse(data, { reportInput: true });
  if (r.success) return { ok: true, value: r.data };
  return {
    ok: false,
    problems: r.error.issues.flatMap((i) => {
      const path = i.path.filter((p): p is string | number => typeof p !== 'symbol');
      // Point at the offending key itself, so the reported line is the key's line.
      if (i.code === 'unrecognized_keys') return i.keys.map((k) => ({ path: [...path, k], message: `unknown key '${k}'` }));
      return [{ path, message: describeZodIssue(i) }];
    }),
  };
}

function describeZodIssue(i: z.core.$ZodIssue): string {
  if (i.code === 'unrecognized_keys') return `unknown key${i.keys.length > 1 ? 's' : ''} ${i.keys.map((k) => `'${k}'`).join(', ')}`;
  if (i.code === 'invalid_type') return `expected ${i.expected}${'input' in i ? `, got ${describeValue(i.input)}` : ''}`;
  return i.message;
}

function describeValue(v: unknown): string {
  if (v === undefined) return 'nothing';
  if (v === null) return 'null';
  if (Array.isArray(v)) return 'a list';
  if (typeof v === 'object') return 'a mapping';
  return `${typeof v} ${JSON.stringify(v)}`;
}

/** Shape problems as issues with file and line; `prefix` may name the thing (a node) per path. */
export function shapeIssues(file: string, parsed: ParsedYaml, problems: readonly { path: (string | number)[]; message: string }[], prefix: (path: readonly (string | number)[]) => string = () => ''): CoreIssue[] {
  return problems.map((p) => {
    const line = parsed.lineOf(p.path);
    return { code: 'invalid_shape', message: `${prefix(p.path)}${p.message}`, file, ...(line !== undefined ? { line } : {}), path: p.path, severity: 'error' as const };
  });
}
