// The factsheet a simulated robot publishes (retained) on connect: the VDA 5050 way for a robot to
// declare what it can do (2.1 §6.15). Standard fields carry what they can: the action types with
// typed parameters (protocolFeatures.agvActions), the payload limit (typeSpecification.maxLoadMass,
// loadSpecification.loadSets[].maxWeight), the message size limit (protocolLimits.maxStringLens.msgLen).
//
// VDA 5050 has no field for "where can this action be used" or "how long does it take", which the
// planner needs. Those go into one vendor block, `factsheet.skillflow` (SkillflowExtension). The
// 2.1 factsheet schema allows additional properties, so the message stays schema-valid and a
// generic VDA 5050 tool simply ignores the block.
import { MOVE_QUERY_TYPE, type Factsheet, type HeaderFactory } from '../mqtt/vda5050.ts';
import { actionDeclarations, type RobotProfile } from './profile.ts';

export const SKILLFLOW_EXTENSION_SCHEMA = 'skillflow-robot/1';

export interface SkillflowSkill {
  /** Capability name, e.g. "grab", "move". */
  readonly capability: string;
  /** The action type to send for it; absent for move, which is travel (edges / a one-node order), not an action. */
  readonly actionType?: string;
  /** Location ids (= order nodeIds) where the robot can use the skill; for move, where it can go. */
  readonly locations: readonly string[];
  /** The robot's own estimate in seconds for one execution (not for move). */
  readonly durationS?: number;
  /** Move only: seconds per metre of floor distance. */
  readonly secondsPerMetre?: number;
}

export interface SkillflowExtension {
  readonly schema: typeof SKILLFLOW_EXTENSION_SCHEMA;
  /** The robot's id in the scenario model (the serialNumber). */
  readonly robotId: string;
  readonly name: string;
  readonly skills: readonly SkillflowSkill[];
  /** Absent when the model gives no payload limit (then maxLoadMass is 0 and means "not declared"). */
  readonly payloadKg?: number;
  readonly gripper?: string;
}

/** A factsheet with our vendor block. */
export type SkillflowFactsheet = Factsheet & { skillflow: SkillflowExtension };

export interface FactsheetOptions {
  readonly maxPayloadBytes: number;
  /** Seconds between periodic states, declared as protocolLimits.timing.defaultStateInterval. */
  readonly stateIntervalS: number;
}

export function buildFactsheet(
  profile: RobotProfile,
  headers: HeaderFactory,
  options: FactsheetOptions,
): SkillflowFactsheet {
  const skills: SkillflowSkill[] = [...profile.skills.values()].map((s) =>
    s.capability === MOVE_QUERY_TYPE
      ? { capability: s.capability, locations: s.locations, secondsPerMetre: s.durationS }
      : { capability: s.capability, actionType: s.capability, locations: s.locations, durationS: s.durationS },
  );
  const header = headers.next(profile.vda, 'factsheet');
  return {
    ...header,
    typeSpecification: {
      seriesName: profile.name,
      seriesDescription: `Skillflow simulated robot '${profile.id}'`,
      // The enums describe vehicles; a simulated stationary arm has to pick something. OMNI/CARRIER
      // are the least wrong, and nothing in Skillflow reads them.
      agvKinematic: 'OMNI',
      agvClass: 'CARRIER',
      maxLoadMass: profile.payloadKg ?? 0,
      localizationTypes: ['NATURAL'],
      navigationTypes: profile.mobile ? ['AUTONOMOUS'] : [],
    },
    physicalParameters: {
      speedMin: 0,
      speedMax: profile.mobile ? (profile.speedMps ?? 1) : 0,
      accelerationMax: 1,
      decelerationMax: 1,
      heightMax: 1,
      width: 1,
      length: 1,
    },
    protocolLimits: {
      maxStringLens: { msgLen: options.maxPayloadBytes },
      maxArrayLens: {},
      timing: { minOrderInterval: 0, minStateInterval: 0, defaultStateInterval: options.stateIntervalS },
    },
    protocolFeatures: { optionalParameters: [], agvActions: actionDeclarations(profile) },
    agvGeometry: {},
    loadSpecification:
      profile.payloadKg === undefined
        ? {}
        : { loadSets: [{ setName: 'DEFAULT', loadType: 'part', maxWeight: profile.payloadKg }] },
    skillflow: {
      schema: SKILLFLOW_EXTENSION_SCHEMA,
      robotId: profile.id,
      name: profile.name,
      skills,
      ...(profile.payloadKg !== undefined ? { payloadKg: profile.payloadKg } : {}),
      ...(profile.gripper !== undefined ? { gripper: profile.gripper } : {}),
    },
  };
}

/**
 * Fleet side: the vendor block of a (validated) factsheet, or undefined when the robot sent none or
 * one this version does not understand. Checks the shape, since the factsheet schema does not.
 */
export function readSkillflowExtension(factsheet: Factsheet): SkillflowExtension | undefined {
  const ext = (factsheet as Factsheet & { skillflow?: unknown }).skillflow;
  if (typeof ext !== 'object' || ext === null) return undefined;
  const e = ext as Record<string, unknown>;
  if (e['schema'] !== SKILLFLOW_EXTENSION_SCHEMA || typeof e['robotId'] !== 'string' || !Array.isArray(e['skills']))
    return undefined;
  const strings = (v: unknown) => Array.isArray(v) && v.every((x) => typeof x === 'string');
  const okSkill = (s: unknown) =>
    typeof s === 'object' &&
    s !== null &&
    typeof (s as Record<string, unknown>)['capability'] === 'string' &&
    strings((s as Record<string, unknown>)['locations']);
  if (!e['skills'].every(okSkill)) return undefined;
  return ext as SkillflowExtension;
}
