import { describe, expect, it } from 'vitest';
import { de, en, format } from './messages.ts';

describe('the message catalogue', () => {
  it('fills placeholders and keeps doubled braces literal', () => {
    expect(format('Saved version {version}', { version: 3 })).toBe('Saved version 3');
    expect(format('{{{name}}} is not a parameter', { name: 'object' })).toBe('{object} is not a parameter');
    expect(format('{missing} stays')).toBe('{missing} stays');
  });

  it('has every text in German with the same placeholders', () => {
    const names = (s: string) => [...s.matchAll(/(?<!\{)\{(\w+)\}/g)].map((m) => m[1]).sort();
    for (const key of Object.keys(en) as (keyof typeof en)[]) {
      expect(de[key].trim(), key).not.toBe('');
      expect(names(de[key]), key).toEqual(names(en[key]));
    }
  });
});
