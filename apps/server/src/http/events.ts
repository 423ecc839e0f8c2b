import type { IncomingMessage, Server } from 'node:http';
import type { Duplex } from 'node:stream';
import { WebSocketServer, type WebSocket } from 'ws';
import type { ExecutionEvent } from '../execution/executor.ts';
import type { LibraryEvent } from '../library/libraryStore.ts';
import type { RequestPolicy } from './requestPolicy.ts';

/** Everything the stream carries: execution events, robot services coming and going, task library changes. */
export type ServerEvent =
  | ExecutionEvent
  | LibraryEvent
  | { readonly type: 'robot_presence'; readonly robot: string; readonly online: boolean; readonly location: string | null }
  | { readonly type: 'robot_joined'; readonly robot: string };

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
    for (const c of this.#clients) if (c.readyState === c.OPEN) c.send(text);
  }

  close(): void {
    for (const c of this.#clients) c.terminate();
    this.#wss?.close();
  }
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
export function routeUpgrades(server: Server, routes: Readonly<Record<string, WebSocketServer>>, policy: RequestPolicy): void {
  server.on('upgrade', (req: IncomingMessage, socket: Duplex, head: Buffer) => {
    // A client that resets mid-handshake must not take the server down with it.
    socket.on('error', () => socket.destroy());
    const wss = routes[new URL(req.url ?? '', 'http://x').pathname];
    if (!wss) return refuse(socket, 404, 'no WebSocket endpoint here');
    const why = policy.check(req, true);
    if (why) return refuse(socket, 403, why);
    wss.handleUpgrade(req, socket, head, (ws) => wss.emit('connection', ws, req));
  });
}

function refuse(socket: Duplex, status: 403 | 404, message: string): void {
  const body = JSON.stringify({ code: status === 403 ? 'forbidden_origin' : 'not_found', message });
  socket.end(`HTTP/1.1 ${status} ${status === 403 ? 'Forbidden' : 'Not Found'}\r\nContent-Type: application/json\r\nContent-Length: ${Buffer.byteLength(body)}\r\nConnection: close\r\n\r\n${body}`);
}
