/**
 * Static analysis of expression ASTs, for task validation and the editor: which names an
 * expression depends on, and which type errors are certain before anything runs.
 */
import type { ValueType } from './evaluate.ts';
import { makeIssue, type ExprIssue, type IssueCode, type IssueParams } from './messages.ts';
import { MAX_EXPRESSION_DEPTH, type Expr, type Span } from './parser.ts';

/** Static type of an expression; `unknown` when it depends on data (properties, untyped variables). */
export type ExprType = ValueType | 'unknown';

/** Variable types, as a map or a plain record (only own properties are consulted). */
export type VariableTypes = ReadonlyMap<string, ExprType> | Readonly<Record<string, ExprType>>;

/** Extra knowledge for {@link inferType}. */
export interface InferOptions {
  /** Result types of host functions; missing ones are `unknown`. */
  readonly functionTypes?: ReadonlyMap<string, ExprType> | Readonly<Record<string, ExprType>>;
  readonly maxDepth?: number;
}

/** The inferred type plus every type error that is certain whatever the data. */
export interface InferResult {
  readonly type: ExprType;
  readonly issues: readonly ExprIssue[];
}

/** The direct sub-expressions of `e`, for generic walks over an expression. */
export function childrenOf(e: Expr): readonly Expr[] {
  switch (e.kind) {
    case 'literal':
    case 'variable':
      return [];
    case 'list':
      return e.items;
    case 'call':
      return e.args;
    case 'member':
      return [e.object];
    case 'unary':
      return [e.operand];
    case 'is':
      return [e.subject];
    case 'binary':
      return [e.left, e.right];
  }
}

/** Nodes in source order. Iterative so that even hand-built, very deep trees cannot overflow. */
function* nodes(ast: Expr): Generator<Expr> {
  const stack: Expr[] = [ast];
  for (let e = stack.pop(); e !== undefined; e = stack.pop()) {
    yield e;
    const c = childrenOf(e);
    for (let i = c.length - 1; i >= 0; i--) stack.push(c[i]!);
  }
}

function collect(ast: Expr, pick: (e: Expr) => string | undefined): readonly string[] {
  const seen = new Set<string>();
  for (const e of nodes(ast)) {
    const name = pick(e);
    if (name !== undefined) seen.add(name);
  }
  return [...seen];
}

/** Variable names the expression reads, deduplicated, in order of first occurrence. */
export function freeVariables(ast: Expr): readonly string[] {
  return collect(ast, (e) => (e.kind === 'variable' ? e.name : undefined));
}

/** Concept names tested with `is` / `is not`, deduplicated, in order of first occurrence. */
export function referencedConcepts(ast: Expr): readonly string[] {
  return collect(ast, (e) => (e.kind === 'is' ? e.concept : undefined));
}

/** Names of called functions, deduplicated, in order of first occurrence. */
export function referencedFunctions(ast: Expr): readonly string[] {
  return collect(ast, (e) => (e.kind === 'call' ? e.callee : undefined));
}

function lookup(
  table: ReadonlyMap<string, ExprType> | Readonly<Record<string, ExprType>> | undefined,
  name: string,
): ExprType {
  if (table === undefined) return 'unknown';
  if (table instanceof Map) return (table as ReadonlyMap<string, ExprType>).get(name) ?? 'unknown';
  const record = table as Readonly<Record<string, ExprType>>;
  // Own properties only, so a variable called `constructor` is not typed as Object's constructor.
  return Object.hasOwn(record, name) ? (record[name] ?? 'unknown') : 'unknown';
}

const known = (t: ExprType): boolean => t !== 'unknown';
const refLike = (t: ExprType): boolean => t === 'instance' || t === 'location' || t === 'unknown';

/**
 * Infers the result type of `ast` and reports only certain errors: a `type_mismatch` is raised
 * when the operand types are known and no data could make the operation succeed.
 */
export function inferType(ast: Expr, varTypes: VariableTypes, options: InferOptions = {}): InferResult {
  const issues: ExprIssue[] = [];
  const maxDepth = options.maxDepth ?? MAX_EXPRESSION_DEPTH;
  const report = <C extends IssueCode>(code: C, params: IssueParams<C>, at: Span): void => {
    issues.push(makeIssue(code, params, at.column, at.length));
  };
  let tooDeep = false;

  const infer = (e: Expr, depth: number): ExprType => {
    if (depth > maxDepth) {
      if (!tooDeep) report('too_deep', { max: maxDepth }, e);
      tooDeep = true;
      return 'unknown';
    }
    const d = depth + 1;
    switch (e.kind) {
      case 'literal':
        return e.value === null ? 'null' : (typeof e.value as 'boolean' | 'number' | 'string');
      case 'list':
        for (const item of e.items) infer(item, d);
        return 'list';
      case 'variable':
        return lookup(varTypes, e.name);
      case 'call':
        for (const a of e.args) infer(a, d);
        return lookup(options.functionTypes, e.callee);
      case 'member': {
        const t = infer(e.object, d);
        if (!refLike(t)) report('not_an_instance', { operation: `Reading property '${e.property}'`, got: t }, e);
        return 'unknown';
      }
      case 'is': {
        const t = infer(e.subject, d);
        if (!refLike(t)) report('not_an_instance', { operation: `'is ${e.concept}'`, got: t }, e.subject);
        return 'boolean';
      }
      case 'unary': {
        const t = infer(e.operand, d);
        if (e.operator === 'not') {
          if (known(t) && t !== 'boolean') {
            report('type_mismatch', { subject: "Operator 'not'", expected: 'a boolean', got: t }, e.operand);
          }
          return 'boolean';
        }
        if (known(t) && t !== 'number')
          report('type_mismatch', { subject: "Unary '-'", expected: 'a number', got: t }, e);
        return 'number';
      }
      case 'binary': {
        const op = e.operator;
        const l = infer(e.left, d);
        const r = infer(e.right, d);
        const subject = `Operator '${op}'`;
        const mismatch = (expected: string): void =>
          report('type_mismatch', { subject, expected, got: `${l} and ${r}` }, e);
        switch (op) {
          case 'and':
          case 'or':
            if (known(l) && l !== 'boolean')
              report('type_mismatch', { subject, expected: 'a boolean', got: l }, e.left);
            if (known(r) && r !== 'boolean')
              report('type_mismatch', { subject, expected: 'a boolean', got: r }, e.right);
            return 'boolean';
          case '==':
          case '!=':
            return 'boolean';
          case '<':
          case '<=':
          case '>':
          case '>=': {
            const ok = (t: ExprType): boolean => t === 'number' || t === 'string' || t === 'unknown';
            if (!ok(l) || !ok(r) || (known(l) && known(r) && l !== r)) mismatch('two numbers or two strings');
            return 'boolean';
          }
          case 'in':
          case 'not in':
            if (known(r) && r !== 'list')
              report('type_mismatch', { subject, expected: 'a list on the right', got: r }, e.right);
            return 'boolean';
          case '+': {
            const addable = (t: ExprType): boolean => t === 'number' || t === 'string' || t === 'list';
            if (known(l) && known(r)) {
              if (l === r && addable(l)) return l;
              mismatch('two numbers, two strings or two lists');
              return 'unknown';
            }
            const k = known(l) ? l : r;
            if (!known(k)) return 'unknown';
            if (addable(k)) return k; // if it succeeds at all, the other side had the same type
            mismatch('two numbers, two strings or two lists');
            return 'unknown';
          }
          case '-':
          case '*':
          case '/':
          case '%':
            if ((known(l) && l !== 'number') || (known(r) && r !== 'number')) mismatch('two numbers');
            else if ((op === '/' || op === '%') && e.right.kind === 'literal' && e.right.value === 0) {
              report('division_by_zero', { operator: op }, e);
            }
            return 'number';
        }
      }
    }
  };

  const type = infer(ast, 1);
  return { type, issues };
}
