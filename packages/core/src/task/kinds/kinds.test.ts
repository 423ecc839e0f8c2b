// The node-kind registry: every kind declares everything the editor and the shared algorithms need.
import { describe, expect, it } from 'vitest';
import { nodeId, type RobotNode, type SelectorNode, type TaskDefinition } from '../model.ts';
import { taskId } from '../../ids.ts';
import { TaskLibrary } from '../library.ts';
import { loadTaskFile, saveTaskFile, taskToFileData } from '../taskFile.ts';
import { kbOf } from '../testing.ts';
import { validateTaskGraph } from '../validate.ts';
import { readNodeField, writeNodeField } from './fields.ts';
import {
  connectHandle,
  createNode,
  handlesOf,
  kindOf,
  kindOfType,
  NODE_KINDS,
  NODE_TYPES,
  transitionsOf,
} from './index.ts';
import { NODE_CATEGORIES, NODE_ICONS } from './types.ts';

const kb = kbOf({
  concepts: 'Box: { parents: [Object, GraspableEntity, StorableEntity, InspectableEntity] }\n',
  locations: 'Storage: {}\nbench: {}\n',
  instances: 'box: { concepts: [Box], properties: { location: Storage } }\n',
});
const emptyLibrary = new TaskLibrary([]);

describe('the node-kind registry', () => {
  it('has one kind per node type, in the schema order, each declaring its own type', () => {
    expect(Object.keys(NODE_KINDS)).toEqual([...NODE_TYPES]);
    for (const t of NODE_TYPES) expect(NODE_KINDS[t].type).toBe(t);
    expect(kindOfType('robot')).toBe(NODE_KINDS.robot);
    expect(kindOfType('toString')).toBeUndefined();
  });

  it('gives every kind a palette entry in English and German, with a known icon, category and colour', () => {
    for (const t of NODE_TYPES) {
      const p = NODE_KINDS[t].palette;
      expect(p.label.en.length, t).toBeGreaterThan(0);
      expect(p.label.de.length, t).toBeGreaterThan(0);
      expect(p.help.en.length, t).toBeGreaterThan(20);
      expect(p.help.de.length, t).toBeGreaterThan(20);
      expect(NODE_ICONS).toContain(p.icon);
      expect(NODE_CATEGORIES).toContain(p.category);
      expect(p.colour).toMatch(/^#[0-9a-f]{6}$/);
    }
    // Two kinds with the same icon would look alike on the canvas.
    expect(new Set(NODE_TYPES.map((t) => NODE_KINDS[t].palette.icon)).size).toBe(NODE_TYPES.length);
  });

  it('creates every kind with defaults the file schema accepts once its transitions and required fields are filled', () => {
    for (const t of NODE_TYPES) {
      const node = createNode(t, `n_${t}`, { skill: 'grab', task: 'other', position: { x: 10, y: 20 } });
      expect(node).toMatchObject({ id: `n_${t}`, type: t, position: { x: 10, y: 20 } });
      expect(
        kindOf(node)
          .fields(node)
          .every((f) => f.label.en && f.label.de && f.help.en && f.help.de),
      ).toBe(true);
      // Each required field and handle of a fresh node is reported, not crashed on.
      const issues = validateTaskGraph({ id: taskId('t'), nodes: [node] }, { library: emptyLibrary, kb });
      for (const h of handlesOf(node))
        if (h.required && !h.adds)
          expect(issues).toContainEqual(
            expect.objectContaining({
              code: 'unconnected_transition',
              node: node.id,
              edge: { source: node.id, handle: h.id },
              path: ['nodes', node.id, ...h.path],
            }),
          );
    }
    expect(createNode('robot', 'g', { skill: 'grab' })).toMatchObject({ skill: 'grab', on: { success: '' } });
  });
});

describe('handles: what the editor draws and connects', () => {
  const inspect: RobotNode = {
    id: nodeId('check'),
    type: 'robot',
    skill: 'inspect' as never,
    location: 'bench',
    inputs: { object: 'box' },
    on: { success: nodeId('done') },
  };

  it('a robot node has one handle per outcome of its skill, connected or not, each with the field it is written to', () => {
    expect(handlesOf(inspect).map((h) => [h.id, h.kind, h.path, h.target ?? null, h.label.de])).toEqual([
      ['success', 'flow', ['next'], 'done', 'Erfolg'],
      ['defect', 'error', ['on', 'defect'], null, 'Mangel'],
      ['error', 'error', ['on', 'error'], null, 'Fehler'],
    ]);
    expect(transitionsOf(inspect)).toEqual([
      { label: 'success', target: 'done', kind: 'flow', handle: 'success', path: ['next'] },
    ]);
  });

  it('connecting and disconnecting an outcome changes only that transition, in the skill’s outcome order', () => {
    const withError = connectHandle(inspect, 'error', nodeId('alarm'))!;
    const withBoth = connectHandle(withError, 'defect', nodeId('note'))!;
    expect(Object.entries(withBoth.on)).toEqual([
      ['success', 'done'],
      ['defect', 'note'],
      ['error', 'alarm'],
    ]);
    expect(connectHandle(withBoth, 'defect', undefined)).toEqual(withError);
    expect(connectHandle(inspect, 'success', undefined)!.on).toEqual({ success: '' });
    // An outcome the skill does not have can be written (validation says so), and goes last.
    expect(Object.keys(connectHandle(withBoth, 'jammed', nodeId('x'))!.on)).toEqual([
      'success',
      'defect',
      'error',
      'jammed',
    ]);
    expect(connectHandle(inspect, 'jammed', undefined)).toBeUndefined();
    expect(inspect.on).toEqual({ success: 'done' });
  });

  it('a selector has a handle per branch plus "add branch"; a removed branch slot can be inserted back', () => {
    const sel: SelectorNode = {
      id: nodeId('choose'),
      type: 'selector',
      branches: [nodeId('a'), nodeId('b')],
      next: nodeId('join'),
    };
    expect(handlesOf(sel).map((h) => [h.id, h.name, h.kind, h.path, h.target ?? null, !!h.adds])).toEqual([
      ['branch:0', 'branch 1', 'branch', ['branches', 0], 'a', false],
      ['branch:1', 'branch 2', 'branch', ['branches', 1], 'b', false],
      ['branch:new', 'new branch', 'branch', ['branches', 2], null, true],
      ['next', 'next', 'continuation', ['next'], 'join', false],
    ]);
    const three = connectHandle(sel, 'branch:new', nodeId('c'))!;
    expect(three.branches).toEqual(['a', 'b', 'c']);
    const withoutA = connectHandle(three, 'branch:0', undefined)!;
    expect(withoutA.branches).toEqual(['b', 'c']);
    expect(connectHandle(withoutA, 'branch:0', nodeId('a'), { insert: true })).toEqual(three);
    expect(connectHandle(sel, 'branch:1', nodeId('z'))!.branches).toEqual(['a', 'z']);
  });

  it('optional transitions (not found, on error) are declared before they are connected and vanish when disconnected', () => {
    const call = createNode('call', 'sub', { task: 'move_object' });
    expect(handlesOf(call).map((h) => [h.id, h.required, h.path])).toEqual([
      ['next', true, ['next']],
      ['error', false, ['on_error']],
    ]);
    const caught = connectHandle(call, 'error', nodeId('recover'))!;
    expect(caught.onError).toBe('recover');
    expect('onError' in connectHandle(caught, 'error', undefined)!).toBe(false);
  });
});

describe('inspector fields', () => {
  it("a robot node's input fields come from its skill, with labels in both languages", () => {
    const paint = createNode('robot', 'p', { skill: 'paint' });
    const inputs = kindOf(paint)
      .fields(paint)
      .find((f) => f.type === 'skill-inputs');
    expect(inputs).toMatchObject({ skill: 'paint', path: ['inputs'], filePath: ['inputs'] });
    expect(
      inputs?.type === 'skill-inputs' && inputs.inputs.map((i) => [i.name, i.expects, i.required, i.label.de]),
    ).toEqual([
      ['object', 'instance', true, 'Objekt'],
      ['colour', 'string', true, 'Farbe'],
    ]);
  });

  it('field paths read and write the domain node without changing it; file paths point where the value is saved', () => {
    const text = `id: t
nodes:
  start: { type: entry, callable: true, parameters: { object: { type: object } }, sentences: { en: ['check {object}'] }, next: c }
  c: { type: computation, steps: [{ set: n, value: '1' }], next: i, not_found: done }
  i: { type: if, condition: n > 0, then: r, else: done }
  r: { type: robot, skill: inspect, location: bench, inputs: { object: object }, next: s, retry: 2, timeout: 30 }
  s: { type: selector, branches: [l], next: done }
  l: { type: log, message: hi, level: warn, next: done }
  done: { type: end, label: Done }
`;
    const loaded = loadTaskFile({ path: 't.yaml', text });
    if (!loaded.ok) throw new Error(JSON.stringify(loaded.issues));
    const task = loaded.value.task;
    const data = taskToFileData(task) as unknown as { nodes: Record<string, Record<string, unknown>> };
    for (const n of task.nodes) {
      for (const f of kindOf(n).fields(n)) {
        const value = readNodeField(n, f.path);
        if (value === undefined) continue;
        let saved: unknown = data.nodes[n.id];
        for (const k of f.filePath) saved = (saved as Record<string | number, unknown>)[k];
        expect(saved, `${n.id}.${f.filePath.join('.')}`).toBeDefined();
      }
    }
    const cond = task.nodes.find((n) => n.id === 'i')!;
    const edited = writeNodeField(cond, ['condition'], 'n > 1');
    expect(readNodeField(edited, ['condition'])).toBe('n > 1');
    expect(readNodeField(cond, ['condition'])).toBe('n > 0');
    const r = task.nodes.find((n) => n.id === 'r')!;
    expect(writeNodeField(r, ['inputs', 'for'], '"scratches"')).toMatchObject({
      inputs: { object: 'object', for: '"scratches"' },
    });
    expect('retry' in writeNodeField(r, ['retry'], undefined)).toBe(false);
    expect(() => writeNodeField(r, ['type'], 'end')).toThrow(/cannot be edited/);
  });
});

describe('a graph drawn from the palette', () => {
  it('shows the problems of unfinished nodes and none once they are connected and filled in', () => {
    const start = createNode('entry', 'start');
    const grab = createNode('robot', 'grab_box', { skill: 'grab' });
    const check = createNode('if', 'check');
    const done = createNode('end', 'done');
    const draft: TaskDefinition = { id: taskId('draft'), nodes: [start, grab, check, done] };
    const codes = (t: TaskDefinition) =>
      validateTaskGraph(t, { library: emptyLibrary, kb }).map(
        (i) => `${i.node ?? '-'}:${i.code}${i.edge ? `@${i.edge.handle}` : ''}`,
      );
    expect(codes(draft)).toEqual([
      'start:unconnected_transition@next',
      'grab_box:unconnected_transition@success',
      'check:unconnected_transition@then',
      'check:unconnected_transition@else',
      'grab_box:unreachable_node',
      'check:unreachable_node',
      'done:unreachable_node',
      'start:no_reachable_end',
      'grab_box:missing_value',
      'grab_box:missing_input',
      'check:missing_value',
    ]);
    const wired: TaskDefinition = {
      ...draft,
      nodes: [
        connectHandle(start, 'next', grab.id)!,
        writeNodeField(
          writeNodeField(connectHandle(grab, 'success', check.id)!, ['location'], 'Storage'),
          ['inputs', 'object'],
          '"box"',
        ),
        writeNodeField(connectHandle(connectHandle(check, 'then', done.id)!, 'else', done.id)!, ['condition'], 'true'),
        done,
      ],
    };
    expect(codes(wired)).toEqual([]);
    expect(saveTaskFile(wired)).toContain('grab_box:\n    type: robot\n    skill: grab\n    location: Storage\n');
  });
});
