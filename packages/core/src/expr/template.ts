/**
 * String templates such as `"The {object} is at {object.location}"`, used for messages the
 * robot speaks or shows. `{{` and `}}` are literal braces; everything between a single `{` and
 * the next `}` outside a string literal is an expression.
 */
import { evaluate, isRef, type EvaluateOptions, type ExprEnv, type Value } from './evaluate.ts';
import { MAX_EXPRESSION_LENGTH } from './lexer.ts';
import { makeIssue, type ExprIssue } from './messages.ts';
import { parse, printExpression, type Expr, type ParseOptions } from './parser.ts';

/** Literal text (braces already unescaped). */
export interface TextSegment {
  readonly kind: 'text';
  readonly text: string;
}

/** A `{…}` placeholder; `column`/`length` cover the braces, in the template's coordinates. */
export interface ExpressionSegment {
  readonly kind: 'expression';
  readonly expr: Expr;
  /** The expression's source text between the braces. */
  readonly source: string;
  readonly column: number;
  readonly length: number;
}

/** One piece of a template. */
export type TemplateSegment = TextSegment | ExpressionSegment;

/** A parsed template. */
export interface Template {
  readonly segments: readonly TemplateSegment[];
}

/** The template, or every syntax issue found in it (columns are positions in the template). */
export type TemplateParseResult =
  | { readonly ok: true; readonly template: Template }
  | { readonly ok: false; readonly issues: readonly ExprIssue[] };

/** The rendered text, or every runtime issue of its placeholders. */
export type RenderResult =
  | { readonly ok: true; readonly text: string }
  | { readonly ok: false; readonly issues: readonly ExprIssue[] };

/** Turns a value into template text. */
export type ValueFormatter = (value: Value) => string;

/** Index of the `}` closing the placeholder whose body starts at `from`, skipping string literals; -1 if none. */
function closingBrace(text: string, from: number): number {
  let quoteChar: string | undefined;
  for (let i = from; i < text.length; i++) {
    const ch = text[i];
    if (quoteChar !== undefined) {
      if (ch === '\\') i++;
      else if (ch === quoteChar) quoteChar = undefined;
    } else if (ch === '"' || ch === "'") {
      quoteChar = ch;
    } else if (ch === '}') {
      return i;
    }
  }
  return -1;
}

/** Splits a template into text and parsed expressions; reports all placeholder issues at once. */
export function parseTemplate(text: string, options: ParseOptions = {}): TemplateParseResult {
  const offset = options.columnOffset ?? 0;
  const maxLength = options.maxLength ?? MAX_EXPRESSION_LENGTH;
  if (text.length > maxLength) {
    return {
      ok: false,
      issues: [makeIssue('too_long', { length: text.length, max: maxLength }, offset + 1, text.length)],
    };
  }
  const segments: TemplateSegment[] = [];
  const issues: ExprIssue[] = [];
  let buffer = '';
  let i = 0;
  while (i < text.length) {
    const ch = text[i]!;
    if (ch === '}') {
      if (text[i + 1] === '}') {
        buffer += '}';
        i += 2;
      } else {
        issues.push(makeIssue('unmatched_brace', {}, offset + i + 1, 1));
        i++;
      }
      continue;
    }
    if (ch !== '{') {
      buffer += ch;
      i++;
      continue;
    }
    if (text[i + 1] === '{') {
      buffer += '{';
      i += 2;
      continue;
    }
    const close = closingBrace(text, i + 1);
    if (close < 0) {
      issues.push(makeIssue('unclosed_placeholder', {}, offset + i + 1, text.length - i));
      break;
    }
    const source = text.slice(i + 1, close);
    const column = offset + i + 1;
    const length = close - i + 1;
    i = close + 1;
    if (source.trim() === '') {
      issues.push(makeIssue('empty_placeholder', {}, column, length));
      continue;
    }
    // The body starts one character after the `{` at `column`.
    const parsed = parse(source, { ...options, columnOffset: column });
    if (!parsed.ok) {
      issues.push(...parsed.issues);
      continue;
    }
    if (buffer !== '') segments.push({ kind: 'text', text: buffer });
    buffer = '';
    segments.push({ kind: 'expression', expr: parsed.ast, source, column, length });
  }
  if (buffer !== '') segments.push({ kind: 'text', text: buffer });
  return issues.length > 0 ? { ok: false, issues } : { ok: true, template: { segments } };
}

// Fifteen significant digits hide binary noise (0.1 + 0.2 renders as 0.3) yet keep real precision.
function formatNumber(n: number): string {
  return String(Number(n.toPrecision(15)));
}

/** Default formatting: refs as their id, lists joined by ", ", numbers without trailing zeros. */
export function formatValue(value: Value): string {
  if (value === null) return 'null';
  if (typeof value === 'boolean') return value ? 'true' : 'false';
  if (typeof value === 'number') return formatNumber(value);
  if (typeof value === 'string') return value;
  if (isRef(value)) return value.id;
  return (value as readonly Value[]).map(formatValue).join(', ');
}

/** Evaluates every placeholder and joins the pieces; reports the issues of all placeholders. */
export function renderTemplate(
  template: Template,
  env: ExprEnv,
  format: ValueFormatter = formatValue,
  options: EvaluateOptions = {},
): RenderResult {
  const parts: string[] = [];
  const issues: ExprIssue[] = [];
  for (const segment of template.segments) {
    if (segment.kind === 'text') {
      parts.push(segment.text);
      continue;
    }
    const result = evaluate(segment.expr, env, options);
    if (result.ok) parts.push(format(result.value));
    else issues.push(...result.issues);
  }
  return issues.length > 0 ? { ok: false, issues } : { ok: true, text: parts.join('') };
}

/** Template source for a parsed template: braces in text escaped, expressions printed canonically. */
export function printTemplate(template: Template): string {
  return template.segments
    .map((s) => (s.kind === 'text' ? s.text.replace(/[{}]/g, (b) => b + b) : `{${printExpression(s.expr)}}`))
    .join('');
}
