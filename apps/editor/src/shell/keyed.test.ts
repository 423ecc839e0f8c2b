import { describe, expect, it } from 'vitest';
import { keyed } from './keyed.ts';

describe('keyed', () => {
  it("keys rows by their text, repeats apart, and keeps a row's key when an earlier row goes", () => {
    const rows = keyed(['a', 'b', 'a', 'a'], (s) => s);
    expect(rows.map((r) => r.key)).toEqual(['a', 'b', 'a#2', 'a#3']);
    expect(rows.map((r) => r.index)).toEqual([0, 1, 2, 3]);
    expect(keyed(['b', 'c'], (s) => s).map((r) => r.key)).toEqual(
      keyed(['a', 'b', 'c'], (s) => s)
        .slice(1)
        .map((r) => r.key),
    );
  });
});
