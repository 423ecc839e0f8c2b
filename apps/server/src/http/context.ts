import type { KnowledgeBase, PlannerConfig, TaskLibrary } from '@skillflow/core';
import type { NluEngine } from '../nlu/engine.ts';
import type { Executor } from '../execution/executor.ts';
import type { FleetGateway } from '../execution/fleetGateway.ts';
import type { FleetAdmission } from '../execution/admission.ts';
import type { RequestPolicy } from './requestPolicy.ts';
import type { DialogueSessions } from '../dialogue/sessions.ts';
import type { Auth } from './auth.ts';
import type { RateLimits } from './rateLimits.ts';
import type { LibraryServices } from './libraryRoutes.ts';

/** What the HTTP routes work on: the loaded scenario and the running services. */
export interface AppContext {
  readonly scenarioDir: string;
  readonly kb: KnowledgeBase;
  readonly library: TaskLibrary;
  readonly planner: PlannerConfig;
  readonly nlu: NluEngine;
  /** Where robot services connect (shown on the start page). */
  readonly brokerUrl?: string;
  readonly executor?: Executor;
  readonly gateway?: FleetGateway;
  /** Robot services the scenario does not list, and a planner's approval of them. */
  readonly admission?: FleetAdmission;
  /** Host and Origin checks for every request; the server always sets one. */
  readonly requestPolicy?: RequestPolicy;
  /** Sign-in; none = off (everyone is a planner, as on loopback without users). */
  readonly auth?: Auth;
  readonly rateLimits?: Partial<RateLimits>;
  /** The editor's task library API (versioned files, watcher); the server always sets it. */
  readonly libraryServices?: LibraryServices;
  /** Retrains the NLU engine if the library's sentences changed; resolves once it knows them. */
  readonly retrainNlu?: () => Promise<void>;
  /** The voice sessions, hearing the executor's events; made by the dialogue routes when not given. */
  readonly dialogue?: DialogueSessions;
}
