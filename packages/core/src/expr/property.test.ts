import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { freeVariables, inferType } from './check.ts';
import { createMapEnv, evaluate, instanceRef, locationRef, type Value } from './evaluate.ts';
import { isKeyword } from './lexer.ts';
import { parse, printExpression, type BinaryOperator, type Expr } from './parser.ts';
import { parseTemplate, printTemplate, renderTemplate } from './template.ts';

const NO_SPAN = { column: 0, length: 0 };

/** The tree without positions, which legitimately change when the source is reformatted. */
function shape(e: Expr): unknown {
  switch (e.kind) {
    case 'literal':
      return { literal: e.value };
    case 'variable':
      return { variable: e.name };
    case 'list':
      return { list: e.items.map(shape) };
    case 'call':
      return { call: e.callee, args: e.args.map(shape) };
    case 'member':
      return { member: shape(e.object), property: e.property };
    case 'unary':
      return { unary: e.operator, operand: shape(e.operand) };
    case 'binary':
      return { binary: e.operator, left: shape(e.left), right: shape(e.right) };
    case 'is':
      return { is: shape(e.subject), concept: e.concept, negated: e.negated };
  }
}

const name = fc.stringMatching(/^[A-Za-z_][A-Za-z0-9_]{0,7}$/).filter((s) => !isKeyword(s));
const anyText = fc.oneof(fc.string({ maxLength: 12 }), fc.string({ unit: 'binary', maxLength: 12 }));
const number = fc.oneof(
  fc.nat(),
  fc.double({ min: 0, max: Number.MAX_VALUE, noNaN: true, noDefaultInfinity: true }).map((n) => (n === 0 ? 0 : n)),
);
const binaryOperators: BinaryOperator[] = [
  'or',
  'and',
  '==',
  '!=',
  '<',
  '<=',
  '>',
  '>=',
  'in',
  'not in',
  '+',
  '-',
  '*',
  '/',
  '%',
];

/** Random trees of the shapes the parser can produce (number literals are never negative). */
const exprArb: fc.Arbitrary<Expr> = fc.letrec<{ expr: Expr }>((tie) => ({
  expr: fc.oneof(
    { maxDepth: 6, depthIdentifier: 'expr' },
    fc.oneof(
      number.map((value): Expr => ({ kind: 'literal', value, ...NO_SPAN })),
      anyText.map((value): Expr => ({ kind: 'literal', value, ...NO_SPAN })),
      fc.constantFrom(true, false, null).map((value): Expr => ({ kind: 'literal', value, ...NO_SPAN })),
      name.map((n): Expr => ({ kind: 'variable', name: n, ...NO_SPAN })),
    ),
    fc.array(tie('expr'), { maxLength: 3 }).map((items): Expr => ({ kind: 'list', items, ...NO_SPAN })),
    fc
      .tuple(name, fc.array(tie('expr'), { maxLength: 3 }))
      .map(([callee, args]): Expr => ({ kind: 'call', callee, args, ...NO_SPAN })),
    fc
      .tuple(tie('expr'), fc.oneof(name, fc.constantFrom('in', 'not', '__proto__', 'constructor'), anyText))
      .map(([object, property]): Expr => ({ kind: 'member', object, property, propertySpan: NO_SPAN, ...NO_SPAN })),
    fc
      .tuple(fc.constantFrom('not' as const, '-' as const), tie('expr'))
      .map(([operator, operand]): Expr => ({ kind: 'unary', operator, operand, ...NO_SPAN })),
    fc
      .tuple(fc.constantFrom(...binaryOperators), tie('expr'), tie('expr'))
      .map(([operator, left, right]): Expr => ({ kind: 'binary', operator, left, right, ...NO_SPAN })),
    fc.tuple(tie('expr'), fc.oneof(name, anyText), fc.boolean()).map(
      ([subject, concept, negated]): Expr => ({
        kind: 'is',
        subject,
        concept,
        negated,
        conceptSpan: NO_SPAN,
        ...NO_SPAN,
      }),
    ),
  ),
})).expr;

/** Strings made of the language's own pieces reach much deeper into the parser than random text. */
const tokenSoup = fc
  .array(
    fc.constantFrom(
      '(',
      ')',
      '[',
      ']',
      ',',
      '.',
      '==',
      '!=',
      '<',
      '<=',
      '>',
      '>=',
      '+',
      '-',
      '*',
      '/',
      '%',
      '!',
      '&&',
      '||',
      'and',
      'or',
      'not',
      'is',
      'in',
      'true',
      'false',
      'null',
      'x',
      'y',
      'object',
      'f',
      '1',
      '0',
      '2.5',
      '"s"',
      "'t'",
      ' ',
      '{',
      '}',
      '"',
      '\\',
      '__proto__',
      'constructor',
    ),
    { maxLength: 40 },
  )
  .map((parts) => parts.join(''));

/**
 * Token soup is mostly refused by the parser; half of these inputs are printed random trees with
 * their spacing disturbed, so properties "for every accepted input" see many accepted inputs.
 */
const acceptedOften = fc.oneof(
  tokenSoup,
  fc.tuple(exprArb, fc.constantFrom('', ' ', '  ')).map(([ast, pad]) =>
    printExpression(ast)
      .replace(/ /g, pad || ' ')
      .replace(/^/, pad),
  ),
);

const env = createMapEnv({
  variables: new Map<string, Value>([
    ['x', 1],
    ['y', 'a'],
    ['object', instanceRef('o')],
  ]),
  properties: new Map([['o', new Map<string, Value>([['location', locationRef('L')]])]]),
  memberships: new Map([['o', ['Box']]]),
  functions: { f: (args) => args.length },
});

describe('property: total functions', () => {
  it('parse never throws and always answers with a result', () => {
    fc.assert(
      fc.property(fc.oneof(fc.string(), fc.string({ unit: 'binary' }), tokenSoup), (source) => {
        const r = parse(source);
        expect(typeof r.ok).toBe('boolean');
        if (!r.ok) {
          expect(r.issues.length).toBeGreaterThan(0);
          for (const i of r.issues) {
            expect(i.code).toMatch(/^[a-z]+(_[a-z]+)*$/);
            expect(i.column).toBeGreaterThanOrEqual(1);
            expect(i.column).toBeLessThanOrEqual(source.length + 1);
          }
        }
      }),
      { numRuns: 2000 },
    );
  });

  it('evaluation, inference and templates never throw on parsed input', () => {
    let accepted = 0;
    let runs = 0;
    fc.assert(
      fc.property(acceptedOften, (source) => {
        runs++;
        const r = parse(source);
        if (r.ok) {
          accepted++;
          const result = evaluate(r.ast, env);
          expect(typeof result.ok).toBe('boolean');
          inferType(r.ast, { x: 'number', y: 'string', object: 'instance' });
          freeVariables(r.ast);
        }
        const t = parseTemplate(source);
        if (t.ok) renderTemplate(t.template, env);
      }),
      { numRuns: 2000 },
    );
    // The property says nothing about inputs the parser refuses: make sure it saw plenty it accepted
    // (token soup alone is accepted about 7 % of the time).
    expect(accepted / runs).toBeGreaterThan(0.3);
  });
});

describe('property: printing', () => {
  it('parse(printExpression(ast)) gives back the same tree', () => {
    fc.assert(
      fc.property(exprArb, (ast) => {
        const printed = printExpression(ast);
        const r = parse(printed);
        if (!r.ok) throw new Error(`printed form does not parse: ${printed}\n${JSON.stringify(r.issues)}`);
        expect(shape(r.ast)).toEqual(shape(ast));
        expect(printExpression(r.ast)).toBe(printed);
      }),
      { numRuns: 3000 },
    );
  });

  it('printing is a fixed point after one parse of arbitrary accepted input', () => {
    let accepted = 0;
    let runs = 0;
    fc.assert(
      fc.property(acceptedOften, (source) => {
        runs++;
        const r = parse(source);
        if (!r.ok) return;
        accepted++;
        const printed = printExpression(r.ast);
        const again = parse(printed);
        expect(again.ok).toBe(true);
        if (again.ok) {
          expect(shape(again.ast)).toEqual(shape(r.ast));
          expect(printExpression(again.ast)).toBe(printed);
        }
      }),
      { numRuns: 2000 },
    );
    expect(accepted / runs).toBeGreaterThan(0.3);
  });

  it('printTemplate round-trips templates', () => {
    const templateArb = fc
      .array(
        fc.oneof(
          fc.string({ maxLength: 8 }).map((text) => text.replace(/[{}]/g, (b) => b + b)),
          exprArb.map((e) => `{${printExpression(e)}}`),
        ),
        { maxLength: 5 },
      )
      .map((parts) => parts.join(''));
    fc.assert(
      fc.property(templateArb, (text) => {
        const t = parseTemplate(text);
        if (!t.ok) throw new Error(`template does not parse: ${text}\n${JSON.stringify(t.issues)}`);
        const printed = printTemplate(t.template);
        const again = parseTemplate(printed);
        expect(again.ok).toBe(true);
        if (again.ok) expect(printTemplate(again.template)).toBe(printed);
      }),
      { numRuns: 500 },
    );
  });
});
