import type { KnowledgeBase } from '@skillflow/core';
import { readSkillflowExtension } from '../fleet/factsheet.ts';
import type { RobotPresence } from './fleetGateway.ts';
import { joinFleet } from './joinFleet.ts';
import type { ExecutionStore } from './store.ts';

/** A robot service that announced itself but is not (yet) part of the fleet. */
export interface Candidate {
  readonly serial: string;
  readonly manufacturer: string;
  readonly name: string | null;
  readonly skills: readonly string[];
  readonly online: boolean;
}

export type Approval =
  | { readonly ok: true; readonly value: { readonly robot: string; readonly joined: boolean } }
  | { readonly ok: false; readonly status: 404 | 422; readonly code: string; readonly message: string };

export interface AdmissionOptions {
  readonly kb: KnowledgeBase;
  readonly store?: ExecutionStore;
  /** A robot joined the fleet (for the event stream). */
  readonly joined: (serial: string) => void;
  readonly log: (line: string) => void;
}

/**
 * Who belongs to the fleet (SECURITY.md): the robots the scenario lists, and those a planner has
 * approved. Any other robot service — even one with valid broker credentials — is only a
 * candidate: listed, never planned onto, until `approve`. Approvals are kept in the execution
 * store, so an approved robot rejoins after a restart.
 */
export class FleetAdmission {
  readonly #o: AdmissionOptions;
  readonly #seen = new Map<string, RobotPresence>();
  readonly #approved: Set<string>;

  constructor(options: AdmissionOptions) {
    this.#o = options;
    this.#approved = new Set(options.store?.approvedRobots() ?? []);
  }

  /** A factsheet arrived (or the robot was seen again): join it when it may, else list it. */
  consider(p: RobotPresence): void {
    const serial = p.robot.serialNumber;
    if (this.#o.kb.getRobot(serial)) return;
    const fresh = !this.#seen.has(serial);
    this.#seen.set(serial, p);
    if (this.#approved.has(serial)) {
      this.#join(p);
      return;
    }
    if (fresh)
      this.#o.log(
        `robot service ${JSON.stringify(p.robot.manufacturer)}/${serial} is not in the scenario: not part of the fleet until a planner approves it (POST /api/robots/${encodeURIComponent(serial)}/approve)`,
      );
  }

  candidates(): Candidate[] {
    return [...this.#seen.values()]
      .filter((p) => !this.#o.kb.getRobot(p.robot.serialNumber))
      .map((p) => {
        const ext = p.factsheet ? readSkillflowExtension(p.factsheet) : undefined;
        return {
          serial: p.robot.serialNumber,
          manufacturer: p.robot.manufacturer,
          name: ext?.name ?? null,
          skills: ext?.skills.map((s) => s.capability) ?? [],
          online: p.online,
        };
      });
  }

  approve(serial: string): Approval {
    if (this.#o.kb.getRobot(serial)) return { ok: true, value: { robot: serial, joined: true } };
    const p = this.#seen.get(serial);
    if (!p)
      return {
        ok: false,
        status: 404,
        code: 'unknown_candidate',
        message: `no robot service '${serial}' has announced itself`,
      };
    if (!p.factsheet)
      return { ok: false, status: 422, code: 'no_factsheet', message: `${serial} has not published a factsheet yet` };
    this.#approved.add(serial);
    this.#o.store?.approveRobot(serial);
    const why = this.#join(p);
    if (why) return { ok: false, status: 422, code: 'cannot_join', message: why };
    return { ok: true, value: { robot: serial, joined: true } };
  }

  #join(p: RobotPresence): string | null {
    const why = joinFleet(this.#o.kb, p);
    if (why === null) {
      this.#seen.delete(p.robot.serialNumber);
      this.#o.joined(p.robot.serialNumber);
      return null;
    }
    if (why === 'known') return null;
    this.#o.log(why);
    return why;
  }
}
