import { describe, expect, it } from 'vitest';
import { selfRepairs, withoutReparanda } from './selfRepair.ts';

const kept = (text: string, lang: string) => withoutReparanda(text, lang).replace(/\s+/g, ' ').trim();

describe('self-repairs', () => {
  it('drops the slip from the last earlier occurrence of the word the repair starts with', () => {
    expect(kept('take the red box, sorry, the blue box', 'en')).toBe('take , , the blue box');
    expect(kept('leg es in die Kiste, äh nein, in den Korb', 'de')).toBe('leg es , , in den Korb');
    expect(kept('move the tray to bay 3, I mean to bay 4', 'en')).toBe('move the tray , to bay 4');
  });

  it('drops the clause so far when the speaker broke off after an article', () => {
    expect(kept('weigh the, no, measure the plate', 'en')).toBe(', , measure the plate');
    expect(kept('wieg die, nein, miss die Platte', 'de')).toBe(', , miss die Platte');
  });

  it('keeps what comes before an editing term it cannot delimit, and says where the repair is', () => {
    const text = 'set the lamp to green, no, orange';
    const [r] = selfRepairs(text, 'en');
    expect(r!.reparandum).toBeNull();
    expect(text.slice(r!.repair.start, r!.repair.end)).toBe('orange');
    expect(kept(text, 'en')).toBe('set the lamp to green, , orange');
    // A separable particle ends a clause: "an" here is no broken-off preposition.
    expect(selfRepairs('mach die Lampe links an, ich mein rechts', 'de')[0]!.reparandum).toBeNull();
  });

  it('is no repair without something before it, a pause around a single word, or anything after it', () => {
    expect(selfRepairs('no wait, I meant the box', 'en')).toEqual([]);
    expect(selfRepairs('there is no box on the table', 'en')).toEqual([]);
    expect(selfRepairs('nein danke', 'de')).toEqual([]);
    expect(selfRepairs('take the box, sorry', 'en')).toEqual([]);
    expect(selfRepairs('take the box, sorry', 'xx')).toEqual([]);
  });

  it('keeps offsets: the text is blanked, not shortened', () => {
    const text = 'hol die Schale, sorry, die Schüssel';
    expect(withoutReparanda(text, 'de')).toHaveLength(text.length);
  });

  it('drops a negated clause that a clause of what to do follows, and keeps a negation on its own', () => {
    expect(kept("don't weigh it, measure the plate", 'en')).toBe(', measure the plate');
    expect(kept('nicht wiegen, die Platte messen', 'de')).toBe(', die Platte messen');
    expect(selfRepairs('do not touch the plate', 'en')).toEqual([]);
    expect(selfRepairs("don't weigh it, don't measure it", 'en')).toEqual([]);
    // "no" with what it rules out; alone it is an editing term.
    expect(kept('no more weighing, just measure the plate', 'en')).toBe(', just measure the plate');
    expect(kept('no tape, staple the lid', 'en')).toBe(', staple the lid');
    expect(kept('set the lamp to green, no, orange', 'en')).toBe('set the lamp to green, , orange');
  });
});
