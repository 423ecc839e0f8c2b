// The skill catalogue the editor builds robot-node forms from.
import { describe, expect, it } from 'vitest';
import { CAPABILITIES } from '../capabilities.ts';
import { ROBOT_ACTION_SPECS } from './robotActions.ts';
import { outcomeLabel, skillCatalogue, skillInfo } from './skillCatalogue.ts';

describe('skillCatalogue', () => {
  it('lists every capability with a robot-action schema, in the capability table’s order', () => {
    expect(skillCatalogue().map((s) => s.skill)).toEqual(
      CAPABILITIES.map((c) => c.capability).filter((c) => ROBOT_ACTION_SPECS.some((s) => s.capability === c)),
    );
    expect(skillCatalogue()).toHaveLength(13);
  });

  it('says per skill its inputs, outcomes and the concept an object needs, in English and German', () => {
    expect(skillInfo('paint')).toEqual({
      skill: 'paint',
      label: { en: 'Paint', de: 'Lackieren' },
      help: { en: 'paint an object in a colour', de: 'ein Objekt in einer Farbe lackieren' },
      skillConcept: 'PaintSkill',
      objectConcept: 'PaintableEntity',
      inputs: [
        {
          name: 'object',
          type: 'object',
          expects: 'instance',
          required: true,
          label: { en: 'Object', de: 'Objekt' },
          description: { en: 'the object to act on', de: 'das Objekt, an dem gearbeitet wird' },
        },
        {
          name: 'colour',
          type: 'colour',
          expects: 'string',
          required: true,
          label: { en: 'Colour', de: 'Farbe' },
          description: { en: 'the colour to paint', de: 'die Farbe, in der lackiert wird' },
        },
      ],
      outcomes: [
        { id: 'success', label: { en: 'success', de: 'Erfolg' }, success: true },
        { id: 'error', label: { en: 'error', de: 'Fehler' }, success: false },
      ],
    });
    expect(skillInfo('move')).toMatchObject({
      objectConcept: null,
      inputs: [],
      outcomes: [{ id: 'success' }, { id: 'navigation_error' }, { id: 'error' }],
    });
    expect(skillInfo('grab')?.objectConcept).toBe('GraspableEntity');
    expect(skillInfo('teleport')).toBeUndefined();
  });

  it('names every outcome and input in both languages', () => {
    for (const s of skillCatalogue()) {
      for (const text of [
        s.label,
        s.help,
        ...s.inputs.flatMap((i) => [i.label, i.description]),
        ...s.outcomes.map((o) => o.label),
      ]) {
        expect(text.en, s.skill).not.toBe('');
        expect(text.de, s.skill).not.toBe('');
      }
      // Every outcome has a translation, not its id shown twice.
      for (const o of s.outcomes) expect(o.label.de, `${s.skill}.${o.id}`).not.toBe(o.id);
    }
    expect(outcomeLabel('jammed')).toEqual({ en: 'jammed', de: 'jammed' });
  });
});
