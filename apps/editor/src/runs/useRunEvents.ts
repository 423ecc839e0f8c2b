import { useCallback, useEffect, useRef, useState } from 'react';
import { ApiError } from '../api/client.ts';
import { useConnection, useServerEvents, type ServerEvent } from '../api/events.ts';
import { studio, type RunDetail, type RunEvent } from '../api/studio.ts';
import { historyFrom, mergeEvents } from './runState.ts';

export interface RunEvents {
  readonly status: 'loading' | 'ready' | 'missing' | 'failed';
  readonly error?: string;
  readonly run: RunDetail | null;
  /** Every event of the run so far, in `seq` order, none twice. */
  readonly events: readonly RunEvent[];
  /** The server keeps no event history (`GET /api/tasks/:id/events` is missing): only live events. */
  readonly noHistory: boolean;
  refresh(): Promise<void>;
  /** Takes the run as a steering route answered it. */
  setRun(run: RunDetail): void;
}

/**
 * One run's events: its stored history (`GET /api/tasks/:id/events?after=SEQ`), then the live
 * stream. The socket is listened to before the history is asked for and both are merged by `seq`,
 * so nothing between the two is lost; after a reconnect the history is asked again from where its
 * last page ended (live events that came first do not count: see historyFrom). A reload therefore
 * shows every event of the run.
 */
export function useRunEvents(id: string): RunEvents {
  const [status, setStatus] = useState<RunEvents['status']>('loading');
  const [error, setError] = useState<string | undefined>();
  const [run, setRun] = useState<RunDetail | null>(null);
  const [events, setEvents] = useState<readonly RunEvent[]>([]);
  const [noHistory, setNoHistory] = useState(false);
  /** How far the stored history has been read (live events do not move it: see historyFrom). */
  const history = useRef(0);

  const add = useCallback((more: readonly RunEvent[]) => {
    if (!more.length) return;
    setEvents((known) => mergeEvents(known, more));
  }, []);

  const onEvent = useCallback(
    (e: ServerEvent) => {
      if (e['task'] !== id) return;
      add([e as RunEvent]);
      // The run's own fields (state, steps, duration, paused) follow its events; the executor says
      // "pausing …" in its own words (speech without a node).
      if (e.type === 'task_state' || e.type === 'task_planned' || (e.type === 'speech' && !e['node']))
        void studio.run(id).then(setRun, () => {});
    },
    [id, add],
  );
  useServerEvents(onEvent);

  const refresh = useCallback(async () => {
    try {
      const detail = await studio.run(id);
      setRun(detail);
    } catch (e) {
      if (e instanceof ApiError && e.status === 404) {
        setStatus('missing');
        setError(e.message);
        return;
      }
      setStatus('failed');
      setError((e as Error).message);
      return;
    }
    try {
      history.current = await historyFrom((after) => studio.runEvents(id, after), history.current, add);
      setNoHistory(false);
    } catch (e) {
      if (e instanceof ApiError && e.status === 404 && e.code === 'not_found') setNoHistory(true);
      else {
        setStatus('failed');
        setError((e as Error).message);
        return;
      }
    }
    setStatus('ready');
  }, [id, add]);

  // On opening a run (refresh is per run id), from scratch; again whenever the socket reconnects:
  // what happened meanwhile.
  useEffect(() => {
    setStatus('loading');
    setEvents([]);
    setRun(null);
    history.current = 0;
    void refresh();
    return useConnection.subscribe((s, before) => {
      if (s.opens !== before.opens) void refresh();
    });
  }, [refresh]);

  return { status, ...(error ? { error } : {}), run, events, noHistory, refresh, setRun };
}
