import { describe, expect, it } from 'vitest';
import { directionIn, hasContextCue, hasObjectPronoun, matchNames, numberIn, tokenize, yesOrNo } from './text.ts';

describe('dialogue text helpers', () => {
  it("cuts words with the engine's tokenizer (symbols of names are the matcher's business)", () => {
    expect(tokenize('Bring the EdelGold B-, and M1.0x4.').map((t) => t.norm)).toEqual([
      'bring',
      'the',
      'edelgold',
      'b',
      'and',
      'm1',
      '0x4',
    ]);
  });

  it('accepts "EdelGlod" as the engine does: one transposition is one edit', () => {
    const names = [{ id: 'EdelGold B-', surfaces: ['EdelGold B-'] }];
    expect(matchNames('the EdelGlod B-', names, 'en').map((m) => m.id)).toEqual(['EdelGold B-']);
    expect(
      matchNames('das Goldgehäuse', [{ id: 'EdelGold B-', surfaces: ['goldenes Gehäuse'] }], 'de').map((m) => m.id),
    ).toEqual(['EdelGold B-']);
  });

  it('matches the longest name, inflection-tolerant in German and with one typo', () => {
    const names = [
      { id: 'EdelGold B-', surfaces: ['EdelGold B-', 'EdelGold', 'goldenes Gehäuse'] },
      { id: 'leather', surfaces: ['brown leather band'] },
    ];
    expect(matchNames('the EdelGold B- please', names, 'en').map((m) => [m.id, m.surface])).toEqual([
      ['EdelGold B-', 'EdelGold B-'],
    ]);
    expect(matchNames('das goldene Gehäuse', names, 'de').map((m) => m.id)).toEqual(['EdelGold B-']);
    expect(matchNames('the brown leathr band', names, 'en').map((m) => m.id)).toEqual(['leather']);
    expect(matchNames('the silver one', names, 'en')).toEqual([]);
  });

  it('reads yes and no in both languages; a no wins', () => {
    expect(['yes', 'Yes please', 'correct', 'ja', 'Richtig!', 'genau'].map((t) => yesOrNo(t, 'en'))).toEqual([
      'yes',
      'yes',
      'yes',
      'yes',
      'yes',
      'yes',
    ]);
    expect(['no', 'nein', 'not correct', 'das ist nicht richtig', 'falsch'].map((t) => yesOrNo(t, 'de'))).toEqual([
      'no',
      'no',
      'no',
      'no',
      'no',
    ]);
    expect(yesOrNo('the housing', 'en')).toBeNull();
  });

  it('finds pronouns, context words, directions and numbers', () => {
    expect(hasObjectPronoun('colour it red', 'en')).toBe(true);
    expect(hasObjectPronoun('prüfe es', 'de')).toBe(true);
    expect(hasObjectPronoun('Prüfen Sie bitte', 'de')).toBe(false);
    expect(hasObjectPronoun('bring sie her', 'de')).toBe(true);
    expect(hasContextCue('hand me the appropriate screws', 'en')).toBe(true);
    expect(hasContextCue('gib mir die passenden Schrauben', 'de')).toBe(true);
    expect(hasContextCue('bring me the housing', 'en')).toBe(false);
    expect(directionIn('put it to the left of the block', 'en')).toEqual({ direction: 'left', word: 'left' });
    expect(directionIn('rechts daneben', 'de')).toEqual({ direction: 'right', word: 'rechts' });
    expect(numberIn('about 2,5 mm', 'de')).toBe(2.5);
    expect(numberIn('three of them', 'en')).toBe(3);
    expect(numberIn('none', 'en')).toBeNull();
  });
});

describe('a reference by what happened to the object', () => {
  it('is a reference to the last object, as a pronoun is', () => {
    expect(hasObjectPronoun('stack the one you just labelled', 'en')).toBe(true);
    expect(hasObjectPronoun('stapel das Ding, das du eben gewogen hast', 'de')).toBe(true);
    expect(hasObjectPronoun('stack the one on the left', 'en')).toBe(false);
  });
});
