import { describe, expect, it } from 'vitest';
import { createMapEnv, exprFailure, instanceRef, locationRef, type Value } from './evaluate.ts';
import { formatValue, parseTemplate, printTemplate, renderTemplate, type Template } from './template.ts';

function tpl(text: string): Template {
  const r = parseTemplate(text);
  if (!r.ok) throw new Error(`template failed: ${JSON.stringify(r.issues)}`);
  return r.template;
}

function issues(text: string) {
  const r = parseTemplate(text);
  if (r.ok) throw new Error(`expected issues for ${text}`);
  return r.issues;
}

const env = createMapEnv({
  variables: new Map<string, Value>([
    ['object', instanceRef('EdelGold B-')],
    ['count', 3],
    ['ratio', 0.1 + 0.2],
    ['items', [1, 'two', locationRef('Storage')]],
    ['nothing', null],
  ]),
  properties: new Map([
    [
      'EdelGold B-',
      new Map<string, Value>([
        ['location', locationRef('Storage')],
        ['weight', 2.5],
      ]),
    ],
  ]),
  functions: { fail: () => exprFailure('no') },
});

function render(text: string): string {
  const r = renderTemplate(tpl(text), env);
  if (!r.ok) throw new Error(`render failed: ${JSON.stringify(r.issues)}`);
  return r.text;
}

describe('parseTemplate', () => {
  it('splits text and expressions', () => {
    const t = tpl('The {object} is at {object.location}');
    expect(t.segments.map((s) => (s.kind === 'text' ? s.text : `<${s.source}>`))).toEqual([
      'The ',
      '<object>',
      ' is at ',
      '<object.location>',
    ]);
    expect(t.segments[1]).toMatchObject({
      kind: 'expression',
      column: 5,
      length: 8,
      expr: { kind: 'variable', column: 6 },
    });
  });

  it('treats {{ and }} as literal braces', () => {
    expect(tpl('a {{b}} c')).toEqual({ segments: [{ kind: 'text', text: 'a {b} c' }] });
    expect(tpl('{{{count}}}').segments.map((s) => s.kind)).toEqual(['text', 'expression', 'text']);
    expect(render('{{{count}}}')).toBe('{3}');
  });

  it('does not end a placeholder at a brace inside a string literal', () => {
    expect(render('{"}" + "{"}')).toBe('}{');
    expect(render("{'a\\'}'}")).toBe("a'}");
  });

  it('reports brace and expression issues with template columns, all at once', () => {
    expect(issues('a } b')).toMatchObject([{ code: 'unmatched_brace', column: 3 }]);
    expect(issues('Hello {name')).toMatchObject([{ code: 'unclosed_placeholder', column: 7 }]);
    expect(issues('x {} y')).toMatchObject([{ code: 'empty_placeholder', column: 3, length: 2 }]);
    expect(issues('x { } y')).toMatchObject([{ code: 'empty_placeholder' }]);
    expect(issues('ab {1 +} {x y}')).toMatchObject([
      { code: 'unexpected_end', column: 8 },
      { code: 'unexpected_token', column: 13 },
    ]);
    expect(issues('{"oops}')).toMatchObject([{ code: 'unclosed_placeholder', column: 1 }]);
  });

  it('honours columnOffset for templates embedded in larger text', () => {
    expect(parseTemplate('{1 +}', { columnOffset: 10 })).toMatchObject({ ok: false, issues: [{ column: 15 }] });
  });

  it('limits the template length', () => {
    expect(issues('x'.repeat(20_000))).toMatchObject([{ code: 'too_long' }]);
    expect(issues(`{${'('.repeat(5000)}}`)).toMatchObject([{ code: 'too_deep' }]);
  });
});

describe('renderTemplate', () => {
  it('renders refs as ids, lists joined, numbers plainly', () => {
    expect(render('The {object} is at {object.location}')).toBe('The EdelGold B- is at Storage');
    expect(render('{count} items: {items}')).toBe('3 items: 1, two, Storage');
    expect(render('{object.weight * 2} kg, {ratio}, {count / 2}, {1.50}')).toBe('5 kg, 0.3, 1.5, 1.5');
    expect(render('{nothing} {count > 1} {[]}')).toBe('null true ');
    expect(render('plain')).toBe('plain');
    expect(render('')).toBe('');
  });

  it('accepts a custom formatter', () => {
    const r = renderTemplate(tpl('{object} / {count}'), env, (v) => `[${formatValue(v)}]`);
    expect(r).toEqual({ ok: true, text: '[EdelGold B-] / [3]' });
  });

  it('reports the runtime issues of every placeholder with template columns', () => {
    const r = renderTemplate(tpl('A {missing} and {object.size} and {fail()}'), env);
    expect(r).toMatchObject({
      ok: false,
      issues: [
        { code: 'unknown_variable', column: 4, length: 7 },
        { code: 'unknown_property', column: 25, length: 4 },
        { code: 'function_failed', column: 36 },
      ],
    });
  });
});

describe('formatValue', () => {
  it('formats every value kind', () => {
    expect(formatValue(null)).toBe('null');
    expect(formatValue(false)).toBe('false');
    expect(formatValue(2)).toBe('2');
    expect(formatValue(2.5)).toBe('2.5');
    expect(formatValue(-0.000001)).toBe('-0.000001');
    expect(formatValue(1e21)).toBe('1e+21');
    expect(formatValue('x')).toBe('x');
    expect(formatValue(instanceRef('r1'))).toBe('r1');
    expect(formatValue([1, [2, 3]])).toBe('1, 2, 3');
  });
});

describe('printTemplate', () => {
  it('round-trips text with braces and canonical expressions', () => {
    const text = 'Put {{ {object} }} at {object.location&&true} ({count+1})';
    const printed = printTemplate(tpl(text));
    expect(printed).toBe('Put {{ {object} }} at {object.location and true} ({count + 1})');
    expect(printTemplate(tpl(printed))).toBe(printed);
  });
});
