// The path node by node: every node a variant reaches, in order, with what it waits for — the
// executor reports each one live from these, so they must be exactly the nodes of the path.
import { describe, expect, it } from 'vitest';
import { initializeTask } from './initialize.ts';
import { simulateAll } from './simulate.ts';
import { kbOf, libraryOf } from './testing.ts';

const kb = kbOf({
  concepts: `
Part:
  parents: [Object, GraspableEntity, StorableEntity, PaintableEntity]
`,
  locations: `
bench: { position: [0, 0] }
Storage: { position: [10, 0] }
Paint: { position: [5, 5] }
`,
  instances: `
wheel: { concepts: [Part], name: { en: front wheel, de: Vorderrad }, properties: { location: Storage } }
`,
});

const library = libraryOf(kb, {
  fetch: `
id: fetch
nodes:
  start: { type: entry, parameters: { part: { type: object, concepts: [Part] } }, next: there }
  there: { type: if, condition: part.location == location("bench"), then: done, else: go }
  go: { type: robot, skill: move, location: Storage, next: grab }
  grab: { type: robot, skill: grab, location: Storage, inputs: { object: part }, next: note }
  note: { type: log, message: "took {part}", next: back }
  back: { type: robot, skill: move, location: bench, next: put }
  put: { type: robot, skill: store, location: bench, inputs: { object: part }, next: done }
  done: { type: end }
`,
  job: `
id: job
nodes:
  start: { type: entry, parameters: { part: { type: object, concepts: [Part] } }, next: count }
  count: { type: computation, steps: [{ set: n, value: "1" }], next: how }
  how: { type: selector, branches: [robot_way, ask], next: tell }
  robot_way: { type: call, task: fetch, args: { part: part }, next: tell }
  ask:
    type: interaction
    say: Please fetch the {part} from the storage.
    expects: done
    timeout: 120
    duration: 40
    location: Storage
    next: paint
  paint: { type: robot, skill: move, location: Paint, next: tell }
  tell: { type: interaction, say: "{part} is ready", next: done }
  done: { type: end }
`,
});

function variants(task: string) {
  const init = initializeTask(library, kb, { task, args: { part: 'wheel' } });
  if (!init.ok) throw new Error(JSON.stringify(init.issues));
  const r = simulateAll(library, kb, init.value);
  expect(r.problems).toEqual([]);
  return r.variants;
}

describe('node visits of a path', () => {
  it('lists every node in order, subtask nodes with their call prefix, each after the actions before it', () => {
    const [robotWay] = variants('job');
    expect(robotWay!.visits.map((v) => `${v.key} ${v.kind} [${v.after.join(',')}]`)).toEqual([
      'start entry []',
      'count computation []',
      'how selector []',
      'robot_way call []',
      'robot_way:start entry []',
      'robot_way:there if []',
      'robot_way:go robot []',
      'robot_way:grab robot [robot_way:go]',
      'robot_way:note log [robot_way:grab]',
      'robot_way:back robot [robot_way:grab]',
      'robot_way:put robot [robot_way:back]',
      'robot_way:done end [robot_way:put]',
      'tell interaction [robot_way:put]',
      'done end [robot_way:put]',
    ]);
    // A robot node's visit has its action's key; the subtask's nodes name their own task.
    expect(robotWay!.actions.map((a) => a.key)).toEqual([
      'robot_way:go',
      'robot_way:grab',
      'robot_way:back',
      'robot_way:put',
    ]);
    expect(robotWay!.visits.find((v) => v.key === 'robot_way:grab')).toMatchObject({ task: 'fetch', node: 'grab' });
    // What a node says or logs is on its visit.
    expect(robotWay!.visits.find((v) => v.key === 'robot_way:note')!.speech).toEqual({
      node: 'robot_way:note',
      text: 'took wheel',
      kind: 'log',
    });
    expect(robotWay!.visits.find((v) => v.key === 'tell')!.speech!.text).toBe('wheel is ready');
  });

  it('a worker step is waited for: its text uses display names, and the robot after it depends on it', () => {
    const worker = variants('job')[1]!;
    const ask = worker.visits.find((v) => v.key === 'ask')!;
    expect(ask.workerStep).toEqual({
      text: { en: 'Please fetch the front wheel from the storage.' },
      expects: 'done',
      timeoutS: 120,
      durationS: 40,
      location: 'Storage',
    });
    expect(worker.actions.map((a) => `${a.key} after [${a.dependsOn.join(',')}]`)).toEqual(['paint after [ask]']);
    expect(worker.visits.find((v) => v.key === 'tell')!.after).toEqual(['paint']);
    // A worker step is no message: the dialogue speaks it from the worker step, once.
    expect(worker.messages.map((m) => m.node)).toEqual(['tell']);
  });

  it('an if that splits on an open location is reached once on each side', () => {
    const lib = libraryOf(kb, {
      open: `
id: open
nodes:
  start: { type: entry, next: c }
  c: { type: call, task: cmp, args: { t: $spot }, next: done }
  done: { type: end }
`,
      cmp: `
id: cmp
nodes:
  start: { type: entry, parameters: { t: { type: location } }, next: check }
  check: { type: if, condition: t == location("bench"), then: a, else: b }
  a: { type: robot, skill: move, location: $t, next: done }
  b: { type: robot, skill: move, location: $t, next: done }
  done: { type: end }
`,
    });
    const init = initializeTask(lib, kb, { task: 'open', args: {} });
    if (!init.ok) throw new Error('init');
    const { variants: vs } = simulateAll(lib, kb, init.value);
    expect(vs.map((v) => v.visits.map((x) => x.key).join(' '))).toEqual([
      'start c c:start c:check c:a c:done done',
      'start c c:start c:check c:b c:done done',
    ]);
  });

  it('a loop reaches a node again under a new key, the same as its action’s', () => {
    const lib = libraryOf(kb, {
      twice: `
id: twice
nodes:
  start: { type: entry, next: init }
  init: { type: computation, steps: [{ set: i, value: "0" }], next: go }
  go: { type: robot, skill: move, location: Storage, next: inc }
  inc: { type: computation, steps: [{ increment: i }], next: again }
  again: { type: if, condition: i < 2, then: go, else: done }
  done: { type: end }
`,
    });
    const init = initializeTask(lib, kb, { task: 'twice', args: {} });
    if (!init.ok) throw new Error('init');
    const [v] = simulateAll(lib, kb, init.value).variants;
    expect(v!.visits.map((x) => x.key)).toEqual([
      'start',
      'init',
      'go',
      'inc',
      'again',
      'go#2',
      'inc#2',
      'again#2',
      'done',
    ]);
    expect(v!.actions.map((a) => a.key)).toEqual(['go', 'go#2']);
  });
});
