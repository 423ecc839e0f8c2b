import type { KnowledgeBase, PlannerConfig, TaskLibrary } from '@skillflow/core';
import type { NluEngine } from '../nlu/engine.ts';
import type { Executor } from '../execution/executor.ts';
import type { FleetGateway } from '../execution/fleetGateway.ts';
import type { RequestPolicy } from './requestPolicy.ts';
import type { LibraryServices } from './libraryRoutes.ts';
import type { DialogueSessions } from '../dialogue/sessions.ts';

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
  /** Host and Origin checks for every request; the server always sets one. */
  readonly requestPolicy?: RequestPolicy;
  /** The editor's task library API (versioned files, watcher); the server always sets it. */
  readonly libraryServices?: LibraryServices;
  /** The voice sessions, hearing the executor's events; made by the dialogue routes when not given. */
  readonly dialogue?: DialogueSessions;
}
