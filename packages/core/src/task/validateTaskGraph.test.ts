// Validation of a task graph that is not (yet) in the library: the editor's unsaved graph and
// the body of POST /api/validate. Problems are data the editor can point at.
import { describe, expect, it } from 'vitest';
import { taskId } from '../ids.ts';
import { connectHandle, createNode } from './kinds/index.ts';
import type { TaskDefinition } from './model.ts';
import { loadTaskFile, taskFromFileData } from './taskFile.ts';
import { kbOf, libraryOf } from './testing.ts';
import { validateTask, validateTaskGraph } from './validate.ts';

const kb = kbOf({
  concepts: 'Box: { parents: [Object, GraspableEntity, StorableEntity] }\n',
  locations: 'Storage: {}\nbench: {}\n',
  instances: 'box: { concepts: [Box], properties: { location: Storage } }\n',
});
const library = libraryOf(kb, {
  fetch: `id: fetch
nodes:
  start: { type: entry, parameters: { object: { type: object, concepts: [GraspableEntity] } }, next: grab }
  grab: { type: robot, skill: grab, location: Storage, inputs: { object: object }, next: done }
  done: { type: end }
`,
});

function draft(yamlNodes: string, id = 'draft'): TaskDefinition {
  const r = loadTaskFile({ path: 'draft.yaml', text: `id: ${id}\nnodes:\n${yamlNodes}` });
  if (!r.ok) throw new Error(JSON.stringify(r.issues));
  return r.value.task;
}

describe('validateTaskGraph', () => {
  it('reports problems of an unsaved graph with node, edge and field path, and no file', () => {
    const task = draft(`  start: { type: entry, next: get }
  get: { type: call, task: fetch, args: { objekt: box }, next: nowhere }
  done: { type: end }
`);
    expect(validateTaskGraph(task, { library, kb })).toEqual([
      {
        code: 'dangling_transition',
        message: "node 'get': transition 'next' goes to unknown node 'nowhere'",
        path: ['nodes', 'get', 'next'],
        severity: 'error',
        node: 'get',
        edge: { source: 'get', handle: 'next' },
      },
      {
        code: 'unreachable_node',
        message: "node 'done': cannot be reached from the entry node",
        path: ['nodes', 'done'],
        severity: 'error',
        node: 'done',
      },
      {
        code: 'no_reachable_end',
        message: "node 'start': no end node can be reached from the entry of 'draft'",
        path: ['nodes', 'start'],
        severity: 'error',
        node: 'start',
      },
      {
        code: 'unknown_argument',
        message: "node 'get': task 'fetch' has no parameter 'objekt' (it has object)",
        path: ['nodes', 'get', 'args', 'objekt'],
        severity: 'error',
        node: 'get',
      },
      {
        code: 'missing_argument',
        message: "node 'get': task 'fetch' needs argument 'object'",
        path: ['nodes', 'get', 'args'],
        severity: 'error',
        node: 'get',
      },
    ]);
  });

  it('gives file and line when the graph has a locator (validateTask is this with the file)', () => {
    const text =
      'id: t\nnodes:\n  start: { type: entry, next: a }\n  a:\n    type: if\n    condition: colour == 3\n    then: done\n    else: done\n  done: { type: end }\n';
    const loaded = loadTaskFile({ path: 'tasks/t.yaml', text });
    if (!loaded.ok) throw new Error('fixture');
    const issues = validateTaskGraph(loaded.value.task, { library, kb, locate: loaded.value });
    expect(issues).toEqual([
      {
        code: 'unknown_variable',
        message: "node 'a': 'colour == 3' uses variable 'colour', which is neither a parameter nor assigned anywhere",
        file: 'tasks/t.yaml',
        line: 6,
        path: ['nodes', 'a', 'condition'],
        severity: 'error',
        node: 'a',
      },
    ]);
    const withT = libraryOf(kb, { t: text }, true);
    expect(validateTask('t', withT, kb)).toEqual(issues);
  });

  it('checks an edited version of a library task against the others, itself included', () => {
    // fetch now calls itself with no way out: the unfolding would never end.
    const edited = draft(
      `  start: { type: entry, parameters: { object: { type: object } }, next: again }
  again: { type: call, task: fetch, args: { object: object }, next: done }
  done: { type: end }
`,
      'fetch',
    );
    expect(validateTaskGraph(edited, { library, kb }).map((i) => `${i.code}: ${i.message}`)).toEqual([
      'recursion_without_exit: recursive subtask cycle fetch → fetch has no branch that ends without calling again',
    ]);
  });

  it('a node fresh from the palette: required transitions unconnected, required fields empty, no crash', () => {
    const start = connectHandle(createNode('entry', 'start'), 'next', 'sub' as never)!;
    const task: TaskDefinition = {
      id: taskId('new_task'),
      nodes: [start, createNode('call', 'sub'), createNode('end', 'done')],
    };
    expect(validateTaskGraph(task, { library, kb }).map((i) => [i.code, i.path?.join('.'), i.edge?.handle])).toEqual([
      ['unconnected_transition', 'nodes.sub.next', 'next'],
      ['unreachable_node', 'nodes.done', undefined],
      ['no_reachable_end', 'nodes.start', undefined],
      ['missing_value', 'nodes.sub.task', undefined],
    ]);
  });

  it('validates graphs that came over the wire as file data', () => {
    const wire = JSON.parse(
      JSON.stringify({
        id: 'wired',
        nodes: {
          start: { type: 'entry', next: 'get' },
          get: { type: 'call', task: 'fetch', args: { object: '"box"' }, next: 'done' },
          done: { type: 'end' },
        },
      }),
    );
    const r = taskFromFileData(wire);
    expect(r.ok && validateTaskGraph(r.value, { library, kb })).toEqual([]);
  });
});
