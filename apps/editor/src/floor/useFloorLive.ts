import { useCallback, useEffect } from 'react';
import { useServerEvents, type ServerEvent } from '../api/events.ts';
import { useScenario } from '../store/scenarioStore.ts';
import { useFloor } from './floorStore.ts';

/** Keeps the floor store current from the event stream while a view that shows it is open. */
export function useFloorLive(): void {
  const robots = useScenario((s) => s.robots);
  const status = useScenario((s) => s.status);
  const refreshRobots = useScenario((s) => s.refreshRobots);
  const load = useFloor((s) => s.load);
  const onEvent = useFloor((s) => s.onEvent);
  const ids = robots.map((r) => r.id).join('\u0000');
  useEffect(() => {
    // Read afresh each time a view opens: the KB may have changed while nothing listened.
    if (status === 'ready') void load(ids ? ids.split('\u0000') : []);
  }, [status, ids, load]);
  useEffect(() => {
    void refreshRobots();
  }, [refreshRobots]);
  useServerEvents(useCallback((e: ServerEvent) => onEvent(e, () => void refreshRobots()), [onEvent, refreshRobots]));
}
