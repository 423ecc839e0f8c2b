import { describe, expect, it } from 'vitest';
import { translator } from '../i18n/useT.ts';
import { refusalText } from './refusalText.ts';

const names: Record<string, string> = { 'EdelGold B-': 'goldenes Gehäuse', Mavic2: 'DJI Mavic 2', Baxter: 'Baxter' };
const name = (id: string) => names[id] ?? id;
const heavy = {
  robot: 'Mavic2',
  reason: 'EdelGold B- weighs 0.35 kg, more than the 0.15 kg Mavic2 can carry',
  refusal: { code: 'too_heavy', object: 'EdelGold B-', weightKg: 0.35, payloadKg: 0.15 } as const,
};

describe('a refusal in the planner’s language', () => {
  it('says it in German with display names and German numbers', () => {
    const de = translator('de');
    expect(refusalText(heavy, de, name, null, 'de')).toBe(
      'goldenes Gehäuse wiegt 0,35 kg, mehr als die 0,15 kg, die DJI Mavic 2 tragen kann',
    );
    const gripper = {
      robot: 'Baxter',
      reason: '…',
      refusal: { code: 'wrong_gripper', object: 'EdelGold B-', needed: 'textile', has: 'metal' } as const,
    };
    expect(refusalText(gripper, de, name, null, 'de')).toBe(
      'goldenes Gehäuse darf nur mit einem Greifer „textile“ angefasst werden; Baxter hat einen Greifer „metal“',
    );
    expect(
      refusalText(
        { robot: 'Baxter', reason: '…', refusal: { code: 'robot_not_allowed', allowed: ['Kuka', 'YuMi'] } },
        de,
        name,
        null,
        'de',
      ),
    ).toBe('die Aufgabe lässt hier nur Kuka, YuMi zu, und Baxter gehört nicht dazu');
  });

  it('in English as the server words it, and a robot’s own words as they came', () => {
    const en = translator('en');
    expect(refusalText(heavy, en, name, null, 'en')).toBe(
      'goldenes Gehäuse weighs 0.35 kg, more than the 0.15 kg DJI Mavic 2 can carry',
    );
    expect(refusalText({ robot: 'Mavic2', reason: 'battery low' }, translator('de'), name, null, 'de')).toBe(
      'battery low',
    );
  });
});
