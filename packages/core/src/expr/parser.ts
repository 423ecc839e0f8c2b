/**
 * AST and recursive-descent parser of the expression language, plus the canonical printer.
 *
 * Precedence, loosest first: `or`/`||` · `and`/`&&` · `not`/`!` (prefix) · `==` `!=` ·
 * `<` `<=` `>` `>=` `is [not]` `[not] in` · `+` `-` · `*` `/` `%` · unary `-` · `.name` `["name"]` ·
 * primaries. Binary arithmetic and logic associate to the left; comparisons do not associate
 * (`a < b < c` is an error rather than a silent `(a < b) < c`).
 */
import { isIdentifierLike, isKeyword, tokenize, type LexOptions, type Punct, type Token } from './lexer.ts';
import { ExprAbort, makeIssue, quote, type ExprIssue } from './messages.ts';

/** Deepest AST (and deepest bracket nesting) accepted; evaluation uses the same bound. */
export const MAX_EXPRESSION_DEPTH = 100;

/** Where a node sits in the source: 1-based column and length in characters. */
export interface Span {
  readonly column: number;
  readonly length: number;
}

/** A literal value written in the source. Parsed number literals are never negative. */
export interface LiteralExpr extends Span {
  readonly kind: 'literal';
  readonly value: null | boolean | number | string;
}

/** `[a, b]`. */
export interface ListExpr extends Span {
  readonly kind: 'list';
  readonly items: readonly Expr[];
}

/** A bare identifier, resolved through the environment. */
export interface VariableExpr extends Span {
  readonly kind: 'variable';
  readonly name: string;
}

/** `x.prop` or `x["prop name"]`: a knowledge-base property, read through the environment. */
export interface MemberExpr extends Span {
  readonly kind: 'member';
  readonly object: Expr;
  readonly property: string;
  readonly propertySpan: Span;
}

/** `name(args…)`: a host-supplied function; the callee is always a plain name. */
export interface CallExpr extends Span {
  readonly kind: 'call';
  readonly callee: string;
  readonly args: readonly Expr[];
}

/** Prefix operators; `!` is parsed as `not`. */
export type UnaryOperator = 'not' | '-';

/** Unary operator application. */
export interface UnaryExpr extends Span {
  readonly kind: 'unary';
  readonly operator: UnaryOperator;
  readonly operand: Expr;
}

/** Binary operators; `||` and `&&` are parsed as `or` and `and`. */
export type BinaryOperator =
  | 'or'
  | 'and'
  | '=='
  | '!='
  | '<'
  | '<='
  | '>'
  | '>='
  | 'in'
  | 'not in'
  | '+'
  | '-'
  | '*'
  | '/'
  | '%';

/** Binary operator application. */
export interface BinaryExpr extends Span {
  readonly kind: 'binary';
  readonly operator: BinaryOperator;
  readonly left: Expr;
  readonly right: Expr;
}

/** `x is Concept` / `x is not Concept`: concept membership of an instance. */
export interface IsExpr extends Span {
  readonly kind: 'is';
  readonly subject: Expr;
  readonly concept: string;
  readonly negated: boolean;
  readonly conceptSpan: Span;
}

/** Any expression node. */
export type Expr = LiteralExpr | ListExpr | VariableExpr | MemberExpr | CallExpr | UnaryExpr | BinaryExpr | IsExpr;

/** Limits and positioning for {@link parse}. */
export interface ParseOptions extends LexOptions {
  readonly maxDepth?: number;
}

/** The AST, or the first syntax issue. */
export type ParseResult =
  | { readonly ok: true; readonly ast: Expr }
  | { readonly ok: false; readonly issues: readonly ExprIssue[] };

/** Parses one expression; never throws on any input. */
export function parse(source: string, options: ParseOptions = {}): ParseResult {
  const lexed = tokenize(source, options);
  if (!lexed.ok) return lexed;
  const tokens = lexed.tokens;
  const first = tokens[0]!;
  if (first.kind === 'eof') {
    return { ok: false, issues: [makeIssue('empty_expression', {}, (options.columnOffset ?? 0) + 1, source.length)] };
  }
  const parser = new Parser(tokens, options.maxDepth ?? MAX_EXPRESSION_DEPTH);
  try {
    const ast = parser.parseExpression();
    parser.expectEnd();
    return { ok: true, ast };
  } catch (e) {
    if (e instanceof ExprAbort) return { ok: false, issues: [e.issue] };
    throw e;
  }
}

const RELATIONAL: ReadonlySet<string> = new Set(['<', '<=', '>', '>=']);

function describe(token: Token): string {
  switch (token.kind) {
    case 'eof':
      return 'end of expression';
    case 'identifier':
      return `identifier ${quote(token.text)}`;
    case 'number':
      return `number ${quote(token.text)}`;
    case 'string':
      return `string ${token.text.length > 40 ? `${token.text.slice(0, 39)}…` : token.text}`;
    case 'keyword':
    case 'punct':
      return `'${token.text}'`;
  }
}

class Parser {
  private readonly tokens: readonly Token[];
  private readonly maxDepth: number;
  private pos = 0;
  private nesting = 0;
  /** End column (exclusive) of the last consumed token, for node spans. */
  private lastEnd = 0;
  // Left-associative loops build deep trees without recursing; heights catch those.
  private readonly heights = new Map<Expr, number>();

  constructor(tokens: readonly Token[], maxDepth: number) {
    this.tokens = tokens;
    this.maxDepth = maxDepth;
  }

  parseExpression(): Expr {
    return this.parseOr();
  }

  expectEnd(): void {
    const t = this.peek();
    if (t.kind !== 'eof') this.fail(t, 'end of expression');
  }

  private peek(ahead = 0): Token {
    return this.tokens[Math.min(this.pos + ahead, this.tokens.length - 1)]!;
  }

  private next(): Token {
    const t = this.peek();
    if (t.kind !== 'eof') this.pos++;
    this.lastEnd = t.column + t.length;
    return t;
  }

  private isPunct(p: Punct, t: Token = this.peek()): boolean {
    return t.kind === 'punct' && t.punct === p;
  }

  private isKeyword(k: string, t: Token = this.peek()): boolean {
    return t.kind === 'keyword' && t.keyword === k;
  }

  private expectPunct(p: Punct, expected: string): Token {
    const t = this.peek();
    if (!this.isPunct(p, t)) this.fail(t, expected);
    return this.next();
  }

  private fail(t: Token, expected: string): never {
    if (t.kind === 'eof') throw new ExprAbort(makeIssue('unexpected_end', { expected }, t.column, 0));
    throw new ExprAbort(makeIssue('unexpected_token', { found: describe(t), expected }, t.column, t.length));
  }

  private enter(t: Token): void {
    this.nesting++;
    if (this.nesting > this.maxDepth) {
      throw new ExprAbort(makeIssue('too_deep', { max: this.maxDepth }, t.column, t.length));
    }
  }

  private leave(): void {
    this.nesting--;
  }

  private finish<T extends Expr>(node: T, children: readonly Expr[]): T {
    let height = 1;
    for (const c of children) height = Math.max(height, (this.heights.get(c) ?? 1) + 1);
    if (height > this.maxDepth) {
      throw new ExprAbort(makeIssue('too_deep', { max: this.maxDepth }, node.column, node.length));
    }
    this.heights.set(node, height);
    return node;
  }

  private span(start: number): Span {
    return { column: start, length: this.lastEnd - start };
  }

  private binary(start: number, operator: BinaryOperator, left: Expr, right: Expr): BinaryExpr {
    return this.finish({ kind: 'binary', operator, left, right, ...this.span(start) }, [left, right]);
  }

  private parseOr(): Expr {
    const start = this.peek().column;
    let left = this.parseAnd();
    while (this.isKeyword('or') || this.isPunct('||')) {
      this.next();
      left = this.binary(start, 'or', left, this.parseAnd());
    }
    return left;
  }

  private parseAnd(): Expr {
    const start = this.peek().column;
    let left = this.parseNot();
    while (this.isKeyword('and') || this.isPunct('&&')) {
      this.next();
      left = this.binary(start, 'and', left, this.parseNot());
    }
    return left;
  }

  private parseNot(): Expr {
    const t = this.peek();
    if (!(this.isKeyword('not', t) || this.isPunct('!', t))) return this.parseEquality();
    this.next();
    this.enter(t);
    const operand = this.parseNot();
    this.leave();
    return this.finish({ kind: 'unary', operator: 'not', operand, ...this.span(t.column) }, [operand]);
  }

  private parseEquality(): Expr {
    const start = this.peek().column;
    const left = this.parseRelational();
    const t = this.peek();
    if (!(this.isPunct('==', t) || this.isPunct('!=', t))) return left;
    this.next();
    const node = this.binary(start, t.text as '==' | '!=', left, this.parseRelational());
    const again = this.peek();
    if (this.isPunct('==', again) || this.isPunct('!=', again)) {
      throw new ExprAbort(makeIssue('chained_comparison', { operator: again.text }, again.column, again.length));
    }
    return node;
  }

  /** The relational operator at the cursor, if any, without consuming it. */
  private relationalAhead(): string | undefined {
    const t = this.peek();
    if (t.kind === 'punct' && RELATIONAL.has(t.punct)) return t.punct;
    if (this.isKeyword('in', t)) return 'in';
    if (this.isKeyword('is', t)) return 'is';
    if (this.isKeyword('not', t) && this.isKeyword('in', this.peek(1))) return 'not in';
    return undefined;
  }

  private parseRelational(): Expr {
    const start = this.peek().column;
    const left = this.parseAdditive();
    const op = this.relationalAhead();
    if (op === undefined) return left;
    let node: Expr;
    if (op === 'is') {
      this.next();
      const negated = this.isKeyword('not');
      if (negated) this.next();
      const c = this.peek();
      let concept: string;
      if (c.kind === 'identifier') concept = c.name;
      else if (c.kind === 'string') concept = c.value;
      else throw new ExprAbort(makeIssue('expected_concept', { found: describe(c) }, c.column, c.length));
      this.next();
      node = this.finish(
        {
          kind: 'is',
          subject: left,
          concept,
          negated,
          conceptSpan: { column: c.column, length: c.length },
          ...this.span(start),
        },
        [left],
      );
    } else {
      this.next();
      if (op === 'not in') this.next();
      node = this.binary(start, op as BinaryOperator, left, this.parseAdditive());
    }
    const again = this.relationalAhead();
    if (again !== undefined) {
      const t = this.peek();
      throw new ExprAbort(makeIssue('chained_comparison', { operator: again }, t.column, t.length));
    }
    return node;
  }

  private parseAdditive(): Expr {
    const start = this.peek().column;
    let left = this.parseMultiplicative();
    for (let t = this.peek(); this.isPunct('+', t) || this.isPunct('-', t); t = this.peek()) {
      this.next();
      left = this.binary(start, t.text as '+' | '-', left, this.parseMultiplicative());
    }
    return left;
  }

  private parseMultiplicative(): Expr {
    const start = this.peek().column;
    let left = this.parseUnary();
    for (let t = this.peek(); this.isPunct('*', t) || this.isPunct('/', t) || this.isPunct('%', t); t = this.peek()) {
      this.next();
      left = this.binary(start, t.text as '*' | '/' | '%', left, this.parseUnary());
    }
    return left;
  }

  private parseUnary(): Expr {
    const t = this.peek();
    if (!this.isPunct('-', t)) return this.parsePostfix();
    this.next();
    this.enter(t);
    const operand = this.parseUnary();
    this.leave();
    return this.finish({ kind: 'unary', operator: '-', operand, ...this.span(t.column) }, [operand]);
  }

  private parsePostfix(): Expr {
    const start = this.peek().column;
    let object = this.parsePrimary();
    for (;;) {
      if (this.isPunct('.')) {
        this.next();
        const p = this.peek();
        // Keywords are fine after a dot: `x.in` cannot be mistaken for anything else.
        if (p.kind !== 'identifier' && p.kind !== 'keyword') {
          throw new ExprAbort(makeIssue('expected_property', { found: describe(p) }, p.column, p.length));
        }
        this.next();
        object = this.member(start, object, p.text, p);
      } else if (this.isPunct('[')) {
        this.next();
        const p = this.peek();
        if (p.kind !== 'string') {
          throw new ExprAbort(makeIssue('expected_property', { found: describe(p) }, p.column, p.length));
        }
        this.next();
        this.expectPunct(']', "']'");
        object = this.member(start, object, p.value, p);
      } else {
        return object;
      }
    }
  }

  private member(start: number, object: Expr, property: string, p: Token): MemberExpr {
    return this.finish(
      {
        kind: 'member',
        object,
        property,
        propertySpan: { column: p.column, length: p.length },
        ...this.span(start),
      },
      [object],
    );
  }

  private parsePrimary(): Expr {
    const t = this.peek();
    switch (t.kind) {
      case 'number':
      case 'string':
        this.next();
        return this.finish({ kind: 'literal', value: t.value, column: t.column, length: t.length }, []);
      case 'keyword':
        if (t.keyword === 'true' || t.keyword === 'false' || t.keyword === 'null') {
          this.next();
          const value = t.keyword === 'null' ? null : t.keyword === 'true';
          return this.finish({ kind: 'literal', value, column: t.column, length: t.length }, []);
        }
        return this.fail(t, 'an expression');
      case 'identifier': {
        this.next();
        if (!this.isPunct('('))
          return this.finish({ kind: 'variable', name: t.name, column: t.column, length: t.length }, []);
        this.next();
        this.enter(t);
        const args = this.parseItems(')', "',' or ')'");
        this.leave();
        return this.finish({ kind: 'call', callee: t.name, args, ...this.span(t.column) }, args);
      }
      case 'punct':
        if (t.punct === '(') {
          this.next();
          this.enter(t);
          const inner = this.parseExpression();
          this.expectPunct(')', "')'");
          this.leave();
          return inner;
        }
        if (t.punct === '[') {
          this.next();
          this.enter(t);
          const items = this.parseItems(']', "',' or ']'");
          this.leave();
          return this.finish({ kind: 'list', items, ...this.span(t.column) }, items);
        }
        return this.fail(t, 'an expression');
      case 'eof':
        return this.fail(t, 'an expression');
    }
  }

  /** Comma-separated expressions up to `close` (already past the opener); a trailing comma is allowed. */
  private parseItems(close: ')' | ']', expected: string): Expr[] {
    const items: Expr[] = [];
    while (!this.isPunct(close)) {
      items.push(this.parseExpression());
      if (this.isPunct(',')) this.next();
      else if (!this.isPunct(close)) this.fail(this.peek(), expected);
    }
    this.next();
    return items;
  }
}

// ---------------------------------------------------------------------------------------------
// Printing

const PREC_OR = 1;
const PREC_AND = 2;
const PREC_NOT = 3;
const PREC_EQUALITY = 4;
const PREC_RELATIONAL = 5;
const PREC_ADDITIVE = 6;
const PREC_MULTIPLICATIVE = 7;
const PREC_UNARY_MINUS = 8;
const PREC_POSTFIX = 9;
const PREC_PRIMARY = 10;

function binaryPrecedence(op: BinaryOperator): number {
  switch (op) {
    case 'or':
      return PREC_OR;
    case 'and':
      return PREC_AND;
    case '==':
    case '!=':
      return PREC_EQUALITY;
    case '<':
    case '<=':
    case '>':
    case '>=':
    case 'in':
    case 'not in':
      return PREC_RELATIONAL;
    case '+':
    case '-':
      return PREC_ADDITIVE;
    case '*':
    case '/':
    case '%':
      return PREC_MULTIPLICATIVE;
  }
}

function precedence(e: Expr): number {
  switch (e.kind) {
    case 'binary':
      return binaryPrecedence(e.operator);
    case 'is':
      return PREC_RELATIONAL;
    case 'unary':
      return e.operator === 'not' ? PREC_NOT : PREC_UNARY_MINUS;
    case 'member':
      return PREC_POSTFIX;
    case 'literal':
      // A negative number prints with a leading minus, so it binds like unary minus.
      return typeof e.value === 'number' && (e.value < 0 || Object.is(e.value, -0)) ? PREC_UNARY_MINUS : PREC_PRIMARY;
    case 'list':
    case 'variable':
    case 'call':
      return PREC_PRIMARY;
  }
}

/** A string literal in double quotes that the lexer reads back to exactly `value`. */
export function printString(value: string): string {
  return `"${value.replace(/[\\"\n\t]/g, (c) => (c === '\n' ? '\\n' : c === '\t' ? '\\t' : `\\${c}`))}"`;
}

function printName(name: string, allowKeywords: boolean): string {
  return isIdentifierLike(name) && (allowKeywords || !isKeyword(name)) ? name : printString(name);
}

function printLiteral(value: LiteralExpr['value']): string {
  if (value === null) return 'null';
  if (typeof value === 'boolean') return value ? 'true' : 'false';
  if (typeof value === 'string') return printString(value);
  if (Object.is(value, -0)) return '-0';
  // String() of a finite number is always re-lexable (`1e+21`, `5e-324`).
  return String(value);
}

/**
 * Canonical source text of an AST: minimal parentheses, words for logic (`and`, `or`, `not`),
 * double-quoted strings. `parse(printExpression(ast))` gives back the same tree for any tree the
 * parser can produce.
 */
export function printExpression(ast: Expr): string {
  return print(ast, 0);
}

function print(e: Expr, minPrec: number): string {
  const text = printBare(e);
  return precedence(e) < minPrec ? `(${text})` : text;
}

function printBare(e: Expr): string {
  switch (e.kind) {
    case 'literal':
      return printLiteral(e.value);
    case 'list':
      return `[${e.items.map((i) => print(i, 0)).join(', ')}]`;
    case 'variable':
      return e.name;
    case 'call':
      return `${e.callee}(${e.args.map((a) => print(a, 0)).join(', ')})`;
    case 'member': {
      const object = print(e.object, PREC_POSTFIX);
      const name = e.property;
      return isIdentifierLike(name) ? `${object}.${name}` : `${object}[${printString(name)}]`;
    }
    case 'unary': {
      if (e.operator === 'not') return `not ${print(e.operand, PREC_NOT)}`;
      const operand = print(e.operand, PREC_UNARY_MINUS);
      // `- -x` rather than `--x`, which reads like a decrement.
      return operand.startsWith('-') ? `- ${operand}` : `-${operand}`;
    }
    case 'is':
      return `${print(e.subject, PREC_RELATIONAL + 1)} is ${e.negated ? 'not ' : ''}${printName(e.concept, false)}`;
    case 'binary': {
      const p = binaryPrecedence(e.operator);
      // Comparisons do not associate, so both sides need a tighter operand.
      const leftPrec = p === PREC_EQUALITY || p === PREC_RELATIONAL ? p + 1 : p;
      return `${print(e.left, leftPrec)} ${e.operator} ${print(e.right, p + 1)}`;
    }
  }
}
