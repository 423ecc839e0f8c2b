/**
 * Evaluation of expression ASTs against an injected environment. The environment is the only
 * window onto the world: variables, knowledge-base properties, concept membership and functions
 * are all looked up through it, and model text never indexes a JavaScript object directly.
 */
import { ExprAbort, makeIssue, type ExprIssue, type IssueCode, type IssueParams } from './messages.ts';
import { MAX_EXPRESSION_DEPTH, parse, type Expr, type ParseOptions, type Span } from './parser.ts';

/** A knowledge-base instance. */
export interface InstanceRef {
  readonly ref: 'instance';
  readonly id: string;
}

/** A location; locations are instances of the knowledge base too. */
export interface LocationRef {
  readonly ref: 'location';
  readonly id: string;
}

/** Everything an expression can compute. Numbers are always finite. */
export type Value = null | boolean | number | string | InstanceRef | LocationRef | readonly Value[];

/** Runtime type names of values (also the static types of `check.ts`, minus `unknown`). */
export type ValueType = 'null' | 'boolean' | 'number' | 'string' | 'instance' | 'location' | 'list';

/** What a host function returns instead of a value when it cannot compute one. */
export interface ExprFailure {
  readonly kind: 'failure';
  readonly message: string;
}

/** A function the host exposes to expressions. Throwing is a host bug and propagates. */
export type ExprFunction = (args: readonly Value[]) => Value | ExprFailure;

/**
 * The host side of evaluation. Member access on both instances and locations goes to
 * `getProperty` with the ref's id, because locations are knowledge-base instances; the ref itself
 * is passed as well for hosts that keep them apart. `undefined` means "no such variable/property".
 */
export interface ExprEnv {
  getVariable(name: string): Value | undefined;
  getProperty(instanceId: string, property: string, target: InstanceRef | LocationRef): Value | undefined;
  isA(instanceId: string, concept: string, target: InstanceRef | LocationRef): boolean;
  /** When present, `x is C` with an unknown concept `C` is an `unknown_concept` issue instead of `false`. */
  hasConcept?(concept: string): boolean;
  /** The function whitelist; only own properties count. */
  readonly functions?: Readonly<Record<string, ExprFunction>>;
}

/** Limits for {@link evaluate}. */
export interface EvaluateOptions {
  readonly maxDepth?: number;
}

/** The value, or the first runtime issue. */
export type EvalResult =
  | { readonly ok: true; readonly value: Value }
  | { readonly ok: false; readonly issues: readonly ExprIssue[] };

/** Builds an {@link InstanceRef}. */
export function instanceRef(id: string): InstanceRef {
  return { ref: 'instance', id };
}

/** Builds a {@link LocationRef}. */
export function locationRef(id: string): LocationRef {
  return { ref: 'location', id };
}

/** Builds the failure a host function returns. */
export function exprFailure(message: string): ExprFailure {
  return { kind: 'failure', message };
}

/** Whether `v` is an instance or location reference. */
export function isRef(v: Value): v is InstanceRef | LocationRef {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

/** The runtime type name of a value. */
export function typeOfValue(v: Value): ValueType {
  if (v === null) return 'null';
  if (typeof v === 'boolean') return 'boolean';
  if (typeof v === 'number') return 'number';
  if (typeof v === 'string') return 'string';
  if (Array.isArray(v)) return 'list';
  return (v as InstanceRef | LocationRef).ref;
}

// Host values can be cyclic or absurdly nested; stop looking rather than overflow the stack.
const MAX_VALUE_DEPTH = 100;

/** Whether an unknown host value is a well-formed {@link Value}. */
export function isValue(x: unknown, depth = 0): x is Value {
  if (depth > MAX_VALUE_DEPTH) return false;
  if (x === null || typeof x === 'boolean' || typeof x === 'string') return true;
  if (typeof x === 'number') return Number.isFinite(x);
  if (Array.isArray(x)) return x.every((item) => isValue(item, depth + 1));
  if (typeof x !== 'object') return false;
  const r = x as { ref?: unknown; id?: unknown };
  return (r.ref === 'instance' || r.ref === 'location') && typeof r.id === 'string';
}

/** Structural equality: refs by kind and id, lists element-wise, never across types. */
export function valueEquals(a: Value, b: Value): boolean {
  if (a === b) return true;
  if (Array.isArray(a)) {
    if (!Array.isArray(b) || a.length !== b.length) return false;
    return a.every((item, i) => valueEquals(item, b[i]!));
  }
  if (isRef(a) && !Array.isArray(b) && isRef(b)) return a.ref === b.ref && a.id === b.id;
  return false;
}

function isFailure(x: unknown): x is ExprFailure {
  return (
    typeof x === 'object' &&
    x !== null &&
    !Array.isArray(x) &&
    (x as { kind?: unknown }).kind === 'failure' &&
    typeof (x as { message?: unknown }).message === 'string'
  );
}

/** Evaluates an AST; runtime problems come back as issues, never as exceptions. */
export function evaluate(ast: Expr, env: ExprEnv, options: EvaluateOptions = {}): EvalResult {
  const evaluator = new Evaluator(env, options.maxDepth ?? MAX_EXPRESSION_DEPTH);
  try {
    return { ok: true, value: evaluator.run(ast, 1) };
  } catch (e) {
    if (e instanceof ExprAbort) return { ok: false, issues: [e.issue] };
    throw e;
  }
}

/** Parses and evaluates in one step. */
export function evaluateSource(source: string, env: ExprEnv, options: ParseOptions & EvaluateOptions = {}): EvalResult {
  const parsed = parse(source, options);
  return parsed.ok ? evaluate(parsed.ast, env, options) : parsed;
}

/** The boolean result of a condition (if nodes); a non-boolean result is a `type_mismatch`. */
export function evaluateCondition(
  ast: Expr,
  env: ExprEnv,
  options: EvaluateOptions = {},
): { readonly ok: true; readonly value: boolean } | { readonly ok: false; readonly issues: readonly ExprIssue[] } {
  const result = evaluate(ast, env, options);
  if (!result.ok) return result;
  if (typeof result.value === 'boolean') return { ok: true, value: result.value };
  const got = typeOfValue(result.value);
  return {
    ok: false,
    issues: [
      makeIssue('type_mismatch', { subject: 'A condition', expected: 'a boolean', got }, ast.column, ast.length),
    ],
  };
}

class Evaluator {
  private readonly env: ExprEnv;
  private readonly maxDepth: number;

  constructor(env: ExprEnv, maxDepth: number) {
    this.env = env;
    this.maxDepth = maxDepth;
  }

  private fail<C extends IssueCode>(code: C, params: IssueParams<C>, at: Span): never {
    throw new ExprAbort(makeIssue(code, params, at.column, at.length));
  }

  private hostValue(v: unknown, source: string, at: Span): Value {
    if (!isValue(v)) this.fail('invalid_value', { source }, at);
    return v;
  }

  private finite(n: number, operator: string, at: Span): number {
    if (!Number.isFinite(n)) this.fail('number_out_of_range', { what: `The result of '${operator}'` }, at);
    return n;
  }

  private boolean(v: Value, subject: string, at: Span): boolean {
    if (typeof v !== 'boolean') this.fail('type_mismatch', { subject, expected: 'a boolean', got: typeOfValue(v) }, at);
    return v;
  }

  run(e: Expr, depth: number): Value {
    if (depth > this.maxDepth) this.fail('too_deep', { max: this.maxDepth }, e);
    const d = depth + 1;
    switch (e.kind) {
      case 'literal':
        return e.value;
      case 'list':
        return e.items.map((item) => this.run(item, d));
      case 'variable': {
        const v = this.env.getVariable(e.name);
        if (v === undefined) this.fail('unknown_variable', { name: e.name }, e);
        return this.hostValue(v, `Variable '${e.name}'`, e);
      }
      case 'member': {
        const target = this.run(e.object, d);
        if (!isRef(target)) {
          this.fail('not_an_instance', { operation: `Reading property '${e.property}'`, got: typeOfValue(target) }, e);
        }
        const v = this.env.getProperty(target.id, e.property, target);
        if (v === undefined)
          this.fail('unknown_property', { property: e.property, instance: target.id }, e.propertySpan);
        return this.hostValue(v, `Property '${e.property}' of '${target.id}'`, e.propertySpan);
      }
      case 'call': {
        const fns = this.env.functions;
        // Own properties only: `constructor`, `toString` or `__proto__` must not reach Object.prototype.
        const fn = fns !== undefined && Object.hasOwn(fns, e.callee) ? fns[e.callee] : undefined;
        const calleeSpan = { column: e.column, length: e.callee.length };
        if (typeof fn !== 'function') this.fail('unknown_function', { name: e.callee }, calleeSpan);
        const args = Object.freeze(e.args.map((a) => this.run(a, d)));
        const result: unknown = fn(args);
        if (isFailure(result)) this.fail('function_failed', { name: e.callee, reason: result.message }, e);
        return this.hostValue(result, `Function '${e.callee}'`, e);
      }
      case 'unary': {
        const v = this.run(e.operand, d);
        if (e.operator === 'not') return !this.boolean(v, "Operator 'not'", e.operand);
        if (typeof v !== 'number')
          this.fail('type_mismatch', { subject: "Unary '-'", expected: 'a number', got: typeOfValue(v) }, e);
        return -v;
      }
      case 'is': {
        const subject = this.run(e.subject, d);
        if (!isRef(subject)) {
          this.fail('not_an_instance', { operation: `'is ${e.concept}'`, got: typeOfValue(subject) }, e.subject);
        }
        if (this.env.hasConcept !== undefined && !this.env.hasConcept(e.concept)) {
          this.fail('unknown_concept', { concept: e.concept }, e.conceptSpan);
        }
        const member = this.env.isA(subject.id, e.concept, subject) === true;
        return e.negated ? !member : member;
      }
      case 'binary':
        return this.binary(e, d);
    }
  }

  private binary(e: Expr & { kind: 'binary' }, d: number): Value {
    const op = e.operator;
    if (op === 'and' || op === 'or') {
      const subject = `Operator '${op}'`;
      const left = this.boolean(this.run(e.left, d), subject, e.left);
      if (op === 'and' ? !left : left) return left;
      return this.boolean(this.run(e.right, d), subject, e.right);
    }
    const left = this.run(e.left, d);
    const right = this.run(e.right, d);
    const mismatch = (expected: string): never =>
      this.fail(
        'type_mismatch',
        { subject: `Operator '${op}'`, expected, got: `${typeOfValue(left)} and ${typeOfValue(right)}` },
        e,
      );
    switch (op) {
      case '==':
        return valueEquals(left, right);
      case '!=':
        return !valueEquals(left, right);
      case '<':
      case '<=':
      case '>':
      case '>=': {
        const comparable =
          (typeof left === 'number' && typeof right === 'number') ||
          (typeof left === 'string' && typeof right === 'string');
        if (!comparable) return mismatch('two numbers or two strings');
        // Strings compare by UTF-16 code units: deterministic, unlike locale collation.
        const l = left as number | string;
        const r = right as number | string;
        return op === '<' ? l < r : op === '<=' ? l <= r : op === '>' ? l > r : l >= r;
      }
      case 'in':
      case 'not in': {
        if (!Array.isArray(right)) {
          return this.fail(
            'type_mismatch',
            { subject: `Operator '${op}'`, expected: 'a list on the right', got: typeOfValue(right) },
            e.right,
          );
        }
        const found = (right as readonly Value[]).some((item) => valueEquals(left, item));
        return op === 'in' ? found : !found;
      }
      case '+':
        if (typeof left === 'number' && typeof right === 'number') return this.finite(left + right, op, e);
        if (typeof left === 'string' && typeof right === 'string') return left + right;
        if (Array.isArray(left) && Array.isArray(right))
          return [...(left as readonly Value[]), ...(right as readonly Value[])];
        return mismatch('two numbers, two strings or two lists');
      case '-':
      case '*':
      case '/':
      case '%': {
        if (typeof left !== 'number' || typeof right !== 'number') return mismatch('two numbers');
        if ((op === '/' || op === '%') && right === 0) return this.fail('division_by_zero', { operator: op }, e);
        const result = op === '-' ? left - right : op === '*' ? left * right : op === '/' ? left / right : left % right;
        return this.finite(result, op, e);
      }
    }
  }
}

/** Plain data for {@link createMapEnv}; maps rather than objects so no name can reach a prototype. */
export interface MapEnvData {
  readonly variables?: ReadonlyMap<string, Value>;
  /** instance id → property → value. */
  readonly properties?: ReadonlyMap<string, ReadonlyMap<string, Value>>;
  /** instance id → every concept it belongs to (inherited ones included). */
  readonly memberships?: ReadonlyMap<string, readonly string[]>;
  /** When given, concepts outside this list are `unknown_concept`. */
  readonly concepts?: readonly string[];
  readonly functions?: Readonly<Record<string, ExprFunction>>;
}

/** An {@link ExprEnv} over plain maps, for tests, previews and simple hosts. */
export function createMapEnv(data: MapEnvData): ExprEnv {
  const concepts = data.concepts === undefined ? undefined : new Set(data.concepts);
  const env: ExprEnv = {
    getVariable: (name) => data.variables?.get(name),
    getProperty: (id, property) => data.properties?.get(id)?.get(property),
    isA: (id, concept) => data.memberships?.get(id)?.includes(concept) ?? false,
    ...(concepts === undefined ? {} : { hasConcept: (concept: string) => concepts.has(concept) }),
    ...(data.functions === undefined ? {} : { functions: data.functions }),
  };
  return env;
}
