import {
  EngineError,
  type Recognition,
  type RecognitionOptions,
  type RecognitionResult,
  type SpeechEngine,
} from './engine.ts';
import { wavOf } from './wav.ts';

/**
 * whisper.cpp's HTTP server (`examples/server`, `whisper-server -m MODEL --host 127.0.0.1 --port
 * 8080`) as the recogniser, following its documented API: `POST /inference`, multipart/form-data
 * with `file` (a WAV), `response_format=json`, `temperature`, `language`; the answer is
 * `{"text": "…"}`, or `{"error": "…"}` (with status 200) when it cannot read the audio.
 * whisper is a batch engine: the press's audio is sent once the button is released.
 */
export interface WhisperCppOptions {
  /** Base URL of the server, e.g. `http://127.0.0.1:8080`. */
  readonly url: string;
  /** How long one transcription may take. */
  readonly timeoutMs?: number;
}

/** whisper's language code of a BCP 47 tag (`de-DE` → `de`). */
export function whisperLanguage(tag: string): string {
  return tag.split(/[-_]/)[0]!.toLowerCase();
}

export function whisperCppEngine(options: WhisperCppOptions): SpeechEngine {
  const base = options.url.replace(/\/+$/, '');
  const timeoutMs = options.timeoutMs ?? 30_000;
  return {
    name: 'whisper.cpp',
    open(o: RecognitionOptions): Recognition {
      const chunks: Buffer[] = [];
      const abort = new AbortController();
      return {
        write(pcm) {
          chunks.push(pcm);
        },
        abort() {
          abort.abort();
        },
        async end(): Promise<RecognitionResult> {
          const pcm = Buffer.concat(chunks);
          if (pcm.length === 0) return { text: '' };
          const form = new FormData();
          form.append(
            'file',
            new Blob([new Uint8Array(wavOf(pcm, o.sampleRate))], { type: 'audio/wav' }),
            'speech.wav',
          );
          form.append('response_format', 'json');
          form.append('temperature', '0.0');
          form.append('language', whisperLanguage(o.lang));
          const timer = setTimeout(() => abort.abort(), timeoutMs);
          let res: Response;
          try {
            res = await fetch(`${base}/inference`, { method: 'POST', body: form, signal: abort.signal });
          } catch (e) {
            throw new EngineError(
              abort.signal.aborted ? 'engine_timeout' : 'engine_unreachable',
              abort.signal.aborted
                ? `whisper.cpp did not answer within ${timeoutMs / 1000} s`
                : `whisper.cpp at ${base} cannot be reached: ${(e as Error).message}`,
            );
          } finally {
            clearTimeout(timer);
          }
          let body: unknown;
          try {
            body = await res.json();
          } catch {
            throw new EngineError('engine_bad_answer', `whisper.cpp answered ${res.status} without JSON`);
          }
          const b = body as { text?: unknown; error?: unknown };
          if (typeof b.error === 'string') throw new EngineError('engine_error', `whisper.cpp: ${b.error}`);
          if (!res.ok) throw new EngineError('engine_error', `whisper.cpp answered ${res.status}`);
          if (typeof b.text !== 'string')
            throw new EngineError('engine_bad_answer', 'whisper.cpp answered without a text');
          // whisper marks silence and noise with bracketed tags ("[BLANK_AUDIO]", "(wind)"): not words.
          const text = b.text
            .replace(/\[[^\]]*\]|\([^)]*\)/g, ' ')
            .replace(/\s+/g, ' ')
            .trim();
          return { text };
        },
      };
    },
  };
}
