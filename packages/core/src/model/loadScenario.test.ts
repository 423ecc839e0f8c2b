// Scenario assembly from texts alone, as the browser does it (the server reads the same texts from disk).
import { describe, expect, it } from 'vitest';
import { formatIssue } from '../issues.ts';
import { DEFAULT_PLANNER_CONFIG } from '../plan/config.ts';
import { loadScenario } from './loadScenario.ts';

const concepts = {
  path: 'concepts.yaml',
  text: 'Box: { parents: [Object, GraspableEntity] }\nGrabber: { parents: [Robot, GrabSkill] }\n',
};
const locations = { path: 'locations.yaml', text: 'Storage: { position: [0, 0] }\n' };
const instances = { path: 'instances.yaml', text: 'box: { concepts: [Box], properties: { location: Storage } }\n' };
const robots = { path: 'robots.yaml', text: 'arm: { concepts: [Grabber], location: Storage, locations: [Storage] }\n' };
const fetch = {
  path: 'tasks/fetch.yaml',
  text: 'id: fetch\nnodes:\n  start: { type: entry, callable: true, parameters: { object: { type: object } }, next: grab }\n  grab: { type: robot, skill: grab, location: Storage, inputs: { object: object }, next: done }\n  done: { type: end }\n',
};

describe('loadScenario', () => {
  it('builds the KB, the validated library and the planner settings from the texts', () => {
    const r = loadScenario({
      concepts,
      locations,
      instances,
      robots,
      tasks: [fetch],
      planner: { path: 'planner.yaml', text: 'actionOverheadS: 7\n' },
    });
    expect(r.ok).toBe(true);
    expect(r.kb?.getInstance('box')?.properties['location']).toBe('Storage');
    expect(r.library?.ids()).toEqual(['fetch']);
    expect(r.planner.actionOverheadS).toBe(7);
    // A callable task without sentences is a warning, not an error.
    expect(r.issues.map(formatIssue)).toEqual([
      "tasks/fetch.yaml:3: nodes.start: node 'start': a callable task needs sentences for the NLU [callable_without_sentences]",
    ]);
  });

  it('keeps what loads and reports the rest with file and line', () => {
    const broken = {
      path: 'tasks/broken.yaml',
      text: 'id: broken\nnodes:\n  start: { type: entry, next: gone }\n  done: { type: end }\n',
    };
    const r = loadScenario({
      concepts,
      locations,
      instances,
      tasks: [fetch, broken],
      planner: { path: 'planner.yaml', text: 'weights: { speed: 1 }\n' },
    });
    expect(r.ok).toBe(false);
    expect(r.library?.ids()).toEqual(['fetch', 'broken']);
    expect(r.planner).toEqual(DEFAULT_PLANNER_CONFIG);
    expect(r.issues.filter((i) => i.severity !== 'warning').map((i) => `${i.file}:${i.line}:${i.code}`)).toEqual([
      'tasks/broken.yaml:3:dangling_transition',
      'tasks/broken.yaml:4:unreachable_node',
      'tasks/broken.yaml:3:no_reachable_end',
      'planner.yaml:1:invalid_shape',
    ]);
  });

  it('without a usable KB there is nothing to check the tasks against', () => {
    const r = loadScenario({
      concepts: { path: 'concepts.yaml', text: 'Box: { parents: [Crate] }\n' },
      tasks: [fetch],
    });
    expect([r.ok, r.kb, r.library]).toEqual([false, undefined, undefined]);
    expect(r.issues.map((i) => i.code)).toEqual(['unknown_parent']);
    expect(loadScenario({ tasks: [fetch] }).issues.map((i) => i.code)).toEqual(['empty_scenario']);
  });
});
