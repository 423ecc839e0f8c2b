import { useEffect } from 'react';
import { create } from 'zustand';

/** An event of the server's stream this app reacts to; others are ignored. */
export type ServerEvent =
  | {
      readonly type: 'library_changed';
      readonly task: string;
      readonly version: string;
      readonly by: 'editor' | 'disk';
    }
  | { readonly type: string; readonly [k: string]: unknown };

/** `opens` counts the times the socket opened, so a view can fetch what it may have missed. */
export const useConnection = create<{ connected: boolean; opens: number }>(() => ({ connected: false, opens: 0 }));

type Listener = (e: ServerEvent) => void;
const listeners = new Set<Listener>();
let socket: WebSocket | null = null;
let retry: ReturnType<typeof setTimeout> | undefined;
let backoff = 500;
/** Highest `seq` handed to listeners; events carry one since issue 16 (CONTRACT-runs.md). */
let lastSeq = 0;
/** While missed events are fetched after a reconnect, live ones wait here so the order holds. */
let held: ServerEvent[] | null = null;

const seqOf = (e: ServerEvent): number | undefined => {
  const seq = (e as Readonly<Record<string, unknown>>)['seq'];
  return typeof seq === 'number' ? seq : undefined;
};

function dispatch(e: ServerEvent) {
  const seq = seqOf(e);
  if (seq !== undefined) {
    if (seq <= lastSeq) return;
    lastSeq = seq;
  }
  listeners.forEach((l) => {
    l(e);
  });
}

/** Everything after `lastSeq` from `GET /api/events?after=SEQ`, page by page, then what arrived meanwhile. */
async function catchUp() {
  held = [];
  try {
    for (let pages = 0; pages < 50; pages++) {
      const r = await fetch(`/api/events?after=${lastSeq}`, {
        credentials: 'same-origin',
        headers: { accept: 'application/json' },
      });
      if (!r.ok) break;
      const body = (await r.json()) as { events?: ServerEvent[]; more?: boolean };
      for (const e of body.events ?? []) if (e && typeof e.type === 'string') dispatch(e);
      if (!body.more || !body.events?.length) break;
    }
  } catch {
    // The socket's own events still come; a view that must not miss any fetches its run's history.
  } finally {
    const waiting = held ?? [];
    held = null;
    waiting.forEach(dispatch);
  }
}

function connect() {
  const url = `${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/api/events`;
  socket = new WebSocket(url);
  socket.onopen = () => {
    backoff = 500;
    useConnection.setState((s) => ({ connected: true, opens: s.opens + 1 }));
    if (lastSeq > 0) void catchUp();
  };
  socket.onmessage = (m) => {
    let e: ServerEvent;
    try {
      e = JSON.parse(String(m.data)) as ServerEvent;
    } catch {
      return;
    }
    if (!e || typeof e.type !== 'string') return;
    if (held) held.push(e);
    else dispatch(e);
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
