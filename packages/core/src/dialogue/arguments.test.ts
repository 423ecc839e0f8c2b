// Slot filling from what the worker said (§5.1.1, §5.2.5): self-repairs and descriptions that are
// only the background of a named object.
import { describe, expect, it } from 'vitest';
import { kbOf, libraryOf } from '../task/testing.ts';
import { requestArguments } from './manager.ts';
import { nluParse } from './testing.ts';
import type { DialogueContext } from './types.ts';

const kb = kbOf({
  concepts: `
Crate:
  parents: [Object, GraspableEntity, StorableEntity]
  synonyms: [crate, Kiste]
Lid:
  parents: [Object, GraspableEntity, StorableEntity]
  synonyms: [lid, Deckel]
`,
  locations: `
Storage: { position: [10, 0] }
Shelf: { position: [0, 5] }
Dock: { position: [5, 5] }
`,
  instances: `
Crate A: { concepts: [Crate], properties: { location: Storage } }
Crate B: { concepts: [Crate], properties: { location: Shelf } }
Crate C: { concepts: [Crate], properties: { location: Dock } }
Lid 1: { concepts: [Lid], properties: { location: Storage } }
Cap 40mm: { concepts: [Lid], properties: { location: Shelf } }
Cap 45mm: { concepts: [Lid], properties: { location: Dock } }
`,
});
const library = libraryOf(kb, {
  fit_lid: `
id: fit_lid
nodes:
  start:
    type: entry
    callable: true
    parameters:
      lid: { type: object, concepts: [Lid] }
      crate: { type: object, concepts: [Crate] }
    sentences:
      en: ["put {lid} on {crate}"]
    next: done
  done: { type: end }
`,
  stamp_crate: `
id: stamp_crate
nodes:
  start:
    type: entry
    callable: true
    parameters:
      crate: { type: object, concepts: [Crate] }
      colour: { type: enum, values: [red, green, blue] }
    sentences:
      en: ["stamp {crate} {colour}"]
    next: done
  done: { type: end }
`,
});
const ctx: DialogueContext = { kb, library };

describe('arguments of a request', () => {
  it('take the value after a self-repair: the slip is dropped, or a value of its kind replaced', () => {
    const named = 'stamp Crate A, sorry, Crate B red';
    expect(
      requestArguments(
        ctx,
        'stamp_crate',
        nluParse(named, 'stamp_crate', 0.9, [
          ['Crate A', 'Crate A'],
          ['Crate B', 'Crate B'],
          ['red', 'red', 'colour'],
        ]),
      ).args,
    ).toEqual({ crate: 'Crate B', colour: 'red' });
    const value = 'stamp Crate C green, no, blue';
    expect(
      requestArguments(
        ctx,
        'stamp_crate',
        nluParse(value, 'stamp_crate', 0.9, [
          ['Crate C', 'Crate C'],
          ['green', 'green', 'colour'],
          ['blue', 'blue', 'colour'],
        ]),
      ).args,
    ).toEqual({ crate: 'Crate C', colour: 'blue' });
  });

  it('read a description of several objects as the background of a name of that kind said later', () => {
    const text = 'once the crate is dry, put Lid 1 on Crate B';
    const parse = nluParse(text, 'fit_lid', 0.9, [
      ['Lid 1', 'Lid 1'],
      ['Crate B', 'Crate B'],
    ]);
    expect(requestArguments(ctx, 'fit_lid', parse).args).toEqual({ lid: 'Lid 1', crate: 'Crate B' });
    // Without a name of its kind the description still asks which one.
    const alone = nluParse('put Lid 1 on the crate', 'fit_lid', 0.9, [['Lid 1', 'Lid 1']]);
    expect(requestArguments(ctx, 'fit_lid', alone).args).toEqual({ lid: 'Lid 1' });
  });

  it('take of two values for one enum parameter the one said in more words', () => {
    const text = 'green light: stamp Crate A bright red';
    const parse = nluParse(text, 'stamp_crate', 0.9, [
      ['green', 'green', 'colour'],
      ['Crate A', 'Crate A'],
      ['bright red', 'red', 'colour'],
    ]);
    expect(requestArguments(ctx, 'stamp_crate', parse).args).toEqual({ crate: 'Crate A', colour: 'red' });
  });

  it('narrow a description by a measure said with it to the object whose name has it', () => {
    const parse = nluParse('put the 45mm lid on Crate B', 'fit_lid', 0.9, [['Crate B', 'Crate B']]);
    expect(requestArguments(ctx, 'fit_lid', parse).args).toEqual({ lid: 'Cap 45mm', crate: 'Crate B' });
  });
});
