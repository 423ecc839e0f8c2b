import { describe, expect, it } from 'vitest';
import { formatIssue } from '../issues.ts';
import { initializeTask } from './initialize.ts';
import { loadTaskLibrary } from './loadTaskLibrary.ts';
import { simulateAll } from './simulate.ts';
import { kbOf, libraryOf } from './testing.ts';

const kb = kbOf({
  concepts:
    'Box: { parents: [Object, GraspableEntity, StorableEntity] }\nBall: { parents: [Object, PaintableEntity] }\n',
  locations: 'Storage: {}\nbench: {}\n',
  instances:
    'box: { concepts: [Box], properties: { location: Storage } }\nball: { concepts: [Ball], properties: { location: bench } }\n',
});

function problems(tasks: Record<string, string>): string[] {
  const { issues } = loadTaskLibrary(
    Object.entries(tasks).map(([id, text]) => ({ path: `tasks/${id}.yaml`, text })),
    kb,
  );
  return issues.map(formatIssue);
}

const entry = (next: string, params = '') => `  start:\n    type: entry\n${params}    next: ${next}\n`;

describe('task validation reports every problem at once, with file, line and node id', () => {
  it('dangling transitions, unreachable nodes and unknown skills', () => {
    const out = problems({
      t: `id: t
nodes:
${entry('a')}  a: { type: robot, skill: grap, location: Storage, next: b }
  b: { type: interaction, say: hi, next: nowhere }
  orphan: { type: end }
  done: { type: end }
`,
    });
    expect(out).toEqual([
      "tasks/t.yaml:7: nodes.b.next: node 'b': transition 'next' goes to unknown node 'nowhere' [dangling_transition]",
      "tasks/t.yaml:8: nodes.orphan: node 'orphan': cannot be reached from the entry node [unreachable_node]",
      "tasks/t.yaml:9: nodes.done: node 'done': cannot be reached from the entry node [unreachable_node]",
      "tasks/t.yaml:3: nodes.start: node 'start': no end node can be reached from the entry of 't' [no_reachable_end]",
      "tasks/t.yaml:6: nodes.a.skill: node 'a': unknown skill 'grap' [unknown_skill]",
    ]);
  });

  it('an endless loop without exit, and a missing entry', () => {
    expect(
      problems({
        loop: `id: loop
nodes:
${entry('a')}  a: { type: log, message: again, next: b }
  b: { type: if, condition: "true", then: a, else: a }
  done: { type: end }
`,
        noentry: 'id: noentry\nnodes:\n  done: { type: end }\n',
      }),
    ).toEqual([
      "tasks/loop.yaml:8: nodes.done: node 'done': cannot be reached from the entry node [unreachable_node]",
      "tasks/loop.yaml:3: nodes.start: node 'start': no end node can be reached from the entry of 'loop' [no_reachable_end]",
      "tasks/noentry.yaml:1: task 'noentry' has no entry node [missing_entry]",
    ]);
  });

  it('unknown concepts, tasks, variables, inputs and type mismatches', () => {
    const out = problems({
      t: `id: t
nodes:
${entry('c', '    parameters:\n      object: { type: object, concepts: [Boxx] }\n      n: { type: number }\n')}  c: { type: computation, steps: [{ set: x, value: "n + 'a'" }, { set: y, value: "objcet.location" }], next: i }
  i: { type: if, condition: object is Sphere, then: call, else: paint }
  call: { type: call, task: move_it, args: { what: object }, next: done }
  paint: { type: robot, skill: paint, location: bench, inputs: { object: n, shade: '"red"' }, next: done }
  done: { type: end }
`,
    });
    expect(out).toEqual([
      "tasks/t.yaml:6: nodes.start.parameters.object: node 'start': parameter 'object': unknown concept 'Boxx' [unknown_concept]",
      "tasks/t.yaml:9: nodes.c.steps.0.value: node 'c': Operator '+' expects two numbers, two strings or two lists, but got number and string in 'n + 'a'' [type_mismatch]",
      "tasks/t.yaml:9: nodes.c.steps.1.value: node 'c': 'objcet.location' uses variable 'objcet', which is neither a parameter nor assigned anywhere (did you mean 'object'?) [unknown_variable]",
      "tasks/t.yaml:10: nodes.i.condition: node 'i': 'object is Sphere' refers to unknown concept 'Sphere' [unknown_concept]",
      "tasks/t.yaml:11: nodes.call.task: node 'call': calls unknown task 'move_it' [unknown_task]",
      "tasks/t.yaml:12: nodes.paint.inputs.object: node 'paint': 'n' is a number, expected a instance [type_mismatch]",
      "tasks/t.yaml:12: nodes.paint.inputs.shade: node 'paint': skill 'paint' has no input 'shade' (it has object, colour) [unknown_input]",
      "tasks/t.yaml:12: nodes.paint.inputs: node 'paint': skill 'paint' needs input 'colour' (the colour to paint) [missing_input]",
    ]);
  });

  it('a transition between skill-selector branches', () => {
    const out = problems({
      t: `id: t
nodes:
${entry('sel')}  sel: { type: selector, branches: [a, b], next: done }
  a: { type: robot, skill: grab, location: Storage, inputs: { object: '"box"' }, next: b }
  b: { type: robot, skill: store, location: Storage, inputs: { object: '"box"' }, next: done }
  done: { type: end }
`,
    });
    expect(out).toEqual([
      "tasks/t.yaml:6: nodes.sel.branches.1: node 'sel': branches 1 and 2 both reach node 'b'; selector branches must not be connected [cross_branch_transition]",
      "tasks/t.yaml:7: nodes.a: node 'a': transitions into branch 2 of selector 'sel' (node 'b') from outside it [cross_branch_transition]",
    ]);
  });

  it('a recursive subtask cycle without a terminating branch, but not one with an exit', () => {
    const recursive = (id: string, callee: string) => `id: ${id}
nodes:
${entry('again')}  again: { type: call, task: ${callee}, next: done }
  done: { type: end }
`;
    expect(problems({ ping: recursive('ping', 'pong'), pong: recursive('pong', 'ping') })).toEqual([
      'tasks/ping.yaml:1: recursive subtask cycle ping → pong → ping has no branch that ends without calling again [recursion_without_exit]',
    ]);
    const countdown = `id: countdown
nodes:
${entry('check', '    parameters:\n      n: { type: number }\n')}  check: { type: if, condition: n > 0, then: next, else: done }
  next: { type: call, task: countdown, args: { n: n - 1 }, next: done }
  done: { type: end }
`;
    expect(problems({ countdown })).toEqual([]);
    // And the simulation unfolds the recursion as far as the arguments say.
    const lib = libraryOf(kb, { countdown });
    const init = initializeTask(lib, kb, { task: 'countdown', args: { n: 3 } });
    if (!init.ok) throw new Error('init');
    const { variants, problems: p } = simulateAll(lib, kb, init.value);
    expect(p).toEqual([]);
    expect(variants).toHaveLength(1);
  });

  it('invalid expressions, templates and YAML shapes', () => {
    expect(
      problems({
        t: `id: t
nodes:
${entry('c')}  c: { type: computation, steps: [{ set: x, value: "1 +" }], next: s }
  s: { type: interaction, say: "value {x", next: done }
  done: { type: end, colour: red }
`,
      }),
    ).toEqual(["tasks/t.yaml:8: nodes.done.colour: node 'done': unknown key 'colour' [invalid_shape]"]);
    expect(
      problems({
        t: `id: t
nodes:
${entry('c')}  c: { type: computation, steps: [{ set: x, value: "1 +" }], next: s }
  s: { type: interaction, say: "value {x", next: done }
  done: { type: end }
`,
      }).map((l) => l.replace(/ \(column.*\)/, '')),
    ).toEqual([
      "tasks/t.yaml:6: nodes.c.steps.0.value: node 'c': Expression ends too early; expected an expression [invalid_expression]",
      "tasks/t.yaml:7: nodes.s.say: node 's': Placeholder '{' is never closed by '}'; write '{{' for a literal brace [invalid_template]",
    ]);
  });

  it('a file whose id does not match its name, and a duplicate id', () => {
    const t = `id: other\nnodes:\n${entry('done')}  done: { type: end }\n`;
    expect(problems({ t })).toEqual([
      "tasks/t.yaml:1: task id 'other' differs from its file name 't' [task_id_mismatch]",
    ]);
    // A second file claiming an id already taken is refused, naming the file that has it.
    const original = `id: t\nnodes:\n${entry('done')}  done: { type: end }\n`;
    expect(problems({ t: original, copy: original })).toEqual([
      "tasks/copy.yaml:1: task id 't' is already used by tasks/t.yaml [duplicate_task]",
    ]);
  });
});

describe('simulation never hangs and never touches the live KB', () => {
  it('stops a probable endless loop after the step budget and names the node', () => {
    const lib = libraryOf(kb, {
      spin: `id: spin
nodes:
${entry('init')}  init: { type: computation, steps: [{ set: i, value: "0" }], next: loop }
  loop: { type: computation, steps: [{ increment: i }], next: test }
  test: { type: if, condition: i >= 0, then: loop, else: done }
  done: { type: end }
`,
    });
    const init = initializeTask(lib, kb, { task: 'spin', args: {} });
    if (!init.ok) throw new Error('init');
    const r = simulateAll(lib, kb, init.value, { maxStepsPerPath: 500 });
    expect(r.variants).toEqual([]);
    expect(r.problems).toEqual([
      expect.objectContaining({ code: 'probable_endless_loop', node: expect.stringMatching(/^(loop|test)$/) }),
    ]);
  });

  it('reports an object that is not where the task expects it, before any robot moves', () => {
    const lib = libraryOf(kb, {
      fetch: `id: fetch
nodes:
${entry('grab', '    parameters:\n      object: { type: object }\n')}  grab: { type: robot, skill: grab, location: Storage, inputs: { object: object }, next: done }
  done: { type: end }
`,
    });
    const init = initializeTask(lib, kb, { task: 'fetch', args: { object: 'ball' } });
    if (!init.ok) throw new Error('init');
    expect(simulateAll(lib, kb, init.value).problems).toEqual([
      expect.objectContaining({
        code: 'not_manipulable',
        node: 'grab',
        message: "grab at Storage: 'ball' is not a GraspableEntity, so it cannot be grabbed",
      }),
    ]);
    const init2 = initializeTask(lib, kb, { task: 'fetch', args: { object: 'box' } });
    if (!init2.ok) throw new Error('init');
    const k = kb.fork();
    k.setProperty('box', 'location', 'bench');
    expect(simulateAll(lib, k, init2.value).problems).toEqual([
      expect.objectContaining({
        code: 'object_not_there',
        message: "grab at Storage: 'box' is at bench, not at Storage",
      }),
    ]);
  });

  it('bad arguments: every problem, each naming the parameter, what was expected and given', () => {
    const lib = libraryOf(kb, {
      two: `id: two
nodes:
${entry('done', '    parameters:\n      object: { label: box, type: object, concepts: [Box] }\n      colour: { type: enum, values: [red, blue] }\n      count: { type: number }\n')}  done: { type: end }
`,
    });
    const r = initializeTask(lib, kb, { task: 'two', args: { object: 'ball', colour: 'green', extra: 1 } });
    expect(r.ok).toBe(false);
    if (r.ok) return;
    expect(r.issues.map((i) => [i.code, i.parameter, i.message])).toEqual([
      ['unknown_argument', 'extra', "there is no parameter 'extra'"],
      ['constraint_violated', 'object', "'ball' cannot be used as the box: it is not a Box"],
      ['not_allowed_value', 'colour', "the colour must be one of red, blue, not 'green'"],
      ['missing_argument', 'count', 'the count is missing'],
    ]);
    expect(initializeTask(lib, kb, { task: 'nope', args: {} })).toEqual({
      ok: false,
      issues: [{ code: 'unknown_task', message: "there is no task 'nope'" }],
    });
  });
});

describe('computation steps', () => {
  it('write sets a KB property on the simulation copy; find, set and increment feed later nodes', () => {
    const lib = libraryOf(kb, {
      label: `id: label
nodes:
${entry('work')}  work:
    type: computation
    steps:
      - find: b
        concepts: [Box]
        nearest_to: location("bench")
      - set: n
        value: "count('Box')"
      - increment: n
        by: "2"
      - write: checked_by
        of: b
        value: "'line ' + 'A'"
    next: say
  say: { type: interaction, say: "{b} checked, n = {n}", next: done }
  done: { type: end }
`,
    });
    const init = initializeTask(lib, kb, { task: 'label', args: {} });
    if (!init.ok) throw new Error('init');
    const { variants, problems } = simulateAll(lib, kb, init.value);
    expect(problems).toEqual([]);
    expect(variants[0]!.finalKb.getProperty('box', 'checked_by')).toBe('line A');
    expect(kb.getProperty('box', 'checked_by')).toBeUndefined();
    expect(variants[0]!.messages.map((m) => m.text)).toEqual(['box checked, n = 3']);
  });
});
