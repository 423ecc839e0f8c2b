// The vocabulary's task words must name what the library has: the dialogue speaks them.
import { describe, expect, it } from 'vitest';
import { formatIssue } from '../issues.ts';
import { loadScenario } from '../model/loadScenario.ts';
import { modelSpeech } from './modelText.ts';

const concepts = {
  path: 'concepts.yaml',
  text: 'Box: { parents: [Object, GraspableEntity] }\nGrabber: { parents: [Robot, GrabSkill] }\n',
};
const locations = { path: 'locations.yaml', text: 'Storage: { position: [0, 0] }\n' };
const instances = { path: 'instances.yaml', text: 'box: { concepts: [Box], properties: { location: Storage } }\n' };
const robots = { path: 'robots.yaml', text: 'arm: { concepts: [Grabber], location: Storage, locations: [Storage] }\n' };
const fetch = {
  path: 'tasks/fetch.yaml',
  text: [
    'id: fetch',
    'nodes:',
    '  start: { type: entry, callable: true, parameters: { object: { type: object } }, sentences: { en: ["fetch the {object}"] }, next: grab }',
    '  grab: { type: robot, skill: grab, location: Storage, inputs: { object: object }, next: tell }',
    '  tell: { type: interaction, say: "The {object} is here.", next: done }',
    '  done: { type: end }',
    '',
  ].join('\n'),
};

describe('task words in vocabulary.yaml', () => {
  it("load when they name the library's tasks, parameters, nodes and placeholders", () => {
    const vocabulary = {
      path: 'vocabulary.yaml',
      text: 'tasks:\n  fetch:\n    will: { en: "fetch {object}", de: "{object} holen" }\n    say:\n      tell: { de: "{object} ist da." }\n',
    };
    const r = loadScenario({ concepts, locations, instances, robots, vocabulary, tasks: [fetch] });
    expect(r.issues.filter((i) => i.severity !== 'warning')).toEqual([]);
    expect(r.kb!.vocabulary.tasks.get('fetch')!.will).toEqual({ en: ['fetch {object}'], de: ['{object} holen'] });
  });

  it('are warned about with file and line otherwise, and the scenario still loads', () => {
    const vocabulary = {
      path: 'vocabulary.yaml',
      text: [
        'tasks:',
        '  fetch:',
        '    will: { en: "fetch {thing}" }',
        '    say:',
        '      tel: { de: "Da." }',
        '      tell: { de: "{object.location} ist da.", fr: "{object est là." }',
        '  carry:',
        '    will: { en: carry it }',
        '',
      ].join('\n'),
    };
    const r = loadScenario({ concepts, locations, instances, robots, vocabulary, tasks: [fetch] });
    // A task edit can leave task words behind (a node renamed in the editor): the server must still
    // start, and what no longer fits is not spoken (below).
    expect(r.ok).toBe(true);
    expect(r.issues.filter((i) => i.path?.[0] === 'tasks').map(formatIssue)).toEqual([
      "vocabulary.yaml:3: tasks.fetch.will.en.0: '{thing}' is no parameter of 'fetch' (object) [unknown_parameter]",
      "vocabulary.yaml:5: tasks.fetch.say.tel: 'fetch' has no interaction or exception node 'tel' [unknown_node]",
      "vocabulary.yaml:6: tasks.fetch.say.tell.de: '{object.location}' is not in the node's own text \"The {object} is here.\" [unknown_placeholder]",
      "vocabulary.yaml:6: tasks.fetch.say.tell.fr: \"{object est là.\" is not a text with {placeholders}: Placeholder '{' is never closed by '}'; write '{{' for a literal brace (column 1) [invalid_template]",
      "vocabulary.yaml:7: tasks.carry: there is no task 'carry' [unknown_task]",
    ]);
    // The German text with a placeholder the node's text lacks is not spoken (no value for it).
    const said = { task: 'fetch', node: 'tell', text: 'The box is here.' };
    expect(modelSpeech(r.library!, r.kb!, said, 'de')).toBeNull();
    expect(modelSpeech(r.library!, r.kb!, said, 'en')).toBe('The box is here.');
  });
});
