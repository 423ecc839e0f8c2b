// The thesis's task examples (§4.5, §6.2.3) loaded from YAML, with the requirements it states.
import { describe, expect, it } from 'vitest';
import { initializeTask } from './initialize.ts';
import { simulateAll } from './simulate.ts';
import { classifyTask } from './itax.ts';
import { canonical, kbOf, libraryOf, requirementsOf } from './testing.ts';

const kb = kbOf({
  concepts: `
Ball:
  parents: [Object, GraspableEntity, StorableEntity, PaintableEntity, PlaceableEntity]
  properties: { wanted_colour: null }
Stone:
  parents: [Object, GraspableEntity]
MetalScrew:
  parents: [Object, GraspableEntity, StorableEntity, ScrewableEntity]
Workpiece:
  parents: [Object, ScrewableEntity, PressableEntity, GraspableEntity]
Plate:
  parents: [Object, EngravableEntity]
`,
  locations: `
bench: { position: [0, 0] }
Storage: { position: [10, 0] }
Location1: { position: [0, 10] }
Location2: { position: [10, 10] }
PaintStation: { position: [5, 5] }
`,
  instances: `
ball: { concepts: [Ball], properties: { location: Storage, wanted_colour: red } }
stone: { concepts: [Stone], properties: { location: bench } }
screw: { concepts: [MetalScrew], properties: { location: Storage } }
workpiece: { concepts: [Workpiece], properties: { location: bench } }
plate1: { concepts: [Plate], properties: { location: Location1 } }
plate2: { concepts: [Plate], properties: { location: Location2 } }
ball1: { concepts: [Ball], properties: { location: Location1 } }
`,
});

describe('Fig. 56: if-statement guarding a paint action', () => {
  const lib = libraryOf(kb, {
    paint_if_possible: `
id: paint_if_possible
nodes:
  start:
    type: entry
    parameters:
      object: { type: object }
    next: paintable
  paintable:
    type: if
    condition: object is PaintableEntity
    then: pick_colour
    else: refuse
  refuse:
    type: interaction
    say: "{object} cannot be painted"
    next: done
  pick_colour:
    type: computation
    steps:
      - set: colour
        value: object.wanted_colour
      - set: A
        value: object.location
    next: paint
  paint:
    type: robot
    skill: paint
    location: $A
    inputs: { object: object, colour: colour }
    next: done
  done: { type: end }
`,
  });

  it('paints a paintable object in the colour its property says', () => {
    const init = initializeTask(lib, kb, { task: 'paint_if_possible', args: { object: 'ball' } });
    if (!init.ok) throw new Error('init');
    const { variants } = simulateAll(lib, kb, init.value);
    expect(variants).toHaveLength(1);
    expect(canonical(variants[0]!.requirement)).toEqual(['{(paint, {Storage})}']);
    expect(variants[0]!.actions[0]!.inputs).toEqual({ object: 'ball', colour: 'red' });
    expect(variants[0]!.finalKb.getProperty('ball', 'colour')).toBe('red');
    // The simulation worked on a copy: the live KB is unchanged.
    expect(kb.getProperty('ball', 'colour')).toBeNull();
  });

  it('tells the worker instead when the object cannot be painted', () => {
    const init = initializeTask(lib, kb, { task: 'paint_if_possible', args: { object: 'stone' } });
    if (!init.ok) throw new Error('init');
    const { variants } = simulateAll(lib, kb, init.value);
    expect(variants).toHaveLength(1);
    expect(variants[0]!.requirement).toEqual([]);
    expect(variants[0]!.messages.map((m) => m.text)).toEqual(['stone cannot be painted']);
  });
});

describe('Fig. 57: skill selector with a red and a green path', () => {
  // SkillA, SkillB, SkillC of the figure are grab, screw and press here.
  const lib = libraryOf(kb, {
    red_or_green: `
id: red_or_green
nodes:
  start: { type: entry, next: choose }
  choose:
    type: selector
    branches: [red_a, green_c]
    next: done
  red_a: { type: robot, skill: grab, location: bench, inputs: { object: '"workpiece"' }, next: red_b }
  red_b: { type: robot, skill: screw, location: bench, inputs: { object: '"workpiece"' }, next: done }
  green_c: { type: robot, skill: press, location: bench, inputs: { object: '"workpiece"' }, next: done }
  done: { type: end }
`,
  });

  it('has one task requirement per path, as in §4.5.5', () => {
    expect(requirementsOf(kb, lib, 'red_or_green', {})).toEqual([
      ['{(grab, {bench}), (screw, {bench})}'],
      ['{(press, {bench})}'],
    ]);
  });

  it('is a complex-dependency (CD) task', () => {
    expect(classifyTask(lib, 'red_or_green')).toBe('CD');
  });
});

describe('Fig. 58: parallel execution, "mount the red ball"', () => {
  const lib = libraryOf(kb, {
    mount_red_ball: `
id: mount_red_ball
nodes:
  start: { type: entry, next: prepare }
  prepare:
    type: parallel
    branches: [fetch_ball, fetch_screw]
    next: hand_over
  hand_over: { type: turnover, next: screw_together }
  fetch_ball: { type: robot, skill: grab, location: Storage, inputs: { object: '"ball"' }, next: to_paint }
  to_paint: { type: robot, skill: move, location: PaintStation, next: drop_ball }
  drop_ball: { type: robot, skill: place, location: PaintStation, inputs: { object: '"ball"' }, next: paint_ball }
  paint_ball: { type: robot, skill: paint, location: PaintStation, inputs: { object: '"ball"', colour: '"red"' }, next: hand_over }
  fetch_screw: { type: robot, skill: grab, location: Storage, inputs: { object: '"screw"' }, next: load_screw }
  load_screw: { type: robot, skill: store, location: Storage, inputs: { object: '"screw"' }, next: to_bench }
  to_bench: { type: robot, skill: move, location: bench, next: unload_screw }
  unload_screw: { type: robot, skill: grab, location: bench, inputs: { object: '"screw"' }, next: hand_over }
  screw_together: { type: robot, skill: screw, location: bench, inputs: { object: '"screw"', to: '"workpiece"' }, next: done }
  done: { type: end }
`,
  });

  it('gives each parallel branch its own robot requirement, synchronised before the screwing', () => {
    const init = initializeTask(lib, kb, { task: 'mount_red_ball', args: {} });
    if (!init.ok) throw new Error('init');
    const { variants, problems } = simulateAll(lib, kb, init.value);
    expect(problems).toEqual([]);
    const v = variants[0]!;
    expect(canonical(v.requirement)).toEqual([
      '{(grab, {Storage}), (move, {PaintStation}), (paint, {PaintStation}), (place, {PaintStation})}',
      '{(grab, {Storage, bench}), (move, {bench}), (store, {Storage})}',
      '{(screw, {bench})}',
    ]);
    // Both branches start at once; the screwing waits for both (the join).
    const deps = Object.fromEntries(v.actions.map((a) => [a.key, a.dependsOn]));
    expect(deps['fetch_ball']).toEqual([]);
    expect(deps['fetch_screw']).toEqual([]);
    expect(deps['screw_together']).toEqual(['paint_ball', 'unload_screw']);
    expect(v.segments[1]!.parallelGroup).toBe('prepare');
    expect(v.finalKb.getProperty('ball', 'colour')).toBe('red');
    expect(v.finalKb.getProperty('screw', 'attached_to')).toBe('workpiece');
  });

  it('is a cross-schedule (XD) task', () => {
    expect(classifyTask(lib, 'mount_red_ball')).toBe('XD');
  });
});

describe('Fig. 59 and Fig. 66: subtask calls unfold with their own scope', () => {
  const bring = `
id: bring_to
nodes:
  start:
    type: entry
    parameters:
      x: { type: object }
      target: { type: location }
    next: where
  where:
    type: computation
    steps:
      - set: A
        value: x.location
    next: go
  go: { type: robot, skill: move, location: $A, next: pick }
  pick: { type: robot, skill: grab, location: $A, inputs: { object: x }, next: load }
  load: { type: robot, skill: store, location: $A, inputs: { object: x }, next: drive }
  drive: { type: robot, skill: move, location: $target, next: unload }
  unload: { type: robot, skill: grab, location: $target, inputs: { object: x }, next: done }
  done: { type: end }
`;
  const lib = libraryOf(kb, {
    bring_to: bring,
    prepare_workpiece: `
id: prepare_workpiece
nodes:
  start:
    type: entry
    parameters:
      first: { type: object }
      second: { type: object }
    next: A_is_mine
  A_is_mine:
    type: computation
    steps:
      - set: A
        value: '"caller"'
    next: bring_first
  bring_first: { type: call, task: bring_to, args: { x: first, target: '"bench"' }, next: bring_second }
  bring_second: { type: call, task: bring_to, args: { x: second, target: '"bench"' }, next: check }
  check:
    type: if
    condition: A == "caller"
    then: done
    else: leaked
  leaked: { type: exception, message: "the subtask changed the caller's variable" }
  done: { type: end }
`,
  });

  it('inlines both calls, each with its own variables', () => {
    const init = initializeTask(lib, kb, { task: 'prepare_workpiece', args: { first: 'ball', second: 'screw' } });
    if (!init.ok) throw new Error('init');
    const { variants, problems } = simulateAll(lib, kb, init.value);
    expect(problems).toEqual([]);
    expect(variants).toHaveLength(1);
    expect(variants[0]!.actions.map((a) => a.key)).toEqual([
      'bring_first:go',
      'bring_first:pick',
      'bring_first:load',
      'bring_first:drive',
      'bring_first:unload',
      'bring_second:go',
      'bring_second:pick',
      'bring_second:load',
      'bring_second:drive',
      'bring_second:unload',
    ]);
    // No turnover: one robot does both (one robot requirement, Algorithm 1 over both calls).
    expect(canonical(variants[0]!.requirement)).toEqual([
      '{(grab, {Storage, bench}), (move, {Storage, bench}), (store, {Storage})}',
    ]);
    expect(variants[0]!.finalKb.getProperty('ball', 'location')).toBe('bench');
    expect(variants[0]!.finalKb.getProperty('screw', 'location')).toBe('bench');
  });

  it('is in-schedule (ID): no turnover, parallel or selector, also in the called task', () => {
    expect(classifyTask(lib, 'prepare_workpiece')).toBe('ID');
  });
});

describe('Fig. 67: task requirements of three paths (§6.2.3)', () => {
  const lib = libraryOf(kb, {
    three_paths: `
id: three_paths
nodes:
  start: { type: entry, next: ways }
  ways:
    type: selector
    branches: [red_engrave, green_paint, purple_move]
    next: to_storage
  red_engrave: { type: robot, skill: engrave, location: Location1, inputs: { object: '"plate1"', text: '"A"' }, next: to_storage }
  green_paint: { type: robot, skill: paint, location: Location1, inputs: { object: '"ball1"', colour: '"green"' }, next: to_storage }
  purple_move: { type: robot, skill: move, location: Location2, next: purple_engrave }
  purple_engrave: { type: robot, skill: engrave, location: Location2, inputs: { object: '"plate2"', text: '"B"' }, next: to_storage }
  to_storage: { type: robot, skill: move, location: Storage, next: done }
  done: { type: end }
`,
  });

  it('gives exactly the thesis requirements of the red, green and purple paths', () => {
    expect(requirementsOf(kb, lib, 'three_paths', {})).toEqual([
      ['{(engrave, {Location1}), (move, {Storage})}'],
      ['{(move, {Storage}), (paint, {Location1})}'],
      ['{(engrave, {Location2}), (move, {Location2, Storage})}'],
    ]);
  });
});

describe('§4.2.2 bring_blue_object as a task with turnovers (Fig. 46)', () => {
  const lib = libraryOf(kb, {
    bring_blue_object: `
id: bring_blue_object
nodes:
  start:
    type: entry
    parameters:
      object: { type: object, concepts: [PaintableEntity] }
    next: take_go
  take_go: { type: robot, skill: move, location: Storage, next: take_grab }
  take_grab: { type: robot, skill: grab, location: Storage, inputs: { object: object }, next: take_store }
  take_store: { type: robot, skill: store, location: Storage, inputs: { object: object }, next: take_drive }
  take_drive: { type: robot, skill: move, location: PaintStation, next: take_unload }
  take_unload: { type: robot, skill: grab, location: PaintStation, inputs: { object: object }, next: hand_over }
  hand_over: { type: turnover, next: paint }
  paint: { type: robot, skill: paint, location: PaintStation, inputs: { object: object, colour: '"blue"' }, next: hand_back }
  hand_back: { type: turnover, next: bring_go }
  bring_go: { type: robot, skill: move, location: PaintStation, next: bring_grab }
  bring_grab: { type: robot, skill: grab, location: PaintStation, inputs: { object: object }, next: bring_store }
  bring_store: { type: robot, skill: store, location: PaintStation, inputs: { object: object }, next: bring_drive }
  bring_drive: { type: robot, skill: move, location: bench, next: bring_unload }
  bring_unload: { type: robot, skill: grab, location: bench, inputs: { object: object }, next: done }
  done: { type: end }
`,
  });

  it('has the three robot requirements of the thesis (green = Storage, purple = PaintStation, blue = bench)', () => {
    expect(requirementsOf(kb, lib, 'bring_blue_object', { object: 'ball' })).toEqual([
      [
        '{(grab, {PaintStation, Storage}), (move, {PaintStation, Storage}), (store, {Storage})}',
        '{(paint, {PaintStation})}',
        '{(grab, {PaintStation, bench}), (move, {PaintStation, bench}), (store, {PaintStation})}',
      ],
    ]);
  });

  it('refuses an argument that violates the parameter constraint, naming the parameter', () => {
    const init = initializeTask(lib, kb, { task: 'bring_blue_object', args: { object: 'stone' } });
    expect(init.ok).toBe(false);
    if (init.ok) return;
    expect(init.issues).toEqual([
      expect.objectContaining({
        code: 'constraint_violated',
        parameter: 'object',
        given: 'stone',
        message: "'stone' cannot be used as the object: it is not a PaintableEntity",
      }),
    ]);
  });
});
