import { describe, expect, it } from 'vitest';
import { patchEntry, withoutEntry } from './kbEntries.ts';

describe('KB file entry edits', () => {
  const data = { Box: { parents: ['Object'], synonyms: ['crate'] }, Ball: null };

  it('patches one entry, removing fields set to undefined and leaving the others alone', () => {
    expect(patchEntry(data, 'Box', { synonyms: undefined, description: 'a box' })).toEqual({
      Box: { parents: ['Object'], description: 'a box' },
      Ball: null,
    });
    // Without dropEmpty an emptied list stays written (an instance's concepts: []).
    expect(patchEntry(data, 'Box', { synonyms: [] })['Box']).toEqual({ parents: ['Object'], synonyms: [] });
  });

  it('drops emptied lists and objects when asked, keeps required lists, and writes an empty concept as null', () => {
    expect(patchEntry(data, 'Box', { synonyms: [], names: {} }, { dropEmpty: true })['Box']).toEqual({
      parents: ['Object'],
    });
    expect(
      patchEntry({ R: { concepts: ['Arm'] } }, 'R', { concepts: [] }, { dropEmpty: true, keepEmpty: ['concepts'] }),
    ).toEqual({ R: { concepts: [] } });
    expect(patchEntry(data, 'Box', { parents: [], synonyms: [] }, { dropEmpty: true, nullWhenEmpty: true })).toEqual({
      Box: null,
      Ball: null,
    });
    expect(patchEntry(data, 'Ball', { parents: ['Object'] })['Ball']).toEqual({ parents: ['Object'] });
  });

  it('removes an entry', () => {
    expect(withoutEntry(data, 'Box')).toEqual({ Ball: null });
  });
});
