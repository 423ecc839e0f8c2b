// The planner warms up on a copy of the KB: every callable task of the scenario is planned (once for
// requests to find, more times only to train the runtime),
// nothing of the live KB changes, and it stops when asked.
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { SimulationCache } from '@skillflow/core';
import { loadScenarioDir } from '../scenario.ts';
import { warmUpPlanner } from './warmup.ts';

const dir = join(new URL('../../../../', import.meta.url).pathname, 'models/mrk40');

describe('warmUpPlanner', () => {
  it('plans every callable task of MRK4.0 once (finding arguments that fit each other) and leaves the KB as it was', async () => {
    const s = loadScenarioDir(dir);
    if (!s.ok) throw new Error('mrk40');
    const { kb, library, planner } = s.value;
    const before = [...kb.getInstances()];
    const done = await warmUpPlanner(kb, library, planner);
    expect(done.map((d) => d.task).sort()).toEqual([
      'bring_matching_screws',
      'bring_object',
      'glue_objects',
      'inspect_object',
      'ship_object',
    ]);
    expect(done.filter((d) => d.skipped)).toEqual([]);
    expect([...kb.getInstances()]).toEqual(before);
    expect([...kb.getInstances()].every((inst, i) => inst === before[i])).toBe(true);
  }, 60_000);

  it('plans each task again for other arguments, to train the runtime, without leaving those plans where requests find them', async () => {
    const s = loadScenarioDir(dir);
    if (!s.ok) throw new Error('mrk40');
    const { kb, library, planner } = s.value;
    const once = new SimulationCache();
    await warmUpPlanner(kb, library, planner, () => false, 1, once);
    const kept = new SimulationCache();
    const done = await warmUpPlanner(kb, library, planner, () => false, 4, kept);
    // The tasks with arguments enough were planned four times (ship_object fits one watch only), …
    expect(Object.fromEntries(done.map((d) => [d.task, d.plans]))).toEqual({
      bring_matching_screws: 4,
      bring_object: 4,
      glue_objects: 4,
      inspect_object: 4,
      ship_object: 1,
    });
    // … but what requests plan with saw only the first plan of each, as with one round.
    expect(kept.misses).toBe(once.misses);
    expect(kept.misses).toBeGreaterThanOrEqual(done.length);
  }, 60_000);

  it('stops when the server closes', async () => {
    const s = loadScenarioDir(dir);
    if (!s.ok) throw new Error('mrk40');
    let calls = 0;
    const done = await warmUpPlanner(s.value.kb, s.value.library, s.value.planner, () => calls++ > 0);
    expect(done.length).toBeLessThanOrEqual(1);
  });
});
