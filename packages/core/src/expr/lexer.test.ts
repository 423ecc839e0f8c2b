import { describe, expect, it } from 'vitest';
import { isKeyword, MAX_EXPRESSION_LENGTH, tokenize, type Token } from './lexer.ts';

function tokens(source: string): readonly Token[] {
  const r = tokenize(source);
  if (!r.ok) throw new Error(`lex failed: ${JSON.stringify(r.issues)}`);
  return r.tokens;
}

function firstIssue(source: string) {
  const r = tokenize(source);
  if (r.ok) throw new Error(`expected a lexical issue for ${source}`);
  return r.issues[0]!;
}

describe('tokenize', () => {
  it('reads integers, decimals and exponents', () => {
    const values = tokens('0 42 3.25 1e3 2.5E-2 1e+21')
      .filter((t) => t.kind === 'number')
      .map((t) => t.kind === 'number' && t.value);
    expect(values).toEqual([0, 42, 3.25, 1000, 0.025, 1e21]);
  });

  it('does not swallow a dot or an e that is not part of the number', () => {
    expect(tokens('1.x').map((t) => t.text)).toEqual(['1', '.', 'x', '']);
    expect(tokens('2e').map((t) => t.kind)).toEqual(['number', 'identifier', 'eof']);
  });

  it('reads strings in both quote styles with all escapes', () => {
    const [a, b] = tokens(`"a\\n\\t\\\\\\"\\'" 'it\\'s "fine"'`);
    expect(a).toMatchObject({ kind: 'string', value: 'a\n\t\\"\'' });
    expect(b).toMatchObject({ kind: 'string', value: `it's "fine"` });
  });

  it('keeps raw newlines and non-ASCII text inside strings', () => {
    expect(tokens('"über\nline ✓"')[0]).toMatchObject({ kind: 'string', value: 'über\nline ✓' });
  });

  it('tells keywords from identifiers', () => {
    const kinds = tokens('and or not is in true false null andy _x location_B').map((t) => t.kind);
    expect(kinds).toEqual([...Array(8).fill('keyword'), 'identifier', 'identifier', 'identifier', 'eof']);
    expect(isKeyword('constructor')).toBe(false);
    expect(isKeyword('in')).toBe(true);
  });

  it('prefers two-character operators', () => {
    expect(
      tokens('a<=b>=c==d!=e&&f||!g<h>i')
        .filter((t) => t.kind === 'punct')
        .map((t) => t.text),
    ).toEqual(['<=', '>=', '==', '!=', '&&', '||', '!', '<', '>']);
  });

  it('reports 1-based columns and lengths, shifted by columnOffset', () => {
    expect(tokens('  foo + "ab"').map((t) => [t.column, t.length])).toEqual([
      [3, 3],
      [7, 1],
      [9, 4],
      [13, 0],
    ]);
    const r = tokenize('x', { columnOffset: 10 });
    expect(r.ok && r.tokens[0]!.column).toBe(11);
  });

  it('rejects stray characters with a hint and the right column', () => {
    expect(firstIssue('a = 1')).toMatchObject({ code: 'unexpected_character', column: 3, length: 1 });
    expect(firstIssue('a = 1').message).toContain("'=='");
    expect(firstIssue('a & b').message).toContain("'and'");
    expect(firstIssue('x # y')).toMatchObject({ code: 'unexpected_character', column: 3 });
    expect(firstIssue('x\u0000')).toMatchObject({ code: 'unexpected_character', column: 2 });
    expect(firstIssue('x\u0000').message).toContain('U+0000');
    expect(firstIssue('😀')).toMatchObject({ code: 'unexpected_character', column: 1, length: 2 });
  });

  it('rejects unterminated strings, unknown escapes and overflowing numbers', () => {
    expect(firstIssue('x + "abc')).toMatchObject({ code: 'unterminated_string', column: 5, length: 4 });
    expect(firstIssue('"abc\\')).toMatchObject({ code: 'unterminated_string', column: 1 });
    expect(firstIssue('"a\\qb"')).toMatchObject({ code: 'invalid_escape', column: 3, length: 2 });
    expect(firstIssue('"a\\qb"').message).toContain('\\q');
    expect(firstIssue('1e999')).toMatchObject({ code: 'number_out_of_range', column: 1, length: 5 });
  });

  it('refuses over-long input before doing any work', () => {
    const issue = firstIssue('a'.repeat(MAX_EXPRESSION_LENGTH + 1));
    expect(issue).toMatchObject({ code: 'too_long', column: 1 });
    expect(tokenize('a'.repeat(MAX_EXPRESSION_LENGTH)).ok).toBe(true);
    expect(tokenize('abc', { maxLength: 2 }).ok).toBe(false);
  });
});
