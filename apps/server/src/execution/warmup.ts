import {
  entryOf,
  modelOracle,
  planTask,
  SimulationCache,
  type KnowledgeBase,
  type PlannerConfig,
  type TaskDefinition,
  type TaskLibrary,
} from '@skillflow/core';

/**
 * Plans every callable task, in the background, right after the server starts: on a fork of the
 * live KB, with the robots' models, for the first arguments that fit. Nothing is executed and the
 * live KB is not touched. The first time a task is planned costs several times what it costs
 * afterwards (the runtime compiles the planner's code for that task's shape, the search analyses
 * its segments) — the worker's first request of a task should not pay for that. What this first
 * plan simulated stays in the simulation cache as long as it holds (exact: see SimulationCache),
 * like any earlier plan would.
 *
 * One plan is not enough for the runtime: simulating glue_objects with new arguments took 73, 46,
 * 39, 37, 34, 27 and then 14 ms in a row, as V8 optimized the simulation's code. So each task is
 * planned `rounds` times in all, for further arguments that fit, with a cache of their own that is
 * dropped afterwards: those plans train the runtime only, and no request finds their results.
 * `kept` is the cache requests plan with (default: the planner's shared one).
 * @returns per task the milliseconds its first plan took, or why it was skipped, and how many plans it made
 */
export async function warmUpPlanner(
  kb: KnowledgeBase,
  library: TaskLibrary,
  config: PlannerConfig,
  stopped: () => boolean = () => false,
  rounds = 6,
  kept?: SimulationCache,
): Promise<{ task: string; ms?: number; skipped?: string; plans: number }[]> {
  const out: { task: string; ms?: number; skipped?: string; plans: number }[] = [];
  const training = new SimulationCache();
  for (const task of library.tasks()) {
    if (stopped()) break;
    if (!entryOf(task)?.callable) continue;
    // The first arguments that fit may not fit each other (a part too small for the housing):
    // a few combinations, until one makes a plan.
    let done: { task: string; ms?: number; skipped?: string } = { task: task.id, skipped: 'no arguments fit' };
    let planned = 0;
    for (const args of argumentCombinations(kb, task, 8 + rounds)) {
      // One plan per turn of the event loop: a request that arrives meanwhile waits for one plan at most.
      await new Promise((r) => setImmediate(r));
      if (stopped()) break;
      const snapshot = kb.fork();
      const t0 = performance.now();
      const r = await planTask(
        {
          kb: snapshot,
          library,
          oracle: modelOracle(snapshot),
          config,
          ...(planned > 0 ? { cache: training } : kept ? { cache: kept } : {}),
        },
        { task: task.id, args },
      );
      if (planned === 0)
        done = r.ok ? { task: task.id, ms: performance.now() - t0 } : { task: task.id, skipped: r.issue.code };
      if (r.ok && ++planned >= rounds) break;
    }
    out.push({ ...done, plans: planned });
  }
  training.clear();
  return out;
}

/** Up to `max` argument sets in model order: per parameter the instances, locations or values that fit it, objects distinct. */
function* argumentCombinations(
  kb: KnowledgeBase,
  task: TaskDefinition,
  max: number,
): Generator<Record<string, string | number>> {
  const params = (entryOf(task)?.parameters ?? []).filter((p) => !p.optional);
  const choices = params.map((p): (string | number)[] => {
    if (p.type === 'object')
      return [...kb.getInstances()]
        .filter((i) => !kb.getLocation(i.id) && !kb.getRobot(i.id) && p.concepts.every((c) => kb.isA(i.id, c)))
        .map((i) => i.id);
    if (p.type === 'location') return [...kb.getLocations()].map((l) => l.id);
    if (p.type === 'number') return [1];
    if (p.type === 'enum') return [...(p.values ?? [])];
    return [p.name];
  });
  if (choices.some((c) => c.length === 0)) return;
  let n = 0;
  const pick = function* (
    i: number,
    args: Record<string, string | number>,
    used: Set<string | number>,
  ): Generator<Record<string, string | number>> {
    if (i === params.length) {
      n++;
      yield { ...args };
      return;
    }
    for (const v of choices[i]!) {
      if (n >= max) return;
      if (params[i]!.type === 'object' && used.has(v)) continue;
      args[params[i]!.name] = v;
      used.add(v);
      yield* pick(i + 1, args, used);
      used.delete(v);
    }
  };
  yield* pick(0, {}, new Set());
}
