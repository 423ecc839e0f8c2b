import type { RunEvent } from '../api/studio.ts';
import type { Translate } from '../i18n/useT.ts';
import type { MessageKey } from '../i18n/messages.ts';
import { textIn } from './runState.ts';

/** How an event reads in the run's timeline, in the UI language with display names. */
export interface EventLine {
  readonly icon: string;
  readonly text: string;
  readonly tone?: 'ok' | 'bad' | 'warn';
  /** The qualified node key it is about, when there is one. */
  readonly node?: string;
}

const str = (v: unknown) => (typeof v === 'string' ? v : v === undefined || v === null ? '' : JSON.stringify(v));

/** How the timeline names things: display names of KB ids, skills, and nodes by their qualified key. */
export interface EventNames {
  readonly name: (id: string) => string;
  readonly skill: (skill: string) => string;
  readonly node: (key: string) => string;
  /** The skill of a plan step, to say "MobiPick: Grab finished" rather than the step's key. */
  readonly stepSkill?: (key: string) => string | undefined;
}

export function describeEvent(e: RunEvent, t: Translate, names: EventNames, lang: string): EventLine {
  const { name, skill } = names;
  const step = (key: string) => {
    const s = names.stepSkill?.(key);
    return s ? skill(s) : names.node(key);
  };
  switch (e.type) {
    case 'task_created': {
      const call = (e['call'] as { task?: string; args?: Record<string, unknown> } | undefined) ?? {};
      return {
        icon: 'start-run',
        text: t('run.ev.created', { task: call.task ?? '', args: formatArgs(call.args ?? {}, name) }),
      };
    }
    case 'task_planned': {
      const plan = e['plan'] as { steps?: { robot: string }[] } | undefined;
      const robots = [...new Set((plan?.steps ?? []).map((s) => s.robot))].map(name).join(', ');
      return { icon: 'flask', text: t('run.ev.planned', { n: plan?.steps?.length ?? 0, robots }) };
    }
    case 'task_state': {
      const state = str(e['state']);
      const reason = str(e['reason']);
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
        text: t('run.ev.state', { state: t(`run.state.${state}` as MessageKey) }) + (reason ? ` — ${reason}` : ''),
        ...(tone ? { tone } : {}),
      };
    }
    case 'node_state': {
      const state = str(e['state']);
      const node = str(e['node']);
      const key: MessageKey =
        state === 'entered' ? 'run.ev.entered' : state === 'left' ? 'run.ev.left' : 'run.ev.nodeFailed';
      const detail = str(e['detail']);
      return {
        icon: str(e['kind']) || 'unknown',
        text: t(key, { node: names.node(node) }) + (detail ? ` — ${detail}` : ''),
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
          }) +
          (outcome && outcome !== 'success' ? ` (${outcome})` : '') +
          (detail ? ` — ${detail}` : ''),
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
            property: str(c['property']),
            before: shown(c['before']),
            after: shown(c['after']),
          }),
        };
      }
      return { icon: 'kb', text: t('run.ev.kbOther', { what: str(c['type']) }) };
    }
    case 'kb_conflict':
      return {
        icon: 'warning',
        text: t('run.ev.conflict', { step: names.node(str(e['step'])), reason: str(e['reason']) }),
        node: str(e['step']),
        tone: 'warn',
      };
    case 'speech':
      return {
        icon: 'voice',
        text: `“${textIn(e['text'], lang)}”`,
        ...(typeof e['node'] === 'string' ? { node: e['node'] as string } : {}),
      };
    case 'worker_step': {
      const state = str(e['state']);
      return {
        icon: 'interaction',
        text: t('run.ev.worker', { text: textIn(e['text'], lang), state: t(`run.worker.${state}` as MessageKey) }),
        node: str(e['node']) || str(e['step']),
        ...(state === 'timed_out' ? { tone: 'warn' as const } : {}),
      };
    }
    case 'transfer_of_control':
      return {
        icon: 'warning',
        text: t('run.ev.blocked', { step: names.node(str(e['step'])), reason: str(e['reason']) }),
        node: str(e['step']),
        tone: 'warn',
      };
    default:
      return { icon: 'unknown', text: e.type };
  }
}

export function formatArgs(args: Readonly<Record<string, unknown>>, name: (id: string) => string): string {
  return Object.entries(args)
    .map(([k, v]) => `${k} = ${typeof v === 'string' ? name(v) : String(v)}`)
    .join(', ');
}
