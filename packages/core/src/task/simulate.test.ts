// Paths that split share what they did before the split (frames, blocks, lists, visit counts)
// instead of copying it; what one side does after the split must stay invisible to the other.
import { describe, expect, it } from 'vitest';
import { initializeTask } from './initialize.ts';
import { simulateAll } from './simulate.ts';
import { kbOf, libraryOf } from './testing.ts';

const kb = kbOf({
  concepts: `
Part:
  parents: [Object, GraspableEntity, StorableEntity]
`,
  locations: `
bench: { position: [0, 0] }
Storage: { position: [10, 0] }
Paint: { position: [5, 5] }
`,
  instances: `
wheel: { concepts: [Part], properties: { location: Storage } }
`,
});

function variants(tasks: Record<string, string>, task: string) {
  const library = libraryOf(kb, tasks);
  const init = initializeTask(library, kb, { task, args: {} });
  if (!init.ok) throw new Error(JSON.stringify(init.issues));
  const r = simulateAll(library, kb, init.value);
  expect(r.problems).toEqual([]);
  return r.variants;
}

describe('paths that split', () => {
  it('a variable set and a loop run on one side after a split are not seen on the other', () => {
    // The first branch is explored first: were the frame or the visit counts shared without a
    // copy, the second would start its loop at i = 10 and with `go#2`.
    const vs = variants(
      {
        count: `
id: count
nodes:
  start: { type: entry, next: init }
  init: { type: computation, steps: [{ set: i, value: "0" }], next: how }
  how: { type: selector, branches: [jump, walk], next: go }
  jump: { type: computation, steps: [{ set: i, value: "10" }], next: go }
  walk: { type: robot, skill: move, location: bench, next: go }
  go: { type: robot, skill: move, location: Storage, next: inc }
  inc: { type: computation, steps: [{ increment: i }], next: again }
  again: { type: if, condition: i < 2, then: go, else: tell }
  tell: { type: log, message: "i is {i}", next: done }
  done: { type: end }
`,
      },
      'count',
    );
    expect(vs.map((v) => v.actions.map((a) => a.key))).toEqual([['go'], ['walk', 'go', 'go#2']]);
    expect(vs.map((v) => v.messages.map((m) => m.text))).toEqual([['i is 11'], ['i is 2']]);
    expect(vs.map((v) => v.choices.map((c) => c.label))).toEqual([['branch 1 of how'], ['branch 2 of how']]);
  });

  it('a split inside a parallel branch gives each side the whole parallel block, joined after both branches', () => {
    const vs = variants(
      {
        par: `
id: par
nodes:
  start: { type: entry, next: fork }
  fork: { type: parallel, branches: [left, right], next: after }
  left: { type: selector, branches: [l_store, l_paint], next: left_done }
  l_store: { type: robot, skill: move, location: Storage, next: left_done }
  l_paint: { type: robot, skill: move, location: Paint, next: left_done }
  left_done: { type: log, message: left done, next: after }
  right: { type: robot, skill: move, location: bench, next: after }
  after: { type: robot, skill: move, location: Storage, next: done }
  done: { type: end }
`,
      },
      'par',
    );
    expect(vs.map((v) => v.actions.map((a) => `${a.key}@${a.segment}[${a.dependsOn.join(',')}]`))).toEqual([
      ['l_store@0[]', 'after@0[l_store,right]', 'right@1[]'],
      ['l_paint@0[]', 'after@0[l_paint,right]', 'right@1[]'],
    ]);
    expect(vs.map((v) => v.segments.map((g) => g.parallelGroup ?? '-'))).toEqual([
      ['-', 'fork'],
      ['-', 'fork'],
    ]);
  });
});
