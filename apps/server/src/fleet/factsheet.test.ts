import { describe, expect, it } from 'vitest';
import { checkMessage, createHeaderFactory, type Factsheet } from '../mqtt/vda5050.ts';
import { buildFactsheet, readSkillflowExtension } from './factsheet.ts';
import { robotProfile } from './profile.ts';
import { loadMrk40 } from './testHelpers.ts';

const kb = loadMrk40();

describe('buildFactsheet', () => {
  it('is a schema-valid 2.1 factsheet for every robot of the scenario', () => {
    const headers = createHeaderFactory();
    for (const robot of kb.getRobots()) {
      const f = buildFactsheet(robotProfile(kb, robot.id), headers, { maxPayloadBytes: 1000, stateIntervalS: 10 });
      expect(checkMessage('factsheet', f)).toBeUndefined();
      expect(readSkillflowExtension(f)).toBe(f.skillflow);
    }
  });

  it('declares YuMi: no payload limit in the model, no travel, its own durations', () => {
    const f = buildFactsheet(robotProfile(kb, 'YuMi'), createHeaderFactory(), {
      maxPayloadBytes: 1000,
      stateIntervalS: 10,
    });
    expect(f.typeSpecification).toMatchObject({ seriesName: 'YuMi', maxLoadMass: 0, navigationTypes: [] });
    expect(f.protocolLimits.maxStringLens).toEqual({ msgLen: 1000 });
    expect(f.skillflow).toEqual({
      schema: 'skillflow-robot/1',
      robotId: 'YuMi',
      name: 'YuMi',
      skills: [
        { capability: 'glue', actionType: 'glue', locations: ['YuMiCell'], durationS: 45 },
        { capability: 'inspect', actionType: 'inspect', locations: ['YuMiCell'], durationS: 30 },
      ],
    });
  });
});

describe('readSkillflowExtension', () => {
  it('ignores factsheets without a block it understands', () => {
    const f = buildFactsheet(robotProfile(kb, 'Kuka'), createHeaderFactory(), {
      maxPayloadBytes: 1000,
      stateIntervalS: 10,
    });
    const { skillflow, ...plain } = f;
    expect(readSkillflowExtension(plain as Factsheet)).toBeUndefined();
    expect(
      readSkillflowExtension({ ...plain, skillflow: { ...skillflow, schema: 'skillflow-robot/2' } } as Factsheet),
    ).toBeUndefined();
    expect(
      readSkillflowExtension({
        ...plain,
        skillflow: { ...skillflow, skills: [{ capability: 'x', locations: 'Storage' }] },
      } as Factsheet),
    ).toBeUndefined();
  });
});
