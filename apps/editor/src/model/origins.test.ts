// Which saved node each node of the working copy is, through renames, removals, undo and redo:
// the save names the renamed ones, and the server moves their translations (vocabulary.yaml).
import { describe, expect, it } from 'vitest';
import { removeNodesChanges, type TaskDefinition } from '@skillflow/core';
import { task } from '../../test/scenario.ts';
import { applyEdits, followOrigins, renameChange, renamesOf, type NodeOrigins, type TaskChange } from './edits.ts';

const saved = task('bring_object');
const savedIds = new Set(saved.nodes.map((n) => n.id as string));

/** Applies each step (its changes) in turn and keeps the history, as the editor's store does. */
function edit(steps: readonly (readonly TaskChange[] | ((now: TaskDefinition) => TaskChange[]) | 'undo' | 'redo')[]) {
  let t = saved;
  let origins: NodeOrigins = new Map();
  const undo: { changes: readonly TaskChange[]; inverse: readonly TaskChange[] }[] = [];
  const redo: typeof undo = [];
  for (const step of steps) {
    const entry = step === 'undo' ? undo.pop()! : step === 'redo' ? redo.pop()! : undefined;
    const changes =
      step === 'undo' ? entry!.inverse : step === 'redo' ? entry!.changes : typeof step === 'function' ? step(t) : step;
    const r = applyEdits(t, changes);
    t = r.task;
    origins = followOrigins(origins, changes, savedIds);
    if (step === 'undo') redo.push(entry!);
    else undo.push(entry ?? { changes, inverse: r.inverse });
  }
  return renamesOf(origins, t);
}

describe('a save names the saved nodes it renamed', () => {
  it('one rename, and two in a row as one', () => {
    expect(edit([[renameChange('announce', 'tell_coming')]])).toEqual([{ from: 'announce', to: 'tell_coming' }]);
    expect(edit([[renameChange('announce', 'tell_coming')], [renameChange('tell_coming', 'say_coming')]])).toEqual([
      { from: 'announce', to: 'say_coming' },
    ]);
  });

  it('nothing once a rename is undone, the rename again when it is redone', () => {
    expect(edit([[renameChange('announce', 'tell_coming')], 'undo'])).toEqual([]);
    expect(edit([[renameChange('announce', 'tell_coming')], 'undo', 'redo'])).toEqual([
      { from: 'announce', to: 'tell_coming' },
    ]);
  });

  it('a swap of two ids through a third', () => {
    expect(
      edit([
        [renameChange('announce', 'tmp')],
        [renameChange('arrived', 'announce')],
        [renameChange('tmp', 'arrived')],
      ]),
    ).toEqual(
      expect.arrayContaining([
        { from: 'arrived', to: 'announce' },
        { from: 'announce', to: 'arrived' },
      ]),
    );
  });

  it('a removed node is gone, and the same node again after its removal is undone', () => {
    const remove = removeNodesChanges(saved, ['announce']);
    // A node removed, another renamed to its id: that one is not the removed node.
    expect(edit([remove, [renameChange('arrived', 'announce')]])).toEqual([{ from: 'arrived', to: 'announce' }]);
    // Undo the removal, then rename: the node is the saved one.
    expect(edit([remove, 'undo', [renameChange('announce', 'tell_coming')]])).toEqual([
      { from: 'announce', to: 'tell_coming' },
    ]);
  });

  it('a renamed node that is removed names nothing', () => {
    expect(
      edit([[renameChange('announce', 'tell_coming')], (now) => removeNodesChanges(now, ['tell_coming'])]),
    ).toEqual([]);
  });
});
