import { useMemo } from 'react';
import { useScenario } from '../store/scenarioStore.ts';

/** The fleet's order for robot colours: the scenario's robots as the server lists them. */
export function useFleetOrder(): readonly string[] {
  const robots = useScenario((s) => s.robots);
  const key = robots.map((r) => r.id).join('\n');
  return useMemo(() => (key ? key.split('\n') : []), [key]);
}
