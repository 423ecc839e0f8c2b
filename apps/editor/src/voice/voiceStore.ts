import { create } from 'zustand';
import { ApiError } from '../api/client.ts';
import {
  dialogueApi,
  socketUrl,
  type DialoguePhase,
  type NluParse,
  type RunView,
  type SpeechPush,
  type SpeechReply,
  type TurnResult,
} from '../api/dialogue.ts';
import type { ServerEvent } from '../api/events.ts';
import { useLang } from '../i18n/useT.ts';
import { answerKind, type AnswerKind } from './answers.ts';
import { FAILED_REPLY_KEYS } from './successRate.ts';
import { hush, speak } from './synthesis.ts';

/**
 * The worker's conversation (thesis §5.2, Fig. 93): one dialogue session per browser, its
 * transcript, what the dialogue waits for, the tasks it started with their progress, the worker's
 * own steps, and the outcome of every request for the success-rate chart. Everything the system
 * says is spoken (unless muted) and written. The session talks over the dialogue WebSocket and
 * falls back to HTTP when the socket is down, so a typed sentence always gets through.
 */

export interface TranscriptItem {
  readonly id: number;
  readonly from: 'worker' | 'system';
  readonly text: string;
  readonly lang: 'en' | 'de';
  readonly key?: string;
  /** The NLU's analysis of a worker line ("intent, entities and confidence on demand"). */
  readonly parse?: NluParse;
  readonly at: number;
}

export interface RunCard {
  readonly id: string;
  readonly task: string;
  /** The request in the worker's own words (the sentence that opened it). */
  readonly title: string;
  readonly args: Readonly<Record<string, unknown>>;
  readonly startedAt: number;
  readonly view?: RunView;
  /** When each step was first seen running (for the time left). */
  readonly sentAt: Readonly<Record<string, number>>;
  readonly feedback: 'none' | 'right' | 'wrong';
}

export interface WorkerStepCard {
  readonly run: string;
  readonly step: string;
  readonly text: string | Readonly<Record<string, string>>;
  readonly expects: 'done' | 'answer';
  readonly options?: readonly string[];
  readonly state: string;
  readonly error?: string;
}

export interface RequestEntry {
  readonly at: number;
  readonly success: boolean;
  readonly run?: string;
}

/** `finishing`: released, the recogniser's last words are on their way. */
export type MicState = 'off' | 'listening' | 'finishing';

interface VoiceState {
  readonly session: string;
  readonly connected: boolean;
  readonly items: readonly TranscriptItem[];
  readonly phase: DialoguePhase;
  readonly answer: AnswerKind;
  /** Turns sent and not answered yet. */
  readonly inFlight: number;
  readonly mic: MicState;
  /** Live transcript while the button is held. */
  readonly partial: string;
  readonly runs: readonly RunCard[];
  readonly steps: readonly WorkerStepCard[];
  readonly requests: readonly RequestEntry[];
  readonly muted: boolean;
  /** A notice for the worker (recognition failed, the dialogue refused a message …). */
  readonly notice: string | null;
  connect(): void;
  say(text: string): void;
  setMic(mic: MicState, partial?: string): void;
  setNotice(notice: string | null): void;
  toggleMute(): void;
  feedback(run: string, correct: boolean): Promise<void>;
  stepDone(run: string, step: string, answer?: string): Promise<void>;
  onServerEvent(e: ServerEvent): void;
}

const SESSION_KEY = 'skillflow.voice.session';
const MUTE_KEY = 'skillflow.voice.muted';
const requestsKey = (session: string) => `skillflow.voice.requests.${session}`;
const MAX_ITEMS = 500;
const MAX_RUNS = 20;

function newSessionId(): string {
  // getRandomValues works on plain-HTTP origins too (a tablet on the factory LAN), randomUUID does not.
  const bytes = new Uint8Array(12);
  crypto.getRandomValues(bytes);
  return `voice-${[...bytes].map((b) => b.toString(16).padStart(2, '0')).join('')}`;
}

function storedSession(): { id: string; resumed: boolean } {
  const stored = globalThis.localStorage?.getItem(SESSION_KEY);
  if (stored && /^[\w-]{1,100}$/.test(stored)) return { id: stored, resumed: true };
  const id = newSessionId();
  globalThis.localStorage?.setItem(SESSION_KEY, id);
  return { id, resumed: false };
}

function loadRequests(session: string): RequestEntry[] {
  try {
    const raw = JSON.parse(globalThis.localStorage?.getItem(requestsKey(session)) ?? '[]') as unknown;
    return Array.isArray(raw)
      ? (
          raw.filter(
            (r) => r && typeof r === 'object' && typeof (r as RequestEntry).success === 'boolean',
          ) as RequestEntry[]
        ).slice(-1000)
      : [];
  } catch {
    return [];
  }
}

const { id: SESSION, resumed: RESUMED } = storedSession();

let socket: WebSocket | null = null;
let retry: ReturnType<typeof setTimeout> | undefined;
let backoff = 500;
let nextId = 1;
/** Worker lines waiting for their turn's answer (to attach the parse), oldest first. */
const awaitingParse: number[] = [];
/** Texts not yet answered, sent again over HTTP if the socket drops before its answer. */
const unanswered: { text: string; lang: string }[] = [];
/** The sentence that opened the request the dialogue works on (a question's answers do not replace it). */
let opening: string | null = null;
const refreshTimers = new Map<string, ReturnType<typeof setTimeout>>();
/** Runs of other voice sessions: their worker steps are not this tab's. */
const foreignRuns = new Set<string>();

export const useVoice = create<VoiceState>((set, get) => {
  const add = (items: readonly Omit<TranscriptItem, 'id' | 'at'>[]) => {
    if (!items.length) return [] as TranscriptItem[];
    const made = items.map((i) => ({ ...i, id: nextId++, at: Date.now() }));
    set((s) => ({ items: [...s.items, ...made].slice(-MAX_ITEMS) }));
    return made;
  };

  const speakAll = (replies: readonly SpeechReply[]) => {
    if (get().muted) return;
    for (const r of replies) speak(r.text, r.lang);
  };

  const record = (entries: RequestEntry[]) => {
    if (!entries.length) return;
    const requests = [...get().requests, ...entries].slice(-1000);
    set({ requests });
    globalThis.localStorage?.setItem(requestsKey(SESSION), JSON.stringify(requests));
  };

  const refreshRun = (id: string) => {
    if (refreshTimers.has(id)) return;
    refreshTimers.set(
      id,
      setTimeout(() => {
        refreshTimers.delete(id);
        dialogueApi
          .run(id)
          .then((view) => {
            const now = Date.now();
            set((s) => ({
              runs: s.runs.map((r) => {
                if (r.id !== id) return r;
                const sentAt = { ...r.sentAt };
                for (const step of view.steps)
                  if (step.status === 'sent' && sentAt[step.key] === undefined) sentAt[step.key] = now;
                return { ...r, view, sentAt };
              }),
            }));
          })
          .catch(() => undefined);
      }, 60),
    );
  };

  const onTurn = (result: TurnResult) => {
    unanswered.shift();
    const workerLine = awaitingParse.shift();
    if (workerLine !== undefined && result.parse)
      set((s) => ({ items: s.items.map((i) => (i.id === workerLine ? { ...i, parse: result.parse } : i)) }));
    add(result.replies.map((r) => ({ from: 'system' as const, text: r.text, lang: r.lang, key: r.key })));
    speakAll(result.replies);
    const now = Date.now();
    const started = result.started.filter((x): x is typeof x & { run: string } => typeof x.run === 'string');
    if (started.length) {
      const title = opening ?? result.parse?.text ?? '';
      set((s) => ({
        runs: [
          ...s.runs,
          ...started.map((x) => ({
            id: x.run,
            task: x.task,
            title,
            args: x.args,
            startedAt: now,
            sentAt: {},
            feedback: 'none' as const,
          })),
        ].slice(-MAX_RUNS),
      }));
      for (const x of started) refreshRun(x.run);
    }
    // A request ends when it starts a task, or when the system gives it up (see successRate.ts).
    if (result.started.length)
      record(result.started.map((x) => ({ at: now, success: true, ...(x.run ? { run: x.run } : {}) })));
    else if (result.replies.some((r) => FAILED_REPLY_KEYS.has(r.key))) record([{ at: now, success: false }]);
    if (result.phase === 'idle') opening = null;
    set((s) => ({
      phase: result.phase,
      answer: answerKind(result.phase, result.replies),
      inFlight: Math.max(0, s.inFlight - 1),
    }));
  };

  const onPush = (push: SpeechPush) => {
    add(push.replies.map((r) => ({ from: 'system' as const, text: r.text, lang: r.lang, key: r.key })));
    speakAll(push.replies);
    set({
      phase: push.phase,
      answer:
        push.phase === get().phase && push.replies.length === 0 ? get().answer : answerKind(push.phase, push.replies),
    });
  };

  const sendHttp = (text: string, lang: string) => {
    dialogueApi
      .utterance(SESSION, text, lang)
      .then(onTurn)
      .catch((e: unknown) => {
        unanswered.shift();
        awaitingParse.shift();
        set((s) => ({ inFlight: Math.max(0, s.inFlight - 1), notice: e instanceof ApiError ? e.message : String(e) }));
      });
  };

  const connect = () => {
    const lang = useLang.getState().lang;
    const ws = new WebSocket(socketUrl(`/api/dialogue/ws?session=${encodeURIComponent(SESSION)}&lang=${lang}`));
    socket = ws;
    ws.onopen = () => {
      backoff = 500;
      set({ connected: true });
    };
    ws.onmessage = (m) => {
      let msg: Record<string, unknown>;
      try {
        msg = JSON.parse(String(m.data)) as Record<string, unknown>;
      } catch {
        return;
      }
      if (msg['type'] === 'speech') onPush(msg as unknown as SpeechPush);
      else if (Array.isArray(msg['replies'])) onTurn(msg as unknown as TurnResult);
      else if (typeof msg['code'] === 'string') {
        // A refused message is still an answered one.
        unanswered.shift();
        awaitingParse.shift();
        set((s) => ({ inFlight: Math.max(0, s.inFlight - 1), notice: String(msg['message'] ?? msg['code']) }));
      }
    };
    ws.onclose = () => {
      if (socket === ws) socket = null;
      set({ connected: false });
      // What the socket took but did not answer goes again over HTTP.
      const lost = unanswered.splice(0);
      for (const u of lost) {
        unanswered.push(u);
        sendHttp(u.text, u.lang);
      }
      retry = setTimeout(() => {
        retry = undefined;
        connect();
      }, backoff);
      backoff = Math.min(backoff * 2, 10_000);
    };
  };

  return {
    session: SESSION,
    connected: false,
    items: [],
    phase: 'idle',
    answer: { kind: 'none' },
    inFlight: 0,
    mic: 'off',
    partial: '',
    runs: [],
    steps: [],
    requests: loadRequests(SESSION),
    muted: globalThis.localStorage?.getItem(MUTE_KEY) === 'true',
    notice: null,

    connect() {
      if (socket || retry !== undefined) return;
      connect();
      if (RESUMED) {
        // A reload continues the conversation: what was said so far, from the server's transcript.
        dialogueApi
          .transcript(SESSION)
          .then((t) => {
            if (get().items.length) return;
            add(t.entries.map((e) => ({ from: e.from, text: e.text, lang: e.lang, ...(e.key ? { key: e.key } : {}) })));
            set({ phase: t.phase, answer: answerKind(t.phase, []) });
          })
          .catch(() => undefined);
      }
    },

    say(raw) {
      const text = raw.trim();
      if (!text) return;
      const lang = useLang.getState().lang;
      if (get().phase === 'idle' && get().inFlight === 0) opening = text;
      hush();
      const [line] = add([{ from: 'worker', text, lang }]);
      awaitingParse.push(line!.id);
      unanswered.push({ text, lang });
      set((s) => ({ inFlight: s.inFlight + 1, notice: null, answer: { kind: 'none' } }));
      if (socket && socket.readyState === WebSocket.OPEN) socket.send(JSON.stringify({ text, lang }));
      else sendHttp(text, lang);
    },

    setMic(mic, partial = '') {
      if (mic === 'listening') hush();
      set({ mic, partial });
    },

    setNotice(notice) {
      set({ notice });
    },

    toggleMute() {
      const muted = !get().muted;
      if (muted) hush();
      globalThis.localStorage?.setItem(MUTE_KEY, String(muted));
      set({ muted });
    },

    async feedback(run, correct) {
      set((s) => ({ runs: s.runs.map((r) => (r.id === run ? { ...r, feedback: correct ? 'right' : 'wrong' } : r)) }));
      if (!correct) {
        const requests = get().requests.map((r) => (r.run === run ? { ...r, success: false } : r));
        set({ requests });
        globalThis.localStorage?.setItem(requestsKey(SESSION), JSON.stringify(requests));
      }
      try {
        const r = await dialogueApi.feedback(SESSION, correct);
        add(r.replies.map((x) => ({ from: 'system' as const, text: x.text, lang: x.lang, key: x.key })));
        speakAll(r.replies);
        set({ phase: r.phase, answer: answerKind(r.phase, r.replies) });
      } catch (e) {
        set({ notice: e instanceof ApiError ? e.message : String(e) });
      }
    },

    async stepDone(run, step, answer) {
      try {
        await dialogueApi.stepDone(run, step, answer);
        set((s) => ({ steps: s.steps.map((x) => (x.run === run && x.step === step ? { ...x, state: 'done' } : x)) }));
      } catch (e) {
        const message = e instanceof ApiError ? e.message : String(e);
        set((s) => ({ steps: s.steps.map((x) => (x.run === run && x.step === step ? { ...x, error: message } : x)) }));
      }
    },

    onServerEvent(e) {
      const run = typeof e['task'] === 'string' ? (e['task'] as string) : undefined;
      if (!run) return;
      const mine = get().runs.some((r) => r.id === run);
      if (e.type === 'worker_step' && typeof e['step'] === 'string') {
        const card: WorkerStepCard = {
          run,
          step: e['step'] as string,
          text: (e['text'] as WorkerStepCard['text']) ?? '',
          expects: e['expects'] === 'answer' ? 'answer' : 'done',
          ...(Array.isArray(e['options'])
            ? { options: (e['options'] as unknown[]).filter((o): o is string => typeof o === 'string') }
            : {}),
          state: String(e['state'] ?? 'waiting'),
        };
        const upsert = () =>
          set((s) => ({
            steps: [...s.steps.filter((x) => !(x.run === card.run && x.step === card.step)), card].slice(-50),
          }));
        if (mine) upsert();
        else if (!foreignRuns.has(run)) {
          // A run this tab did not start: its worker steps are for the workplace, unless another voice session started it.
          dialogueApi
            .run(run)
            .then((view) => {
              const by = view.startedBy as { kind?: string; session?: string } | null;
              if (by?.kind === 'voice' && by.session !== SESSION) foreignRuns.add(run);
              else upsert();
            })
            .catch(() => undefined);
        }
      }
      if (mine) refreshRun(run);
    },
  };
});

/** What the status lights show (Fig. 92/93): the microphone, the system working, a question open. */
export function lightsOf(s: Pick<VoiceState, 'mic' | 'inFlight' | 'phase' | 'steps'>): {
  listening: boolean;
  processing: boolean;
  waiting: boolean;
} {
  return {
    listening: s.mic === 'listening',
    processing: s.inFlight > 0 || s.mic === 'finishing',
    waiting: s.inFlight === 0 && (s.phase !== 'idle' || s.steps.some((x) => x.state === 'waiting')),
  };
}
