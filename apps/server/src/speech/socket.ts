import { WebSocketServer, type WebSocket } from 'ws';
import { EngineError, type Recognition, type SpeechEngine } from './engine.ts';

/** Longest press the server listens to; past it the recognition ends with an error. */
export const MAX_SECONDS = 60;
/** Audio frames from the browser are ~100 ms (3.2 kB at 16 kHz); anything far larger is refused. */
const MAX_FRAME = 64 * 1024;

const LANG = /^[a-z]{2,3}(?:-[A-Za-z]{2,4})?$/;

/**
 * The voice tab's audio socket, `/api/speech/ws?lang=de-DE&rate=16000` (routed through the same
 * Host/Origin policy and roles as every socket): binary frames are 16-bit mono PCM at `rate`, a text
 * frame `{"type":"released"}` (the talk button let go) closes the press. The server answers `{"type":"partial","text"}` while a
 * streaming engine hears, then `{"type":"final","text","confidence"?}` or
 * `{"type":"error","code","message"}`, and closes. One socket is one press; a bad frame closes that
 * socket only.
 */
export function speechSocket(engine: SpeechEngine | null): WebSocketServer {
  const wss = new WebSocketServer({ noServer: true, maxPayload: MAX_FRAME });
  wss.on('error', (e) => process.stderr.write(`speech websocket: ${e.message}\n`));
  wss.on('connection', (socket: WebSocket, req) => {
    socket.on('error', () => socket.terminate());
    const send = (body: object) => {
      if (socket.readyState === socket.OPEN) socket.send(JSON.stringify(body));
    };
    const refuse = (code: string, message: string) => {
      send({ type: 'error', code, message });
      socket.close(1000);
    };
    const url = new URL(req.url ?? '', 'http://x');
    const lang = url.searchParams.get('lang') ?? 'en-US';
    const rate = Number(url.searchParams.get('rate') ?? 16000);
    if (!engine)
      return refuse(
        'no_engine',
        'this server has no speech recogniser (set SKILLFLOW_SPEECH_ENGINE and SKILLFLOW_SPEECH_URL)',
      );
    if (!LANG.test(lang))
      return refuse('bad_request', `'lang' must be a language tag such as en-US or de-DE, not '${lang.slice(0, 20)}'`);
    if (!Number.isInteger(rate) || rate < 8000 || rate > 48000)
      return refuse(
        'bad_request',
        `'rate' must be a sample rate between 8000 and 48000 Hz, not '${String(url.searchParams.get('rate')).slice(0, 20)}'`,
      );
    const limit = MAX_SECONDS * rate * 2;
    let bytes = 0;
    let done = false;
    const recognition: Recognition = engine.open({
      lang,
      sampleRate: rate,
      onPartial: (text) => send({ type: 'partial', text }),
    });
    socket.on('close', () => {
      if (!done) recognition.abort();
      done = true;
    });
    socket.on('message', (data, isBinary) => {
      if (done) return;
      if (isBinary) {
        const chunk = Buffer.isBuffer(data) ? data : Array.isArray(data) ? Buffer.concat(data) : Buffer.from(data);
        bytes += chunk.length;
        if (chunk.length % 2 !== 0)
          return finish(() => refuse('bad_audio', 'audio frames must be 16-bit samples (an even number of bytes)'));
        if (bytes > limit) return finish(() => refuse('too_long', `a press may last at most ${MAX_SECONDS} s`));
        recognition.write(chunk);
        return;
      }
      let message: { type?: unknown };
      try {
        message = JSON.parse(String(data)) as { type?: unknown };
      } catch {
        return finish(() => refuse('bad_request', 'text frames must be JSON {"type":"released"}'));
      }
      if (message?.type !== 'released')
        return finish(() =>
          refuse(
            'bad_request',
            `unknown message type '${String(message?.type).slice(0, 20)}'; expected {"type":"released"}`,
          ),
        );
      done = true;
      recognition
        .end()
        .then((r) => {
          send({ type: 'final', text: r.text, ...(r.confidence !== undefined ? { confidence: r.confidence } : {}) });
          socket.close(1000);
        })
        .catch((e: unknown) =>
          refuse(e instanceof EngineError ? e.code : 'engine_error', e instanceof Error ? e.message : String(e)),
        );
    });
    const finish = (fn: () => void) => {
      done = true;
      recognition.abort();
      fn();
    };
  });
  return wss;
}
