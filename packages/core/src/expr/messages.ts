/**
 * The catalogue of every issue the expression language reports. Codes are stable (validation,
 * the editor and translations key on them); messages are English and always name the offending
 * thing so a planner can act without reading the source.
 */

/** An expected failure in an expression; never thrown. */
export interface ExprIssue {
  readonly code: IssueCode;
  readonly message: string;
  /** 1-based position in the expression (or in the surrounding text when a column offset was given). */
  readonly column: number;
  /** How many characters the issue covers, starting at `column`. */
  readonly length?: number;
}

type NoParams = Readonly<Record<never, never>>;

const MESSAGES = {
  // Limits
  too_long: (p: { length: number; max: number }) =>
    `Expression is too long (${p.length} characters; at most ${p.max} are allowed)`,
  too_deep: (p: { max: number }) => `Expression is nested too deeply (at most ${p.max} levels are allowed)`,

  // Lexing
  unexpected_character: (p: { char: string; hint?: string }) =>
    `Unexpected character ${p.char}${p.hint === undefined ? '' : `; ${p.hint}`}`,
  unterminated_string: (_: NoParams) => 'String is missing its closing quote',
  invalid_escape: (p: { escape: string }) => `Unknown escape sequence '${p.escape}' (allowed are \\n \\t \\\\ \\' \\")`,
  number_out_of_range: (p: { what: string }) => `${p.what} is too large to be represented as a number`,

  // Parsing
  empty_expression: (_: NoParams) => 'Expression is empty',
  unexpected_token: (p: { found: string; expected: string }) => `Unexpected ${p.found}; expected ${p.expected}`,
  unexpected_end: (p: { expected: string }) => `Expression ends too early; expected ${p.expected}`,
  expected_concept: (p: { found: string }) =>
    `Expected a concept name after 'is', found ${p.found}` +
    (p.found === "'null'" ? "; to test for null write '== null'" : ''),
  expected_property: (p: { found: string }) =>
    `Expected a property name, found ${p.found}; write x.name or x["name with spaces"]`,
  chained_comparison: (p: { operator: string }) =>
    `Comparisons cannot be chained; put parentheses around the comparison before '${p.operator}'`,

  // Evaluation and static checks
  unknown_variable: (p: { name: string }) => `Unknown variable '${p.name}'`,
  unknown_property: (p: { property: string; instance: string }) => `'${p.instance}' has no property '${p.property}'`,
  unknown_function: (p: { name: string }) => `Unknown function '${p.name}'`,
  unknown_concept: (p: { concept: string }) => `Unknown concept '${p.concept}'`,
  not_an_instance: (p: { operation: string; got: string }) =>
    `${p.operation} needs an instance or a location, but got ${p.got}`,
  type_mismatch: (p: { subject: string; expected: string; got: string }) =>
    `${p.subject} expects ${p.expected}, but got ${p.got}`,
  division_by_zero: (p: { operator: string }) => `Division by zero in '${p.operator}'`,
  function_failed: (p: { name: string; reason: string }) => `Function '${p.name}' failed: ${p.reason}`,
  invalid_value: (p: { source: string }) => `${p.source} produced something that is not an expression value`,

  // Templates
  unclosed_placeholder: (_: NoParams) => "Placeholder '{' is never closed by '}'; write '{{' for a literal brace",
  unmatched_brace: (_: NoParams) => "Unmatched '}'; write '}}' for a literal brace",
  empty_placeholder: (_: NoParams) => "Placeholder '{}' is empty; write '{{}}' for literal braces",
} satisfies Record<string, (params: never) => string>;

type Catalogue = typeof MESSAGES;

/** Every issue code the expression language can report. */
export type IssueCode = keyof Catalogue;

/** The parameters the message of `C` is built from. */
export type IssueParams<C extends IssueCode> = Parameters<Catalogue[C]>[0];

/** All issue codes, e.g. for documentation or translation tables. */
export const ISSUE_CODES: readonly IssueCode[] = Object.freeze(Object.keys(MESSAGES) as IssueCode[]);

/** The English message for an issue code. */
export function issueMessage<C extends IssueCode>(code: C, params: IssueParams<C>): string {
  const render = MESSAGES[code] as (p: IssueParams<C>) => string;
  return render(params);
}

/** Builds an issue from the catalogue. */
export function makeIssue<C extends IssueCode>(
  code: C,
  params: IssueParams<C>,
  column: number,
  length: number,
): ExprIssue {
  return { code, message: issueMessage(code, params), column, length: Math.max(length, 0) };
}

/**
 * Internal control flow: lets the recursive parser and evaluator stop at the first issue without
 * threading results through every frame. Always caught at the module boundary, never escapes.
 */
export class ExprAbort {
  readonly issue: ExprIssue;
  constructor(issue: ExprIssue) {
    this.issue = issue;
  }
}

/** Quotes user text for a message, shortening it so one huge literal cannot flood a report. */
export function quote(text: string, max = 40): string {
  const short = text.length > max ? `${text.slice(0, max - 1)}…` : text;
  return `'${short}'`;
}
