import { describe, expect, it } from 'vitest';
import { foldWord, normalizeWord, tokenize } from './tokens.ts';
import { allowedEdits, editDistance, typoDistance } from './editDistance.ts';
import { stem } from './stem.ts';

describe('normalise', () => {
  it('tokenises on non-word characters and keeps offsets into the original text', () => {
    const text = 'Bring mir das "EdelGold B-", bitte!';
    const tokens = tokenize(text);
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
    const tokens = tokenize(text);
    expect(tokens.map((t) => t.norm)).toEqual(['bring', 'the', 'file', 'grün']);
    expect(tokens[3]!.folded).toBe('gruen');
    expect(text.slice(tokens[3]!.start, tokens[3]!.end)).toBe('Gru\u0308n');
    expect(normalizeWord('½')).toBe('12');
  });

  it('counts offsets in UTF-16 code units after astral characters', () => {
    const text = '🤖 bring';
    expect(tokenize(text)[0]).toMatchObject({ start: 3, end: 8 });
  });
});

describe('Damerau–Levenshtein (optimal string alignment)', () => {
  it('counts a transposition as one edit', () => {
    expect(editDistance('edelglod', 'edelgold', 2)).toBe(1);
    expect(editDistance('brnig', 'bring', 2)).toBe(1);
  });

  it('counts insertions, deletions and substitutions', () => {
    expect(editDistance('uhrwrk', 'uhrwerk', 2)).toBe(1);
    expect(editDistance('kitten', 'sitting', 5)).toBe(3);
    expect(editDistance('', 'abc', 5)).toBe(3);
    expect(editDistance('same', 'same', 0)).toBe(0);
  });

  it('stops early and reports max + 1 beyond the budget', () => {
    expect(editDistance('abcdef', 'uvwxyz', 1)).toBe(2);
    expect(editDistance('a', 'abcdef', 2)).toBe(3);
  });

  it('tolerates no edit below 4 letters, 1 for 4–7 and 2 from 8', () => {
    expect([3, 4, 7, 8, 12].map(allowedEdits)).toEqual([0, 1, 1, 2, 2]);
  });
});

describe('one typo tolerance for the engine and the dialogue', () => {
  it('takes "EdelGlod" for "EdelGold" (one transposition) and refuses what is too far or starts differently', () => {
    expect(typoDistance('edelglod', 'edelgold')).toBe(1);
    expect(typoDistance('leathr', 'leather')).toBe(1);
    expect(typoDistance('xdelgold', 'edelgold')).toBeUndefined();
    expect(typoDistance('a4', 'a3')).toBeUndefined();
    expect(typoDistance('let', 'left')).toBeUndefined();
    // The generic form works on token sequences too.
    expect(editDistance(['bring', 'me', 'it'], ['bring', 'it', 'me'])).toBe(1);
  });
});

describe('Snowball stems', () => {
  it('gives German inflections, ASCII umlauts and English forms one stem', () => {
    expect(new Set(['befestige', 'befestigen'].map((w) => stem(w, 'de')))).toEqual(new Set(['befest']));
    expect(stem('gruen', 'de')).toBe(stem('grün', 'de'));
    expect(stem('goldenes', 'de')).toBe(stem('goldene', 'de'));
    // A "u" between vowels is no umlaut: "schauen" is the imperative "schau"'s verb, "neue" is "neu".
    expect(stem('schauen', 'de')).toBe(stem('schau', 'de'));
    expect(stem('neue', 'de')).toBe(stem('neu', 'de'));
    expect(stem('pruefen', 'de')).toBe(stem('prüfen', 'de'));
    expect(stem('glued', 'en')).toBe(stem('gluing', 'en'));
    expect(stem('screws', 'en-GB')).toBe('screw');
    // Digits and unknown languages are left alone.
    expect(stem('m1', 'de')).toBe('m1');
    expect(stem('bonjour', 'xx')).toBe('bonjour');
  });
});
