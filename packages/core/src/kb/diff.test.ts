import { describe, expect, it } from 'vitest';
import { robotId } from '../ids.ts';
import { skill, skillset } from '../skills.ts';
import { kbOf } from '../task/testing.ts';
import { aboxChanges, rebaseKnowledgeBase, replayChanges } from './diff.ts';

const concepts = 'Part:\n  parents: [Object, GraspableEntity]\n  properties:\n    colour: null\n';
const locations = 'Shelf:\n  position: [0, 0]\nBench:\n  position: [5, 0]\nOven:\n  position: [9, 0]\n';
const instances = (extra = '') =>
  `bolt:\n  concepts: [Part]\n  properties: { location: Shelf, colour: grey }\nnut:\n  concepts: [Part]\n  properties: { location: Shelf }\n${extra}`;
const robots = 'arm:\n  concepts: [Robot]\n  location: Bench\n  locations: [Bench]\n';

describe('rebaseKnowledgeBase: a reloaded model keeps what execution changed', () => {
  const files = kbOf({ concepts, locations, instances: instances(), robots });

  it('carries execution’s changes over to the edited model', () => {
    const live = files.fork();
    live.setProperty('bolt', 'location', 'Bench');
    live.setProperty('nut', 'colour', 'red');
    // The planner adds a washer and changes nothing the runs touched.
    const edited = kbOf({
      concepts,
      locations,
      instances: instances('washer:\n  concepts: [Part]\n  properties: { location: Oven }\n'),
      robots,
    });
    const r = rebaseKnowledgeBase(files, edited, live);
    expect(r.kb.getProperty('bolt', 'location')).toBe('Bench');
    expect(r.kb.getProperty('nut', 'colour')).toBe('red');
    expect(r.kb.getProperty('washer', 'location')).toBe('Oven');
    expect(r.kept).toHaveLength(2);
    expect(r.dropped).toEqual([]);
    // The edited KB itself (what the files say) is left as loaded.
    expect(edited.getProperty('bolt', 'location')).toBe('Shelf');
  });

  it("lets the planner's own edit of a property win, and drops changes of removed instances", () => {
    const live = files.fork();
    live.setProperty('bolt', 'location', 'Bench');
    live.setProperty('nut', 'location', 'Bench');
    // The planner put the bolt into the oven by hand and deleted the nut.
    const edited = kbOf({
      concepts,
      locations,
      instances: 'bolt:\n  concepts: [Part]\n  properties: { location: Oven, colour: grey }\n',
      robots,
    });
    const r = rebaseKnowledgeBase(files, edited, live);
    expect(r.kb.getProperty('bolt', 'location')).toBe('Oven');
    expect(r.kb.getInstance('nut')).toBeUndefined();
    expect(r.dropped.map((d) => d.why)).toEqual([
      'the edit sets bolt.location itself',
      "the model no longer has 'nut'",
    ]);
  });

  it('drops a move to a place the model no longer has', () => {
    const live = files.fork();
    live.setProperty('nut', 'location', 'Oven');
    live.setProperty('bolt', 'colour', 'red');
    const edited = kbOf({
      concepts,
      locations: 'Shelf:\n  position: [0, 0]\nBench:\n  position: [5, 0]\n',
      instances: instances(),
      robots,
    });
    const r = rebaseKnowledgeBase(files, edited, live);
    expect(r.kb.getProperty('nut', 'location')).toBe('Shelf');
    expect(r.kb.getProperty('bolt', 'colour')).toBe('red');
    expect(r.dropped.map((d) => d.why)).toEqual(["'Oven', where nut is, is no longer in the model"]);
  });

  it('keeps a robot that joined at run time, unless the model defines it now', () => {
    const live = files.fork();
    const instance = {
      id: 'rover' as never,
      concepts: ['Robot'] as never,
      properties: { location: 'Bench' },
      name: 'rover',
      synonyms: [],
    };
    live.addRobot({ id: robotId('rover'), skillset: skillset([skill('grab', ['Bench'])]) }, instance);
    const r = rebaseKnowledgeBase(files, kbOf({ concepts, locations, instances: instances(), robots }), live);
    expect(
      r.kb
        .getRobot('rover')
        ?.skillset.get('grab' as never)
        ?.locations.has('Bench' as never),
    ).toBe(true);
    const defined = kbOf({
      concepts,
      locations,
      instances: instances(),
      robots: `${robots}rover:\n  concepts: [Robot]\n  location: Shelf\n  locations: [Shelf]\n`,
    });
    const again = rebaseKnowledgeBase(files, defined, live);
    expect(again.kb.getRobot('rover')?.skillset.get('grab' as never)).toBeUndefined();
    expect(again.dropped.map((d) => d.why)).toContain("the model defines 'rover' now");
  });

  it('aboxChanges lists what differs; replayChanges skips changes of instances that are gone', () => {
    const live = files.fork();
    live.setProperty('bolt', 'colour', 'blue');
    expect(aboxChanges(files, live)).toEqual([
      { type: 'property_set', instance: 'bolt', property: 'colour', before: 'grey', after: 'blue' },
    ]);
    expect(aboxChanges(files, files.fork())).toEqual([]);
    const target = kbOf({ concepts, locations, instances: 'bolt:\n  concepts: [Part]\n', robots });
    const skipped = replayChanges(target, [
      ...aboxChanges(files, live),
      { type: 'property_set', instance: 'nut' as never, property: 'location', before: 'Shelf', after: 'Bench' },
    ]);
    expect(skipped.map((c) => (c.type === 'property_set' ? c.instance : ''))).toEqual(['nut']);
    expect(target.getProperty('bolt', 'colour')).toBe('blue');
  });
});
