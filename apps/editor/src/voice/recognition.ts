/**
 * Speech recognition for push-to-talk (thesis §5.2.2): the microphone is open only while the
 * worker holds the button. Two adapters behind one interface: the browser's Web Speech API where
 * it is offered, and the server's recogniser (`/api/speech/ws`: 16 kHz mono PCM streamed from an
 * AudioWorklet, the configured engine transcribes). Neither is required: the text field always works.
 */
import { socketUrl } from '../api/dialogue.ts';
// Emitted as a file of its own: the CSP allows worklet modules from this origin, not data: URLs.
import pcm16Worklet from './pcm16.worklet.js?url&no-inline';

export interface RecognitionHandlers {
  /** What was heard so far (live transcript). */
  partial(text: string): void;
  /** What was said, once the button is released; empty when nothing was heard. */
  final(text: string, confidence?: number): void;
  /** `not-allowed` (microphone blocked), `network`, `no-speech`, an engine's code … */
  error(code: string, message?: string): void;
}

export interface Recognizer {
  readonly kind: 'browser' | 'server';
  /** Opens the microphone; `lang` is a BCP 47 tag (en-US, de-DE). */
  start(lang: string, handlers: RecognitionHandlers): void;
  /** Closes the microphone; the final result follows. */
  stop(): void;
}

// ── Web Speech API ─────────────────────────────────────────────────────────────────────────────

interface SpeechAlternative {
  readonly transcript: string;
  readonly confidence: number;
}
interface SpeechResult {
  readonly isFinal: boolean;
  readonly length: number;
  readonly [i: number]: SpeechAlternative;
}
interface SpeechResultEvent {
  readonly resultIndex: number;
  readonly results: { readonly length: number; readonly [i: number]: SpeechResult };
}
interface WebSpeechRecognition {
  lang: string;
  continuous: boolean;
  interimResults: boolean;
  maxAlternatives: number;
  onresult: ((e: SpeechResultEvent) => void) | null;
  onerror: ((e: { readonly error: string; readonly message?: string }) => void) | null;
  onend: (() => void) | null;
  start(): void;
  stop(): void;
  abort(): void;
}
type RecognitionCtor = new () => WebSpeechRecognition;

function webSpeechCtor(): RecognitionCtor | undefined {
  const w = globalThis as unknown as { SpeechRecognition?: RecognitionCtor; webkitSpeechRecognition?: RecognitionCtor };
  return w.SpeechRecognition ?? w.webkitSpeechRecognition;
}

export function browserRecognitionAvailable(): boolean {
  return webSpeechCtor() !== undefined;
}

export function browserRecognizer(): Recognizer {
  let current: WebSpeechRecognition | null = null;
  return {
    kind: 'browser',
    start(lang, h) {
      const Ctor = webSpeechCtor();
      if (!Ctor) return h.error('unsupported');
      current?.abort();
      const rec = new Ctor();
      current = rec;
      rec.lang = lang;
      rec.continuous = true;
      rec.interimResults = true;
      rec.maxAlternatives = 1;
      let finals = '';
      let interim = '';
      let confidence: number | undefined;
      let failed = false;
      rec.onresult = (e) => {
        finals = '';
        interim = '';
        for (let i = 0; i < e.results.length; i++) {
          const r = e.results[i]!;
          const best = r[0];
          if (!best) continue;
          if (r.isFinal) {
            finals += (finals ? ' ' : '') + best.transcript.trim();
            confidence = best.confidence;
          } else interim += (interim ? ' ' : '') + best.transcript.trim();
        }
        h.partial([finals, interim].filter(Boolean).join(' '));
      };
      rec.onerror = (e) => {
        // "no-speech" and "aborted" end an attempt without words; the others are real failures.
        if (e.error === 'no-speech' || e.error === 'aborted') return;
        failed = true;
        h.error(e.error, e.message);
      };
      rec.onend = () => {
        if (current === rec) current = null;
        if (failed) return;
        // Some engines keep the last words interim until the end: they count as said.
        h.final((finals || interim).trim(), finals ? confidence : undefined);
      };
      try {
        rec.start();
      } catch (e) {
        h.error('start_failed', (e as Error).message);
      }
    },
    stop() {
      current?.stop();
    },
  };
}

// ── The server's recogniser ───────────────────────────────────────────────────────────────────

/** The sample rate the server expects (the engines' native rate). */
export const SERVER_SAMPLE_RATE = 16_000;

export function serverRecognizer(): Recognizer {
  let stopRequested = false;
  let release: (() => void) | null = null;
  return {
    kind: 'server',
    start(lang, h) {
      stopRequested = false;
      const socket = new WebSocket(
        socketUrl(`/api/speech/ws?lang=${encodeURIComponent(lang)}&rate=${SERVER_SAMPLE_RATE}`),
      );
      socket.binaryType = 'arraybuffer';
      const queued: ArrayBuffer[] = [];
      let media: MediaStream | null = null;
      let audio: AudioContext | null = null;
      let node: AudioWorkletNode | null = null;
      let settled = false;
      const settle = (fn: () => void) => {
        if (settled) return;
        settled = true;
        fn();
        socket.close();
      };
      socket.onopen = () => {
        for (const chunk of queued.splice(0)) socket.send(chunk);
        if (stopRequested) socket.send(JSON.stringify({ type: 'released' }));
      };
      socket.onmessage = (m) => {
        let msg: { type?: string; text?: string; code?: string; message?: string; confidence?: number };
        try {
          msg = JSON.parse(String(m.data)) as typeof msg;
        } catch {
          return;
        }
        if (msg.type === 'partial' && typeof msg.text === 'string') h.partial(msg.text);
        else if (msg.type === 'final') settle(() => h.final((msg.text ?? '').trim(), msg.confidence));
        else if (msg.type === 'error') settle(() => h.error(msg.code ?? 'engine_error', msg.message));
      };
      socket.onerror = () => settle(() => h.error('network'));
      socket.onclose = () => settle(() => h.error('network'));
      let finished = false;
      const finish = () => {
        if (finished || !node) return;
        finished = true;
        media?.getTracks().forEach((t) => {
          t.stop();
        });
        node?.port.postMessage('flush');
        // The worklet posts what it still holds, then the end follows it.
        setTimeout(() => {
          void audio?.close();
          if (socket.readyState === WebSocket.OPEN) socket.send(JSON.stringify({ type: 'released' }));
        }, 0);
      };
      release = finish;
      void (async () => {
        try {
          media = await navigator.mediaDevices.getUserMedia({
            audio: { channelCount: 1, echoCancellation: true, noiseSuppression: true },
          });
          audio = new AudioContext();
          await audio.audioWorklet.addModule(pcm16Worklet);
          const source = audio.createMediaStreamSource(media);
          node = new AudioWorkletNode(audio, 'pcm16', { processorOptions: { targetRate: SERVER_SAMPLE_RATE } });
          node.port.onmessage = (e: MessageEvent<ArrayBuffer>) => {
            if (socket.readyState === WebSocket.OPEN) socket.send(e.data);
            else if (socket.readyState === WebSocket.CONNECTING) queued.push(e.data);
          };
          source.connect(node);
          if (stopRequested) finish();
        } catch (e) {
          const name = (e as { name?: string }).name;
          finished = true;
          settle(() =>
            h.error(
              name === 'NotAllowedError' || name === 'SecurityError' ? 'not-allowed' : 'audio-capture',
              (e as Error).message,
            ),
          );
          media?.getTracks().forEach((t) => {
            t.stop();
          });
        }
      })();
    },
    stop() {
      stopRequested = true;
      release?.();
      release = null;
    },
  };
}
