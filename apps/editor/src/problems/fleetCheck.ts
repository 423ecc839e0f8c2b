import type { TaskDefinition } from '@skillflow/core';
import type { LocationView, RobotView } from '../api/client.ts';
import type { Translate } from '../i18n/useT.ts';
import { kindOf, readNodeField } from '../model/registry.ts';
import type { Problem } from './problems.ts';

/**
 * Fleet-aware checks before anyone plans: a robot node whose skill no robot of the fleet offers
 * at any location the node could take. A fixed location must be one where some robot offers the
 * skill; a `$variable` can take any location, so it needs the skill somewhere. Which fields hold
 * the skill and the location is read from the registry's field descriptors.
 */
export function fleetProblems(
  task: TaskDefinition,
  robots: readonly RobotView[],
  locations: readonly LocationView[],
  t: Translate,
  skillName: (s: string) => string,
): Problem[] {
  const out: Problem[] = [];
  const locName = (id: string) => locations.find((l) => l.id === id)?.name ?? id;
  for (const n of task.nodes) {
    const fields = kindOf(n).fields(n);
    const skillField = fields.find((f) => f.type === 'skill');
    if (!skillField) continue;
    const skill = readNodeField(n, skillField.path);
    if (typeof skill !== 'string' || !skill) continue;
    const locField = fields.find((f) => f.type === 'location-term');
    const at = locField ? readNodeField(n, locField.path) : undefined;
    const offering = robots.filter((r) => (r.skills[skill]?.length ?? 0) > 0);
    const report = (message: string, path: readonly (string | number)[]) =>
      out.push({
        id: `fleet:${n.id}:${path.join('.')}`,
        source: 'fleet',
        severity: 'error',
        code: 'fleet_cannot',
        message,
        node: n.id,
        path: ['nodes', n.id, ...path],
      });
    if (offering.length === 0) {
      report(t('fleet.noRobotForSkill', { skill: skillName(skill) }), skillField.filePath);
      continue;
    }
    if (typeof at === 'string' && at && !at.startsWith('$')) {
      const here = offering.filter((r) => r.skills[skill]!.includes(at));
      if (here.length === 0) {
        const offered = [...new Set(offering.flatMap((r) => r.skills[skill]!))].map(locName).join(', ');
        report(
          t('fleet.noRobotAtLocation', { skill: skillName(skill), location: locName(at), offered }),
          locField!.filePath,
        );
      }
    }
  }
  return out;
}
