// Fault injection for the simulated fleet: the failures a fleet manager / executor must survive,
// on demand. Faults are configuration (startSimFleet({faults}), `--fault robot:kind[:skill]`) or
// injected at run time (fleet.injectFault). Each fault is consumed when it triggers, so "fail the
// next grab" is one fault with times: 1.

/**
 * - `fail`: the action ends FAILED with an error (travel: stops, error on the node/edge).
 * - `disconnect`: mid-action the robot's TCP socket is destroyed, so the broker publishes its last
 *   will (CONNECTIONBROKEN). The robot keeps executing, as VDA 5050 requires.
 * - `hang`: the action is accepted and RUNNING (travel: driving) but never finishes; only
 *   cancelOrder ends it. This is the "robot stopped answering" case an executor times out on.
 * - `refuse`: canPerform / estimateDuration answer `{feasible:false, reason:"refused"}`.
 */
export type FaultKind = 'fail' | 'disconnect' | 'hang' | 'refuse';

export const FAULT_KINDS: readonly FaultKind[] = ['fail', 'disconnect', 'hang', 'refuse'];

export interface Fault {
  readonly kind: FaultKind;
  /**
   * Only actions of this skill (an actionType such as "grab"; "move" = travel between nodes).
   * For `refuse`: the queried actionType. Default: any.
   */
  readonly skill?: string;
  /** How many actions (queries for `refuse`) it affects. Default 1; `refuse` defaults to Infinity. */
  readonly times?: number;
  /**
   * `fail`: the errorType reported, which is the skill's outcome when it is one of
   * robotActionSpec(skill).outcomes (e.g. "navigation_error", "not_found"). Default
   * "navigation_error" for travel, "actionFailed" (= outcome `error`) otherwise. For inspect,
   * outcome "defect" is a result, not a failure: FINISHED with {"verdict":"fail"}.
   */
  readonly outcome?: string;
  /** `fail` / `disconnect`: when, as a fraction 0..1 of the action's duration. Default 0.5. */
  readonly at?: number;
  /** `disconnect`: reconnect after this many ms (wall clock); default: stay offline until stop(). */
  readonly reconnectAfterMs?: number;
  /** Text for the error / refusal; default names the injected fault. */
  readonly description?: string;
}

/** What a fault can trigger on: a node action of a skill, travel (skill "move"), or a query about a skill. */
export interface FaultTarget {
  readonly step: 'action' | 'travel' | 'query';
  readonly skill: string;
}

/** The pending faults of one robot, in the order they were added. */
export class FaultBook {
  readonly #faults: Array<{ fault: Fault; left: number }> = [];

  add(fault: Fault): void {
    const left = fault.times ?? (fault.kind === 'refuse' ? Infinity : 1);
    if (left > 0) this.#faults.push({ fault, left });
  }

  clear(): void {
    this.#faults.length = 0;
  }

  list(): Fault[] {
    return this.#faults.map((f) => f.fault);
  }

  /**
   * The first fault that applies to `target`, consumed once. Queries only ever trigger `refuse`;
   * actions and travel trigger the others.
   */
  take(target: FaultTarget): Fault | undefined {
    const i = this.#faults.findIndex(({ fault }) => {
      if ((fault.kind === 'refuse') !== (target.step === 'query')) return false;
      return fault.skill === undefined || fault.skill === target.skill;
    });
    if (i < 0) return undefined;
    const entry = this.#faults[i]!;
    if (--entry.left <= 0) this.#faults.splice(i, 1);
    return entry.fault;
  }
}

export type FaultSpecResult =
  | { readonly ok: true; readonly robot: string; readonly fault: Fault }
  | { readonly ok: false; readonly message: string };

/**
 * Parses the CLI form `robot:kind[:skill[:outcome]]`, e.g. `Mavic2:fail:move:navigation_error`,
 * `MobiPick:disconnect`, `YuMi:refuse:glue`. An empty skill (`MobiPick:fail::not_found`) means any.
 */
export function parseFaultSpec(text: string): FaultSpecResult {
  const parts = text.split(':');
  const [robot, kind, skill, outcome, ...rest] = parts;
  if (!robot || !kind || rest.length > 0)
    return { ok: false, message: `fault '${text}': expected robot:kind[:skill[:outcome]]` };
  if (!(FAULT_KINDS as readonly string[]).includes(kind)) {
    return { ok: false, message: `fault '${text}': unknown kind '${kind}' (one of ${FAULT_KINDS.join(', ')})` };
  }
  if (outcome !== undefined && kind !== 'fail')
    return { ok: false, message: `fault '${text}': only 'fail' takes an outcome` };
  const fault: Fault = {
    kind: kind as FaultKind,
    ...(skill ? { skill } : {}),
    ...(outcome ? { outcome } : {}),
  };
  return { ok: true, robot, fault };
}
