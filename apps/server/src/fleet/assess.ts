// The robot's own judgement of one action, from its view of the scenario KB: can it do it here,
// and how long will it take. The same function answers canPerform/estimateDuration queries and
// decides at run time whether an action fails, so "the robot said yes" and "the robot did it"
// agree in the simulation.
import {
  assessFromModel,
  estimateSeconds,
  robotActionSpec,
  type KbChange,
  type KnowledgeBase,
  type PropertyValue,
  type Refusal,
} from '@skillflow/core';
import { MOVE_QUERY_TYPE, type ActionParameter } from '../mqtt/vda5050.ts';
import type { RobotProfile } from './profile.ts';

export interface ActionQuestion {
  /** Capability, e.g. "grab", or "move". */
  readonly skill: string;
  /** Where the action happens; for move the destination. */
  readonly location: string;
  readonly inputs: Readonly<Record<string, PropertyValue>>;
  /** Move only: start; default where the robot is. */
  readonly from?: string;
}

/**
 * `reason` is a snake_case code as asyncapi's queryResult asks (unknown_action, out_of_reach,
 * too_heavy, wrong_gripper, unknown_object, not_manipulable, infeasible); `detail` is prose; `refusal`
 * is core's reason as data where the model refused (too_heavy, wrong_gripper).
 */
export type Assessment =
  | { readonly feasible: true; readonly durationS: number }
  | { readonly feasible: false; readonly reason: string; readonly detail: string; readonly refusal?: Refusal };

/** Action parameters as core inputs: `[{key:"object", value:"EdelGold B-"}]` → `{object: "EdelGold B-"}`. */
export function inputsOf(parameters: readonly ActionParameter[] | undefined): Record<string, PropertyValue> {
  const inputs: Record<string, PropertyValue> = {};
  for (const { key, value } of parameters ?? []) inputs[key] = value as PropertyValue;
  return inputs;
}

export function assessAction(kb: KnowledgeBase, profile: RobotProfile, q: ActionQuestion): Assessment {
  const skill = profile.skills.get(q.skill);
  if (!skill)
    return no(
      'unknown_action',
      `${profile.id} has no ${q.skill} skill (it has ${[...profile.skills.keys()].join(', ')})`,
    );
  if (!skill.locations.includes(q.location)) {
    const where = q.skill === MOVE_QUERY_TYPE ? `go to ${q.location}` : `${q.skill} at ${q.location}`;
    return no('out_of_reach', `${profile.id} cannot ${where}; it can ${q.skill} at ${skill.locations.join(', ')}`);
  }
  const query = {
    robot: profile.id,
    skill: q.skill,
    location: q.location,
    inputs: q.inputs,
    ...(q.from !== undefined ? { from: q.from } : {}),
  };
  if (q.skill !== MOVE_QUERY_TYPE) {
    const effect = robotActionSpec(q.skill)?.effect({ kb, robot: profile.id, location: q.location, inputs: q.inputs });
    // object_not_there is not a reason to refuse: each simulated robot has its own fork of the KB
    // and does not see other robots move objects, so its belief about where parts lie is stale.
    if (effect && !effect.ok && effect.code !== 'object_not_there') return no(effect.code, effect.message);
  }
  const a = assessFromModel(kb, query);
  if (a.feasible) return { feasible: true, durationS: a.durationS };
  // The model's own reason as data: its code is the queryResult's reason, and it travels along.
  const detail = a.reason ?? 'not feasible according to the model';
  return a.refusal ? { feasible: false, reason: a.refusal.code, detail, refusal: a.refusal } : no('infeasible', detail);
}

/** Seconds of travel from `from` to `to` by the robot's own estimate (move_per_m × distance). */
export function travelSeconds(kb: KnowledgeBase, profile: RobotProfile, from: string, to: string): number {
  return estimateSeconds(kb, { robot: profile.id, skill: MOVE_QUERY_TYPE, location: to, from, inputs: {} });
}

/**
 * Applies the skill's KB effect to the robot's own view after it succeeded. Where the robot's
 * belief about an object's location is stale (see assessAction), it first updates the belief to
 * "the object was where I acted on it".
 */
export function applyEffect(
  kb: KnowledgeBase,
  profile: RobotProfile,
  skill: string,
  location: string,
  inputs: Readonly<Record<string, PropertyValue>>,
): readonly KbChange[] {
  const spec = robotActionSpec(skill);
  if (!spec) return [];
  const ctx = { kb, robot: profile.id, location, inputs };
  let effect = spec.effect(ctx);
  if (!effect.ok && effect.code === 'object_not_there' && typeof inputs['object'] === 'string') {
    kb.setProperty(inputs['object'], 'location', location);
    effect = spec.effect(ctx);
  }
  if (!effect.ok) return [];
  kb.applyChanges(effect.changes);
  return effect.changes;
}

function no(reason: string, detail: string): Assessment {
  return { feasible: false, reason, detail };
}
