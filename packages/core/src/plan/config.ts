import { z } from 'zod';
import type { CoreIssue } from '../issues.ts';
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
  })
  .strict();

export type PlannerConfig = z.output<typeof plannerConfigSchema>;

export const DEFAULT_PLANNER_CONFIG: PlannerConfig = plannerConfigSchema.parse({});

/** Reads `planner.yaml`; every problem names file and line. */
export function loadPlannerConfig(file: SourceFile): { ok: true; value: PlannerConfig } | { ok: false; issues: CoreIssue[] } {
  const parsed = parseYaml(file);
  if (!parsed.ok) return { ok: false, issues: [parsed.issue] };
  const shape = checkShape(plannerConfigSchema, parsed.parsed.data ?? {});
  if (!shape.ok) {
    return {
      ok: false,
      issues: shapeIssues(file.path, parsed.parsed, shape.problems),
    };
  }
  return { ok: true, value: shape.value as PlannerConfig };
}
