// What a simulated robot knows about itself, read once from the scenario KB: its VDA 5050 identity,
// its skills with the locations where it can use them, payload, gripper and its own durations.
// Everything the factsheet declares and the order checks enforce comes from here, so the two
// cannot disagree.
import {
  DEFAULT_ACTION_SECONDS,
  DEFAULT_SECONDS_PER_METRE,
  type KnowledgeBase,
  type PropertyValue,
} from '@skillflow/core';
import {
  MOVE_QUERY_TYPE,
  QUERY_ACTIONS,
  robotIdProblem,
  SKILL_ACTIONS,
  type AgvActionDeclaration,
  type RobotId,
} from '../mqtt/vda5050.ts';

/** Manufacturer used when the robot's KB instance has no `manufacturer` property. */
export const DEFAULT_MANUFACTURER = 'skillflow-sim';

export interface SkillProfile {
  readonly capability: string;
  /** Location ids where the robot can use the skill (for move: where it can go). */
  readonly locations: readonly string[];
  /** The robot's own estimate in seconds (move: per metre, see secondsPerMetre). */
  readonly durationS: number;
}

export interface RobotProfile {
  /** KB robot id; also the VDA 5050 serialNumber, so topics and the model use the same name. */
  readonly id: string;
  readonly vda: RobotId;
  readonly name: string;
  readonly skills: ReadonlyMap<string, SkillProfile>;
  /** Travel: robots with the `move` skill drive between nodes; the others only act where they stand. */
  readonly mobile: boolean;
  readonly secondsPerMetre: number;
  readonly payloadKg?: number;
  readonly gripper?: string;
  readonly speedMps?: number;
}

/** Reads one robot's profile. Throws RangeError for an id that is not a robot or cannot be a serialNumber. */
export function robotProfile(kb: KnowledgeBase, id: string): RobotProfile {
  const robot = kb.getRobot(id);
  if (!robot) throw new RangeError(`no robot '${id}' in the scenario`);
  const manufacturer = kb.getProperty(id, 'manufacturer');
  const vda: RobotId = {
    manufacturer: typeof manufacturer === 'string' && manufacturer ? manufacturer : DEFAULT_MANUFACTURER,
    serialNumber: id,
  };
  const problem = robotIdProblem(vda);
  if (problem) throw new RangeError(`robot '${id}' cannot be simulated: ${problem}`);

  const durations = asRecord(kb.getProperty(id, 'durations'));
  const secondsPerMetre =
    typeof durations['move_per_m'] === 'number' ? durations['move_per_m'] : DEFAULT_SECONDS_PER_METRE;
  const skills = new Map<string, SkillProfile>();
  for (const s of robot.skillset.values()) {
    const own = durations[s.capability];
    const durationS =
      s.capability === MOVE_QUERY_TYPE ? secondsPerMetre : typeof own === 'number' ? own : DEFAULT_ACTION_SECONDS;
    skills.set(s.capability, { capability: s.capability, locations: [...s.locations], durationS });
  }
  const payload = kb.getProperty(id, 'payload_kg');
  const gripper = kb.getProperty(id, 'gripper');
  const speed = kb.getProperty(id, 'speed_mps');
  return {
    id,
    vda,
    name: kb.getInstance(id)?.name ?? id,
    skills,
    mobile: skills.has(MOVE_QUERY_TYPE),
    secondsPerMetre,
    ...(typeof payload === 'number' ? { payloadKg: payload } : {}),
    ...(typeof gripper === 'string' ? { gripper } : {}),
    ...(typeof speed === 'number' ? { speedMps: speed } : {}),
  };
}

/**
 * Predefined VDA 5050 instant actions the simulated robot implements (2.1 §6.8.2). Declared in the
 * factsheet like our own, so a fleet manager can see what it may send.
 */
export const PREDEFINED_INSTANT_ACTIONS: readonly AgvActionDeclaration[] = [
  {
    actionType: 'cancelOrder',
    actionDescription: 'Stop the running order; running and waiting actions end FAILED.',
    actionScopes: ['INSTANT'],
  },
  {
    actionType: 'startPause',
    actionDescription: 'Pause: running actions PAUSED, no driving.',
    actionScopes: ['INSTANT'],
  },
  { actionType: 'stopPause', actionDescription: 'Resume after startPause.', actionScopes: ['INSTANT'] },
  { actionType: 'stateRequest', actionDescription: 'Publish a state now.', actionScopes: ['INSTANT'] },
  { actionType: 'factsheetRequest', actionDescription: 'Publish the factsheet now.', actionScopes: ['INSTANT'] },
];

const SKILL_BY_TYPE = new Map(SKILL_ACTIONS.map((a) => [a.actionType, a]));

/**
 * The declaration of a skill's action type. A capability without an entry in SKILL_ACTIONS (a
 * capability added to core but not yet to the protocol) gets a minimal one rather than none, so
 * the robot stays usable; skills.test.ts in the mqtt layer is where such a gap should be closed.
 */
export function skillDeclaration(capability: string): AgvActionDeclaration {
  return (
    SKILL_BY_TYPE.get(capability) ?? {
      actionType: capability,
      actionDescription: `${capability} (no protocol declaration yet)`,
      actionScopes: ['NODE'],
      actionParameters: [{ key: 'object', valueDataType: 'STRING', isOptional: true }],
      blockingTypes: ['HARD', 'SOFT'],
    }
  );
}

/** Every action type this robot accepts: one per skill except move (travel is nodes/edges), the queries, the predefined ones. */
export function actionDeclarations(profile: RobotProfile): AgvActionDeclaration[] {
  const skills = [...profile.skills.keys()].filter((c) => c !== MOVE_QUERY_TYPE).map(skillDeclaration);
  return [...skills, ...QUERY_ACTIONS, ...PREDEFINED_INSTANT_ACTIONS];
}

function asRecord(v: PropertyValue | undefined): Record<string, PropertyValue> {
  return v !== null && typeof v === 'object' && !Array.isArray(v) ? (v as Record<string, PropertyValue>) : {};
}
