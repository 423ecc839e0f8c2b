import { z } from 'zod';
import type { CoreIssue } from '../issues.ts';
import type { KnowledgeBase } from '../kb/knowledgeBase.ts';
import { checkShape, shapeIssues } from '../model/shape.ts';
import { parseYaml, type SourceFile } from '../model/yamlSource.ts';

/**
 * Weights of the robot cost value (thesis §6.3.2). A robot's cost says how valuable it is for
 * production; the planner multiplies it by the robot's runtime, so valuable robots are used only
 * when they are worth it. Every default has a reason:
 * - `skillCount` 1: a robot with many skills can serve many tasks; it is the thesis's first factor.
 * - `uniqueness` 2: a robot whose skills few others have is the only way to do some tasks, so
 *   binding it blocks those tasks; weighted highest of the static factors.
 * - `usage` 1: skills that are in high demand make a robot busy soon; learned from executed tasks
 *   and seedable per capability in `usage`.
 * - `location` 0.1: travel to the first action; small, because the thesis notes it changes during
 *   execution and the travel time is already part of the runtime.
 * `actionOverheadS` 2: every command costs a robot some seconds to accept, confirm and report,
 * even a move to where it already stands; without it a robot could join a plan for free.
 *
 * The worker is a participant of the plan (`worker`): a step of theirs (an interaction node that
 * waits for them) costs their time × `weight`, as a robot's costs its runtime × its robot cost.
 * - `weight` 10: a robot's cost value lies between 1 and about 5; a worker's time counts twice the
 *   most valuable robot's, because robots are there to free people for what only they can do.
 *   So a robot that can do the step is chosen unless it would take it far longer.
 * - `stepS` 60: the worker's time for a step whose node gives no `duration`.
 * - `secondsPerMetre` 0.8: walking pace (1.25 m/s) to a step's location and back.
 * - `timeoutS` 300: how long a run waits for a worker step whose node gives no `timeout`, before a
 *   person is asked what to do.
 * - `location`: where the worker stands; default `Workplace` when the scenario has such a location.
 */
export const plannerConfigSchema = z
  .object({
    weights: z
      .object({
        skillCount: z.number().min(0).default(1),
        uniqueness: z.number().min(0).default(2),
        usage: z.number().min(0).default(1),
        location: z.number().min(0).default(0.1),
      })
      .strict()
      .default({ skillCount: 1, uniqueness: 2, usage: 1, location: 0.1 }),
    actionOverheadS: z.number().min(0).default(2),
    /** How often each capability is used, relative (seed; execution adds to it). */
    usage: z.record(z.string(), z.number().min(0)).default({}),
    /** Ranked runner-up candidates kept in the plan output. */
    runnersUp: z.number().int().min(0).max(50).default(5),
    /** Execution variants considered at most (a safety net for huge task trees). */
    maxVariants: z.number().int().positive().default(100_000),
    /** Search nodes expanded at most before the search stops and reports `truncated` (safety net). */
    maxNodes: z.number().int().positive().default(50_000_000),
    /** Infeasible candidates listed in the plan output at most. */
    maxInfeasibleListed: z.number().int().min(0).default(20),
    worker: z
      .object({
        location: z
          .string()
          .min(1)
          .optional()
          .describe('Where the worker stands (a location id); default Workplace when the scenario has one'),
        weight: z
          .number()
          .min(0)
          .default(10)
          .describe("Cost per second of the worker's time (a robot's cost value is 1 to about 5)"),
        stepS: z
          .number()
          .positive()
          .default(60)
          .describe("Seconds of the worker's time for a step whose node gives no duration"),
        secondsPerMetre: z
          .number()
          .min(0)
          .default(0.8)
          .describe('Walking: seconds per metre to a step’s location and back'),
        timeoutS: z
          .number()
          .positive()
          .default(300)
          .describe('Seconds a run waits for a worker step whose node gives no timeout'),
      })
      .strict()
      .default({ weight: 10, stepS: 60, secondsPerMetre: 0.8, timeoutS: 300 })
      .describe('The worker as a participant of the plan: where they stand and what their time costs'),
  })
  .strict();

export type PlannerConfig = z.output<typeof plannerConfigSchema>;

export const DEFAULT_PLANNER_CONFIG: PlannerConfig = plannerConfigSchema.parse({});

/** Reads `planner.yaml`; every problem names file and line. `isLocation` checks the worker's location against the scenario. */
export function loadPlannerConfig(
  file: SourceFile,
  isLocation?: (id: string) => boolean,
): { ok: true; value: PlannerConfig } | { ok: false; issues: CoreIssue[] } {
  const parsed = parseYaml(file);
  if (!parsed.ok) return { ok: false, issues: [parsed.issue] };
  const shape = checkShape(plannerConfigSchema, parsed.parsed.data ?? {});
  if (!shape.ok) {
    return {
      ok: false,
      issues: shapeIssues(file.path, parsed.parsed, shape.problems),
    };
  }
  const where = shape.value.worker.location;
  if (where !== undefined && isLocation && !isLocation(where)) {
    return {
      ok: false,
      issues: shapeIssues(file.path, parsed.parsed, [
        { path: ['worker', 'location'], message: `worker.location: no location '${where}' in the scenario` },
      ]),
    };
  }
  return { ok: true, value: shape.value as PlannerConfig };
}

/**
 * Where the scenario's worker stands: `worker.location`, else `Workplace` when the scenario has
 * such a location, else nowhere (then no walking is counted, and no move is announced as coming
 * to the worker).
 */
export function workerLocation(config: PlannerConfig, kb: KnowledgeBase): string | undefined {
  const named = config.worker.location;
  if (named !== undefined) return kb.getLocation(named) ? named : undefined;
  return kb.getLocation('Workplace') ? 'Workplace' : undefined;
}
