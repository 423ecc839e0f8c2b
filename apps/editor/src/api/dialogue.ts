/**
 * The dialogue, task-run and speech routes the voice tab uses, typed as the server sends them
 * (`apps/server/src/http/dialogueRoutes.ts`, the runs contract `/work/wt/CONTRACT-runs.md`).
 */
import { ApiError } from './client.ts';

export interface SpeechReply {
  readonly text: string;
  readonly lang: 'en' | 'de';
  /** Catalogue key the text was made from (`ask_object`, `confirm_intent`, `say`, …). */
  readonly key: string;
  /** The answers the question offers, when the server names them (display names). */
  readonly options?: readonly string[];
}

export interface NluParse {
  readonly text: string;
  readonly lang: string;
  readonly intent: { readonly name: string; readonly confidence: number } | null;
  readonly ranking: readonly { readonly name: string; readonly confidence: number }[];
  readonly entities: readonly {
    readonly entity: string;
    readonly value: string;
    readonly text: string;
    readonly start: number;
    readonly end: number;
    readonly confidence: number;
  }[];
}

export type DialoguePhase = 'idle' | 'confirming_intent' | 'asking_parameter' | 'confirming_stop' | (string & {});

export interface StartedRun {
  readonly run: string | null;
  readonly task: string;
  readonly args: Readonly<Record<string, unknown>>;
}

/** One turn's answer (HTTP and WebSocket alike). */
export interface TurnResult {
  readonly type?: 'turn';
  readonly replies: readonly SpeechReply[];
  readonly phase: DialoguePhase;
  readonly started: readonly StartedRun[];
  readonly parse: NluParse;
  readonly seq?: number;
}

/** What the system says between the worker's turns (status speech, the worker's own steps). */
export interface SpeechPush {
  readonly type: 'speech';
  readonly replies: readonly SpeechReply[];
  readonly phase: DialoguePhase;
}

export interface TranscriptLine {
  readonly seq: number;
  readonly at: string;
  readonly from: 'worker' | 'system';
  readonly text: string;
  readonly lang: 'en' | 'de';
  readonly key?: string;
  readonly run?: string;
}

export interface UtteranceRecord {
  readonly request: number;
  readonly text: string;
  readonly lang: string;
  readonly outcome: string;
  readonly task: string | null;
  readonly feedback: boolean | null;
  /** When the server records them (newer servers). */
  readonly session?: string;
  readonly at?: string;
}

export interface RunStep {
  readonly key: string;
  readonly robot: string;
  readonly skill: string;
  readonly location: string;
  readonly inputs: Readonly<Record<string, unknown>>;
  readonly status: string;
}

export interface RunView {
  readonly id: string;
  readonly task: string;
  readonly args: Readonly<Record<string, unknown>>;
  readonly state: 'planning' | 'queued' | 'running' | 'blocked' | 'done' | 'failed' | 'cancelled' | (string & {});
  readonly reason: string | null;
  readonly startedBy: unknown;
  readonly plan: {
    readonly estimatedDurationS: number;
    readonly steps: readonly { readonly key: string; readonly startS: number; readonly endS: number }[];
  } | null;
  readonly steps: readonly RunStep[];
}

/** The server-side recogniser, when one is configured (`GET /api/speech`). */
export interface SpeechEngineInfo {
  readonly engine: string | null;
}

async function call<T>(method: string, path: string, body?: unknown): Promise<T> {
  let response: Response;
  try {
    response = await fetch(path, {
      method,
      credentials: 'same-origin',
      headers: { accept: 'application/json', ...(body !== undefined ? { 'content-type': 'application/json' } : {}) },
      ...(body !== undefined ? { body: JSON.stringify(body) } : {}),
    });
  } catch (e) {
    throw new ApiError(0, 'network_error', `the server cannot be reached (${(e as Error).message})`, {});
  }
  const text = await response.text();
  let parsed: unknown;
  try {
    parsed = text ? JSON.parse(text) : undefined;
  } catch {
    parsed = undefined;
  }
  if (!response.ok) {
    const b = (parsed && typeof parsed === 'object' ? parsed : {}) as Record<string, unknown>;
    throw new ApiError(
      response.status,
      typeof b['code'] === 'string' ? b['code'] : `http_${response.status}`,
      typeof b['message'] === 'string' ? b['message'] : `${method} ${path} answered ${response.status}`,
      b,
    );
  }
  return parsed as T;
}

const enc = encodeURIComponent;

export const dialogueApi = {
  utterance: (session: string, text: string, lang: string) =>
    call<TurnResult>('POST', `/api/dialogue/${enc(session)}/utterance`, { text, lang }),
  feedback: (session: string, correct: boolean) =>
    call<{ replies: SpeechReply[]; phase: DialoguePhase }>('POST', `/api/dialogue/${enc(session)}/feedback`, {
      correct,
    }),
  transcript: (session: string, after = 0) =>
    call<{ entries: TranscriptLine[]; last: number; phase: DialoguePhase }>(
      'GET',
      `/api/dialogue/${enc(session)}/transcript?after=${after}`,
    ),
  utterances: () => call<UtteranceRecord[]>('GET', '/api/dialogue/utterances'),
  run: (id: string) => call<RunView>('GET', `/api/tasks/${enc(id)}`),
  stepDone: (run: string, step: string, answer?: string) =>
    call<unknown>('POST', `/api/tasks/${enc(run)}/steps/${enc(step)}/done`, answer !== undefined ? { answer } : {}),
  speechEngine: () => call<SpeechEngineInfo>('GET', '/api/speech'),
};

/** `ws://host/path` of this page's origin. */
export function socketUrl(path: string): string {
  return `${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}${path}`;
}
