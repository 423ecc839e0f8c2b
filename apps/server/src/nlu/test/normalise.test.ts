import { describe, expect, it } from 'vitest';
import { foldWord, normaliseWord, tokenise } from '../embedded/normalise.ts';
import { allowedEdits, damerauLevenshtein } from '../embedded/edit-distance.ts';
import { hashString, Prng } from '../embedded/prng.ts';

describe('normalise', () => {
  it('tokenises on non-word characters and keeps offsets into the original text', () => {
    const text = 'Bring mir das "EdelGold B-", bitte!';
    const tokens = tokenise(text);
    expect(tokens.map((t) => t.norm)).toEqual(['bring', 'mir', 'das', 'edelgold', 'b', 'bitte']);
    for (const t of tokens) expect(text.slice(t.start, t.end).toLowerCase()).toBe(t.norm);
  });

  it('folds umlauts and ß, strips Latin accents, keeps other scripts intact', () => {
    expect(foldWord('größe')).toBe('groesse');
    expect(foldWord('kühlkörper')).toBe('kuehlkoerper');
    expect(foldWord('café')).toBe('cafe');
    expect(foldWord('हिन्दी')).toBe('हिन्दी');
  });

  it('applies NFKC per token without breaking offsets (full-width, ligatures, decomposed umlauts)', () => {
    const text = 'ＢＲＩＮＧ the ﬁle Gru\u0308n';
    const tokens = tokenise(text);
    expect(tokens.map((t) => t.norm)).toEqual(['bring', 'the', 'file', 'grün']);
    expect(tokens[3]!.folded).toBe('gruen');
    expect(text.slice(tokens[3]!.start, tokens[3]!.end)).toBe('Gru\u0308n');
    expect(normaliseWord('½')).toBe('12');
  });

  it('counts offsets in UTF-16 code units after astral characters', () => {
    const text = '🤖 bring';
    expect(tokenise(text)[0]).toMatchObject({ start: 3, end: 8 });
  });
});

describe('Damerau–Levenshtein (optimal string alignment)', () => {
  it('counts a transposition as one edit', () => {
    expect(damerauLevenshtein('edelglod', 'edelgold', 2)).toBe(1);
    expect(damerauLevenshtein('brnig', 'bring', 2)).toBe(1);
  });

  it('counts insertions, deletions and substitutions', () => {
    expect(damerauLevenshtein('uhrwrk', 'uhrwerk', 2)).toBe(1);
    expect(damerauLevenshtein('kitten', 'sitting', 5)).toBe(3);
    expect(damerauLevenshtein('', 'abc', 5)).toBe(3);
    expect(damerauLevenshtein('same', 'same', 0)).toBe(0);
  });

  it('stops early and reports max + 1 beyond the budget', () => {
    expect(damerauLevenshtein('abcdef', 'uvwxyz', 1)).toBe(2);
    expect(damerauLevenshtein('a', 'abcdef', 2)).toBe(3);
  });

  it('tolerates no edit below 4 letters, 1 for 4–7 and 2 from 8', () => {
    expect([3, 4, 7, 8, 12].map(allowedEdits)).toEqual([0, 1, 1, 2, 2]);
  });
});

describe('Prng', () => {
  it('is reproducible from its seed and uniform enough for shuffling', () => {
    const a = new Prng(42);
    const b = new Prng(42);
    const xs = Array.from({ length: 1000 }, () => a.next());
    expect(xs).toEqual(Array.from({ length: 1000 }, () => b.next()));
    expect(Math.min(...xs)).toBeGreaterThanOrEqual(0);
    expect(Math.max(...xs)).toBeLessThan(1);
    const mean = xs.reduce((s, x) => s + x, 0) / xs.length;
    expect(mean).toBeGreaterThan(0.45);
    expect(mean).toBeLessThan(0.55);
    expect(new Prng(1).shuffle([1, 2, 3, 4, 5]).sort()).toEqual([1, 2, 3, 4, 5]);
    expect(hashString('de')).not.toBe(hashString('en'));
  });
});
