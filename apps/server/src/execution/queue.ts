import type { TaskRun } from './run.ts';

/** Runs that still hold robots: their unfinished steps are work queued on those robots. */
const HOLDING: ReadonlySet<TaskRun['state']> = new Set(['queued', 'running', 'blocked']);

/**
 * Seconds of work already queued per robot (thesis §6.3.2: "if a robot is currently performing
 * another task or is already scheduled, the time until this task is completed is added"): for
 * every other run that holds robots, each step not yet done, at its planned duration — a step in
 * flight with what is left of it. The planner adds it to the robot's runtime, so a busy robot is
 * dearer than an idle one and its new work starts after.
 * @param now ms (Date.now()), to tell how far a step in flight has come
 */
export function queuedWork(runs: Iterable<TaskRun>, now: number, except?: string): Map<string, number> {
  const queued = new Map<string, number>();
  for (const run of runs) {
    if (run.id === except || !HOLDING.has(run.state) || !run.plan) continue;
    const planned = new Map(run.plan.steps.map((s) => [s.key, s.endS - s.startS] as const));
    for (const step of run.steps) {
      if (step.status !== 'waiting' && step.status !== 'sent') continue;
      const seconds = planned.get(step.key) ?? 0;
      const left =
        step.status === 'sent' && step.sentAt !== undefined
          ? Math.max(0, seconds - (now - step.sentAt) / 1000)
          : seconds;
      if (left > 0) queued.set(step.robot, (queued.get(step.robot) ?? 0) + left);
    }
  }
  return queued;
}
