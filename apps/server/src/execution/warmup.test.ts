// The planner warms up on a copy of the KB: every callable task of the scenario is planned once,
// nothing of the live KB changes, and it stops when asked.
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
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

  it('stops when the server closes', async () => {
    const s = loadScenarioDir(dir);
    if (!s.ok) throw new Error('mrk40');
    let calls = 0;
    const done = await warmUpPlanner(s.value.kb, s.value.library, s.value.planner, () => calls++ > 0);
    expect(done.length).toBeLessThanOrEqual(1);
  });
});
