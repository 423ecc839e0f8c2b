import { describe, expect, it } from 'vitest';
import { loadKnowledgeBase, type KnowledgeBaseSources } from '../model/loadKnowledgeBase.ts';
import { inverseChange, type KnowledgeBase } from './knowledgeBase.ts';

/** Loads YAML texts given per file; fails the test loudly when the fixture itself is wrong. */
export function kbFrom(files: {
  concepts?: string;
  instances?: string;
  locations?: string;
  robots?: string;
}): KnowledgeBase {
  const sources: Record<string, { path: string; text: string }> = {};
  for (const [k, text] of Object.entries(files)) sources[k] = { path: `${k}.yaml`, text };
  const r = loadKnowledgeBase(sources as KnowledgeBaseSources);
  if (!r.ok) throw new Error(r.issues.map((i) => `${i.file}:${i.line}: ${i.message}`).join('\n'));
  return r.value;
}

// Thesis Fig. 43, verbatim.
const FIG43_CONCEPTS = `
Screw:
  parents: [Object]
  properties:
    dimension: null
    head: null
    type: null

Cube:
  parents: [Object]
  properties:
    dimension: null

Wood_screw:
  parents: [Screw]
  override:
    type: wood

Metal_screw:
  parents: [Screw, ScrewableEntity]
  properties:
    magnetic: null
  override:
    type: metal
`;
const FIG43_INSTANCES = `
WScrew_M6:
  concepts: [Wood_screw]
  properties:
    location: bench
    dimension: M6
    head: Torx
    torque: 10Nm

MScrew_4mm:
  concepts: [Metal_screw]
  properties:
    magnetic: true
    location: box4
    dimension: 4mm
    head: Torx
    torque: 8Nm
`;
const FIG43_LOCATIONS = `
bench: { position: [0, 0] }
box4: { position: [3, 4] }
`;

describe('thesis Fig. 43: concepts and instances in YAML', () => {
  const kb = kbFrom({ concepts: FIG43_CONCEPTS, instances: FIG43_INSTANCES, locations: FIG43_LOCATIONS });

  it('resolves overridden inherited values', () => {
    expect(kb.getProperty('WScrew_M6', 'type')).toBe('wood');
    expect(kb.getProperty('MScrew_4mm', 'type')).toBe('metal');
  });

  it('keeps the instance values and properties no concept declared', () => {
    expect(kb.getProperty('MScrew_4mm', 'dimension')).toBe('4mm');
    expect(kb.getProperty('WScrew_M6', 'torque')).toBe('10Nm');
    expect(kb.getPropertyOrigins('WScrew_M6', 'torque')).toEqual([
      { origin: 'instance', value: '10Nm', source: 'instance' },
    ]);
  });

  it('inherits LocationEntity through the built-in Object', () => {
    expect(kb.getProperty('WScrew_M6', 'location')).toBe('bench');
    expect(kb.isA('WScrew_M6', 'LocationEntity')).toBe(true);
    expect(kb.isA('WScrew_M6', 'ObjectEntity')).toBe(true); // §7.3.3's name for Object
  });

  it('knows only the metal screw can be screwed (ScrewableEntity, §4.1)', () => {
    expect(kb.isA('MScrew_4mm', 'ScrewableEntity')).toBe(true);
    expect(kb.isA('WScrew_M6', 'ScrewableEntity')).toBe(false);
  });

  it('finds instances of a concept transitively', () => {
    expect(kb.instancesOf('Screw').map((i) => i.id)).toEqual(['WScrew_M6', 'MScrew_4mm']);
    expect(kb.instancesOf('Cube')).toEqual([]);
    expect(kb.instancesOf('Object').map((i) => i.id)).toEqual(['WScrew_M6', 'MScrew_4mm']);
  });

  it('says declared-without-value apart from not declared at all', () => {
    expect(kb.getProperty('WScrew_M6', 'magnetic')).toBeUndefined();
    const k2 = kbFrom({ concepts: FIG43_CONCEPTS, instances: 'c:\n  concepts: [Cube]\n' });
    expect(k2.getProperty('c', 'dimension')).toBeNull();
    expect(k2.getProperty('c', 'colour')).toBeUndefined();
  });

  it('finds the nearest instance with given properties (§4.5.4)', () => {
    expect(kb.nearestInstance({ concepts: ['Screw'], properties: { head: 'Torx' } }, 'box4')?.id).toBe('MScrew_4mm');
    expect(kb.nearestInstance({ concepts: ['Screw'], properties: { head: 'Torx' } }, 'bench')?.id).toBe('WScrew_M6');
    expect(kb.nearestInstance({ concepts: ['Screw'], properties: { head: 'Phillips' } }, 'bench')).toBeUndefined();
    expect(kb.findInstances({ concepts: ['Screw', 'ScrewableEntity'] }).map((i) => i.id)).toEqual(['MScrew_4mm']);
  });
});

describe('same-named properties from different parents (§4.1)', () => {
  const concepts = `
Painted:
  properties: { colour: red, size: null }
Sized:
  properties: { size: 10 }
Ball:
  parents: [Object, Painted, Sized]
BigBall:
  parents: [Ball]
  override: { Sized.size: 50 }
AnyBall:
  parents: [Ball]
  override: { size: 7 }
`;
  const instances = `
b1: { concepts: [Ball] }
b2: { concepts: [Ball], properties: { Sized.size: 12 } }
b3: { concepts: [BigBall] }
b4: { concepts: [AnyBall] }
b5: { concepts: [Ball], properties: { size: 3 } }
`;
  const kb = kbFrom({ concepts, instances });

  it('resolves to the nearest parent in declared order that has a value', () => {
    // Painted comes first but declares size without a value; Sized has 10.
    expect(kb.getProperty('b1', 'size')).toBe(10);
    expect(kb.getPropertyOrigins('b1', 'size')).toEqual([
      { origin: 'Painted', value: null, source: 'default' },
      { origin: 'Sized', value: 10, source: 'default' },
    ]);
  });

  it('sets one origin with a qualified key and leaves the other alone', () => {
    expect(kb.getPropertyOrigins('b2', 'size')).toEqual([
      { origin: 'Painted', value: null, source: 'default' },
      { origin: 'Sized', value: 12, source: 'instance' },
    ]);
  });

  it('overrides one origin from a subconcept', () => {
    expect(kb.getPropertyOrigins('b3', 'size')).toEqual([
      { origin: 'Painted', value: null, source: 'default' },
      { origin: 'Sized', value: 50, source: 'override', by: 'BigBall' },
    ]);
  });

  it('an unqualified override or own value applies to every origin and wins the lookup', () => {
    expect(kb.getProperty('b4', 'size')).toBe(7);
    expect(kb.getPropertyOrigins('b4', 'size').map((o) => o.value)).toEqual([7, 7]);
    expect(kb.getProperty('b5', 'size')).toBe(3);
    expect(kb.getPropertyOrigins('b5', 'size').map((o) => o.source)).toEqual(['instance', 'instance']);
  });
});

describe('robots (§4.3, Fig. 79)', () => {
  const concepts = `
MiR200:
  parents: [Robot, MoveSkill, StoreSkill]
UR_Arm:
  parents: [Robot, GrabSkill, ScrewSkill]
MobiPick:
  parents: [MiR200, UR_Arm]
`;
  const locations = `
l1: { zones: [floor] }
l2: { zones: [floor] }
l3: {}
`;
  const robots = `
mir:
  concepts: [MiR200]
  location: l1
  locations: ['@floor']
mobipick:
  concepts: [MobiPick]
  location: l2
  locations: ['*']
  skills:
    screw: [l3]
`;
  const kb = kbFrom({ concepts, locations, robots });

  it('a combined robot gains every skill of both parts', () => {
    expect(kb.capabilitiesOf('mobipick').sort()).toEqual(['grab', 'move', 'screw', 'store']);
    expect(kb.capabilitiesOf('mir').sort()).toEqual(['move', 'store']);
  });

  it('has a skillset with per-capability locations, zones expanded', () => {
    const ss = kb.getRobot('mobipick')!.skillset;
    expect([...ss.get('screw' as never)!.locations]).toEqual(['l3']);
    expect([...ss.get('move' as never)!.locations]).toEqual(['l1', 'l2', 'l3']);
    expect([...kb.getRobot('mir')!.skillset.get('move' as never)!.locations]).toEqual(['l1', 'l2']);
  });

  it('keeps the current location as a live property and robots as instances', () => {
    expect(kb.getProperty('mobipick', 'location')).toBe('l2');
    expect(kb.isA('mobipick', 'Robot')).toBe(true);
    expect(kb.isA('mobipick', 'GrabSkill')).toBe(true);
  });

  it('makes locations first-class instances', () => {
    expect(kb.isA('l1', 'Location')).toBe(true);
    expect(kb.getProperty('l1', 'zones')).toEqual(['floor']);
  });
  it('a robot that joins a KB does not join its forks or the KB it was forked from', () => {
    // Forks share the robots until one side adds one (simulation forks at every branch point).
    const live = kb.fork();
    const before = live.fork();
    const joined = (id: string) => ({
      robot: { id: id as never, skillset: kb.getRobot('mir')!.skillset },
      instance: {
        id: id as never,
        concepts: ['MiR200'] as never,
        properties: { location: 'l1' },
        name: id,
        synonyms: [],
      },
    });
    const rover = joined('rover');
    expect(live.addRobot(rover.robot, rover.instance)).toBe(true);
    const after = live.fork();
    const drone = joined('drone');
    expect(after.addRobot(drone.robot, drone.instance)).toBe(true);
    expect([...live.getRobots()].map((r) => r.id)).toEqual(['mir', 'mobipick', 'rover']);
    expect([...before.getRobots()].map((r) => r.id)).toEqual(['mir', 'mobipick']);
    expect([...kb.getRobots()].map((r) => r.id)).toEqual(['mir', 'mobipick']);
    expect([...after.getRobots()].map((r) => r.id)).toEqual(['mir', 'mobipick', 'rover', 'drone']);
    expect(live.getRobot('drone')).toBeUndefined();
  });
});

describe('run-time changes and cheap copies', () => {
  const kb = kbFrom({ concepts: FIG43_CONCEPTS, instances: FIG43_INSTANCES, locations: FIG43_LOCATIONS });

  it('a fork and the live KB never see each other’s writes', () => {
    const live = kb.fork();
    const sim = live.fork();
    sim.setProperty('WScrew_M6', 'location', 'box4');
    live.setProperty('MScrew_4mm', 'head', 'Hex');
    expect(live.getProperty('WScrew_M6', 'location')).toBe('bench');
    expect(sim.getProperty('WScrew_M6', 'location')).toBe('box4');
    expect(sim.getProperty('MScrew_4mm', 'head')).toBe('Torx');
    expect(kb.getProperty('MScrew_4mm', 'head')).toBe('Torx');
  });

  it('changes are reversible', () => {
    const k = kb.fork();
    const change = k.setProperty('WScrew_M6', 'colour', 'blue');
    expect(k.getProperty('WScrew_M6', 'colour')).toBe('blue');
    k.applyChange(inverseChange(change));
    expect(k.getProperty('WScrew_M6', 'colour')).toBeUndefined();
  });

  it('an object stored on a robot is where the robot is', () => {
    const k = kbFrom({
      concepts: `${FIG43_CONCEPTS}\nBot: { parents: [Robot, MoveSkill] }\n`,
      locations: FIG43_LOCATIONS,
      instances: FIG43_INSTANCES,
      robots: 'r1: { concepts: [Bot], location: bench, locations: ["*"] }',
    });
    k.setProperty('MScrew_4mm', 'location', 'r1');
    expect(k.locationOf('MScrew_4mm')).toBe('bench');
    k.setProperty('r1', 'location', 'box4');
    expect(k.locationOf('MScrew_4mm')).toBe('box4');
  });

  it('a copy of a 10,000-instance KB shares every instance instead of cloning it', () => {
    const lines = ['bench: { position: [0, 0] }'];
    const inst: string[] = [];
    for (let i = 0; i < 10_000; i++)
      inst.push(`s${i}: { concepts: [Metal_screw], properties: { location: bench, dimension: ${i} } }`);
    const big = kbFrom({ concepts: FIG43_CONCEPTS, instances: inst.join('\n'), locations: lines.join('\n') });
    const copy = big.fork();
    expect(copy.getInstanceCount()).toBe(10_001);
    // Same object, not an equal clone: the copy did not duplicate instance data.
    expect(copy.getInstance('s9999')).toBe(big.getInstance('s9999'));
    copy.setProperty('s5', 'dimension', 'changed');
    expect(copy.getInstance('s5')).not.toBe(big.getInstance('s5'));
    expect(big.getProperty('s5', 'dimension')).toBe(5);
    // Many nested forks still read right (that they stay shallow is checked in layered.test.ts).
    let k = copy;
    for (let i = 0; i < 100; i++) k = k.fork();
    expect(k.getProperty('s5', 'dimension')).toBe('changed');
  });
});
