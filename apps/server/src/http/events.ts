import type { Server } from 'node:http';
import { WebSocketServer, type WebSocket } from 'ws';
import type { ExecutionEvent } from '../execution/executor.ts';

/** Everything the stream carries: execution events, and robot services coming and going. */
export type ServerEvent = ExecutionEvent | { readonly type: 'robot_presence'; readonly robot: string; readonly online: boolean; readonly location: string | null };

/** Pushes every execution event as JSON to the WebSocket clients of `/api/events`. */
export class EventHub {
  #wss: WebSocketServer | undefined;
  readonly #clients = new Set<WebSocket>();

  attach(server: Server, path: string): void {
    this.#wss = new WebSocketServer({ server, path, maxPayload: 64 * 1024 });
    this.#wss.on('connection', (socket) => {
      this.#clients.add(socket);
      socket.on('close', () => this.#clients.delete(socket));
      // Clients only listen; anything they send is ignored rather than trusted.
      socket.on('message', () => {});
    });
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
