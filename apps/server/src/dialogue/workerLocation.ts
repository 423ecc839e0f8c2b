import type { KnowledgeBase, PlannerConfig } from '@skillflow/core';

/**
 * Where the scenario's worker stands (the contract of runs and worker steps): `planner.yaml`'s
 * `worker: { location }` when the scenario names one, else `Workplace` when the scenario has such a
 * location, else nowhere. The executor announces moves there ("… is coming to your workplace"),
 * the dialogue grounds "this housing" to what lies there, worker steps are addressed there.
 */
export function workerLocationOf(planner: PlannerConfig, kb: KnowledgeBase): string | undefined {
  // Read through an index: the planner schema gains `worker` with the executor's worker steps.
  const worker = (planner as { readonly worker?: { readonly location?: unknown } }).worker;
  const named = typeof worker?.location === 'string' ? worker.location : undefined;
  if (named !== undefined) return kb.getLocation(named) ? named : undefined;
  return kb.getLocation('Workplace') ? 'Workplace' : undefined;
}
