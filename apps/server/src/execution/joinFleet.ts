import {
  capabilitySpec,
  instanceId,
  robotId,
  skill,
  skillset,
  type Instance,
  type KnowledgeBase,
  type PropertyValue,
} from '@skillflow/core';
import { readSkillflowExtension } from '../fleet/factsheet.ts';
import type { RobotPresence } from './fleetGateway.ts';

/**
 * A robot service that announces itself with a factsheet joins the fleet (issue: "a robot that
 * connects with a factsheet joins the fleet"): from the factsheet's Skillflow block it becomes a
 * robot of the KB with the skills it declares, at the locations the scenario knows, with its own
 * duration estimates, payload and gripper. Robots the scenario already models are left as they
 * are. Returns why it did not join, or null when it did.
 */
export function joinFleet(kb: KnowledgeBase, presence: RobotPresence): string | null {
  const serial = presence.robot.serialNumber;
  if (kb.getRobot(serial) || !presence.factsheet) return 'known';
  const ext = readSkillflowExtension(presence.factsheet);
  if (!ext) return `${serial}: its factsheet has no Skillflow skills block`;
  const skills = ext.skills
    .filter((s) => capabilitySpec(s.capability))
    .map((s) => ({ ...s, locations: s.locations.filter((l) => kb.getLocation(l)) }))
    .filter((s) => s.locations.length > 0);
  if (!skills.length) return `${serial}: none of its skills is usable at a location of this scenario`;
  const durations: Record<string, PropertyValue> = {};
  for (const s of skills) {
    if (s.durationS !== undefined) durations[s.capability] = s.durationS;
    if (s.secondsPerMetre !== undefined) durations['move_per_m'] = s.secondsPerMetre;
  }
  const at =
    presence.state?.lastNodeId && kb.getLocation(presence.state.lastNodeId)
      ? presence.state.lastNodeId
      : skills[0]!.locations[0]!;
  const instance: Instance = {
    id: instanceId(serial),
    concepts: ['Robot', ...skills.map((s) => capabilitySpec(s.capability)!.skillConcept)] as never,
    properties: {
      location: at,
      manufacturer: presence.robot.manufacturer,
      durations,
      ...(ext.payloadKg !== undefined ? { payload_kg: ext.payloadKg } : {}),
      ...(ext.gripper !== undefined ? { gripper: ext.gripper } : {}),
    },
    name: ext.name || serial,
    synonyms: [],
  };
  kb.addRobot(
    { id: robotId(serial), skillset: skillset(skills.map((s) => skill(s.capability, s.locations))) },
    instance,
  );
  return null;
}
