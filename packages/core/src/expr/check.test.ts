import { describe, expect, it } from 'vitest';
import {
  freeVariables,
  inferType,
  referencedConcepts,
  referencedFunctions,
  type ExprType,
  type VariableTypes,
} from './check.ts';
import { parse, type Expr } from './parser.ts';

function ast(source: string): Expr {
  const r = parse(source);
  if (!r.ok) throw new Error(`parse failed for ${source}: ${JSON.stringify(r.issues)}`);
  return r.ast;
}

const types: VariableTypes = {
  count: 'number',
  name: 'string',
  flag: 'boolean',
  object: 'instance',
  location_B: 'location',
  items: 'list',
  nothing: 'null',
};

function infer(source: string, vars: VariableTypes = types) {
  return inferType(ast(source), vars);
}

describe('name collection', () => {
  const e = ast(
    'object.colour == name and f(count, object) and g() or object is Box and x is not Station and y is Box or f(z)',
  );

  it('lists free variables once, in order of first use', () => {
    expect(freeVariables(e)).toEqual(['object', 'name', 'count', 'x', 'y', 'z']);
  });

  it('lists concepts after is / is not', () => {
    expect(referencedConcepts(e)).toEqual(['Box', 'Station']);
    expect(referencedConcepts(ast('x is "Big box"'))).toEqual(['Big box']);
  });

  it('lists called functions', () => {
    expect(referencedFunctions(e)).toEqual(['f', 'g']);
  });

  it('ignores property names, which are not variables', () => {
    expect(freeVariables(ast('a.b.c["d"]'))).toEqual(['a']);
    expect(freeVariables(ast('1 + 2'))).toEqual([]);
  });

  it('walks very deep hand-built trees without recursion', () => {
    let deep: Expr = { kind: 'variable', name: 'v', column: 1, length: 1 };
    for (let i = 0; i < 100_000; i++) deep = { kind: 'unary', operator: '-', operand: deep, column: 1, length: 1 };
    expect(freeVariables(deep)).toEqual(['v']);
  });
});

describe('inferType', () => {
  const resultTypes: [string, ExprType][] = [
    ['1', 'number'],
    ['"a"', 'string'],
    ['true', 'boolean'],
    ['null', 'null'],
    ['[1]', 'list'],
    ['count', 'number'],
    ['object', 'instance'],
    ['location_B', 'location'],
    ['undeclared', 'unknown'],
    ['object.colour', 'unknown'],
    ['count + 1', 'number'],
    ['name + "s"', 'string'],
    ['items + [1]', 'list'],
    ['object.weight + 1', 'number'],
    ['"x" + object.colour', 'string'],
    ['object.a + object.b', 'unknown'],
    ['count * 2 - 1', 'number'],
    ['-object.weight', 'number'],
    ['count < 3', 'boolean'],
    ['object == location_B', 'boolean'],
    ['object is Box', 'boolean'],
    ['1 in items', 'boolean'],
    ['flag and not flag', 'boolean'],
    ['f(1)', 'unknown'],
  ];
  for (const [source, type] of resultTypes) {
    it(`${source} : ${type}`, () => expect(infer(source)).toEqual({ type, issues: [] }));
  }

  it('reports certain mismatches with their columns', () => {
    const r = infer('count + "a"');
    expect(r.type).toBe('unknown');
    expect(r.issues).toEqual([
      {
        code: 'type_mismatch',
        message: "Operator '+' expects two numbers, two strings or two lists, but got number and string",
        column: 1,
        length: 11,
      },
    ]);
    expect(infer('flag + 1').issues).toMatchObject([{ code: 'type_mismatch' }]);
    expect(infer('object + object.x').issues).toMatchObject([{ code: 'type_mismatch' }]);
    expect(infer('name * 2').issues).toMatchObject([{ code: 'type_mismatch' }]);
    expect(infer('count < name').issues).toMatchObject([{ code: 'type_mismatch' }]);
    expect(infer('flag < object.x').issues).toMatchObject([{ code: 'type_mismatch' }]);
    expect(infer('-name').issues).toMatchObject([{ code: 'type_mismatch' }]);
    expect(infer('1 in name').issues).toMatchObject([{ code: 'type_mismatch', column: 6 }]);
    expect(infer('flag and count').issues).toMatchObject([{ code: 'type_mismatch', column: 10, length: 5 }]);
    expect(infer('not count').issues).toMatchObject([{ code: 'type_mismatch', column: 5 }]);
  });

  it('stays silent when data could make it work', () => {
    for (const source of [
      'object.colour < 3',
      'object.x + 1',
      'undeclared and flag',
      'object.a in object.b',
      'not object.ok',
      'count == name',
    ]) {
      expect(infer(source).issues).toEqual([]);
    }
  });

  it('reports member access and is on values that cannot be instances', () => {
    expect(infer('count.colour').issues).toMatchObject([{ code: 'not_an_instance', column: 1, length: 12 }]);
    expect(infer('name is Box').issues).toMatchObject([{ code: 'not_an_instance', column: 1, length: 4 }]);
    expect(infer('location_B.capacity').issues).toEqual([]);
    expect(infer('location_B is Station').issues).toEqual([]);
  });

  it('reports division by a literal zero', () => {
    expect(infer('count / 0').issues).toMatchObject([{ code: 'division_by_zero' }]);
    expect(infer('count % 0.0').issues).toMatchObject([{ code: 'division_by_zero' }]);
    expect(infer('count / (count - 3)').issues).toEqual([]);
  });

  it('collects every issue, not just the first', () => {
    expect(infer('(count + "a") and (name - 1 > 0) and not 3').issues.map((i) => i.code)).toEqual([
      'type_mismatch',
      'type_mismatch',
      'type_mismatch',
    ]);
  });

  it('accepts maps and only own record properties for variable types', () => {
    expect(inferType(ast('count + 1'), new Map([['count', 'string' as ExprType]])).issues).toHaveLength(1);
    // `constructor` is Object's function on a record's prototype; it must not be mistaken for a type.
    expect(infer('constructor + 1', {})).toEqual({ type: 'number', issues: [] });
    expect(infer('toString', {})).toEqual({ type: 'unknown', issues: [] });
  });

  it('uses declared function result types', () => {
    expect(inferType(ast('len(items) + "x"'), types, { functionTypes: { len: 'number' } }).issues).toMatchObject([
      { code: 'type_mismatch' },
    ]);
    expect(inferType(ast('toString() + 1'), types, { functionTypes: {} }).type).toBe('number');
  });

  it('reports too_deep once for hand-built deep trees', () => {
    let deep: Expr = { kind: 'literal', value: 1, column: 1, length: 1 };
    for (let i = 0; i < 100_000; i++) deep = { kind: 'unary', operator: '-', operand: deep, column: 1, length: 1 };
    expect(inferType(deep, {}).issues).toMatchObject([{ code: 'too_deep' }]);
  });
});
