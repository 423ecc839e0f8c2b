import { describe, expect, it } from 'vitest';
import { withoutDegreeAdverbs } from './degreeAdverbs.ts';

describe('"right" as a degree adverb names no side', () => {
  it('is blanked before a time or place adverb, offsets kept', () => {
    expect(withoutDegreeAdverbs('fetch Rectangle 3 right away', 'en')).toBe('fetch Rectangle 3       away');
    expect(withoutDegreeAdverbs('Right now, ball 1 to the workbench', 'en')).toBe('      now, ball 1 to the workbench');
    expect(withoutDegreeAdverbs('put it right here', 'en')).toBe('put it       here');
  });

  it('stays where it is a direction', () => {
    for (const t of [
      'screw ball 2 on the right',
      'glue it to the right of the last part',
      'the right side, please',
      'right, ball 3',
    ])
      expect(withoutDegreeAdverbs(t, 'en')).toBe(t);
  });

  it('leaves other languages as they are', () => {
    expect(withoutDegreeAdverbs('Kugel 3 rechts anschrauben', 'de')).toBe('Kugel 3 rechts anschrauben');
  });
});
