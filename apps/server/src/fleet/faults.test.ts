import { describe, expect, it } from 'vitest';
import { FaultBook, parseFaultSpec } from './faults.ts';

describe('FaultBook', () => {
  it('consumes a fault once per trigger; refuse stays armed; queries only trigger refuse', () => {
    const book = new FaultBook();
    book.add({ kind: 'fail', skill: 'grab', times: 2 });
    book.add({ kind: 'hang' });
    book.add({ kind: 'refuse' });
    expect(book.take({ step: 'query', skill: 'grab' })?.kind).toBe('refuse');
    expect(book.take({ step: 'travel', skill: 'move' })?.kind).toBe('hang');
    expect(book.take({ step: 'travel', skill: 'move' })).toBeUndefined();
    expect(book.take({ step: 'action', skill: 'grab' })?.kind).toBe('fail');
    expect(book.take({ step: 'action', skill: 'grab' })?.kind).toBe('fail');
    expect(book.take({ step: 'action', skill: 'grab' })).toBeUndefined();
    expect(book.take({ step: 'query', skill: 'glue' })?.kind).toBe('refuse');
    expect(book.list()).toEqual([{ kind: 'refuse' }]);
    book.clear();
    expect(book.take({ step: 'query', skill: 'glue' })).toBeUndefined();
  });
});

describe('parseFaultSpec', () => {
  it('reads robot:kind[:skill[:outcome]]', () => {
    expect(parseFaultSpec('Mavic2:fail:move:navigation_error')).toEqual({
      ok: true,
      robot: 'Mavic2',
      fault: { kind: 'fail', skill: 'move', outcome: 'navigation_error' },
    });
    expect(parseFaultSpec('MobiPick:disconnect')).toEqual({
      ok: true,
      robot: 'MobiPick',
      fault: { kind: 'disconnect' },
    });
    expect(parseFaultSpec('MobiPick:fail::not_found')).toEqual({
      ok: true,
      robot: 'MobiPick',
      fault: { kind: 'fail', outcome: 'not_found' },
    });
  });

  it('rejects what it cannot read', () => {
    expect(parseFaultSpec('MobiPick')).toMatchObject({ ok: false, message: expect.stringContaining('robot:kind') });
    expect(parseFaultSpec('MobiPick:explode')).toMatchObject({
      ok: false,
      message: expect.stringContaining("unknown kind 'explode'"),
    });
    expect(parseFaultSpec('MobiPick:hang:grab:x')).toMatchObject({
      ok: false,
      message: expect.stringContaining("only 'fail'"),
    });
    expect(parseFaultSpec('a:fail:b:c:d')).toMatchObject({ ok: false });
  });
});
