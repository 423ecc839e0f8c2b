/**
 * Tokenizer for the expression language. Iterative and linear in the input, so hostile input
 * costs at most one pass; the length limit is enforced before any work is done.
 */
import { makeIssue, quote, type ExprIssue } from './messages.ts';

/** Longest expression source accepted, in UTF-16 code units. */
export const MAX_EXPRESSION_LENGTH = 10_000;

const KEYWORD_LIST = ['and', 'or', 'not', 'is', 'in', 'true', 'false', 'null'] as const;

/** Reserved words; they cannot be variable, function or (bare) concept names. */
export type Keyword = (typeof KEYWORD_LIST)[number];

// A Set, not an object, so that names like `constructor` never hit a prototype.
const KEYWORDS: ReadonlySet<string> = new Set(KEYWORD_LIST);

/** Whether `name` is a reserved word. */
export function isKeyword(name: string): name is Keyword {
  return KEYWORDS.has(name);
}

const IDENTIFIER = /^[A-Za-z_][A-Za-z0-9_]*$/;

/** Whether `name` is spelled like an identifier (keywords included). */
export function isIdentifierLike(name: string): boolean {
  return IDENTIFIER.test(name);
}

/** Operator and delimiter tokens. */
export type Punct =
  | '('
  | ')'
  | '['
  | ']'
  | ','
  | '.'
  | '=='
  | '!='
  | '<'
  | '<='
  | '>'
  | '>='
  | '+'
  | '-'
  | '*'
  | '/'
  | '%'
  | '!'
  | '&&'
  | '||';

interface TokenBase {
  /** 1-based, including any column offset. */
  readonly column: number;
  readonly length: number;
  /** The source text of the token. */
  readonly text: string;
}

/** One lexical token. */
export type Token =
  | (TokenBase & { readonly kind: 'number'; readonly value: number })
  | (TokenBase & { readonly kind: 'string'; readonly value: string })
  | (TokenBase & { readonly kind: 'identifier'; readonly name: string })
  | (TokenBase & { readonly kind: 'keyword'; readonly keyword: Keyword })
  | (TokenBase & { readonly kind: 'punct'; readonly punct: Punct })
  | (TokenBase & { readonly kind: 'eof' });

/** Options shared by the tokenizer and the parser. */
export interface LexOptions {
  /** Added to every column, for expressions embedded in a larger text (templates, YAML lines). */
  readonly columnOffset?: number;
  readonly maxLength?: number;
}

/** Tokens ending with an `eof` token, or the first lexical issue. */
export type LexResult =
  | { readonly ok: true; readonly tokens: readonly Token[] }
  | { readonly ok: false; readonly issues: readonly ExprIssue[] };

const TWO_CHAR: ReadonlySet<string> = new Set(['==', '!=', '<=', '>=', '&&', '||']);
const ONE_CHAR: ReadonlySet<string> = new Set(['(', ')', '[', ']', ',', '.', '<', '>', '+', '-', '*', '/', '%', '!']);
const ESCAPES: ReadonlyMap<string, string> = new Map([
  ['n', '\n'],
  ['t', '\t'],
  ['\\', '\\'],
  ["'", "'"],
  ['"', '"'],
]);
const HINTS: ReadonlyMap<string, string> = new Map([
  ['=', "use '==' to compare"],
  ['&', "use 'and' or '&&'"],
  ['|', "use 'or' or '||'"],
  ['{', 'braces are only meaningful in templates'],
  ['}', 'braces are only meaningful in templates'],
  ['$', 'variable names are written without $'],
]);

function isDigit(c: number): boolean {
  return c >= 48 && c <= 57;
}

function isIdentStart(c: number): boolean {
  return (c >= 65 && c <= 90) || (c >= 97 && c <= 122) || c === 95;
}

function isIdentPart(c: number): boolean {
  return isIdentStart(c) || isDigit(c);
}

function isSpace(c: number): boolean {
  return c === 32 || c === 9 || c === 10 || c === 13;
}

function describeChar(ch: string): string {
  const cp = ch.codePointAt(0) ?? 0;
  const printable = cp > 32 && cp !== 127 && !(cp >= 0x80 && cp <= 0x9f);
  const hex = `U+${cp.toString(16).toUpperCase().padStart(4, '0')}`;
  return printable ? `'${ch}' (${hex})` : hex;
}

/** Splits `source` into tokens; returns the first lexical issue instead of throwing. */
export function tokenize(source: string, options: LexOptions = {}): LexResult {
  const offset = options.columnOffset ?? 0;
  const maxLength = options.maxLength ?? MAX_EXPRESSION_LENGTH;
  if (source.length > maxLength) {
    return fail(makeIssue('too_long', { length: source.length, max: maxLength }, offset + 1, source.length));
  }
  const tokens: Token[] = [];
  const n = source.length;
  let i = 0;
  const col = (index: number): number => offset + index + 1;

  while (i < n) {
    const c = source.charCodeAt(i);
    if (isSpace(c)) {
      i++;
      continue;
    }
    const start = i;

    if (isDigit(c)) {
      while (i < n && isDigit(source.charCodeAt(i))) i++;
      if (source[i] === '.' && i + 1 < n && isDigit(source.charCodeAt(i + 1))) {
        i++;
        while (i < n && isDigit(source.charCodeAt(i))) i++;
      }
      if (source[i] === 'e' || source[i] === 'E') {
        let j = i + 1;
        if (source[j] === '+' || source[j] === '-') j++;
        // Only an exponent when digits follow; `2e` stays a number followed by an identifier.
        if (j < n && isDigit(source.charCodeAt(j))) {
          i = j;
          while (i < n && isDigit(source.charCodeAt(i))) i++;
        }
      }
      const text = source.slice(start, i);
      const value = Number(text);
      if (!Number.isFinite(value)) {
        return fail(makeIssue('number_out_of_range', { what: `Number ${quote(text)}` }, col(start), i - start));
      }
      tokens.push({ kind: 'number', value, text, column: col(start), length: i - start });
      continue;
    }

    if (isIdentStart(c)) {
      while (i < n && isIdentPart(source.charCodeAt(i))) i++;
      const text = source.slice(start, i);
      const base = { text, column: col(start), length: i - start };
      tokens.push(
        isKeyword(text) ? { kind: 'keyword', keyword: text, ...base } : { kind: 'identifier', name: text, ...base },
      );
      continue;
    }

    if (c === 34 || c === 39) {
      const q = source[i];
      i++;
      let value = '';
      let closed = false;
      while (i < n) {
        const ch = source[i]!;
        if (ch === q) {
          i++;
          closed = true;
          break;
        }
        if (ch === '\\') {
          const next = source[i + 1];
          if (next === undefined) break;
          const escaped = ESCAPES.get(next);
          if (escaped === undefined) {
            return fail(makeIssue('invalid_escape', { escape: `\\${next}` }, col(i), 2));
          }
          value += escaped;
          i += 2;
          continue;
        }
        value += ch;
        i++;
      }
      if (!closed) return fail(makeIssue('unterminated_string', {}, col(start), n - start));
      const text = source.slice(start, i);
      tokens.push({ kind: 'string', value, text, column: col(start), length: i - start });
      continue;
    }

    const two = source.slice(i, i + 2);
    if (TWO_CHAR.has(two)) {
      tokens.push({ kind: 'punct', punct: two as Punct, text: two, column: col(start), length: 2 });
      i += 2;
      continue;
    }
    const one = source[i]!;
    if (ONE_CHAR.has(one)) {
      tokens.push({ kind: 'punct', punct: one as Punct, text: one, column: col(start), length: 1 });
      i++;
      continue;
    }

    const cp = source.codePointAt(i) ?? c;
    const ch = String.fromCodePoint(cp);
    const hint = HINTS.get(ch);
    const params = hint === undefined ? { char: describeChar(ch) } : { char: describeChar(ch), hint };
    return fail(makeIssue('unexpected_character', params, col(start), ch.length));
  }
  tokens.push({ kind: 'eof', text: '', column: col(n), length: 0 });
  return { ok: true, tokens };
}

function fail(issue: ExprIssue): LexResult {
  return { ok: false, issues: [issue] };
}
