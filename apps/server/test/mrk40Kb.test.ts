// The MRK4.0 knowledge base against thesis ch. 7: Table 4 exactly, and the object model of §7.3.1.
import { describe, expect, it } from 'vitest';
import { join } from 'node:path';
import { loadScenarioDir } from '../src/scenario.ts';
import { REPO } from './helpers.ts';

const r = loadScenarioDir(join(REPO, 'models/mrk40'));
if (!r.ok) throw new Error(JSON.stringify(r.issues, null, 2));
const kb = r.value.kb;
const num = (id: string) => kb.getLocation(id)!.number;

function table4(): Record<string, Record<string, number[]>> {
  const out: Record<string, Record<string, number[]>> = {};
  for (const robot of kb.getRobots()) {
    out[robot.id] = Object.fromEntries(
      [...robot.skillset.values()].map((s) => [
        s.capability,
        [...s.locations]
          .map(num)
          .filter((n): n is number => n !== undefined)
          .sort(),
      ]),
    );
  }
  return out;
}

describe('MRK4.0 fleet = thesis Table 4', () => {
  it('has exactly the skills and locations of Table 4', () => {
    expect(table4()).toEqual({
      MobiPick: { grab: [1, 2, 3, 4, 5], move: [1, 2, 3, 4, 5], store: [1, 2, 3, 4, 5] },
      YuMi: { glue: [2], inspect: [2] },
      Mavic2: { grab: [1, 2, 3, 4], move: [1, 2, 3, 4], store: [1, 2, 3, 4] },
      Sawyer: { grab: [5] },
      Kuka: { inspect: [3] },
      MiR_Toolbox: { move: [1, 2, 3, 4, 5], store: [1, 2, 3, 4, 5] },
      Baxter: { grab: [1, 2, 3, 4, 5], move: [1, 2, 3, 4, 5] },
    });
  });

  it('builds MobiPick from MiR and UR concepts (Fig. 79) and Baxter from Baxter + Mobility Base', () => {
    expect(kb.isA('MobiPick', 'MiR200')).toBe(true);
    expect(kb.isA('MobiPick', 'UR_Arm')).toBe(true);
    expect(kb.isA('Baxter', 'MobilityBase')).toBe(true);
    expect(kb.getProperty('MobiPick', 'payload_kg')).toBe(10);
  });
});

describe('MRK4.0 objects (§7.3.1)', () => {
  it('only Edelmeier housings can be glued', () => {
    expect(kb.isA('EdelGold B-', 'GlueableEntity')).toBe(true);
    expect(kb.isA('Berger Gold A1', 'GlueableEntity')).toBe(false);
    expect(kb.getProperty('Berger Gold A1', 'manufacturer')).toBe('Berger');
  });

  it('gold finishes are inspectable and need a textile gripper', () => {
    expect(kb.isA('EdelGold B-', 'InspectableEntity')).toBe(true);
    expect(kb.getProperty('EdelGold B-', 'required_gripper')).toBe('textile');
  });

  it('has the §7.5 components with weights, heavier housings than the drone can carry', () => {
    for (const id of ['EdelGold B-', 'Precise Clock A3', 'Crystalclear 45mm', 'brown leather band']) {
      expect(kb.getInstance(id), id).toBeDefined();
      expect(typeof kb.getProperty(id, 'weight_kg'), id).toBe('number');
    }
    const payload = kb.getProperty('Mavic2', 'payload_kg') as number;
    expect(kb.getProperty('EdelGold B-', 'weight_kg') as number).toBeGreaterThan(payload);
    expect(kb.getProperty('Precise Clock A3', 'weight_kg') as number).toBeLessThan(payload);
  });

  it('matches clockwork and housing by their size interface, screws by their thread', () => {
    expect(kb.getProperty('Precise Clock A3', 'clockwork_diameter_mm')).toBe(
      kb.getProperty('EdelGold B-', 'clockwork_diameter_mm'),
    );
    expect(kb.getProperty('Crystalclear 45mm', 'glass_diameter_mm')).toBe(
      kb.getProperty('Precise Clock A3', 'glass_diameter_mm'),
    );
    const thread = kb.getProperty('EdelGold B-', 'thread_diameter_mm');
    expect(
      kb.findInstances({ concepts: ['Screw'], properties: { thread_diameter_mm: thread ?? null } }).map((s) => s.id),
    ).toEqual(['Screw M1.0x4', 'Screw M1.0x3']);
  });
});
