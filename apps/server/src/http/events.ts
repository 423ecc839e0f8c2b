import type { Server } from 'node:http';
import { WebSocketServer, type WebSocket } from 'ws';
import type { ExecutionEvent } from '../execution/executor.ts';

/** Everything the stream carries: execution events, and robot services coming and going. */
export type ServerEvent =
  | ExecutionEvent
  | { readonly type: 'robot_presence'; readonly robot: string; readonly online: boolean; readonly location: string | null }
  | { readonly type: 'robot_joined'; readonly robot: string };

/** Pushes every execution event as JSON to the WebSocket clients of `/api/events`. */
export class EventHub {
  #wss: WebSocketServer | undefined;
  readonly #clients = new Set<WebSocket>();

  /** The WebSocket server for `/api/events`; upgrades are routed to it by `routeUpgrades`. */
  attach(): WebSocketServer {
    this.#wss = new WebSocketServer({ noServer: true, maxPayload: 64 * 1024 });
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
    for (const c of this.#clients) if (c.readyState === c.OPEN) c.send(text);
  }

  close(): void {
    for (const c of this.#clients) c.terminate();
    this.#wss?.close();
  }
}

/**
 * The dialogue as a WebSocket session (a voice tab): each message `{text, lang}` is one turn of
 * the session named in the URL (`/api/dialogue/ws?session=ID`); the answer is the same JSON as the
 * HTTP route's, and a bad message gets `{code, message}` instead of closing the socket.
 */
export function dialogueSocket(turn: (session: string, text: unknown, lang: unknown) => Promise<object>): WebSocketServer {
  const wss = new WebSocketServer({ noServer: true, maxPayload: 16 * 1024 });
  wss.on('connection', (socket, req) => {
    const session = new URL(req.url ?? '', 'http://x').searchParams.get('session') || `ws-${Math.random().toString(36).slice(2)}`;
    socket.on('message', async (data) => {
      let message: { text?: unknown; lang?: unknown };
      try {
        message = JSON.parse(String(data)) as { text?: unknown; lang?: unknown };
      } catch {
        socket.send(JSON.stringify({ code: 'bad_request', message: 'expected JSON {text, lang}' }));
        return;
      }
      try {
        socket.send(JSON.stringify(await turn(session, message.text, message.lang)));
      } catch (e) {
        const err = e as { code?: string; message?: string };
        socket.send(JSON.stringify({ code: err.code ?? 'unexpected_error', message: err.message ?? 'error' }));
      }
    });
  });
  return wss;
}

/** One HTTP server, several WebSocket endpoints: each upgrade goes to the server of its path. */
export function routeUpgrades(server: Server, routes: Readonly<Record<string, WebSocketServer>>): void {
  server.on('upgrade', (req, socket, head) => {
    const wss = routes[new URL(req.url ?? '', 'http://x').pathname];
    if (!wss) {
      socket.destroy();
      return;
    }
    wss.handleUpgrade(req, socket, head, (ws) => wss.emit('connection', ws, req));
  });
}
