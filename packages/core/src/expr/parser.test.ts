import { describe, expect, it } from 'vitest';
import { MAX_EXPRESSION_LENGTH } from './lexer.ts';
import { MAX_EXPRESSION_DEPTH, parse, printExpression, type Expr } from './parser.ts';

/** Fully bracketed S-expression, so tests state the tree shape without depending on the printer. */
function sx(e: Expr): string {
  switch (e.kind) {
    case 'literal':
      return JSON.stringify(e.value);
    case 'variable':
      return e.name;
    case 'list':
      return `[${e.items.map(sx).join(' ')}]`;
    case 'call':
      return `(call ${e.callee}${e.args.map((a) => ` ${sx(a)}`).join('')})`;
    case 'member':
      return `(. ${sx(e.object)} ${JSON.stringify(e.property)})`;
    case 'unary':
      return `(${e.operator} ${sx(e.operand)})`;
    case 'binary':
      return `(${e.operator} ${sx(e.left)} ${sx(e.right)})`;
    case 'is':
      return `(${e.negated ? 'is-not' : 'is'} ${sx(e.subject)} ${e.concept})`;
  }
}

function tree(source: string): string {
  const r = parse(source);
  if (!r.ok) throw new Error(`parse failed for ${source}: ${JSON.stringify(r.issues)}`);
  return sx(r.ast);
}

function ast(source: string): Expr {
  const r = parse(source);
  if (!r.ok) throw new Error(`parse failed for ${source}: ${JSON.stringify(r.issues)}`);
  return r.ast;
}

function issue(source: string) {
  const r = parse(source);
  if (r.ok) throw new Error(`expected a parse issue for ${source}, got ${sx(r.ast)}`);
  expect(r.issues).toHaveLength(1);
  return r.issues[0]!;
}

describe('parse: literals and primaries', () => {
  it('parses every literal kind', () => {
    expect(tree('42')).toBe('42');
    expect(tree('4.5')).toBe('4.5');
    expect(tree('"hi"')).toBe('"hi"');
    expect(tree("'hi'")).toBe('"hi"');
    expect(tree('true')).toBe('true');
    expect(tree('false')).toBe('false');
    expect(tree('null')).toBe('null');
    expect(tree('[]')).toBe('[]');
    expect(tree('[1, "a", [b]]')).toBe('[1 "a" [b]]');
    expect(tree('[1, 2,]')).toBe('[1 2]');
  });

  it('parses variables, member access and calls', () => {
    expect(tree('location_B')).toBe('location_B');
    expect(tree('object.location.name')).toBe('(. (. object "location") "name")');
    expect(tree('object["storage place"].x')).toBe('(. (. object "storage place") "x")');
    expect(tree('x.in')).toBe('(. x "in")');
    expect(tree('distance(a, b.location)')).toBe('(call distance a (. b "location"))');
    expect(tree('now()')).toBe('(call now)');
    expect(tree('f (1)')).toBe('(call f 1)');
  });

  it('normalizes symbolic logic operators to words', () => {
    expect(tree('a && b || !c')).toBe(tree('a and b or not c'));
  });
});

describe('parse: precedence and associativity', () => {
  const cases: [string, string][] = [
    ['1 + 2 * 3', '(+ 1 (* 2 3))'],
    ['1 * 2 + 3', '(+ (* 1 2) 3)'],
    ['1 - 2 - 3', '(- (- 1 2) 3)'],
    ['8 / 4 / 2', '(/ (/ 8 4) 2)'],
    ['7 % 4 * 2', '(* (% 7 4) 2)'],
    ['(1 + 2) * 3', '(* (+ 1 2) 3)'],
    ['-2 * 3', '(* (- 2) 3)'],
    ['- -x', '(- (- x))'],
    ['-x.y', '(- (. x "y"))'],
    ['a + b < c * d', '(< (+ a b) (* c d))'],
    ['a < b == c >= d', '(== (< a b) (>= c d))'],
    ['a == b and c != d', '(and (== a b) (!= c d))'],
    ['a or b and c', '(or a (and b c))'],
    ['a and b or c', '(or (and a b) c)'],
    ['a or b or c', '(or (or a b) c)'],
    ['a and b and c', '(and (and a b) c)'],
    ['not a and b', '(and (not a) b)'],
    ['not a == b', '(not (== a b))'],
    ['! a == b', '(not (== a b))'],
    ['not not a', '(not (not a))'],
    ['not (a or b)', '(not (or a b))'],
    ['x is Box and y is not Box', '(and (is x Box) (is-not y Box))'],
    ['x.location is Station', '(is (. x "location") Station)'],
    ['x is "Big box"', '(is x Big box)'],
    ['a + 1 in [1, 2]', '(in (+ a 1) [1 2])'],
    ['a not in b or c', '(or (not in a b) c)'],
    ['not a in b', '(not (in a b))'],
    ['x is Box == true', '(== (is x Box) true)'],
  ];
  for (const [source, expected] of cases) {
    it(`${source}  ⇒  ${expected}`, () => expect(tree(source)).toBe(expected));
  }

  it('refuses to chain comparisons instead of guessing', () => {
    expect(issue('a < b < c')).toMatchObject({ code: 'chained_comparison', column: 7 });
    expect(issue('a == b != c')).toMatchObject({ code: 'chained_comparison', column: 8 });
    expect(issue('x is A is B')).toMatchObject({ code: 'chained_comparison', column: 8 });
    expect(issue('a in b in c')).toMatchObject({ code: 'chained_comparison', column: 8 });
    expect(tree('(a < b) < c')).toBe('(< (< a b) c)');
  });
});

describe('parse: spans', () => {
  it('gives every node its 1-based column and length', () => {
    const e = ast('count + obj.weight');
    expect(e).toMatchObject({ kind: 'binary', column: 1, length: 18 });
    if (e.kind !== 'binary' || e.right.kind !== 'member') throw new Error('shape');
    expect(e.left).toMatchObject({ column: 1, length: 5 });
    expect(e.right).toMatchObject({ column: 9, length: 10, propertySpan: { column: 13, length: 6 } });
  });

  it('includes parentheses of operands in the parent span', () => {
    expect(ast('(a) + (b)')).toMatchObject({ column: 1, length: 9 });
  });

  it('records the concept span of is', () => {
    expect(ast('x is not Box')).toMatchObject({ conceptSpan: { column: 10, length: 3 }, negated: true });
  });

  it('shifts all columns by columnOffset', () => {
    const r = parse('a + b', { columnOffset: 20 });
    expect(r.ok && r.ast.column).toBe(21);
    expect(parse('a +', { columnOffset: 20 })).toMatchObject({ ok: false, issues: [{ column: 24 }] });
  });
});

describe('parse: syntax issues', () => {
  it('reports empty input', () => {
    expect(issue('')).toMatchObject({ code: 'empty_expression', column: 1 });
    expect(issue('   ')).toMatchObject({ code: 'empty_expression' });
  });

  it('reports unexpected tokens with their column and what was expected', () => {
    const i = issue('a + * b');
    expect(i).toMatchObject({ code: 'unexpected_token', column: 5, length: 1 });
    expect(i.message).toBe("Unexpected '*'; expected an expression");
    expect(issue('a b')).toMatchObject({ code: 'unexpected_token', column: 3 });
    expect(issue('a b').message).toContain("identifier 'b'");
    expect(issue('f(a b)')).toMatchObject({ code: 'unexpected_token', column: 5 });
    expect(issue('f(a b)').message).toContain("',' or ')'");
    expect(issue('[1 2]').message).toContain("',' or ']'");
    expect(issue(')')).toMatchObject({ code: 'unexpected_token', column: 1 });
    expect(issue('[,]')).toMatchObject({ code: 'unexpected_token', column: 2 });
    expect(issue('true(1)')).toMatchObject({ code: 'unexpected_token', column: 5 });
  });

  it('reports input that ends too early at the end column', () => {
    expect(issue('(a + b')).toMatchObject({ code: 'unexpected_end', column: 7, length: 0 });
    expect(issue('(a + b').message).toContain("')'");
    expect(issue('a and')).toMatchObject({ code: 'unexpected_end', column: 6 });
    expect(issue('x[')).toMatchObject({ code: 'expected_property', column: 3 });
  });

  it('requires a concept after is, with advice for null', () => {
    expect(issue('x is 3')).toMatchObject({ code: 'expected_concept', column: 6 });
    expect(issue('x is null').message).toContain("'== null'");
    expect(issue('x is not')).toMatchObject({ code: 'expected_concept', column: 9 });
  });

  it('requires a name or a string literal as property', () => {
    expect(issue('x.3')).toMatchObject({ code: 'expected_property', column: 3 });
    expect(issue('x[0]')).toMatchObject({ code: 'expected_property', column: 3 });
    expect(issue('x[name]')).toMatchObject({ code: 'expected_property', column: 3 });
    expect(issue('x["a"')).toMatchObject({ code: 'unexpected_end', column: 6 });
  });

  it('rejects keywords where names are needed', () => {
    expect(issue('and')).toMatchObject({ code: 'unexpected_token', column: 1 });
    expect(issue('in(1)')).toMatchObject({ code: 'unexpected_token', column: 1 });
  });

  it('passes lexical issues through', () => {
    expect(issue('a == "x')).toMatchObject({ code: 'unterminated_string', column: 6 });
  });
});

describe('parse: limits', () => {
  // No timing assertion (timed unit tests are noise on shared machines): a hang or stack
  // overflow would fail the test through vitest's timeout or a RangeError instead.
  const quick = (source: string) => {
    const r = parse(source);
    if (r.ok) throw new Error('expected an issue');
    return r.issues[0]!;
  };

  it("returns too_long for '('.repeat(100000) without touching the input", () => {
    expect(quick('('.repeat(100_000))).toMatchObject({ code: 'too_long', column: 1 });
    expect(quick('a'.repeat(5_000_000))).toMatchObject({ code: 'too_long' });
  });

  it('returns too_deep for nesting within the length limit', () => {
    const n = MAX_EXPRESSION_LENGTH / 2;
    expect(quick(`${'('.repeat(n)}x${')'.repeat(n - 1)}`)).toMatchObject({ code: 'too_deep' });
    expect(quick('['.repeat(MAX_EXPRESSION_LENGTH))).toMatchObject({ code: 'too_deep' });
    expect(quick(`${'-'.repeat(MAX_EXPRESSION_LENGTH - 1)}1`)).toMatchObject({ code: 'too_deep' });
    expect(quick(`${'not '.repeat(2000)}x`)).toMatchObject({ code: 'too_deep' });
    expect(quick('f('.repeat(3000))).toMatchObject({ code: 'too_deep' });
  });

  it('bounds the height of long left-associative chains too', () => {
    expect(quick(`${'1+'.repeat(4000)}1`)).toMatchObject({ code: 'too_deep' });
    expect(quick(`x${'.a'.repeat(3000)}`)).toMatchObject({ code: 'too_deep' });
    expect(quick(`${'a or '.repeat(1500)}a`)).toMatchObject({ code: 'too_deep' });
  });

  it('accepts nesting up to the limit', () => {
    const d = MAX_EXPRESSION_DEPTH;
    expect(parse(`${'('.repeat(d)}x${')'.repeat(d)}`).ok).toBe(true);
    expect(parse(`${'('.repeat(d + 1)}x${')'.repeat(d + 1)}`).ok).toBe(false);
    expect(parse(`1${'+1'.repeat(d - 1)}`).ok).toBe(true); // height d
    expect(parse(`1${'+1'.repeat(d)}`).ok).toBe(false);
    expect(parse('((x))', { maxDepth: 1 }).ok).toBe(false);
  });
});

describe('printExpression', () => {
  const canonical: [string, string][] = [
    ['a&&b||!c', 'a and b or not c'],
    ['(1 + 2) * 3', '(1 + 2) * 3'],
    ['1 + (2 * 3)', '1 + 2 * 3'],
    ['1 - (2 - 3)', '1 - (2 - 3)'],
    ['(1 - 2) - 3', '1 - 2 - 3'],
    ['(a < b) < c', '(a < b) < c'],
    ['a == (b == c)', 'a == (b == c)'],
    ['not (a and b)', 'not (a and b)'],
    ['-(-x)', '- -x'],
    ['-(a + b)', '-(a + b)'],
    ["x['storage place']", 'x["storage place"]'],
    ['x["plain"]', 'x.plain'],
    ['(a + b).c', '(a + b).c'],
    ['(x is Box) == (y is not "Big box")', 'x is Box == y is not "Big box"'],
    ['x is "and"', 'x is "and"'],
    ['\'say "hi"\\n\'', '"say \\"hi\\"\\n"'],
    ['f( a ,[ 1,2 ], )', 'f(a, [1, 2])'],
    ['a not in [ ]', 'a not in []'],
    ['1.50', '1.5'],
    ['1e21', '1e+21'],
  ];
  for (const [source, printed] of canonical) {
    it(`${source}  ⇒  ${printed}`, () => {
      expect(printExpression(ast(source))).toBe(printed);
      expect(tree(printed)).toBe(tree(source));
    });
  }

  it('keeps the meaning of hand-built negative literals', () => {
    const negative: Expr = { kind: 'literal', value: -2, column: 0, length: 0 };
    const member: Expr = {
      kind: 'member',
      object: negative,
      property: 'x',
      propertySpan: { column: 0, length: 0 },
      column: 0,
      length: 0,
    };
    expect(printExpression(member)).toBe('(-2).x');
  });
});
