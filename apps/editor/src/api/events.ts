import { useEffect } from 'react';
import { create } from 'zustand';

/** An event of the server's stream this app reacts to; others are ignored. */
export type ServerEvent =
  | { readonly type: 'library_changed'; readonly task: string; readonly version: string; readonly by: 'editor' | 'disk' }
  | { readonly type: string; readonly [k: string]: unknown };

export const useConnection = create<{ connected: boolean }>(() => ({ connected: false }));

type Listener = (e: ServerEvent) => void;
const listeners = new Set<Listener>();
let socket: WebSocket | null = null;
let retry: ReturnType<typeof setTimeout> | undefined;
let backoff = 500;

function connect() {
  const url = `${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/api/events`;
  socket = new WebSocket(url);
  socket.onopen = () => {
    backoff = 500;
    useConnection.setState({ connected: true });
  };
  socket.onmessage = (m) => {
    let e: ServerEvent;
    try {
      e = JSON.parse(String(m.data)) as ServerEvent;
    } catch {
      return;
    }
    if (e && typeof e.type === 'string') listeners.forEach((l) => l(e));
  };
  socket.onclose = () => {
    useConnection.setState({ connected: false });
    socket = null;
    // Reconnect with backoff; the server may be restarting.
    retry = setTimeout(connect, backoff);
    backoff = Math.min(backoff * 2, 10_000);
  };
}

/** Subscribes to the server's event stream (one socket for the whole app, opened on first use). */
export function useServerEvents(listener: Listener): void {
  useEffect(() => {
    listeners.add(listener);
    if (!socket && retry === undefined) connect();
    return () => {
      listeners.delete(listener);
    };
  }, [listener]);
}
