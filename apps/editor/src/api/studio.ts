/**
 * The server's Try / Run / Knowledge base / Export routes (issue 16, `CONTRACT-studio.md`,
 * `CONTRACT-runs.md`) as typed functions, beside the editor's own in `client.ts`. Wire types
 * follow the contract; fields a server may leave out are optional, and the views say so
 * rather than guess.
 */
import type { Refusal } from '@skillflow/core';
import { ApiError, enc, etag, request, type TaskFileData } from './client.ts';

// ── Try ───────────────────────────────────────────────────────────────────────────────────────

export type Oracle = 'model' | 'fleet';

export interface PlanStepWire {
  /** Qualified node key (`to_station:one_grab`): unique in the plan, the same as in run events. */
  readonly key: string;
  readonly task: string;
  readonly node: string;
  readonly nodeId?: string;
  readonly taskId?: string;
  readonly skill: string;
  readonly robot: string;
  readonly location: string;
  readonly inputs: Readonly<Record<string, unknown>>;
  readonly dependsOn: readonly string[];
  readonly segment: number;
  readonly parallelGroup?: string;
  readonly startS: number;
  readonly endS: number;
}

export interface TravelWire {
  readonly robot: string;
  readonly from: string;
  readonly to: string;
  readonly distanceM: number;
  readonly startS: number;
  readonly endS: number;
  /** The step the drive leads to. */
  readonly beforeStep: string;
}

export interface RefusalWire {
  readonly key: string;
  readonly nodeId?: string;
  readonly taskId?: string;
  readonly robot: string;
  readonly location?: string;
  /** In words, with display names ("EdelGold B- weighs 0.35 kg, more than …"). */
  readonly reason: string;
  /** The same as data, to be said in the planner's language (absent when the robot gave words only). */
  readonly refusal?: Refusal;
}

export interface RunnerUpWire {
  readonly rank: number;
  readonly cost: number;
  /** How much more than the chosen plan it costs. */
  readonly extraCost?: number;
  readonly variant: number;
  readonly assignment: readonly string[];
  readonly bindings: Readonly<Record<string, string>>;
  readonly why: string;
}

/** A step the plan asks of the worker (an interaction node that waits for them). */
export interface WorkerStepWire {
  readonly key: string;
  readonly task: string;
  readonly node: string;
  /** What the worker is asked, per language. */
  readonly text: Readonly<Record<string, string>>;
  /** Their time: the step plus the walk there and back (`walkS`). */
  readonly seconds: number;
  readonly walkS: number;
  readonly cost: number;
  readonly dependsOn: readonly string[];
  readonly startS: number;
  readonly endS: number;
}

/** The worker as a participant of the plan: where they stand, what they are asked, why. */
export interface PlanWorkerWire {
  readonly location: string | null;
  readonly weight: number;
  readonly steps: readonly WorkerStepWire[];
  readonly seconds: number;
  readonly cost: number;
  /** Why the worker is asked, or why a robot does it instead (the planner's words, English). */
  readonly note?: string;
}

export interface PlanWire {
  readonly task: string;
  readonly args: Readonly<Record<string, unknown>>;
  readonly variant: {
    readonly index: number;
    readonly choices: readonly string[];
    readonly assumptions: readonly string[];
  };
  readonly bindings: Readonly<Record<string, string>>;
  readonly segments: readonly {
    readonly index: number;
    readonly robot: string;
    readonly requirement: string;
    readonly parallelGroup?: string;
  }[];
  readonly steps: readonly PlanStepWire[];
  readonly travel?: readonly TravelWire[];
  readonly refusals?: readonly RefusalWire[];
  readonly cost: {
    readonly total: number;
    readonly perRobot: readonly {
      readonly robot: string;
      readonly runtimeS: number;
      readonly robotCost: number;
      readonly cost: number;
    }[];
  };
  readonly estimatedDurationS: number;
  readonly runnersUp: readonly RunnerUpWire[];
  readonly worker?: PlanWorkerWire;
  readonly infeasible?: readonly {
    readonly variant: number;
    readonly assignment: readonly string[];
    readonly reasons: readonly string[];
  }[];
  readonly messages?: readonly { readonly node: string; readonly text: string }[];
  /** Which oracle answered and which robots it had to choose from. */
  readonly basis?: {
    readonly oracle: Oracle;
    readonly robots: readonly string[] /** Seconds of work already queued per robot (only robots with some). */;
    readonly queuedS?: Readonly<Record<string, number>>;
  };
  /** Display names (in the language asked for) of the robots, places and objects the plan names. */
  readonly names?: Readonly<Record<string, string>>;
  /** Whether the graph as drawn was planned (not the saved one). */
  readonly draft?: boolean;
}

export interface NearMissWire {
  readonly robot: string;
  readonly meets: readonly string[];
  readonly lacks: readonly string[];
}

/** Why no plan could be made (the planner's issue, Maps as objects). */
export interface PlanIssueWire {
  readonly code: string;
  readonly message: string;
  readonly arguments?: readonly { readonly parameter?: string; readonly message: string }[];
  readonly unmatched?: {
    readonly variant: number;
    readonly segment?: number;
    readonly requirement?: string;
    readonly actions?: readonly string[];
    readonly closest: readonly NearMissWire[];
    readonly message: string;
  };
  readonly infeasible?: readonly {
    readonly variant: number;
    readonly assignment: readonly string[];
    readonly reasons: readonly string[];
  }[];
  readonly issues?: readonly { readonly message: string; readonly node?: string; readonly code?: string }[];
  readonly bindings?: Readonly<Record<string, string>>;
}

export type PlanAnswer =
  | { readonly ok: true; readonly plan: PlanWire }
  | { readonly ok: false; readonly status: number; readonly issue: PlanIssueWire };

export interface PreflightPath {
  readonly index: number;
  readonly choices: readonly string[];
  readonly ok: boolean;
  readonly problem?: { readonly code: string; readonly message: string; readonly node?: string };
  readonly kbChanges: readonly {
    readonly instance: string;
    readonly name?: string;
    readonly property: string;
    readonly from: unknown;
    readonly to: unknown;
  }[];
  readonly requirement: string;
  readonly actions: readonly {
    readonly key: string;
    readonly nodeId?: string;
    readonly skill: string;
    readonly location: string;
  }[];
  /** Qualified node keys visited, in order. */
  readonly nodes: readonly string[];
}

export interface Preflight {
  readonly paths: readonly PreflightPath[];
  readonly truncated?: boolean;
}

// ── Runs ──────────────────────────────────────────────────────────────────────────────────────

export type RunState = 'planning' | 'queued' | 'running' | 'blocked' | 'done' | 'failed' | 'cancelled';

export type StartedBy =
  | { readonly kind: 'voice'; readonly session?: string }
  | { readonly kind: 'editor' | 'api'; readonly user?: string | null };

export interface RunSummary {
  readonly id: string;
  readonly task: string;
  readonly args?: Readonly<Record<string, unknown>>;
  readonly state: RunState;
  readonly startedBy?: StartedBy | string | null;
  readonly createdAt?: string;
  readonly endedAt?: string | null;
  readonly durationSeconds?: number | null;
}

export interface RunStep {
  readonly key: string;
  readonly robot: string;
  readonly skill: string;
  readonly location: string;
  readonly status: string;
  readonly outcome?: string;
  readonly detail?: string;
}

export interface RunDetail extends RunSummary {
  readonly paused?: boolean;
  readonly reason?: string | null;
  /** The reason as data (a run message), to say it in the planner's language. */
  readonly why?: unknown;
  readonly plan?: PlanWire | null;
  readonly steps: readonly RunStep[];
}

/** One event of the server's stream, as stored (`seq`, `at`) and as sent on the WebSocket. */
export interface RunEvent {
  readonly type: string;
  readonly seq?: number;
  readonly at?: string;
  readonly task?: string;
  readonly [k: string]: unknown;
}

// ── Knowledge base ────────────────────────────────────────────────────────────────────────────

export const KB_KINDS = ['concepts', 'instances', 'locations', 'robots', 'vocabulary'] as const;
export type KbKind = (typeof KB_KINDS)[number];

export interface KbFile {
  readonly kind: KbKind;
  readonly file: string;
  readonly version: string;
  readonly data: Readonly<Record<string, unknown>> | null;
}

export interface KbIssue {
  readonly code?: string;
  readonly message: string;
  readonly severity?: 'error' | 'warning';
  readonly file?: string;
  readonly line?: number;
  readonly path?: readonly (string | number)[] | string;
  readonly task?: string;
  readonly node?: string;
}

export interface KbImpact {
  readonly issues: readonly KbIssue[];
  readonly impact: { readonly tasks: readonly { readonly task: string; readonly issues: readonly KbIssue[] }[] };
}

export interface InstanceDetail {
  readonly id: string;
  readonly name: string;
  readonly concepts: readonly string[];
  readonly synonyms: readonly string[];
  readonly properties: Readonly<Record<string, unknown>>;
  /** Per property: the value of every origin (nearest first). */
  readonly origins: Readonly<
    Record<
      string,
      | readonly {
          readonly origin?: string;
          readonly concept?: string;
          readonly value: unknown;
          readonly kind?: string;
        }[]
      | unknown
    >
  >;
  readonly location: string | null;
}

// ── Export ────────────────────────────────────────────────────────────────────────────────────

export interface ExportPreview {
  readonly intents: readonly {
    readonly task: string;
    readonly lang: string;
    readonly examples: number;
    readonly samples: readonly string[];
  }[];
  readonly overlaps: readonly {
    readonly a: string;
    readonly b: string;
    readonly lang: string;
    readonly sentences?: readonly string[];
    readonly message: string;
  }[];
  readonly problems: readonly (string | { readonly message: string; readonly file?: string })[];
  /** Corpus and exporter warnings (a task without sentences, an ambiguous name …). */
  readonly warnings?: readonly (
    | string
    | { readonly lang?: string; readonly task?: string; readonly code?: string; readonly message: string }
  )[];
  readonly files?: { readonly rasa: readonly string[]; readonly mix: readonly string[] };
}

/** The JSON export the server has had since issue 5: files with their validation problems. */
export interface ExportFiles {
  readonly files: Readonly<Record<string, string>>;
  readonly problems: readonly string[];
  readonly warnings: readonly string[];
}

// The transport is the editor's own (client.ts): one request function, one error type.
const call = request;

export const studio = {
  /** Plans the task as drawn (`draft`) or as saved; a refusal (422) is an answer, not an error. */
  async plan(
    task: string,
    args: Readonly<Record<string, unknown>>,
    options: { oracle?: Oracle; draft?: TaskFileData; lang?: string } = {},
  ): Promise<PlanAnswer> {
    try {
      const { value } = await call<PlanWire>('POST', '/api/plan', {
        task,
        args,
        ...(options.oracle ? { oracle: options.oracle } : {}),
        ...(options.draft ? { draft: options.draft } : {}),
        ...(options.lang ? { lang: options.lang } : {}),
      });
      return { ok: true, plan: value };
    } catch (e) {
      if (e instanceof ApiError && (e.status === 422 || e.status === 404)) {
        const issues = Array.isArray(e.body['issues'])
          ? (e.body['issues'] as NonNullable<PlanIssueWire['issues']>)
          : undefined;
        const issue: PlanIssueWire = (e.body['issue'] as PlanIssueWire | undefined) ?? {
          code: e.code,
          message: e.message,
          ...(issues ? { issues } : {}),
        };
        return {
          ok: false,
          status: e.status,
          issue: { ...issue, code: issue.code ?? e.code, message: issue.message ?? e.message },
        };
      }
      throw e;
    }
  },
  preflight: async (task: string, args: Readonly<Record<string, unknown>>, draft?: TaskFileData, lang?: string) =>
    (
      await call<Preflight>('POST', '/api/preflight', {
        task,
        args,
        ...(draft ? { draft } : {}),
        ...(lang ? { lang } : {}),
      })
    ).value,

  startRun: async (task: string, args: Readonly<Record<string, unknown>>) =>
    (await call<{ id: string; state: RunState }>('POST', '/api/tasks', { task, args, startedBy: { kind: 'editor' } }))
      .value,
  runs: async () => (await call<RunSummary[]>('GET', '/api/tasks')).value,
  run: async (id: string) => (await call<RunDetail>('GET', `/api/tasks/${enc(id)}`)).value,
  runEvents: async (id: string, after = 0) =>
    (await call<{ events: RunEvent[]; last: number }>('GET', `/api/tasks/${enc(id)}/events?after=${after}`)).value,
  events: async (after: number) =>
    (await call<{ events: RunEvent[]; more?: boolean }>('GET', `/api/events?after=${after}`)).value,
  steer: async (id: string, verb: 'cancel' | 'pause' | 'resume') =>
    (await call<RunDetail>('POST', `/api/tasks/${enc(id)}/${verb}`, {})).value,
  resolve: async (id: string, action: 'retry' | 'skip' | 'replan' | 'abort') =>
    (await call<RunDetail>('POST', `/api/tasks/${enc(id)}/resolve`, { action })).value,

  kbFile: async (kind: KbKind): Promise<KbFile> => {
    const { value, response } = await call<KbFile>('GET', `/api/kb/files/${kind}`);
    return { ...value, version: value.version ?? response.headers.get('etag') ?? '' };
  },
  checkKbFile: async (kind: KbKind, data: unknown) =>
    (await call<KbImpact>('POST', `/api/kb/files/${kind}/check`, { data })).value,
  saveKbFile: async (kind: KbKind, version: string, data: unknown) =>
    (
      await call<KbImpact & { version: string }>(
        'PUT',
        `/api/kb/files/${kind}`,
        { data },
        { 'if-match': etag(version) },
      )
    ).value,
  instance: async (id: string) => (await call<InstanceDetail>('GET', `/api/kb/instances/${enc(id)}`)).value,

  exportPreview: async () => (await call<ExportPreview>('GET', '/api/export/preview')).value,
  exportFiles: async (format: 'rasa' | 'mix') => (await call<ExportFiles>('GET', `/api/export/${format}`)).value,
};
