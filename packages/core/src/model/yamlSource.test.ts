import { describe, expect, it } from 'vitest';
import { dumpYaml, parseYaml } from './yamlSource.ts';

function parsed(text: string) {
  const r = parseYaml({ path: 'm.yaml', text });
  if (!r.ok) throw new Error(r.issue.message);
  return r.parsed;
}

describe('parseYaml: data and the lines it came from', () => {
  it('finds the line of keys, list items and flow entries; a missing path gives its deepest prefix', () => {
    const p = parsed(
      '# head\nnodes:\n  a: { type: end, position: {x: 1, y: 2} }\n  b:\n    steps:\n      - set: x\n        value: "1"\n',
    );
    expect(p.data).toEqual({
      nodes: { a: { type: 'end', position: { x: 1, y: 2 } }, b: { steps: [{ set: 'x', value: '1' }] } },
    });
    expect(p.lineOf([])).toBe(2);
    expect(p.lineOf(['nodes', 'a', 'position', 'y'])).toBe(3);
    expect(p.lineOf(['nodes', 'b', 'steps', 0, 'value'])).toBe(7);
    expect(p.lineOf(['nodes', 'b', 'steps', 3])).toBe(5);
    expect(p.lineOf(['nodes', 'c', 'type'])).toBe(2);
  });

  it('refuses a second document, unresolved aliases and alias bombs, with file and line', () => {
    const issue = (text: string) => {
      const r = parseYaml({ path: 'm.yaml', text });
      return r.ok ? undefined : r.issue;
    };
    expect(issue('a: 1\n---\nb: 2\n')).toMatchObject({
      code: 'yaml_syntax',
      file: 'm.yaml',
      line: 2,
      message: expect.stringContaining('one YAML document'),
    });
    expect(issue('a: *nowhere\n')).toMatchObject({ code: 'yaml_syntax', file: 'm.yaml' });
    const bomb = [
      'a: &a [x, x, x, x, x, x, x, x, x, x]',
      ...Array.from(
        { length: 8 },
        (_, i) =>
          `${String.fromCharCode(98 + i)}: &${String.fromCharCode(98 + i)} [${Array(10)
            .fill(`*${String.fromCharCode(97 + i)}`)
            .join(', ')}]`,
      ),
    ].join('\n');
    expect(issue(bomb)).toMatchObject({ code: 'yaml_syntax', message: expect.stringContaining('alias') });
  });

  it('empty and comment-only files hold no data', () => {
    expect(parsed('').data).toBeUndefined();
    expect(parsed('# nothing yet\n').data).toBeUndefined();
  });
});

describe('dumpYaml: the canonical text', () => {
  it('quotes what other YAML readers would misread, folds long text, keeps key order', () => {
    const text = dumpYaml({
      z: 1,
      on: 'off',
      n: '12',
      y: 2,
      t: 'line\n',
      long: 'word '.repeat(30).trim(),
      list: ['a'],
    });
    expect(text).toBe(
      `z: 1\n"on": "off"\nn: "12"\ny: 2\nt: "line\\n"\nlong: >-\n  ${'word '.repeat(23).trim()}\n  ${'word '.repeat(7).trim()}\nlist:\n  - a\n`,
    );
  });
});
