import { randomUUID } from 'node:crypto';
import { WebSocketServer } from 'ws';
import type { DialogueSessions } from './sessions.ts';

/**
 * The dialogue as a WebSocket session (a voice tab): each message `{text, lang}` is one turn of the
 * session named in the URL (`/api/dialogue/ws?session=ID&lang=de`), answered with the HTTP turn's
 * JSON plus `type: 'turn'`; between turns the tab receives what the system says on its own
 * (`type: 'speech'`: status speech, the worker's own steps). A bad message gets `{code, message}`
 * instead of closing the socket; a malformed frame closes that one connection (see `guarded`).
 */
export function dialogueSocket(sessions: DialogueSessions): WebSocketServer {
  const wss = new WebSocketServer({ noServer: true, maxPayload: 16 * 1024 });
  wss.on('error', (e) => process.stderr.write(`dialogue websocket: ${e.message}\n`));
  wss.on('connection', (socket, req) => {
    socket.on('error', () => socket.terminate());
    const url = new URL(req.url ?? '', 'http://x');
    const given = url.searchParams.get('session');
    const session = given && given.length <= 200 ? given : `ws-${randomUUID()}`;
    const lang = url.searchParams.get('lang') ?? undefined;
    const send = (data: object) => {
      if (socket.readyState === socket.OPEN) socket.send(JSON.stringify(data));
    };
    const unlisten = sessions.listen(session, lang, send);
    socket.on('close', unlisten);
    socket.on('message', async (data) => {
      let message: { text?: unknown; lang?: unknown };
      try {
        message = JSON.parse(String(data)) as { text?: unknown; lang?: unknown };
      } catch {
        return send({ code: 'bad_request', message: 'expected JSON {text, lang}' });
      }
      const text = message?.text;
      if (typeof text !== 'string' || text.length === 0 || text.length > 2000) return send({ code: 'bad_request', message: "'text' must be a non-empty string of at most 2000 characters" });
      try {
        send({ type: 'turn', session, ...(await sessions.turn(session, text, typeof message.lang === 'string' ? message.lang : (lang ?? 'en'))) });
      } catch (e) {
        const err = e as { code?: string; message?: string };
        send({ code: err.code ?? 'unexpected_error', message: err.message ?? 'error' });
      }
    });
  });
  return wss;
}
