import { valueEquals, type KnowledgeBase } from '../kb/knowledgeBase.ts';
import type { PropertyValue } from '../kb/values.ts';
import { robotActionSpec } from '../task/robotActions.ts';

/** One concrete action a robot is asked about: "can you grab `EdelGold B-` at Storage?" */
export interface ActionQuery {
  readonly robot: string;
  readonly skill: string;
  /** Concrete location id. */
  readonly location: string;
  readonly inputs: Readonly<Record<string, PropertyValue>>;
  /** Where the robot will come from, for travel estimates of `move`. */
  readonly from?: string;
  /** The node's `robots`: concepts of which the robot must be one (checked by {@link honourRobotConcepts}). */
  readonly robots?: readonly string[];
}

/**
 * Why a robot cannot do an action, as data, so that every reader gets it in their own language
 * with display names (the editor's Try panel, a German planner); `reason` is its English text.
 * A robot service may send one over MQTT too (asyncapi: queryResult `refusal`).
 */
export type Refusal =
  /** The object is heavier than the robot may carry (`weight_kg` > `payload_kg`). */
  | { readonly code: 'too_heavy'; readonly object: string; readonly weightKg: number; readonly payloadKg: number }
  /** The object may only be touched with a gripper of one kind (`required_gripper`); `has` is the robot's, if any. */
  | { readonly code: 'wrong_gripper'; readonly object: string; readonly needed: string; readonly has?: string }
  /** The task's robot node allows only robots of these concepts (`robots:`). */
  | { readonly code: 'robot_not_allowed'; readonly allowed: readonly string[] };

export type RefusalCode = Refusal['code'];

/** Every refusal code, for readers that check a robot's answer. */
export const REFUSAL_CODES: readonly RefusalCode[] = ['too_heavy', 'wrong_gripper', 'robot_not_allowed'];

/** The English sentence of a refusal by `robot` (ids as given; readers swap in display names). */
export function refusalText(robot: string, r: Refusal): string {
  switch (r.code) {
    case 'too_heavy':
      return `${r.object} weighs ${r.weightKg} kg, more than the ${r.payloadKg} kg ${robot} can carry`;
    case 'wrong_gripper':
      return `${r.object} may only be touched with a ${r.needed} gripper; ${robot} has ${r.has !== undefined ? `a ${r.has} one` : 'none'}`;
    case 'robot_not_allowed':
      return `the task allows only ${r.allowed.join(' or ')} here, and ${robot} is none`;
  }
}

/** A "no" with its reason as data and as English text. */
function refused(robot: string, refusal: Refusal): { feasible: false; reason: string; refusal: Refusal } {
  return { feasible: false, reason: refusalText(robot, refusal), refusal };
}

export interface ActionAssessment {
  readonly feasible: boolean;
  /** Why not, in words a worker or planner understands. */
  readonly reason?: string;
  /** Why not, as data (when the answer says it in a form the planner knows). */
  readonly refusal?: Refusal;
  /**
   * The robot's own estimate of how long the action takes, in seconds; the planner uses it for the
   * action's runtime (thesis §6.3.2: "each robot can give an estimate"). Absent when the robot
   * gives none: the planner then uses the robot's model (`durations` in the KB).
   */
  readonly durationS?: number;
}

/**
 * The robot services' answer to "can you do this, and how long will it take?" (thesis §6.3.1:
 * gripping usually works only for objects the robot was trained on). Injected: the server
 * implements it over MQTT; tests and `skillflow plan` use {@link assessFromModel}.
 */
export interface FeasibilityOracle {
  /** What answers: `model` (the scenario data), `fleet` (the robot services over MQTT), … — the plan names it. */
  readonly name?: string;
  assess(query: ActionQuery): Promise<ActionAssessment>;
  /** Many questions at once (over MQTT: one message per robot); answers in the same order. */
  assessAll?(queries: readonly ActionQuery[]): Promise<ActionAssessment[]>;
  /**
   * The answer at once, for an oracle that only reads data it has (the model): the search then
   * asks exactly what it visits, without waiting. Oracles that ask someone leave it out; the
   * search then asks everything it may need up front, in one batch.
   */
  assessNow?(query: ActionQuery): ActionAssessment;
  /**
   * True when robots a and b give the same answer to every question, so that a plan with one is
   * as good as the plan with the other (symmetry breaking). Without it, the search compares the
   * answers it has.
   */
  interchangeable?(a: string, b: string): boolean;
  /**
   * Set when every answer is {@link assessFromModel} on this KB: the planner then answers for the
   * oracle on a recording fork and knows what the answers rest on, so that answers kept from an
   * earlier plan are confirmed by checking those reads instead of asking again.
   */
  readonly model?: KnowledgeBase;
}

/** Seconds an action takes when the robot model gives no estimate. */
export const DEFAULT_ACTION_SECONDS = 10;
/** Seconds per metre when a mobile robot gives no speed. */
export const DEFAULT_SECONDS_PER_METRE = 1;

/**
 * The reference answer from scenario data, used by the simulated fleet and by offline planning:
 * the limits the skill registry names for the skill (`limits`): payload (`payload_kg` ≥ the
 * object's `weight_kg`) and gripper (`gripper` must equal the object's `required_gripper`), and
 * durations from the robot's `durations` map (`move_per_m` for travel).
 */
export function assessFromModel(kb: KnowledgeBase, q: ActionQuery): ActionAssessment & { readonly durationS: number } {
  const durations = asRecord(kb.getProperty(q.robot, 'durations'));
  const durationS = estimateSeconds(kb, q, durations);
  const object = typeof q.inputs['object'] === 'string' ? (q.inputs['object'] as string) : undefined;
  const limits = robotActionSpec(q.skill)?.limits ?? [];
  if (object && limits.includes('payload')) {
    const weight = kb.getProperty(object, 'weight_kg');
    const payload = kb.getProperty(q.robot, 'payload_kg');
    if (typeof weight === 'number' && typeof payload === 'number' && weight > payload)
      return { ...refused(q.robot, { code: 'too_heavy', object, weightKg: weight, payloadKg: payload }), durationS };
  }
  if (object && limits.includes('gripper')) {
    const needed = kb.getProperty(object, 'required_gripper');
    const gripper = kb.getProperty(q.robot, 'gripper');
    if (typeof needed === 'string' && gripper !== needed)
      return {
        ...refused(q.robot, {
          code: 'wrong_gripper',
          object,
          needed,
          ...(typeof gripper === 'string' ? { has: gripper } : {}),
        }),
        durationS,
      };
  }
  return { feasible: true, durationS };
}

/** Seconds for one action by one robot: its own estimate, travel for moves. */
export function estimateSeconds(
  kb: KnowledgeBase,
  q: ActionQuery,
  durations = asRecord(kb.getProperty(q.robot, 'durations')),
): number {
  if (q.skill === 'move') {
    const from = q.from ?? kb.locationOf(q.robot);
    const metres = from === undefined ? 0 : kb.distance(from, q.location);
    const perMetre = typeof durations['move_per_m'] === 'number' ? durations['move_per_m'] : DEFAULT_SECONDS_PER_METRE;
    return Number.isFinite(metres) ? metres * perMetre : 0;
  }
  const own = durations[q.skill];
  return typeof own === 'number' ? own : DEFAULT_ACTION_SECONDS;
}

/**
/**
 * The refusal of a robot the task model does not allow for the action (a robot node's `robots`:
 * it must be one of those concepts), or undefined when it is allowed. The planner applies it to
 * every question before any oracle is asked (AnswerBook), so the restriction holds whoever
 * answers "can you?".
 */
export function robotConceptRefusal(kb: KnowledgeBase, q: ActionQuery): ActionAssessment | undefined {
  if (q.robots && !q.robots.some((c) => kb.isA(q.robot, c)))
    return refused(q.robot, { code: 'robot_not_allowed', allowed: q.robots });
  return undefined;
}

/** An oracle that first refuses robots the task model does not allow ({@link robotConceptRefusal}), then asks `oracle`. */
export function honourRobotConcepts(kb: KnowledgeBase, oracle: FeasibilityOracle): FeasibilityOracle {
  return {
    ...(oracle.name !== undefined ? { name: oracle.name } : {}),
    assess: async (q) => robotConceptRefusal(kb, q) ?? oracle.assess(q),
    ...(oracle.assessNow ? { assessNow: (q: ActionQuery) => robotConceptRefusal(kb, q) ?? oracle.assessNow!(q) } : {}),
  };
}

/**
 * Wraps the model-based answer as an oracle (offline planning, `POST /api/plan` with the model,
 * tests). Its answers depend only on the robot's own properties and where it is, so two robots
 * alike in both are interchangeable.
 */
export function modelOracle(kb: KnowledgeBase): FeasibilityOracle {
  return {
    name: 'model',
    model: kb,
    assess: async (q) => assessFromModel(kb, q),
    assessAll: async (qs) => qs.map((q) => assessFromModel(kb, q)),
    assessNow: (q) => assessFromModel(kb, q),
    interchangeable: (a, b) => sameModel(kb, a, b),
  };
}

/** Two robot instances with the same value for every property (whichever concept gives it) and at the same place. */
function sameModel(kb: KnowledgeBase, a: string, b: string): boolean {
  if (!kb.getInstance(a) || !kb.getInstance(b) || kb.locationOf(a) !== kb.locationOf(b)) return false;
  const names = new Set([...kb.getPropertyNames(a), ...kb.getPropertyNames(b)]);
  for (const p of names) if (!valueEquals(kb.getProperty(a, p), kb.getProperty(b, p))) return false;
  return true;
}

function asRecord(v: PropertyValue | undefined): Record<string, PropertyValue> {
  return v !== null && typeof v === 'object' && !Array.isArray(v) ? (v as Record<string, PropertyValue>) : {};
}
