import type { KnowledgeBase, PlannerConfig, SourceFile, TaskLibrary } from '@skillflow/core';
import type { NluEngine } from '../nlu/engine.ts';
import type { Executor } from '../execution/executor.ts';
import type { FleetGateway } from '../execution/fleetGateway.ts';
import type { FleetAdmission } from '../execution/admission.ts';
import type { RequestPolicy } from './requestPolicy.ts';
import type { DialogueSessions } from '../dialogue/sessions.ts';
import type { Auth } from './auth.ts';
import type { RateLimits } from './rateLimits.ts';
import type { LibraryStore } from '../library/libraryStore.ts';
import type { ScenarioFileKind } from '../library/scenarioSources.ts';
import type { KnowledgeFiles } from '../library/kbFiles.ts';
import type { TaskLayout } from '../layout/index.ts';

/** What the library routes work on, besides the app context. */
export interface LibraryServices {
  readonly store: LibraryStore;
  /** The KB and planner files as the server runs on them. */
  readonly scenarioFiles: Readonly<Record<ScenarioFileKind, SourceFile | null>>;
  /** The KB files as versioned documents (read, check, save, live swap). */
  readonly kbFiles?: KnowledgeFiles;
}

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
  /** Whether the start-up warm-ups (planner, dialogue, layout) are done: until then a first request may wait for one. */
  readonly warmedUp?: () => boolean;
  /** The editor's automatic layout in its warm thread; made on first use when not given. */
  readonly layout?: TaskLayout;
}
