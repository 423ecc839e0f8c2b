import type { RunEvent } from '../api/studio.ts';
import type { Translate } from '../i18n/useT.ts';
import type { MessageKey } from '../i18n/messages.ts';
import { textIn } from './runState.ts';
import { outcomeText, propertyText, sayRunMessage, type MessageNames, type Said } from './runMessage.ts';

/** How an event reads in the run's timeline, in the UI language with display names. */
export interface EventLine {
  readonly icon: string;
  readonly text: string;
  /** What a robot or the planner said about it in its own (English) words: shown beside, muted. */
  readonly detail?: string;
  readonly tone?: 'ok' | 'bad' | 'warn';
  /** The qualified node key it is about, when there is one. */
  readonly node?: string;
}

const str = (v: unknown) => (typeof v === 'string' ? v : v === undefined || v === null ? '' : JSON.stringify(v));

/** How the timeline names things: display names of KB ids, skills, the task, and nodes by their qualified key. */
export interface EventNames extends MessageNames {
  /** The skill of a plan step, to say "MobiPick: Grab finished" rather than the step's key. */
  readonly stepSkill?: (key: string) => string | undefined;
  /** A parameter of the task by its display name (its label in the UI language). */
  readonly param?: (name: string) => string;
}

export function describeEvent(e: RunEvent, t: Translate, names: EventNames, lang: string): EventLine {
  const { name, skill } = names;
  /** The executor's message in words, else (an event of an older server) its English text as it is. */
  const said = (message: unknown, text: string): Said => sayRunMessage(message, t, names, lang) ?? { text };
  const detailOf = (s: Said) => (s.detail ? { detail: s.detail } : {});
  const step = (key: string) => {
    const s = names.stepSkill?.(key);
    return s ? skill(s) : names.node(key);
  };
  switch (e.type) {
    case 'task_created': {
      const call = (e['call'] as { task?: string; args?: Record<string, unknown> } | undefined) ?? {};
      return {
        icon: 'start-run',
        text: t('run.ev.created', {
          task: names.task?.(call.task ?? '') ?? call.task ?? '',
          args: formatArgs(call.args ?? {}, name, names.param),
        }),
      };
    }
    case 'task_planned': {
      const plan = e['plan'] as { steps?: { robot: string }[] } | undefined;
      const robots = [...new Set((plan?.steps ?? []).map((s) => s.robot))].map(name).join(', ');
      return { icon: 'flask', text: t('run.ev.planned', { n: plan?.steps?.length ?? 0, robots }) };
    }
    case 'task_state': {
      const state = str(e['state']);
      const reason = str(e['reason']) ? said(e['why'], str(e['reason'])) : null;
      const tone =
        state === 'done'
          ? 'ok'
          : state === 'failed' || state === 'cancelled'
            ? 'bad'
            : state === 'blocked'
              ? 'warn'
              : undefined;
      return {
        icon: state === 'done' ? 'check-circle' : state === 'failed' ? 'error' : 'runs',
        text: t('run.ev.state', { state: t(`run.state.${state}` as MessageKey) }) + (reason ? ` — ${reason.text}` : ''),
        ...(reason ? detailOf(reason) : {}),
        ...(tone ? { tone } : {}),
      };
    }
    case 'node_state': {
      const state = str(e['state']);
      const node = str(e['node']);
      const key: MessageKey =
        state === 'entered' ? 'run.ev.entered' : state === 'left' ? 'run.ev.left' : 'run.ev.nodeFailed';
      const detail = str(e['detail']) ? said(e['why'], str(e['detail'])) : null;
      return {
        icon: str(e['kind']) || 'unknown',
        text: t(key, { node: names.node(node) }) + (detail ? ` — ${detail.text}` : ''),
        ...(detail ? detailOf(detail) : {}),
        node,
        ...(state === 'failed' ? { tone: 'bad' as const } : {}),
      };
    }
    case 'action_sent':
      return {
        icon: 'robot',
        text: t('run.ev.sent', {
          robot: name(str(e['robot'])),
          skill: skill(str(e['skill'])),
          location: name(str(e['location'])),
        }),
        node: str(e['step']),
      };
    case 'action_state': {
      const status = str(e['status']);
      const outcome = str(e['outcome']);
      const detail = str(e['detail']);
      const tone = status === 'finished' ? 'ok' : status === 'failed' ? 'bad' : undefined;
      return {
        icon: 'robot',
        text:
          t('run.ev.action', {
            robot: name(str(e['robot'])),
            step: step(str(e['step'])),
            status: t(`run.action.${status}` as MessageKey),
          }) + (outcome && outcome !== 'success' ? ` (${outcomeText(outcome, t)})` : ''),
        ...(detail ? { detail } : {}),
        node: str(e['step']),
        ...(tone ? { tone } : {}),
      };
    }
    case 'kb_change': {
      const c = (e['change'] as Record<string, unknown> | undefined) ?? {};
      if (c['type'] === 'property_set') {
        const shown = (v: unknown) =>
          typeof v === 'string' ? name(v) : v === undefined || v === null ? '–' : JSON.stringify(v);
        return {
          icon: 'kb',
          text: t('run.ev.kb', {
            instance: name(str(c['instance'])),
            property: propertyText(str(c['property']), t),
            before: shown(c['before']),
            after: shown(c['after']),
          }),
        };
      }
      return { icon: 'kb', text: t('run.ev.kbOther', { what: str(c['type']) }) };
    }
    case 'kb_conflict': {
      const reason = said(e['why'], str(e['reason']));
      return {
        icon: 'warning',
        text: t('run.ev.conflict', { step: names.node(str(e['step'])), reason: reason.text }),
        ...detailOf(reason),
        node: str(e['step']),
        tone: 'warn',
      };
    }
    case 'speech': {
      // What was said, as it was said: the robot's own words are on the lines about its action.
      const words = said(e['message'], textIn(e['texts'] ?? e['text'], lang));
      return {
        icon: 'voice',
        text: `“${words.text}”`,
        ...(typeof e['node'] === 'string' ? { node: e['node'] as string } : {}),
      };
    }
    case 'worker_step': {
      const state = str(e['state']);
      return {
        icon: 'interaction',
        text: t('run.ev.worker', { text: textIn(e['text'], lang), state: t(`run.worker.${state}` as MessageKey) }),
        node: str(e['node']) || str(e['step']),
        ...(state === 'timed_out' ? { tone: 'warn' as const } : {}),
      };
    }
    case 'transfer_of_control': {
      const reason = said(e['why'], str(e['reason']));
      return {
        icon: 'warning',
        text: t('run.ev.blocked', { step: names.node(str(e['step'])), reason: reason.text }),
        ...detailOf(reason),
        node: str(e['step']),
        tone: 'warn',
      };
    }
    default:
      return { icon: 'unknown', text: e.type };
  }
}

/** A task call's arguments: parameters by their display name where the task gives one, values by theirs. */
export function formatArgs(
  args: Readonly<Record<string, unknown>>,
  name: (id: string) => string,
  param: (name: string) => string = (k) => k,
): string {
  return Object.entries(args)
    .map(([k, v]) => `${param(k)} = ${typeof v === 'string' ? name(v) : String(v)}`)
    .join(', ');
}
