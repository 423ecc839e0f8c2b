/**
 * Expected failures are data: every loader, validator and algorithm of core returns issues with a
 * snake_case `code`, a `message` a person can act on, and where it happened (file, line, path,
 * node id). Bugs throw; bad input never does.
 */
export interface CoreIssue {
  readonly code: string;
  readonly message: string;
  /** Model file the issue is about, relative to the scenario folder (e.g. `concepts.yaml`). */
  readonly file?: string;
  /** 1-based line in `file`. */
  readonly line?: number;
  /** Path inside the file's data (e.g. `['Wood_screw', 'parents', 0]`). */
  readonly path?: readonly (string | number)[];
  readonly severity?: 'error' | 'warning';
}

export type Result<T, E = CoreIssue[]> =
  | { readonly ok: true; readonly value: T }
  | { readonly ok: false; readonly issues: E };

export function ok<T>(value: T): { readonly ok: true; readonly value: T } {
  return { ok: true, value };
}

export function fail<E = CoreIssue[]>(issues: E): { readonly ok: false; readonly issues: E } {
  return { ok: false, issues };
}

/** `file:line: message` — the one place issues are turned into text for terminals and logs. */
export function formatIssue(issue: CoreIssue): string {
  const where = issue.file ? `${issue.file}${issue.line ? `:${issue.line}` : ''}: ` : '';
  const path = issue.path?.length ? `${issue.path.join('.')}: ` : '';
  return `${where}${path}${issue.message} [${issue.code}]`;
}

export function exhaustiveSwitchError(value: never, what = 'value'): never {
  throw new Error(`Unexpected ${what}: ${JSON.stringify(value)}`);
}
