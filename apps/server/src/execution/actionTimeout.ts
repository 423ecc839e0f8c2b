/**
 * How long an action may run before the fleet gives it up (issue 9: a hanging robot must not hold
 * a task for ten minutes). A robot node's own `timeout` wins; otherwise the limit follows from the
 * robot's own estimate for this very action — what it answered when asked right before the order
 * went out (travel to the node included) — times a factor, never below a floor. A robot that gives
 * no estimate gets the plan's estimate instead. When the limit passes, the action is cancelled and
 * the task blocks for a decision (transfer of control).
 */
export interface ActionTimeoutPolicy {
  /** Limit = factor × estimate … */
  readonly factor: number;
  /** … but at least this many seconds (estimates of a fraction of a second are not a limit). */
  readonly floorS: number;
  /** Used when neither the robot nor the plan gives an estimate. */
  readonly fallbackS: number;
}

export const DEFAULT_ACTION_TIMEOUT: ActionTimeoutPolicy = { factor: 3, floorS: 10, fallbackS: 600 };

export interface ActionLimit {
  readonly seconds: number;
  /** Why this limit, in words for the blocked task's reason. */
  readonly basis: string;
}

export function actionLimit(
  policy: ActionTimeoutPolicy,
  nodeTimeoutS: number | undefined,
  robotEstimateS: number | undefined,
  planEstimateS: number | undefined,
): ActionLimit {
  if (nodeTimeoutS !== undefined && nodeTimeoutS > 0)
    return { seconds: nodeTimeoutS, basis: 'the timeout of its node' };
  const estimate =
    robotEstimateS !== undefined && Number.isFinite(robotEstimateS) && robotEstimateS >= 0
      ? { s: robotEstimateS, whose: 'its own estimate' }
      : planEstimateS !== undefined && planEstimateS > 0
        ? { s: planEstimateS, whose: "the plan's estimate" }
        : undefined;
  if (!estimate) return { seconds: policy.fallbackS, basis: 'the default limit (no estimate)' };
  const derived = policy.factor * estimate.s;
  if (derived < policy.floorS)
    return {
      seconds: policy.floorS,
      basis: `at least ${policy.floorS} s (${policy.factor} × ${round(estimate.s)} s, ${estimate.whose}, is less)`,
    };
  return { seconds: round(derived), basis: `${policy.factor} × ${round(estimate.s)} s, ${estimate.whose}` };
}

function round(s: number): number {
  return Math.round(s * 100) / 100;
}
