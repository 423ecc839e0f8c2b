// Typed reversible graph changes: what the editor's undo/redo and copy/paste are built on.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { taskId } from '../ids.ts';
import {
  addNodeChanges,
  applyTaskChanges,
  connectChanges,
  invertTaskChanges,
  pasteNodesChanges,
  removeNodesChanges,
  updateNodeFieldChanges,
  type TaskChange,
} from './changes.ts';
import { createNode, handlesOf, transitionsOf } from './kinds/index.ts';
import { NODE_TYPES } from './kinds/index.ts';
import type { NodeType, TaskDefinition } from './model.ts';
import { loadTaskFile, saveTaskFile } from './taskFile.ts';

/** One thing a planner does in the editor, with picks resolved against the current graph. */
type Edit =
  | { readonly op: 'add'; readonly type: NodeType; readonly skill: string; readonly x: number }
  | { readonly op: 'remove'; readonly picks: readonly number[] }
  | { readonly op: 'connect'; readonly node: number; readonly handle: number; readonly target: number | null }
  | { readonly op: 'move'; readonly node: number; readonly x: number; readonly y: number; readonly clear: boolean }
  | { readonly op: 'label'; readonly node: number; readonly label: string | null }
  | { readonly op: 'rename'; readonly node: number; readonly suffix: number }
  | { readonly op: 'describe'; readonly description: string | null }
  | { readonly op: 'paste'; readonly picks: readonly number[]; readonly dx: number };

const edit: fc.Arbitrary<Edit> = fc.oneof(
  {
    arbitrary: fc.record({
      op: fc.constant('add' as const),
      type: fc.constantFrom<NodeType>(...NODE_TYPES, 'selector', 'parallel', 'robot', 'robot'),
      skill: fc.constantFrom('grab', 'inspect', 'move', 'paint'),
      x: fc.integer({ min: -500, max: 500 }),
    }),
    weight: 4,
  },
  fc.record({ op: fc.constant('remove' as const), picks: fc.array(fc.nat(), { minLength: 1, maxLength: 3 }) }),
  {
    arbitrary: fc.record({
      op: fc.constant('connect' as const),
      node: fc.nat(),
      handle: fc.nat(),
      target: fc.option(fc.nat(), { nil: null, freq: 3 }),
    }),
    weight: 12,
  },
  fc.record({
    op: fc.constant('move' as const),
    node: fc.nat(),
    x: fc.integer({ min: -500, max: 500 }),
    y: fc.integer({ min: -500, max: 500 }),
    clear: fc.boolean(),
  }),
  fc.record({
    op: fc.constant('label' as const),
    node: fc.nat(),
    label: fc.option(fc.string({ maxLength: 8 }), { nil: null }),
  }),
  fc.record({ op: fc.constant('rename' as const), node: fc.nat(), suffix: fc.nat({ max: 3 }) }),
  fc.record({
    op: fc.constant('describe' as const),
    description: fc.option(fc.string({ maxLength: 8 }), { nil: null }),
  }),
  fc.record({
    op: fc.constant('paste' as const),
    picks: fc.array(fc.nat(), { maxLength: 3 }),
    dx: fc.integer({ min: -50, max: 50 }),
  }),
);

let fresh = 0;
function changesFor(task: TaskDefinition, e: Edit): TaskChange[] {
  const nodes = task.nodes;
  const pick = (i: number) => nodes[i % nodes.length]!;
  if (e.op === 'add')
    return addNodeChanges(
      task,
      createNode(e.type, `n${fresh++}`, { skill: e.skill, task: 'other', position: { x: e.x, y: 0 } }),
    );
  if (e.op === 'describe') {
    const to = { id: task.id, ...(e.description !== null ? { description: e.description } : {}) };
    return [
      {
        type: 'task_update',
        from: { id: task.id, ...(task.description !== undefined ? { description: task.description } : {}) },
        to,
      },
    ];
  }
  if (nodes.length === 0) return [];
  switch (e.op) {
    case 'remove':
      return removeNodesChanges(
        task,
        e.picks.map((i) => pick(i).id),
      );
    case 'connect': {
      const n = pick(e.node);
      const handles = handlesOf(n);
      if (handles.length === 0) return [];
      return connectChanges(
        task,
        n.id,
        handles[e.handle % handles.length]!.id,
        e.target === null ? undefined : pick(e.target).id,
      );
    }
    case 'move': {
      const n = pick(e.node);
      return [
        {
          type: 'node_move',
          node: n.id,
          ...(n.position ? { from: n.position } : {}),
          ...(e.clear ? {} : { to: { x: e.x, y: e.y } }),
        },
      ];
    }
    case 'label':
      return updateNodeFieldChanges(task, pick(e.node).id, ['label'], e.label ?? undefined);
    case 'rename': {
      const n = pick(e.node);
      const to = `${n.id}_r${e.suffix}`;
      return nodes.some((x) => x.id === to) ? [] : [{ type: 'node_rename', from: n.id, to: to as never }];
    }
    case 'paste':
      return pasteNodesChanges(
        task,
        e.picks.map(pick).filter((n, i, all) => all.indexOf(n) === i),
        { x: e.dx, y: e.dx },
      );
  }
}

/** Runs the edits one after the other; returns the graph and every change made. */
function perform(task: TaskDefinition, edits: readonly Edit[]): { task: TaskDefinition; changes: TaskChange[] } {
  const changes: TaskChange[] = [];
  let t = task;
  for (const e of edits) {
    const c = changesFor(t, e);
    t = applyTaskChanges(t, c);
    changes.push(...c);
  }
  return { task: t, changes };
}

const start: TaskDefinition = { id: taskId('drawn'), nodes: [createNode('entry', 'start'), createNode('end', 'done')] };

describe('typed reversible task changes', () => {
  it('applying changes and then their inverse gives back the same task, byte for byte in the file', () => {
    fc.assert(
      fc.property(
        fc.array(edit, { maxLength: 25 }),
        fc.array(edit, { minLength: 1, maxLength: 25 }),
        (setup, edits) => {
          const before = perform(start, setup).task;
          const { task: after, changes } = perform(before, edits);
          // The changes alone reproduce the edit, and undo it.
          expect(applyTaskChanges(before, changes)).toEqual(after);
          const undone = applyTaskChanges(after, invertTaskChanges(changes));
          expect(undone).toEqual(before);
          expect(saveTaskFile(undone)).toBe(saveTaskFile(before));
          // Redo after undo is the edit again.
          expect(applyTaskChanges(undone, invertTaskChanges(invertTaskChanges(changes)))).toEqual(after);
        },
      ),
      { numRuns: 300 },
    );
  });

  it('removing nodes clears the transitions into them in the same change list, and undo restores them', () => {
    fc.assert(
      fc.property(
        fc.array(edit, { maxLength: 30 }),
        fc.array(fc.nat(), { minLength: 1, maxLength: 3 }),
        (setup, picks) => {
          const before = perform(start, setup).task;
          fc.pre(before.nodes.length > 0);
          const ids = picks.map((i) => before.nodes[i % before.nodes.length]!.id);
          const changes = removeNodesChanges(before, ids);
          const after = applyTaskChanges(before, changes);
          expect(after.nodes.map((n) => n.id)).toEqual(before.nodes.map((n) => n.id).filter((id) => !ids.includes(id)));
          for (const n of after.nodes) for (const t of transitionsOf(n)) expect(ids).not.toContain(t.target);
          expect(applyTaskChanges(after, invertTaskChanges(changes))).toEqual(before);
        },
      ),
      { numRuns: 200 },
    );
  });

  it('an edge drawn from "add branch" becomes a new branch slot, and undo removes exactly it', () => {
    const task: TaskDefinition = {
      ...start,
      nodes: [...start.nodes, { ...createNode('selector', 'choose'), branches: ['a' as never] }],
    };
    const changes = connectChanges(task, 'choose', 'branch:new', 'done');
    expect(changes).toEqual([{ type: 'transition_set', node: 'choose', handle: 'branch:1', to: 'done' }]);
    const after = applyTaskChanges(task, changes);
    expect(after.nodes[2]).toMatchObject({ branches: ['a', 'done'] });
    expect(applyTaskChanges(after, invertTaskChanges(changes))).toEqual(task);
  });

  it('renaming a node takes every transition into it along', () => {
    const loaded = loadTaskFile({
      path: 't.yaml',
      text: 'id: t\nnodes:\n  start: { type: entry, next: a }\n  a: { type: if, condition: "true", then: b, else: b }\n  b: { type: end }\n',
    });
    if (!loaded.ok) throw new Error('fixture');
    const renamed = applyTaskChanges(loaded.value.task, [
      { type: 'node_rename', from: 'b' as never, to: 'finished' as never },
    ]);
    expect(saveTaskFile(renamed)).toContain('    then: finished\n    else: finished\n  finished:\n');
  });

  it('pastes nodes with fresh ids, keeps the transitions among them and leaves the others unconnected', () => {
    const loaded = loadTaskFile({
      path: 'src.yaml',
      text: 'id: src\nnodes:\n  start: { type: entry, next: a }\n  a: { type: log, message: one, next: b, position: { x: 0, y: 0 } }\n  b: { type: selector, branches: [a, done], next: done }\n  done: { type: end }\n',
    });
    if (!loaded.ok) throw new Error('fixture');
    const target: TaskDefinition = { id: taskId('dst'), nodes: [createNode('entry', 'start'), createNode('log', 'a')] };
    const src = loaded.value.task;
    const changes = pasteNodesChanges(target, [src.nodes[1]!, src.nodes[2]!], { x: 40, y: 40 });
    const after = applyTaskChanges(target, changes);
    expect(after.nodes.slice(2)).toEqual([
      { id: 'a_2', type: 'log', message: 'one', level: 'info', next: 'b', position: { x: 40, y: 40 } },
      { id: 'b', type: 'selector', branches: ['a_2'], next: '' },
    ]);
  });

  it('refuses a change that does not fit the task (an undo stack out of step), saying which', () => {
    expect(() =>
      applyTaskChanges(start, [
        {
          type: 'transition_set',
          node: 'start' as never,
          handle: 'next',
          from: 'elsewhere' as never,
          to: 'done' as never,
        },
      ]),
    ).toThrow("transition_set: 'next' of node 'start' goes to 'nothing', not to 'elsewhere'");
    expect(() => applyTaskChanges(start, addNodeChanges(start, createNode('end', 'done')))).toThrow(
      "node_add: task 'drawn' already has a node 'done'",
    );
    expect(() => applyTaskChanges(start, [{ type: 'node_move', node: 'ghost' as never, to: { x: 1, y: 1 } }])).toThrow(
      "node_move: task 'drawn' has no node 'ghost'",
    );
  });
});
