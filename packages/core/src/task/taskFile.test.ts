// The task file / wire shape: taskFromFileData checks what comes in, taskToFileData is what goes out.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { dumpYaml } from '../model/yamlSource.ts';
import { loadTaskFile, saveTaskFile, TASK_FILE_HEADER, taskFromFileData, taskToFileData } from './taskFile.ts';

const text = `id: rich
description: every kind once
nodes:
  start:
    type: entry
    callable: true
    parameters:
      object: { type: object, label: which object, concepts: [GraspableEntity] }
      colour: { type: enum, values: [red, blue], optional: true }
    sentences: { en: ['fetch {object}'], de: ['hol {object}'] }
    next: find
  find:
    type: computation
    steps:
      - { set: n, value: '0' }
      - { increment: n }
      - { find: spot, concepts: [Location], where: { zone: '"A"' }, nearest_to: object.location }
      - { write: checked, of: object, value: 'true' }
    next: cond
    not_found: fail
  cond: { type: if, condition: n > 0, then: choose, else: fail }
  choose: { type: selector, branches: [grab, both], next: sub }
  grab: { type: robot, label: Grab it, skill: grab, location: $spot, inputs: { object: object }, next: sub, on: { error: fail }, retry: 1, timeout: 5.5, position: { x: 1, y: 2 } }
  both: { type: parallel, branches: [hand, say], next: sub }
  hand: { type: turnover, next: sub }
  say: { type: interaction, say: 'Here is {object}', next: sub }
  sub: { type: call, task: other, args: { x: object, at: $spot }, next: note, on_error: fail }
  note: { type: log, message: done, level: warn, next: done }
  fail: { type: exception, message: 'No {object}' }
  done: { type: end, description: finished }
`;

describe('task file data', () => {
  const loaded = loadTaskFile({ path: 'rich.yaml', text });
  if (!loaded.ok) throw new Error(JSON.stringify(loaded.issues));
  const task = loaded.value.task;

  it('goes over the wire and back to the same task, and saving is the header plus its dump', () => {
    const wire = JSON.parse(JSON.stringify(taskToFileData(task)));
    const back = taskFromFileData(wire);
    expect(back).toEqual({ ok: true, value: task });
    expect(saveTaskFile(task)).toBe(TASK_FILE_HEADER + dumpYaml(taskToFileData(task)));
  });

  it('names the node and the path of every shape problem', () => {
    const r = taskFromFileData({
      id: 'x',
      nodes: { a: { type: 'robot', skill: 'grab', colour: 'red' }, b: { type: 'teleport' }, c: { type: 'end' } },
    });
    expect(
      taskFromFileData({ id: 'x', nodes: { a: { type: 'selektor', branches: ['b'], next: 'b' }, b: {} } }),
    ).toMatchObject({
      issues: [
        {
          message:
            "node 'a': unknown node type 'selektor' (did you mean 'selector'?) (one of entry, end, robot, turnover, interaction, computation, if, selector, parallel, call, exception, log)",
        },
        {
          message:
            "node 'b': needs a type (one of entry, end, robot, turnover, interaction, computation, if, selector, parallel, call, exception, log)",
        },
      ],
    });
    expect(r).toEqual({
      ok: false,
      issues: [
        {
          code: 'invalid_shape',
          message: "node 'a': expected string, got nothing",
          path: ['nodes', 'a', 'location'],
          severity: 'error',
          node: 'a',
        },
        {
          code: 'invalid_shape',
          message: "node 'a': expected string, got nothing",
          path: ['nodes', 'a', 'next'],
          severity: 'error',
          node: 'a',
        },
        {
          code: 'invalid_shape',
          message: "node 'a': unknown key 'colour'",
          path: ['nodes', 'a', 'colour'],
          severity: 'error',
          node: 'a',
        },
        {
          code: 'invalid_shape',
          message:
            "node 'b': unknown node type 'teleport' (one of entry, end, robot, turnover, interaction, computation, if, selector, parallel, call, exception, log)",
          path: ['nodes', 'b', 'type'],
          severity: 'error',
          node: 'b',
        },
      ],
    });
    expect(taskFromFileData({ nodes: {} })).toEqual({
      ok: false,
      issues: [{ code: 'invalid_shape', message: 'expected string, got nothing', path: ['id'], severity: 'error' }],
    });
  });

  it('never throws, whatever arrives', () => {
    fc.assert(
      fc.property(
        fc.oneof(fc.anything(), fc.record({ id: fc.string(), nodes: fc.dictionary(fc.string(), fc.anything()) })),
        (data) => {
          const r = taskFromFileData(data);
          if (!r.ok)
            for (const i of r.issues)
              expect(i).toMatchObject({ code: 'invalid_shape', message: expect.any(String), path: expect.any(Array) });
        },
      ),
      { numRuns: 500 },
    );
  });
});
