// Reference words against empty subjects: "it" / "es" refers to an object only where it can be one.
import { describe, expect, it } from 'vitest';
import { hasRelativeReference, referenceSpans } from './references.ts';
import { tokenize } from './tokens.ts';

const references = (text: string, lang: string) =>
  referenceSpans(text, tokenize(text), lang).map((r) => text.slice(r.start, r.end));

describe('reference words', () => {
  it('are objects after a verb, also in a clause with a complementizer', () => {
    expect(references('put it on the shelf if you can', 'en')).toEqual(['it']);
    expect(references('bring es mir, wenn du Zeit hast', 'de')).toEqual(['es']);
    expect(references('the crate is done, so stack it', 'en')).toEqual(['it']);
    expect(references('es muss auf die Palette', 'de')).toEqual(['es']);
  });

  it('are no objects first in a clause that a complementizer continues', () => {
    expect(references('it would be great if the lift worked again', 'en')).toEqual([]);
    expect(references('and it seemed to me that nobody came', 'en')).toEqual([]);
    expect(references('es wäre prima, wenn der Aufzug ginge', 'de')).toEqual([]);
  });

  it('are no objects as the subject of a question tag', () => {
    expect(references('the lift works again, doesn’t it?', 'en')).toEqual([]);
    expect(references('that was a long day, wasn’t it', 'en')).toEqual([]);
  });

  it('are no objects first in a German clause without a noun', () => {
    expect(references('ich fürchte, es hagelt morgen', 'de')).toEqual([]);
    expect(references('ich fürchte, es hat Kratzer', 'de')).toEqual(['es']);
  });
});

describe('a reference by what happened to the object', () => {
  it('is one reference from its head to the end of its relative clause', () => {
    expect(references('stack the one you just labelled on the pallet', 'en')).toEqual(['the one you just labelled']);
    expect(references('weigh the part that we sent back', 'en')).toEqual(['the part that we sent back']);
    expect(references('wieg das Ding, das du vorhin verpackt hast, noch mal', 'de')).toEqual([
      'das Ding, das du vorhin verpackt hast',
    ]);
    expect(references('stapel die, die ich eben gewogen habe', 'de')).toEqual(['die, die ich eben gewogen habe']);
  });

  it('needs a head, a subject and a past verb', () => {
    expect(references('the one thing I need is a pallet', 'en')).toEqual([]);
    expect(references('stack the one on the left', 'en')).toEqual([]);
    expect(references('die Kiste, die du siehst, ist leer', 'de')).toEqual([]);
    expect(hasRelativeReference('the one you just labelled', 'en')).toBe(true);
    expect(hasRelativeReference('das Ding, das du hast', 'de')).toBe(true);
    expect(hasRelativeReference('the one on the left', 'en')).toBe(false);
  });
});
