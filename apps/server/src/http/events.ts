import type { IncomingMessage, Server } from 'node:http';
import type { Duplex } from 'node:stream';
import { WebSocketServer, type WebSocket } from 'ws';
import type { ExecutionEvent } from '../execution/run.ts';
import type { LibraryEvent } from '../library/libraryStore.ts';
import type { KbFileEvent } from '../library/kbFiles.ts';
import type { RequestPolicy } from './requestPolicy.ts';
import { upgradeRefusal } from './access.ts';
import { authOf, type Auth, type Principal } from './auth.ts';
import { messageBudget } from './rateLimits.ts';

/** Everything the stream carries: execution events, robot services coming and going, task library changes. */
export type ServerEvent =
  | ExecutionEvent
  | LibraryEvent
  | KbFileEvent
  | {
      readonly type: 'robot_presence';
      readonly robot: string;
      readonly online: boolean;
      readonly location: string | null;
    }
  | { readonly type: 'robot_joined'; readonly robot: string };

/** Bytes queued for one events client before it counts as gone. */
const MAX_BUFFERED_BYTES = 4 * 1024 * 1024;

/** Pushes every execution event as JSON to the WebSocket clients of `/api/events`. */
export class EventHub {
  #wss: WebSocketServer | undefined;
  readonly #clients = new Set<WebSocket>();

  /** The WebSocket server for `/api/events`; upgrades are routed to it by `routeUpgrades`. */
  attach(): WebSocketServer {
    this.#wss = guarded(new WebSocketServer({ noServer: true, maxPayload: 4 * 1024 }));
    this.#wss.on('connection', (socket) => {
      this.#clients.add(socket);
      socket.on('close', () => this.#clients.delete(socket));
      // Clients only listen; anything they send is ignored rather than trusted.
      socket.on('message', () => {});
    });
    return this.#wss;
  }

  publish(event: ServerEvent): void {
    const text = JSON.stringify(event);
    for (const c of this.#clients) {
      if (c.readyState !== c.OPEN) continue;
      // A client that stopped reading is let go rather than buffered for without bound.
      if (c.bufferedAmount > MAX_BUFFERED_BYTES) c.terminate();
      else c.send(text);
    }
  }

  close(): void {
    for (const c of this.#clients) c.terminate();
    this.#wss?.close();
  }
}

/**
 * The dialogue as a WebSocket session (a voice tab): each message `{text, lang}` is one turn of
 * the session named in the URL (`/api/dialogue/ws?session=ID&lang=de`); the answer is the same JSON
 * as the HTTP route's with `type: 'turn'`, and a bad message gets `{code, message}` instead of
 * closing the socket. Between turns the tab receives what the dialogue says on its own (`listen`:
 * `type: 'speech'` — status speech, the worker's own steps).
 */
export function dialogueSocket(
  turn: (who: Principal | null, session: string, message: unknown) => Promise<object>,
  perMinute: number,
  listen?: (
    who: Principal | null,
    session: string,
    lang: string | undefined,
    push: (message: object) => void,
  ) => () => void,
): WebSocketServer {
  const wss = guarded(new WebSocketServer({ noServer: true, maxPayload: 16 * 1024 }));
  wss.on('connection', (socket, req) => {
    const url = new URL(req.url ?? '', 'http://x');
    const session = url.searchParams.get('session') || `ws-${Math.random().toString(36).slice(2)}`;
    const who = authOf(req) ?? null;
    const budget = messageBudget(perMinute);
    const reply = (body: object) => {
      if (socket.readyState === socket.OPEN) socket.send(JSON.stringify(body));
    };
    const unlisten = listen?.(who, session.slice(0, 200), url.searchParams.get('lang') ?? undefined, reply);
    socket.on('close', () => unlisten?.());
    socket.on('message', async (data) => {
      if (!budget.take())
        return reply({ code: 'rate_limited', message: `too many dialogue messages; at most ${perMinute} a minute` });
      let message: unknown;
      try {
        message = JSON.parse(String(data));
      } catch {
        return reply({ code: 'bad_request', message: 'expected JSON {text, lang}' });
      }
      try {
        reply({ type: 'turn', ...(await turn(who, session.slice(0, 200), message)) });
      } catch (e) {
        const err = e as { code?: string; message?: string; status?: number };
        if (typeof err.status !== 'number' || err.status >= 500)
          process.stderr.write(`dialogue socket: ${(e as Error).stack ?? String(e)}\n`);
        reply({
          code: err.code ?? 'unexpected_error',
          message: typeof err.status === 'number' && err.status < 500 ? (err.message ?? 'error') : 'internal error',
        });
      }
    });
  });
  return wss;
}

/**
 * A malformed frame (too large, bad opcode, unmasked, bad UTF-8, RSV bits, bad close code,
 * fragmented control frame) makes `ws` emit `'error'` on that socket; unheard, that event would
 * end the process. Each such error closes its one connection (ws has already sent the close code
 * that names the fault) and nothing else.
 */
function guarded(wss: WebSocketServer): WebSocketServer {
  wss.on('error', (e) => process.stderr.write(`websocket server: ${e.message}\n`));
  wss.on('connection', (socket: WebSocket) => {
    socket.on('error', () => socket.terminate());
  });
  return wss;
}

/**
 * One HTTP server, several WebSocket endpoints: each upgrade goes to the server of its path, once
 * the request policy (Host, Origin) accepts it.
 */
export function routeUpgrades(
  server: Server,
  routes: Readonly<Record<string, WebSocketServer>>,
  policy: RequestPolicy,
  auth: Auth,
): void {
  server.on('upgrade', (req: IncomingMessage, socket: Duplex, head: Buffer) => {
    // A client that resets mid-handshake must not take the server down with it.
    socket.on('error', () => socket.destroy());
    const pathname = new URL(req.url ?? '', 'http://x').pathname;
    const wss = routes[pathname];
    if (!wss) return refuse(socket, 404, 'not_found', 'no WebSocket endpoint here');
    const why = policy.check(req, true);
    if (why) return refuse(socket, 403, 'forbidden_origin', why);
    // The same sign-in and roles as HTTP: the session cookie or a bearer token.
    const no = upgradeRefusal(auth, req, pathname);
    if (no) return refuse(socket, no.status, no.code, no.message);
    wss.handleUpgrade(req, socket, head, (ws) => wss.emit('connection', ws, req));
  });
}

const REASONS: Record<number, string> = { 401: 'Unauthorized', 403: 'Forbidden', 404: 'Not Found' };

function refuse(socket: Duplex, status: 401 | 403 | 404, code: string, message: string): void {
  const body = JSON.stringify({ code, message });
  socket.end(
    `HTTP/1.1 ${status} ${REASONS[status]}\r\nContent-Type: application/json\r\nContent-Length: ${Buffer.byteLength(body)}\r\nConnection: close\r\n\r\n${body}`,
  );
}
