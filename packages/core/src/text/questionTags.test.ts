import { describe, expect, it } from 'vitest';
import { heardText } from './heard.ts';
import { questionTag, withoutQuestionTag } from './questionTags.ts';

const tagOf = (text: string, lang: string) => {
  const r = questionTag(text, lang);
  return r === null ? null : text.slice(r.start, r.end);
};

describe('question tags', () => {
  it('are an auxiliary with a pronoun, or one agreement particle, after the last pause', () => {
    expect(tagOf("you'll stack the crates, won't you?", 'en')).toBe("won't you");
    expect(tagOf('the lift works again, doesn’t it?', 'en')).toBe('doesn’t it');
    expect(tagOf('stack the crates first, right?', 'en')).toBe('right');
    expect(tagOf('du stapelst die Kisten, oder?', 'de')).toBe('oder');
    expect(tagOf('die Kisten kommen ins Regal, nicht wahr?', 'de')).toBe('nicht wahr');
  });

  it('are not a last clause with content, or a sentence without a pause', () => {
    expect(tagOf('stack the crates, then sweep the floor', 'en')).toBeNull();
    expect(tagOf('right?', 'en')).toBeNull();
    expect(tagOf('stapel die Kisten, oder die Paletten', 'de')).toBeNull();
    expect(tagOf('stack the crates, right', 'xx')).toBeNull();
  });

  it('are blanked with the offsets kept, together with self-repairs in what a listener keeps', () => {
    const text = 'stack the red, sorry, the blue crates, ok?';
    expect(withoutQuestionTag(text, 'en')).toHaveLength(text.length);
    expect(heardText(text, 'en').replace(/\s+/g, ' ').trim()).toBe('stack , , the blue crates, ?');
  });
});
