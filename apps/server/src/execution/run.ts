import type { KbChange, NodeVisit, Plan, TaskCall } from '@skillflow/core';
import type { RunMessage } from './runMessages.ts';

export type { RunMessage } from './runMessages.ts';

/*
 * A task run as the executor keeps, stores and publishes it: its state, its steps and nodes, and
 * the events that changed them. Its own module so the queue and the store, which read runs, do not
 * import the executor that makes them.
 */

export type TaskState = 'planning' | 'queued' | 'running' | 'blocked' | 'done' | 'failed' | 'cancelled';
export type StepStatus = 'waiting' | 'sent' | 'finished' | 'failed' | 'skipped' | 'cancelled';

export interface StepRecord {
  readonly key: string;
  readonly robot: string;
  readonly skill: string;
  readonly location: string;
  readonly inputs: Plan['steps'][number]['inputs'];
  readonly dependsOn: readonly string[];
  status: StepStatus;
  outcome?: string;
  detail?: string;
  /** Ids of the VDA 5050 order and action that carry it, kept so a restarted server can ask. */
  orderId?: string;
  actionId?: string;
  /** When it was sent (ms), so that the work left of it counts as queued for its robot. */
  sentAt?: number;
}

/** Where a node of the run's path stands: not reached yet, reached, left, or where it went wrong. */
export type NodeState = 'pending' | 'entered' | 'left' | 'failed';

/** A worker step's course: the run waits for the worker until done, or a person decides after the timeout. */
export type WorkerStepState = 'waiting' | 'done' | 'timed_out' | 'cancelled';

export interface WorkerStepRecord {
  readonly text: Readonly<Record<string, string>>;
  readonly expects: 'done' | 'answer';
  readonly options?: readonly string[];
  readonly timeoutS: number;
  state?: WorkerStepState;
  /** When it began to wait (ISO), so that a restarted server waits only for the rest. */
  since?: string;
  answer?: string;
}

/** One node of the run's path (the plan's visits) and how far the run is with it. */
export interface NodeRecord {
  readonly key: string;
  readonly taskId: string;
  readonly nodeId: string;
  readonly kind: NodeVisit['kind'];
  readonly after: readonly string[];
  readonly speech?: NodeVisit['speech'];
  readonly worker?: WorkerStepRecord;
  state: NodeState;
  detail?: string;
}

/** Who started a run: a voice session, the editor, or other software through the API (with the signed-in user). */
export type StartedBy =
  | { readonly kind: 'voice'; readonly session: string; readonly user?: string }
  | { readonly kind: 'editor' | 'api'; readonly user?: string };

/** Every state change, for the WebSocket stream and the log (typed union keyed by `type`). */
export type ExecutionEvent =
  | {
      readonly type: 'task_created';
      readonly task: string;
      readonly call: TaskCall;
      readonly startedBy: StartedBy;
      readonly by: string | null;
    }
  /** `reason` in English (logs, API clients); `why`, the same as a message the editor says in the planner's words. */
  | {
      readonly type: 'task_state';
      readonly task: string;
      readonly state: TaskState;
      readonly reason?: string;
      readonly why?: RunMessage;
    }
  | { readonly type: 'task_planned'; readonly task: string; readonly plan: Plan }
  | {
      readonly type: 'action_sent';
      readonly task: string;
      readonly step: string;
      readonly robot: string;
      readonly skill: string;
      readonly location: string;
    }
  | {
      readonly type: 'action_state';
      readonly task: string;
      readonly step: string;
      readonly robot: string;
      readonly status: StepStatus;
      readonly outcome?: string;
      readonly detail?: string;
    }
  | { readonly type: 'kb_change'; readonly task: string; readonly change: KbChange }
  | {
      readonly type: 'kb_conflict';
      readonly task: string;
      readonly step: string;
      readonly reason: string;
      readonly why: RunMessage;
    }
  /**
   * The model's texts (with the node that says it: its key, task and id) and the executor's own
   * sentences (no node; `message` is the sentence as data, `text` its English).
   */
  | {
      readonly type: 'speech';
      readonly task: string;
      readonly text: string;
      /** A model text (a node's) in each language the scenario has words for, `en` as `text`. */
      readonly texts?: Readonly<Record<string, string>>;
      readonly message?: RunMessage;
      readonly node?: string;
      readonly taskId?: string;
      readonly nodeId?: string;
      readonly kind?: 'say' | 'log';
      readonly lang?: string;
    }
  | {
      readonly type: 'transfer_of_control';
      readonly task: string;
      readonly step: string;
      readonly reason: string;
      readonly why: RunMessage;
      readonly options: readonly Resolution[];
    }
  | {
      readonly type: 'node_state';
      readonly task: string;
      /** The node's key on the path (`bring/move_object:grab_a`; a robot node's is its step's). */
      readonly node: string;
      readonly taskId: string;
      readonly nodeId: string;
      readonly kind: NodeVisit['kind'];
      readonly state: 'entered' | 'left' | 'failed';
      readonly detail?: string;
      /** The detail as a message, when it is the executor's (an outcome, skipped, cancelled, timed out). */
      readonly why?: RunMessage;
    }
  | {
      readonly type: 'worker_step';
      readonly task: string;
      readonly step: string;
      readonly node: string;
      readonly taskId: string;
      readonly nodeId: string;
      readonly text: Readonly<Record<string, string>>;
      readonly state: WorkerStepState;
      readonly timeoutSeconds: number;
      /** When it began to wait (ISO): the timeout runs from there, also across a restart. */
      readonly since?: string;
      readonly expects: 'done' | 'answer';
      readonly options?: readonly string[];
      readonly answer?: string;
    };

/** An event as it is published and stored: numbered in order (never reused, also across restarts) and timed. */
export type RecordedEvent = ExecutionEvent & { readonly seq: number; readonly at: string };

/** What a person or external software may answer when a task is blocked (thesis §4.5.7, §6.4.3). */
export type Resolution = 'retry' | 'skip' | 'replan' | 'abort';

export interface TaskRun {
  readonly id: string;
  readonly call: TaskCall;
  /** Who started it; its `user` (null: sign-in off, or robot software) may steer it as a worker. */
  readonly startedBy: StartedBy;
  readonly createdAt: string;
  endedAt?: string;
  state: TaskState;
  /** Paused: actions in flight finish, no new ones are sent until resumed. */
  paused?: boolean;
  /** Automatic re-plans after a robot dropped out, so that a flapping fleet cannot loop forever. */
  replans?: number;
  /** Outcomes other than success that robots reported, by step key: the path the task took. */
  outcomes?: Record<string, string>;
  /** The exception the model raised on that path: the task fails with it once its actions are done. */
  raised?: string;
  /** KB writes of the path's computation nodes, and which of them were applied already. */
  writes?: Plan['writes'];
  appliedWrites?: number[];
  plan?: Plan;
  steps: StepRecord[];
  /** The path node by node (robot nodes and worker steps included), as far as the run got. */
  nodes?: NodeRecord[];
  reason?: string;
  /** `reason` as a message (absent in runs stored before there were messages). */
  why?: RunMessage;
  readonly events: RecordedEvent[];
}
