/**
 * The thesis study's measure (ch. 8.3): how often a request was done as the worker meant it, in
 * relation to the requests that were not. A request counts as a success when it started a task
 * and the worker did not press "wrong" afterwards; as a failure when the system could not take it
 * (not understood, no such task, refused, given up, denied) or the worker said it was wrong.
 * Small talk, cancellations by the worker and superseded questions count as neither.
 */

/** How requests ended, as the dialogue records them (`UtteranceRecord.outcome`). */
const FAILED_OUTCOMES = new Set(['rephrase', 'unknown_task', 'denied', 'gave_up', 'not_possible', 'invalid']);

/** Reply keys that end a request without a task (the same outcomes, as the worker hears them). */
export const FAILED_REPLY_KEYS = new Set([
  'rephrase',
  'unknown_task',
  'denied',
  'gave_up',
  'gave_up_confirm',
  'not_possible',
  'invalid',
  'no_way',
]);

export interface RequestResult {
  /** Order of the request (1, 2, …) in its series. */
  readonly n: number;
  readonly success: boolean;
}

/** Success or failure of a server record; null when it does not count. */
export function recordSuccess(r: { readonly outcome: string; readonly feedback: boolean | null }): boolean | null {
  if (r.outcome === 'started') return r.feedback !== false;
  return FAILED_OUTCOMES.has(r.outcome) ? false : null;
}

export interface RatePoint {
  /** The request number the point stands at. */
  readonly n: number;
  /** Share of successes among the last `window` requests up to `n`, 0…1. */
  readonly rate: number;
  /** How many requests the share is of (fewer than `window` at the start). */
  readonly of: number;
}

/** The success rate over a sliding window of requests, one point per request. */
export function rollingRate(results: readonly boolean[], window: number): RatePoint[] {
  const points: RatePoint[] = [];
  let successes = 0;
  for (let i = 0; i < results.length; i++) {
    if (results[i]) successes++;
    if (i >= window && results[i - window]) successes--;
    const of = Math.min(i + 1, window);
    points.push({ n: i + 1, rate: successes / of, of });
  }
  return points;
}
