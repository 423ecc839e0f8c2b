/**
 * The executor's own sentences and reasons (`speech.message`, `task_state.why`, …: a key and the
 * ids it is about, see the server's runMessages.ts) in the UI language, with display names. What a
 * robot or the planner said in its own (English) words comes back as `detail`, shown beside the
 * sentence but not in it. An unknown key gives null: the caller shows the event's English text.
 */
import { en, type MessageKey } from '../i18n/messages.ts';
import type { Translate } from '../i18n/useT.ts';
import { issueTitle } from '../try/issueTitle.ts';
import { textIn, type RunMessageWire } from './runState.ts';

export type { RunMessageWire } from './runState.ts';

/** How messages name things: KB ids, skills, nodes by their key, and the task by its id. */
export interface MessageNames {
  readonly name: (id: string) => string;
  readonly skill: (skill: string) => string;
  readonly node: (key: string) => string;
  /** The task's display name; without it, the id in words (`inspect_object` → "inspect object"). */
  readonly task?: (id: string) => string;
}

/** A message in words: the sentence, and the robot's or planner's own words about it, if any. */
export interface Said {
  readonly text: string;
  readonly detail?: string;
}

const has = (key: string): key is MessageKey => Object.hasOwn(en, key);

export function isRunMessage(v: unknown): v is RunMessageWire {
  return typeof v === 'object' && v !== null && typeof (v as { key?: unknown }).key === 'string';
}

/** An action's outcome code in words; a code a robot invents stays as it is. */
export function outcomeText(code: string, t: Translate): string {
  const key = `run.outcome.${code}`;
  return has(key) ? t(key) : code;
}

/** A KB property in words, for the ones runs change; another stays its id. */
export function propertyText(property: string, t: Translate): string {
  const key = `run.property.${property}`;
  return has(key) ? t(key) : property;
}

export function sayRunMessage(m: unknown, t: Translate, names: MessageNames, lang: string): Said | null {
  if (!isRunMessage(m)) return null;
  const p = m.params ?? {};
  const str = (k: string) => (typeof p[k] === 'string' ? (p[k] as string) : '');
  const task = () => names.task?.(str('task')) ?? str('task').replaceAll('_', ' ');
  // Skills read as verbs inside a sentence: "could not grab", "konnte … nicht greifen".
  const verb = () => names.skill(str('skill')).toLocaleLowerCase(lang);
  const withDetail = (text: string, detail: string): Said => (detail ? { text, detail } : { text });
  const action = (key: 'run.msg.robot_failed' | 'run.msg.robot_lost', more: Record<string, string>) => {
    const object = str('object');
    const params = { robot: names.name(str('robot')), skill: verb(), location: names.name(str('location')), ...more };
    return object ? t(key, { ...params, object: names.name(object) }) : t(`${key}.noObject` as MessageKey, params);
  };
  const nested = (key: 'run.msg.cannot_do' | 'run.msg.decision_needed'): Said | null => {
    const inner = sayRunMessage(p['problem'], t, names, lang);
    return inner ? { ...inner, text: t(key, { problem: inner.text }) } : null;
  };
  switch (m.key) {
    case 'task_starting':
    case 'task_done':
    case 'task_pausing':
    case 'task_continuing':
      return { text: t(`run.msg.${m.key}`, { task: task() }) };
    case 'robot_coming':
    case 'robot_not_responding':
    case 'robot_awaited':
    case 'waiting_for_robot':
      return { text: t(`run.msg.${m.key}`, { robot: names.name(str('robot')) }) };
    case 'plan_refused':
      return withDetail(t(issueTitle(str('code'))), str('message'));
    case 'cannot_do':
    case 'decision_needed':
      return nested(`run.msg.${m.key}`);
    case 'robot_failed':
      return withDetail(action('run.msg.robot_failed', { outcome: outcomeText(str('outcome'), t) }), str('detail'));
    case 'robot_lost':
      return withDetail(action('run.msg.robot_lost', { problem: t(issueTitle(str('code'))) }), str('message'));
    case 'worker_unconfirmed':
      return {
        text: t('run.msg.worker_unconfirmed', {
          text: textIn(p['text'], lang) || names.node(str('node')),
          seconds: typeof p['timeoutS'] === 'number' ? p['timeoutS'] : '?',
        }),
      };
    case 'action_aborted':
      return {
        text: t('run.msg.action_aborted', {
          robot: names.name(str('robot')),
          skill: verb(),
          location: names.name(str('location')),
          outcome: outcomeText(str('outcome'), t),
        }),
      };
    case 'aborted':
    case 'cancelled_on_request':
      return { text: t(`run.msg.${m.key}`) };
    case 'task_raised':
      // The model's own text, in the planner's words already.
      return { text: str('message') };
    case 'step_outcome':
      return withDetail(outcomeText(str('outcome'), t), str('detail'));
    case 'step_skipped':
      return { text: t('run.action.skipped') };
    case 'step_cancelled':
      return { text: t('run.action.cancelled') };
    case 'step_timed_out':
      return { text: t('run.worker.timed_out') };
    case 'kb_conflict': {
      const code = str('code');
      const key = has(`run.msg.kb_conflict.${code}`)
        ? (`run.msg.kb_conflict.${code}` as MessageKey)
        : 'run.msg.kb_conflict.other';
      return withDetail(
        t(key, {
          robot: names.name(str('robot')),
          skill: verb(),
          object: names.name(str('object')),
          location: names.name(str('location')),
        }),
        str('message'),
      );
    }
    default:
      return null;
  }
}
