import type { SpeechEngine } from './engine.ts';
import { whisperCppEngine } from './whisperCpp.ts';

/** The engines a server can be configured with, by the name `SKILLFLOW_SPEECH_ENGINE` takes. */
const ENGINES: Readonly<Record<string, (url: string) => SpeechEngine>> = {
  'whisper.cpp': (url) => whisperCppEngine({ url }),
};

/**
 * The server's recogniser from its environment: `SKILLFLOW_SPEECH_ENGINE=whisper.cpp` and
 * `SKILLFLOW_SPEECH_URL=http://127.0.0.1:8080` (a whisper.cpp server). Neither set: none (the
 * browser's own recognition and typing still work). A wrong value is an error that names it.
 */
export function speechEngineFromEnv(env: Readonly<Record<string, string | undefined>>): {
  engine: SpeechEngine | null;
  error?: string;
} {
  const name = env['SKILLFLOW_SPEECH_ENGINE'];
  const url = env['SKILLFLOW_SPEECH_URL'];
  if (!name && !url) return { engine: null };
  const make = name ? ENGINES[name] : undefined;
  if (!make)
    return {
      engine: null,
      error: `SKILLFLOW_SPEECH_ENGINE must be one of ${Object.keys(ENGINES).join(', ')}, not '${name ?? ''}'`,
    };
  if (!url || !/^https?:\/\/\S+$/.test(url))
    return { engine: null, error: `SKILLFLOW_SPEECH_URL must be the engine's http:// URL, not '${url ?? ''}'` };
  return { engine: make(url) };
}
