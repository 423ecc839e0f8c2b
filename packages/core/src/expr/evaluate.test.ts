import { describe, expect, it } from 'vitest';
import {
  createMapEnv,
  evaluate,
  evaluateCondition,
  evaluateSource,
  exprFailure,
  instanceRef,
  isValue,
  locationRef,
  valueEquals,
  type ExprEnv,
  type ExprFunction,
  type InstanceRef,
  type LocationRef,
  type Value,
} from './evaluate.ts';
import { MAX_EXPRESSION_DEPTH, parse, type Expr } from './parser.ts';

const box1 = instanceRef('box 1');
const box2 = instanceRef('box 2');
const storage = locationRef('Storage');

const functions: Record<string, ExprFunction> = {
  max: (args) =>
    args.every((a) => typeof a === 'number') ? Math.max(...(args as number[])) : exprFailure('max needs numbers'),
  len: (args) => (Array.isArray(args[0]) ? args[0].length : exprFailure('len needs a list')),
  broken: () => ({ not: 'a value' }) as unknown as Value,
};

const env = createMapEnv({
  variables: new Map<string, Value>([
    ['count', 3],
    ['half', 0.5],
    ['name', 'gold'],
    ['flag', true],
    ['nothing', null],
    ['object', box1],
    ['other', box2],
    ['object_again', instanceRef('box 1')],
    ['location_B', storage],
    ['items', [1, 'two', box1]],
  ]),
  properties: new Map([
    [
      'box 1',
      new Map<string, Value>([
        ['colour', 'red'],
        ['weight', 2.5],
        ['location', storage],
        ['storage place', 'shelf 3'],
      ]),
    ],
    ['Storage', new Map<string, Value>([['capacity', 10]])],
  ]),
  memberships: new Map([
    ['box 1', ['Box', 'Container', 'Thing']],
    ['Storage', ['Station', 'Thing']],
  ]),
  concepts: ['Box', 'Container', 'Thing', 'Station', 'Robot'],
  functions,
});

function run(source: string, e: ExprEnv = env): Value {
  const r = evaluateSource(source, e);
  if (!r.ok) throw new Error(`evaluation of ${source} failed: ${JSON.stringify(r.issues)}`);
  return r.value;
}

function fails(source: string, e: ExprEnv = env) {
  const r = evaluateSource(source, e);
  if (r.ok) throw new Error(`expected ${source} to fail, got ${JSON.stringify(r.value)}`);
  expect(r.issues).toHaveLength(1);
  return r.issues[0]!;
}

describe('evaluate: literals, variables, lists', () => {
  it('evaluates literals and variables', () => {
    expect(run('1.5')).toBe(1.5);
    expect(run('"a"')).toBe('a');
    expect(run('null')).toBeNull();
    expect(run('count')).toBe(3);
    expect(run('object')).toEqual(box1);
    expect(run('[count, name, [nothing]]')).toEqual([3, 'gold', [null]]);
  });
});

describe('evaluate: arithmetic', () => {
  it('computes with the usual precedence', () => {
    expect(run('1 + 2 * 3')).toBe(7);
    expect(run('(1 + 2) * 3')).toBe(9);
    expect(run('10 - 4 - 3')).toBe(3);
    expect(run('16 / 4 / 2')).toBe(2);
    expect(run('7 / 2')).toBe(3.5);
    expect(run('7 % 4')).toBe(3);
    expect(run('-7 % 4')).toBe(-3); // remainder keeps the sign of the dividend
    expect(run('-count + 1')).toBe(-2);
    expect(run('- -count')).toBe(3);
    expect(run('half * count')).toBe(1.5);
  });

  it('concatenates strings and lists with +', () => {
    expect(run('name + " " + "housing"')).toBe('gold housing');
    expect(run('[1] + [2, 3]')).toEqual([1, 2, 3]);
  });

  it('rejects mixed or non-numeric operands as type_mismatch', () => {
    const i = fails('count + "a"');
    expect(i).toMatchObject({ code: 'type_mismatch', column: 1, length: 11 });
    expect(i.message).toBe("Operator '+' expects two numbers, two strings or two lists, but got number and string");
    expect(fails('"a" - "b"')).toMatchObject({ code: 'type_mismatch' });
    expect(fails('true * 2')).toMatchObject({ code: 'type_mismatch' });
    expect(fails('object + 1').message).toContain('instance and number');
    expect(fails('-name')).toMatchObject({ code: 'type_mismatch', column: 1 });
    expect(fails('null + 1')).toMatchObject({ code: 'type_mismatch' });
  });

  it('reports division by zero for / and %', () => {
    expect(fails('count / 0')).toMatchObject({ code: 'division_by_zero', column: 1, length: 9 });
    expect(fails('1 + count % (count - 3)')).toMatchObject({ code: 'division_by_zero', column: 5 });
  });

  it('reports overflow instead of producing Infinity', () => {
    expect(fails('1e308 * 10')).toMatchObject({ code: 'number_out_of_range' });
    expect(fails('1e308 + 1e308')).toMatchObject({ code: 'number_out_of_range' });
  });
});

describe('evaluate: comparison and equality', () => {
  it('orders numbers and strings', () => {
    expect(run('1 < 2')).toBe(true);
    expect(run('2 <= 2')).toBe(true);
    expect(run('3 > 4')).toBe(false);
    expect(run('4 >= 5')).toBe(false);
    expect(run('"apple" < "banana"')).toBe(true);
    expect(run('"B" < "a"')).toBe(true); // code units, not locale
  });

  it('refuses to order mixed types', () => {
    expect(fails('1 < "2"')).toMatchObject({ code: 'type_mismatch' });
    expect(fails('object < other')).toMatchObject({ code: 'type_mismatch' });
    expect(fails('null >= 0')).toMatchObject({ code: 'type_mismatch' });
  });

  it('compares any values structurally with == and !=', () => {
    expect(run('1 == 1.0')).toBe(true);
    expect(run('1 == "1"')).toBe(false);
    expect(run('nothing == null')).toBe(true);
    expect(run('count != 3')).toBe(false);
    expect(run('[1, [2, "x"]] == [1, [2, "x"]]')).toBe(true);
    expect(run('[1, 2] == [2, 1]')).toBe(false);
    expect(run('[1] == 1')).toBe(false);
  });

  it('compares refs by kind and id, never equal to strings', () => {
    expect(run('object == object_again')).toBe(true);
    expect(run('object == other')).toBe(false);
    expect(run('object == "box 1"')).toBe(false);
    expect(run('object != "box 1"')).toBe(true);
    expect(run('object.location == location_B')).toBe(true);
    expect(valueEquals(instanceRef('Storage'), locationRef('Storage'))).toBe(false);
    expect(valueEquals(locationRef('Storage'), locationRef('Storage'))).toBe(true);
    expect(valueEquals([instanceRef('a')], [instanceRef('a')])).toBe(true);
  });
});

describe('evaluate: logic', () => {
  it('implements and, or, not with both spellings', () => {
    for (const [a, b] of [
      [true, true],
      [true, false],
      [false, true],
      [false, false],
    ] as const) {
      expect(run(`${a} and ${b}`)).toBe(a && b);
      expect(run(`${a} && ${b}`)).toBe(a && b);
      expect(run(`${a} or ${b}`)).toBe(a || b);
      expect(run(`${a} || ${b}`)).toBe(a || b);
    }
    expect(run('not flag')).toBe(false);
    expect(run('!flag')).toBe(false);
    expect(run('not not flag')).toBe(true);
    expect(run('not count == 3')).toBe(false);
  });

  it('short-circuits so the right side may be guarded', () => {
    expect(run('false and undefined_thing')).toBe(false);
    expect(run('true or 1 / 0 == 1')).toBe(true);
    expect(run('nothing != null and nothing.colour == "red"')).toBe(false);
  });

  it('requires booleans and points at the offending operand', () => {
    expect(fails('count and flag')).toMatchObject({ code: 'type_mismatch', column: 1, length: 5 });
    expect(fails('flag and count')).toMatchObject({ code: 'type_mismatch', column: 10, length: 5 });
    expect(fails('flag and count').message).toBe("Operator 'and' expects a boolean, but got number");
    expect(fails('false or "yes"')).toMatchObject({ code: 'type_mismatch', column: 10 });
    expect(fails('not name')).toMatchObject({ code: 'type_mismatch', column: 5 });
    expect(fails('nothing or true')).toMatchObject({ code: 'type_mismatch' });
  });
});

describe('evaluate: in', () => {
  it('tests list membership structurally', () => {
    expect(run('1 in items')).toBe(true);
    expect(run('"two" in items')).toBe(true);
    expect(run('object_again in items')).toBe(true);
    expect(run('"box 1" in items')).toBe(false);
    expect(run('3 in items')).toBe(false);
    expect(run('3 not in items')).toBe(true);
    expect(run('[1] in [[1], [2]]')).toBe(true);
    expect(run('1 in []')).toBe(false);
  });

  it('needs a list on the right', () => {
    expect(fails('"o" in name')).toMatchObject({ code: 'type_mismatch', column: 8, length: 4 });
    expect(fails('1 not in 1')).toMatchObject({ code: 'type_mismatch' });
  });
});

describe('evaluate: is / is not', () => {
  it('asks the environment for concept membership', () => {
    expect(run('object is Box')).toBe(true);
    expect(run('object is Container')).toBe(true);
    expect(run('object is Robot')).toBe(false);
    expect(run('object is not Robot')).toBe(true);
    expect(run('object is not Box')).toBe(false);
    expect(run('other is Box')).toBe(false);
  });

  it('treats locations as instances', () => {
    expect(run('location_B is Station')).toBe(true);
    expect(run('object.location is Station and object.location is not Box')).toBe(true);
  });

  it('reports unknown concepts when the environment knows its concepts', () => {
    const i = fails('object is Boxx');
    expect(i).toMatchObject({ code: 'unknown_concept', column: 11, length: 4 });
    expect(i.message).toBe("Unknown concept 'Boxx'");
    const lenient = createMapEnv({ variables: new Map([['o', box1]]) });
    expect(run('o is Boxx', lenient)).toBe(false);
  });

  it('needs an instance or location on the left', () => {
    expect(fails('name is Box')).toMatchObject({ code: 'not_an_instance', column: 1, length: 4 });
    expect(fails('nothing is Box').message).toContain('got null');
    expect(fails('"box 1" is Box')).toMatchObject({ code: 'not_an_instance' });
  });

  it('passes id, concept and ref to isA', () => {
    const calls: unknown[][] = [];
    const spy: ExprEnv = {
      getVariable: () => storage,
      getProperty: () => undefined,
      isA: (...args) => {
        calls.push(args);
        return true;
      },
    };
    expect(run('here is "Charging station"', spy)).toBe(true);
    expect(calls).toEqual([['Storage', 'Charging station', storage]]);
  });
});

describe('evaluate: member access', () => {
  it('reads knowledge-base properties through getProperty', () => {
    expect(run('object.colour')).toBe('red');
    expect(run('object.weight * 2')).toBe(5);
    expect(run('object["storage place"]')).toBe('shelf 3');
    expect(run('object.location.capacity')).toBe(10);
    expect(run('location_B.capacity')).toBe(10);
  });

  it('delegates LocationRef access to getProperty with the location id and the ref', () => {
    const calls: [string, string, InstanceRef | LocationRef][] = [];
    const spy: ExprEnv = {
      getVariable: () => storage,
      getProperty: (id, property, target) => {
        calls.push([id, property, target]);
        return 1;
      },
      isA: () => false,
    };
    expect(run('loc.capacity', spy)).toBe(1);
    expect(calls).toEqual([['Storage', 'capacity', storage]]);
  });

  it('reports unknown properties at the property name', () => {
    const i = fails('object.colour == object.size');
    expect(i).toMatchObject({ code: 'unknown_property', column: 25, length: 4 });
    expect(i.message).toBe("'box 1' has no property 'size'");
    expect(fails('object["no such"]')).toMatchObject({ code: 'unknown_property', column: 8, length: 9 });
  });

  it('reports member access on non-instances', () => {
    const i = fails('count.colour');
    expect(i).toMatchObject({ code: 'not_an_instance', column: 1, length: 12 });
    expect(i.message).toBe("Reading property 'colour' needs an instance or a location, but got number");
    expect(fails('nothing.colour')).toMatchObject({ code: 'not_an_instance' });
    expect(fails('items.length')).toMatchObject({ code: 'not_an_instance' });
    expect(fails('name.length')).toMatchObject({ code: 'not_an_instance' });
  });
});

describe('evaluate: unknown variables', () => {
  it('reports the name and column', () => {
    const i = fails('count + 2 * missing_thing');
    expect(i).toMatchObject({ code: 'unknown_variable', column: 13, length: 13 });
    expect(i.message).toBe("Unknown variable 'missing_thing'");
  });
});

describe('evaluate: function calls', () => {
  it('calls whitelisted host functions with evaluated arguments', () => {
    expect(run('max(1, count, 2)')).toBe(3);
    expect(run('len(items) + 1')).toBe(4);
  });

  it('reports unknown functions at the callee, as data', () => {
    const i = fails('1 + nope(2)');
    expect(i).toMatchObject({ code: 'unknown_function', column: 5, length: 4 });
    expect(i.message).toBe("Unknown function 'nope'");
    expect(fails('f()', createMapEnv({}))).toMatchObject({ code: 'unknown_function' });
  });

  it('turns host failures and malformed results into issues', () => {
    const i = fails('max(1, "a")');
    expect(i).toMatchObject({ code: 'function_failed', column: 1, length: 11 });
    expect(i.message).toBe("Function 'max' failed: max needs numbers");
    expect(fails('broken()')).toMatchObject({ code: 'invalid_value' });
  });

  it('gives functions a frozen argument list', () => {
    let seen: readonly Value[] = [];
    const e = createMapEnv({
      functions: {
        keep: (args) => {
          seen = args;
          return null;
        },
      },
    });
    run('keep(1, [2])', e);
    expect(seen).toEqual([1, [2]]);
    expect(Object.isFrozen(seen)).toBe(true);
  });
});

describe('evaluate: host values are validated', () => {
  const hostile: ExprEnv = {
    getVariable: (name) =>
      (({ fn: () => 1, nan: Number.NaN, obj: { a: 1 }, inf: Infinity, undef: [undefined] }) as Record<string, unknown>)[
        name
      ] as Value,
    getProperty: () => ({ ref: 'robot', id: 'r' }) as unknown as Value,
    isA: () => false,
  };
  for (const name of ['fn', 'nan', 'obj', 'inf', 'undef']) {
    it(`rejects ${name}`, () => expect(fails(name, hostile)).toMatchObject({ code: 'invalid_value' }));
  }

  it('rejects cyclic lists instead of overflowing', () => {
    const cyclic: unknown[] = [];
    cyclic.push(cyclic);
    expect(isValue(cyclic)).toBe(false);
    const e: ExprEnv = { getVariable: () => cyclic as Value, getProperty: () => undefined, isA: () => false };
    expect(fails('x', e)).toMatchObject({ code: 'invalid_value' });
  });
});

describe('evaluate: no JavaScript property access driven by model text', () => {
  // A deliberately naive host: its data are plain objects. Only own properties must ever be read.
  function recordingEnv() {
    const propertyCalls: [string, string][] = [];
    const variableCalls: string[] = [];
    const e: ExprEnv = {
      getVariable: (name) => {
        variableCalls.push(name);
        return name === 'x' ? box1 : undefined;
      },
      getProperty: (id, property) => {
        propertyCalls.push([id, property]);
        return undefined;
      },
      isA: () => false,
      functions: { ok: () => 1 },
    };
    return { e, propertyCalls, variableCalls };
  }

  for (const prop of ['__proto__', 'constructor', 'prototype', 'toString', 'hasOwnProperty', '__defineGetter__']) {
    it(`x.${prop} and x["${prop}"] only reach getProperty`, () => {
      const { e, propertyCalls } = recordingEnv();
      expect(fails(`x.${prop}`, e)).toMatchObject({ code: 'unknown_property' });
      expect(fails(`x["${prop}"]`, e)).toMatchObject({ code: 'unknown_property' });
      expect(propertyCalls).toEqual([
        ['box 1', prop],
        ['box 1', prop],
      ]);
    });
  }

  it('looks variables up through getVariable only', () => {
    const { e, variableCalls } = recordingEnv();
    expect(fails('constructor', e)).toMatchObject({ code: 'unknown_variable' });
    expect(fails('__proto__', e)).toMatchObject({ code: 'unknown_variable' });
    expect(variableCalls).toEqual(['constructor', '__proto__']);
    // The map-based environment is not fooled either.
    expect(fails('constructor')).toMatchObject({ code: 'unknown_variable' });
    expect(fails('object.constructor')).toMatchObject({ code: 'unknown_property' });
    expect(fails('object.__proto__')).toMatchObject({ code: 'unknown_property' });
  });

  it('only calls own, whitelisted functions', () => {
    const { e } = recordingEnv();
    for (const name of ['constructor', 'toString', 'hasOwnProperty', 'valueOf', '__proto__', '__lookupGetter__']) {
      expect(fails(`${name}("x")`, e)).toMatchObject({ code: 'unknown_function' });
    }
    const inherited = Object.create({ evil: () => 'pwned' }) as Record<string, ExprFunction>;
    const e2 = createMapEnv({ functions: inherited });
    expect(fails('evil()', e2)).toMatchObject({ code: 'unknown_function' });
    const notAFunction = createMapEnv({ functions: { value: 42 } as unknown as Record<string, ExprFunction> });
    expect(fails('value()', notAFunction)).toMatchObject({ code: 'unknown_function' });
  });

  it('leaves Object.prototype untouched', () => {
    const { e } = recordingEnv();
    for (const s of [
      'x.__proto__.polluted',
      'x["__proto__"]["polluted"]',
      'x.constructor.prototype',
      '__proto__.polluted',
    ]) {
      evaluateSource(s, e);
      evaluateSource(s, env);
    }
    expect(({} as Record<string, unknown>)['polluted']).toBeUndefined();
    expect(Object.getOwnPropertyNames(Object.prototype)).not.toContain('polluted');
  });
});

describe('evaluate: depth limit', () => {
  function deepNot(depth: number): Expr {
    let e: Expr = { kind: 'literal', value: true, column: 1, length: 4 };
    for (let i = 0; i < depth; i++) e = { kind: 'unary', operator: 'not', operand: e, column: 1, length: 1 };
    return e;
  }

  it('refuses hand-built trees deeper than the limit instead of overflowing the stack', () => {
    const r = evaluate(deepNot(100_000), env);
    expect(r).toMatchObject({ ok: false, issues: [{ code: 'too_deep' }] });
  });

  it('evaluates trees at the limit', () => {
    expect(evaluate(deepNot(MAX_EXPRESSION_DEPTH - 1), env)).toEqual({
      ok: true,
      value: MAX_EXPRESSION_DEPTH % 2 !== 0,
    });
    expect(evaluate(deepNot(MAX_EXPRESSION_DEPTH), env).ok).toBe(false);
    expect(evaluate(deepNot(5), env, { maxDepth: 5 }).ok).toBe(false);
  });

  it('evaluates whatever the parser accepts', () => {
    const parsed = parse(`1${'+1'.repeat(MAX_EXPRESSION_DEPTH - 1)}`);
    if (!parsed.ok) throw new Error('should parse');
    expect(evaluate(parsed.ast, env)).toEqual({ ok: true, value: MAX_EXPRESSION_DEPTH });
  });
});

describe('evaluateCondition', () => {
  it('returns booleans and rejects other results', () => {
    const ok = parse('object is Box');
    const bad = parse('count + 1');
    if (!ok.ok || !bad.ok) throw new Error('should parse');
    expect(evaluateCondition(ok.ast, env)).toEqual({ ok: true, value: true });
    expect(evaluateCondition(bad.ast, env)).toMatchObject({
      ok: false,
      issues: [
        { code: 'type_mismatch', message: 'A condition expects a boolean, but got number', column: 1, length: 9 },
      ],
    });
  });
});

describe('evaluateSource', () => {
  it('returns parse issues unchanged', () => {
    expect(evaluateSource('1 +', env)).toMatchObject({ ok: false, issues: [{ code: 'unexpected_end' }] });
  });
});
