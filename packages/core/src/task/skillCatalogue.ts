import { CAPABILITIES } from '../capabilities.ts';
import type { ExprType } from '../expr/index.ts';
import type { Capability, ConceptId } from '../ids.ts';
import { localized, type LocalizedText } from '../localized.ts';
import { robotActionSpec, type ActionInputType } from './robotActions.ts';

/**
 * What a planner needs to know about each skill to fill in a robot node: the capability table
 * (thesis §4.3–4.4: skill concept, the concept an object needs) joined with the robot-action
 * schema (§4.5.2: inputs, outcomes), with display names in English and German.
 */

/** One input of a skill besides its location. */
export interface SkillInput {
  readonly name: string;
  readonly type: ActionInputType;
  /** The expression type its value must have (an object input is an instance). */
  readonly expects: ExprType;
  readonly required: boolean;
  readonly label: LocalizedText;
  readonly description: LocalizedText;
}

/** One way a skill can end; the first outcome of every skill is success. */
export interface SkillOutcome {
  readonly id: string;
  readonly label: LocalizedText;
  readonly success: boolean;
}

/** A skill as the editor's palette and inspector show it. */
export interface SkillInfo {
  readonly skill: Capability;
  readonly label: LocalizedText;
  readonly help: LocalizedText;
  /** The concept a robot inherits to have the skill (`GrabSkill`). */
  readonly skillConcept: ConceptId;
  /** The concept an object needs for the skill to act on it (`GraspableEntity`); null when it acts on the robot itself. */
  readonly objectConcept: ConceptId | null;
  readonly inputs: readonly SkillInput[];
  readonly outcomes: readonly SkillOutcome[];
}

/** Expression type of each kind of robot-node input. */
export const INPUT_EXPR_TYPE: Readonly<Record<ActionInputType, ExprType>> = {
  object: 'instance',
  location: 'location',
  string: 'string',
  number: 'number',
  colour: 'string',
};

const OUTCOME_LABELS: Readonly<Record<string, LocalizedText>> = {
  success: localized('success', 'Erfolg'),
  error: localized('error', 'Fehler'),
  navigation_error: localized('navigation error', 'Navigationsfehler'),
  not_found: localized('not found', 'nicht gefunden'),
  defect: localized('defect', 'Mangel'),
};

/** Display name of a robot-action outcome; unknown outcomes show their id. */
export function outcomeLabel(outcome: string): LocalizedText {
  return OUTCOME_LABELS[outcome] ?? localized(outcome, outcome);
}

const CATALOGUE: readonly SkillInfo[] = CAPABILITIES.flatMap((c): SkillInfo[] => {
  const spec = robotActionSpec(c.capability);
  if (!spec) return [];
  return [
    {
      skill: c.capability,
      label: c.label,
      help: c.help,
      skillConcept: c.skillConcept,
      objectConcept: c.entityConcept,
      inputs: Object.entries(spec.inputs).map(([name, i]) => ({
        name,
        type: i.type,
        expects: INPUT_EXPR_TYPE[i.type],
        required: i.required,
        label: i.label,
        description: i.help,
      })),
      outcomes: spec.outcomes.map((id, index) => ({ id, label: outcomeLabel(id), success: index === 0 })),
    },
  ];
});
const BY_SKILL = new Map(CATALOGUE.map((s) => [s.skill as string, s]));

/** Every skill a robot node can use, in the order of the capability table. */
export function skillCatalogue(): readonly SkillInfo[] {
  return CATALOGUE;
}

/** One skill of the catalogue; undefined for an unknown skill. */
export function skillInfo(skill: string): SkillInfo | undefined {
  return BY_SKILL.get(skill);
}
