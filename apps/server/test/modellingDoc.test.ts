import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { skillCatalogue } from '@skillflow/core';
import { EXAMPLE_DIR, generatedSections, renderDoc } from '../src/docs/modellingDoc.ts';
import { REPO } from './helpers.ts';

describe('docs/modelling.md', () => {
  const text = readFileSync(join(REPO, 'docs/modelling.md'), 'utf8');

  it('its generated parts are current (run npm run docs)', () => {
    expect(renderDoc(text, generatedSections(REPO))).toBe(text);
  });

  it('the skill table lists every skill of the registry with its checked limits; the worked example is the fixture that runs', () => {
    for (const s of skillCatalogue()) expect(text).toContain(`| \`${s.skill}\` | \`${s.skillConcept}\` |`);
    expect(text).toContain(
      '| `grab` | `GrabSkill` | `GraspableEntity` | `object` (object) | `success`, `not_found`, `error` | `payload_kg` ≥ object `weight_kg`; object `required_gripper` = robot `gripper` |',
    );
    expect(text).toContain(
      '| `paint` | `PaintSkill` | `PaintableEntity` | `object` (object), `colour` (colour) | `success`, `error` | — |',
    );
    expect(text).toContain(readFileSync(join(REPO, EXAMPLE_DIR, 'tasks/carry_panel.yaml'), 'utf8').trimEnd());
  });

  it('renderDoc refuses a marker without a section and a section without markers', () => {
    expect(() => renderDoc('<!-- generated:nope -->\n<!-- /generated:nope -->', {})).toThrow(
      "no generated section 'nope'",
    );
    expect(() => renderDoc('no markers', { skills: 'x' })).toThrow("no markers for 'skills'");
  });
});
