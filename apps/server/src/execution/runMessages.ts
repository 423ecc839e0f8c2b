import type { PlanIssue } from '@skillflow/core';

/*
 * What the executor says about a run in its own words, as data: a key and the ids it is about.
 * The English text of events (`speech.text`, `task_state.reason`, …) is rendered from it here, for
 * logs and API clients; the editor renders the same message in the planner's language with display
 * names (robots, objects, locations, skills, the task), so nothing a person reads is an id or an
 * English-only sentence. Params hold ids and codes, never display text — except what comes from
 * elsewhere in English and stays secondary (a robot's `detail`, the planner's `message`).
 */

/** A robot action as a message names it: who, which skill, on what, where. */
interface ActionParams {
  readonly robot: string;
  readonly skill: string;
  readonly object?: string;
  readonly location: string;
}

export type RunMessage =
  /** Said when a run starts, ends, is paused or goes on (`task` is the task id). */
  | {
      readonly key: 'task_starting' | 'task_done' | 'task_pausing' | 'task_continuing';
      readonly params: { readonly task: string };
    }
  /** Said before a robot drives to the worker's place. */
  | { readonly key: 'robot_coming'; readonly params: { readonly robot: string } }
  /** Said when a robot dropped out and the run looks for another assignment. */
  | { readonly key: 'robot_not_responding'; readonly params: { readonly robot: string } }
  /** Said when a retry waits for its robot to be online again. */
  | { readonly key: 'robot_awaited'; readonly params: { readonly robot: string } }
  /** The run's reason while it waits for that robot. */
  | { readonly key: 'waiting_for_robot'; readonly params: { readonly robot: string } }
  /** The planner found no plan (`code` is PlanIssue's; `message` its English explanation). */
  | { readonly key: 'plan_refused'; readonly params: { readonly code: PlanIssue['code']; readonly message: string } }
  /** Said when the planner refused the task. */
  | { readonly key: 'cannot_do'; readonly params: { readonly problem: RunMessage } }
  /** A robot action ended with an outcome other than success (`detail`: the robot's own words). */
  | {
      readonly key: 'robot_failed';
      readonly params: ActionParams & { readonly outcome: string; readonly detail?: string };
    }
  /** A robot dropped out and re-planning found no other robot for its action. */
  | {
      readonly key: 'robot_lost';
      readonly params: ActionParams & { readonly code: PlanIssue['code']; readonly message: string };
    }
  /** A worker step nobody confirmed in time (`node`: its key on the path; `text`: its text per language). */
  | {
      readonly key: 'worker_unconfirmed';
      readonly params: {
        readonly node: string;
        readonly text: Readonly<Record<string, string>>;
        readonly timeoutS: number;
      };
    }
  /** Said when the run is blocked: the problem, and that a person decides. */
  | { readonly key: 'decision_needed'; readonly params: { readonly problem: RunMessage } }
  /** A blocked run was aborted on the step that failed. */
  | { readonly key: 'action_aborted'; readonly params: Omit<ActionParams, 'object'> & { readonly outcome: string } }
  /** A blocked run was aborted (or its retry found the run cancelled) without a reason of its own. */
  | { readonly key: 'aborted'; readonly params: Record<string, never> }
  | { readonly key: 'cancelled_on_request'; readonly params: Record<string, never> }
  /** The task model raised an exception on the path the run took (`message`: the model's own text). */
  | { readonly key: 'task_raised'; readonly params: { readonly message: string } }
  /** How a node of the path ended, as its `detail` says: a robot's outcome (with its words), skipped, cancelled, timed out. */
  | { readonly key: 'step_outcome'; readonly params: { readonly outcome: string; readonly detail?: string } }
  | { readonly key: 'step_skipped' | 'step_cancelled' | 'step_timed_out'; readonly params: Record<string, never> }
  /** The KB and the world disagree after an action (`code`: the skill effect's, e.g. `object_not_there`). */
  | {
      readonly key: 'kb_conflict';
      readonly params: ActionParams & { readonly code: string; readonly message: string };
    };

export type RunMessageKey = RunMessage['key'];

/** A task id as the English sentences say it: `glue_objects` → "glue objects". */
const spokenTask = (task: string) => task.replaceAll('_', ' ');

/** The English text of a message: the `text` / `reason` events carry beside it. */
export function runMessageText(m: RunMessage): string {
  switch (m.key) {
    case 'task_starting':
      return `Starting ${spokenTask(m.params.task)}.`;
    case 'task_done':
      return `Done: ${spokenTask(m.params.task)}.`;
    case 'task_pausing':
      return `Pausing ${spokenTask(m.params.task)}.`;
    case 'task_continuing':
      return `Continuing ${spokenTask(m.params.task)}.`;
    case 'robot_coming':
      return `${m.params.robot} is coming to your workplace.`;
    case 'robot_not_responding':
      return `${m.params.robot} is not responding; looking for another way.`;
    case 'robot_awaited':
      return `Waiting for ${m.params.robot} to come back.`;
    case 'waiting_for_robot':
      return `waiting for ${m.params.robot} to come back`;
    case 'plan_refused':
      return m.params.message;
    case 'cannot_do':
      return `I cannot do that: ${runMessageText(m.params.problem)}.`;
    case 'robot_failed':
      return actionProblem(m.params, m.params.outcome, m.params.detail);
    case 'robot_lost':
      return actionProblem(m.params, 'disconnected', `no other robot can take over: ${m.params.message}`);
    case 'worker_unconfirmed': {
      const text = m.params.text['en'] ?? Object.values(m.params.text)[0] ?? m.params.node;
      return `nobody confirmed the worker's step "${text}" within ${m.params.timeoutS} s`;
    }
    case 'decision_needed':
      return `Problem: ${runMessageText(m.params.problem)}. The task waits for a decision.`;
    case 'action_aborted':
      return `${m.params.robot}: ${m.params.skill} at ${m.params.location}: ${m.params.outcome}`;
    case 'aborted':
      return 'aborted';
    case 'cancelled_on_request':
      return 'cancelled on request';
    case 'step_outcome':
      return m.params.detail ? `${m.params.outcome}: ${m.params.detail}` : m.params.outcome;
    case 'step_skipped':
      return 'skipped';
    case 'step_cancelled':
      return 'cancelled';
    case 'step_timed_out':
      return 'timed out';
    case 'task_raised':
    case 'kb_conflict':
      return m.params.message;
  }
}

function actionProblem(a: ActionParams, outcome: string, detail: string | undefined): string {
  const object = a.object !== undefined ? ` ${a.object}` : '';
  return `${a.robot} could not ${a.skill}${object} at ${a.location}: ${outcome}${detail ? ` (${detail})` : ''}`;
}
