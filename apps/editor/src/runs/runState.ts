/**
 * A run as the canvas shows it at one moment: the events up to a point of the timeline folded into
 * the state of every node of the open task, the plan's step states, what was said, what changed in
 * the KB and whether the task waits for a decision. Pure, so live view and replay are one function
 * of "events so far" and the scrubber is an index.
 */
import type { PlanWire, RunEvent, RunState } from '../api/studio.ts';
import type { NodeRunState, Resolution } from '../try/overlayStore.ts';
import { topNodeOf } from '../try/planView.ts';

/** The executor's words about a run as data (`speech.message`, `task_state.why`, …; runMessage.ts says them). */
export interface RunMessageWire {
  readonly key: string;
  readonly params?: Readonly<Record<string, unknown>>;
}

const messageOf = (v: unknown): RunMessageWire | undefined =>
  typeof v === 'object' && v !== null && typeof (v as { key?: unknown }).key === 'string'
    ? (v as RunMessageWire)
    : undefined;

export interface KeyState {
  readonly state: NodeRunState;
  /** Seq of the event that set it (for ordering "the latest thing inside a call"). */
  readonly seq: number;
  readonly detail?: string;
  /** The detail as a message, when the executor gave one. */
  readonly why?: RunMessageWire;
}

export interface RunSnapshot {
  readonly state: RunState | null;
  readonly reason: string | null;
  /** `reason` as a message (null for events of a server without messages). */
  readonly why: RunMessageWire | null;
  readonly paused: boolean;
  readonly plan: PlanWire | null;
  /** State of every qualified node key the events named. */
  readonly keys: ReadonlyMap<string, KeyState>;
  /** Plan step key → its action status (`sent`, `finished`, `failed`, …). */
  readonly steps: ReadonlyMap<string, string>;
  readonly speech: readonly {
    readonly seq: number;
    readonly node?: string;
    readonly text: string;
    readonly message?: RunMessageWire;
  }[];
  readonly kbChanges: readonly { readonly seq: number; readonly change: Readonly<Record<string, unknown>> }[];
  readonly workerSteps: ReadonlyMap<
    string,
    { readonly node?: string; readonly text: string; readonly state: string; readonly options?: readonly string[] }
  >;
  readonly blocked: {
    readonly step: string;
    readonly reason: string;
    readonly why?: RunMessageWire;
    readonly options: readonly Resolution[];
  } | null;
}

const ENDED: readonly string[] = ['done', 'failed', 'cancelled'];
export const isEnded = (s: string | null | undefined) => !!s && ENDED.includes(s);

/** A worker step's text in the UI language (the server sends `{en, de}` or one string). */
export function textIn(text: unknown, lang: string): string {
  if (typeof text === 'string') return text;
  if (text && typeof text === 'object') {
    const t = text as Record<string, string>;
    return t[lang] ?? t['en'] ?? Object.values(t)[0] ?? '';
  }
  return '';
}

const ACTION_STATE: Readonly<Record<string, NodeRunState>> = {
  waiting: 'running',
  sent: 'running',
  finished: 'done',
  failed: 'failed',
  skipped: 'skipped',
  cancelled: 'cancelled',
};
const NODE_STATE: Readonly<Record<string, NodeRunState>> = { entered: 'running', left: 'done', failed: 'failed' };
const WORKER_STATE: Readonly<Record<string, NodeRunState>> = {
  waiting: 'waiting',
  done: 'done',
  timed_out: 'failed',
  cancelled: 'cancelled',
};

/** The run after `events` (in `seq` order), as far as they go. */
export function snapshot(events: readonly RunEvent[], lang = 'en'): RunSnapshot {
  let state: RunState | null = null;
  let reason: string | null = null;
  let why: RunMessageWire | null = null;
  let paused = false;
  let plan: PlanWire | null = null;
  let blocked: RunSnapshot['blocked'] = null;
  const keys = new Map<string, KeyState>();
  const steps = new Map<string, string>();
  const speech: { seq: number; node?: string; text: string; message?: RunMessageWire }[] = [];
  const kbChanges: { seq: number; change: Record<string, unknown> }[] = [];
  const workerSteps = new Map<string, { node?: string; text: string; state: string; options?: readonly string[] }>();
  const set = (key: string, s: NodeRunState, seq: number, detail?: string, about?: RunMessageWire) =>
    keys.set(key, { state: s, seq, ...(detail ? { detail } : {}), ...(about ? { why: about } : {}) });

  events.forEach((e, i) => {
    const seq = typeof e.seq === 'number' ? e.seq : i;
    switch (e.type) {
      case 'task_state': {
        state = e['state'] as RunState;
        reason = typeof e['reason'] === 'string' ? (e['reason'] as string) : null;
        why = reason !== null ? (messageOf(e['why']) ?? null) : null;
        if (state !== 'blocked') blocked = null;
        if (typeof e['paused'] === 'boolean') paused = e['paused'] as boolean;
        break;
      }
      case 'task_paused':
        paused = e['paused'] !== false;
        break;
      case 'task_planned':
        plan = (e['plan'] as PlanWire) ?? null;
        break;
      case 'node_state': {
        const s = NODE_STATE[String(e['state'])];
        const key = String(e['node']);
        // A node left after failing stays failed.
        if (s && !(s === 'done' && keys.get(key)?.state === 'failed'))
          set(key, s, seq, typeof e['detail'] === 'string' ? (e['detail'] as string) : undefined, messageOf(e['why']));
        break;
      }
      case 'action_sent': {
        const key = String(e['step']);
        steps.set(key, 'sent');
        set(key, 'running', seq);
        break;
      }
      case 'action_state': {
        const key = String(e['step']);
        const status = String(e['status']);
        steps.set(key, status);
        const s = ACTION_STATE[status];
        const detail =
          typeof e['detail'] === 'string'
            ? (e['detail'] as string)
            : typeof e['outcome'] === 'string' && e['outcome'] !== 'success'
              ? (e['outcome'] as string)
              : undefined;
        const outcome = typeof e['outcome'] === 'string' && e['outcome'] !== 'success' ? e['outcome'] : undefined;
        // The outcome as the executor's node details say it, so the canvas shows it in words.
        const about = outcome
          ? {
              key: 'step_outcome',
              params: { outcome, ...(typeof e['detail'] === 'string' ? { detail: e['detail'] } : {}) },
            }
          : undefined;
        if (s) set(key, s, seq, detail, about);
        break;
      }
      case 'transfer_of_control': {
        const key = String(e['step']);
        const about = messageOf(e['why']);
        blocked = {
          step: key,
          reason: String(e['reason'] ?? ''),
          ...(about ? { why: about } : {}),
          options: (e['options'] as Resolution[]) ?? [],
        };
        set(key, 'blocked', seq, blocked.reason, about);
        break;
      }
      case 'worker_step': {
        const key = String(e['step']);
        const node = typeof e['node'] === 'string' ? (e['node'] as string) : key;
        const ws = String(e['state']);
        workerSteps.set(key, {
          node,
          text: textIn(e['text'], lang),
          state: ws,
          ...(Array.isArray(e['options']) ? { options: e['options'] as string[] } : {}),
        });
        const s = WORKER_STATE[ws];
        if (s) set(node, s, seq, textIn(e['text'], lang));
        break;
      }
      case 'speech':
        speech.push({
          seq,
          ...(typeof e['node'] === 'string' ? { node: e['node'] as string } : {}),
          // A model text in the planner's language where the server gives it (`texts`), else as said.
          text: textIn(e['texts'] ?? e['text'], lang),
          ...(messageOf(e['message']) ? { message: messageOf(e['message'])! } : {}),
        });
        break;
      case 'kb_change':
        kbChanges.push({ seq, change: (e['change'] as Record<string, unknown>) ?? {} });
        break;
      default:
        break;
    }
  });
  return { state, reason, why, paused, plan, keys, steps, speech, kbChanges, workerSteps, blocked };
}

const RANK: Readonly<Record<NodeRunState, number>> = {
  failed: 6,
  blocked: 5,
  waiting: 4,
  running: 3,
  cancelled: 2,
  skipped: 1,
  done: 0,
};
const FINISHED: readonly string[] = ['finished', 'skipped', 'cancelled'];

/**
 * The state of each node of the open task: its own keys and everything inside it. The most
 * pressing state wins (failed, blocked, waiting, running, …, done); a node whose plan steps are
 * not all finished yet is still running once it has started (a subtask call between two of its
 * actions, a paused run); the detail is that of the latest event inside.
 */
export function nodeStates(
  snap: RunSnapshot,
  nodeIds: Iterable<string>,
): Map<string, { state: NodeRunState; detail?: string; why?: RunMessageWire; inner?: string }> {
  const ids = new Set(nodeIds);
  const out = new Map<
    string,
    { state: NodeRunState; detail?: string; why?: RunMessageWire; inner?: string; seq: number; rank: number }
  >();
  for (const [key, k] of snap.keys) {
    const id = topNodeOf(key);
    if (!ids.has(id)) continue;
    const prev = out.get(id);
    const rank = RANK[k.state];
    const inner = key !== id && !key.startsWith(`${id}#`) ? key : undefined;
    if (!prev || rank > prev.rank || (rank === prev.rank && k.seq > prev.seq)) {
      out.set(id, {
        state: k.state,
        seq: k.seq,
        rank,
        ...(k.detail
          ? { detail: k.detail, ...(k.why ? { why: k.why } : {}) }
          : prev?.detail
            ? { detail: prev.detail, ...(prev.why ? { why: prev.why } : {}) }
            : {}),
        ...(inner ? { inner } : prev?.inner ? { inner: prev.inner } : {}),
      });
    }
  }
  if (snap.plan && snap.state !== 'done' && snap.state !== 'cancelled') {
    for (const step of snap.plan.steps) {
      const id = topNodeOf(step.key);
      const v = out.get(id);
      if (v && v.rank < RANK.running && !FINISHED.includes(snap.steps.get(step.key) ?? ''))
        out.set(id, { ...v, state: 'running', rank: RANK.running });
    }
  }
  return new Map(
    [...out].map(([id, v]) => [
      id,
      {
        state: v.state,
        ...(v.detail ? { detail: v.detail } : {}),
        ...(v.why ? { why: v.why } : {}),
        ...(v.inner ? { inner: v.inner } : {}),
      },
    ]),
  );
}

/** Seconds from the first event to each event (`at` as ISO time); 0 where the server sends none. */
export function eventTimes(events: readonly RunEvent[]): number[] {
  const t0 = events.length && events[0]!.at ? Date.parse(events[0]!.at) : NaN;
  return events.map((e) => (e.at && Number.isFinite(t0) ? Math.max(0, (Date.parse(e.at) - t0) / 1000) : 0));
}

/**
 * How far the run has got on the plan's own timeline (seconds, for the schedule's "now" line): a
 * finished step counts to its planned end, a running one from its planned start by the time it
 * has run so far (never past its planned end), so a robot faster or slower than planned moves the
 * line through its bar rather than off the chart. `now` is the moment shown (ms since epoch):
 * the last applied event's time in a replay, the clock while live.
 */
export function planProgress(events: readonly RunEvent[], plan: PlanWire | null, now: number): number | undefined {
  if (!plan) return undefined;
  const sent = new Map<string, number>();
  const done = new Set<string>();
  for (const e of events) {
    const step = typeof e['step'] === 'string' ? (e['step'] as string) : undefined;
    if (!step) continue;
    if (e.type === 'action_sent' && e.at) sent.set(step, Date.parse(e.at));
    else if (e.type === 'action_state' && FINISHED.concat('failed').includes(String(e['status']))) done.add(step);
  }
  let at: number | undefined;
  for (const s of plan.steps) {
    let p: number | undefined;
    if (done.has(s.key)) p = s.endS;
    else if (sent.has(s.key)) p = Math.min(s.endS, s.startS + Math.max(0, (now - sent.get(s.key)!) / 1000));
    if (p !== undefined) at = Math.max(at ?? 0, p);
  }
  return at;
}

/** Merges a page of events into what is known, by `seq`, dropping repeats; the result is in order. */
export function mergeEvents(known: readonly RunEvent[], more: readonly RunEvent[]): RunEvent[] {
  const bySeq = new Map<number, RunEvent>();
  const unnumbered: RunEvent[] = [];
  for (const e of [...known, ...more]) {
    if (typeof e.seq === 'number') bySeq.set(e.seq, e);
    else if (!unnumbered.includes(e)) unnumbered.push(e);
  }
  return [...[...bySeq.values()].sort((a, b) => a.seq! - b.seq!), ...unnumbered];
}

/**
 * A run's stored history from `after` on, page by page (`GET /api/tasks/:id/events?after=SEQ`), and
 * the cursor to go on from next time. The cursor moves with the history only: a live event that
 * arrived first must not move it, or the history before that event would never be asked for (a run
 * opened while it starts showed its timeline from its first failure on).
 */
export async function historyFrom(
  page: (after: number) => Promise<{ readonly events: readonly RunEvent[] }>,
  after: number,
  onPage: (events: readonly RunEvent[]) => void,
  maxPages = 100,
): Promise<number> {
  let cursor = after;
  for (let n = 0; n < maxPages; n++) {
    const r = await page(cursor);
    onPage(r.events);
    const next = r.events.reduce((m, e) => (typeof e.seq === 'number' && e.seq > m ? e.seq : m), cursor);
    // A page that brought nothing new is the end (the route answers everything after `cursor`).
    if (!r.events.length || next <= cursor) break;
    cursor = next;
  }
  return cursor;
}
