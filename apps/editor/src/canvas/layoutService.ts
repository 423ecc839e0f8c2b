// Automatic layout off the page's main thread. elkjs takes most of a second for the first layout
// of a large task (its code runs unoptimized the first time), so it runs in a worker of its own,
// and a page opened on a task (/tasks/:id) starts fetching and laying out that task right away,
// from the page's tiny entry, while the app's own bundle is still loading. Kept free of the app's
// modules (core included), so that the entry stays small.
import type { TaskFileData } from '../api/client.ts';

export type Positions = ReadonlyMap<string, { readonly x: number; readonly y: number }>;

export interface LayoutRequest {
  readonly kind: 'layout';
  readonly id: number;
  readonly data: TaskFileData;
}
export type LayoutReply =
  | {
      readonly kind: 'layout';
      readonly id: number;
      readonly positions: readonly (readonly [string, { x: number; y: number }])[];
      /** When the worker began, in ms since the epoch, and how long the layout took there. */
      readonly startedAt: number;
      readonly ms: number;
    }
  | { readonly kind: 'layout'; readonly id: number; readonly error: string };

let worker: Worker | undefined;
let serial = 0;
const waiting = new Map<number, { resolve: (p: Positions) => void; reject: (e: Error) => void }>();
/** Layouts asked for by document (task id and version), so the prefetch and the editor share one. */
const byVersion = new Map<string, Promise<Positions>>();

function layoutWorker(): Worker {
  if (worker) return worker;
  worker = new Worker(new URL('./layout.worker.ts', import.meta.url), { type: 'module' });
  worker.onmessage = (e: MessageEvent<LayoutReply>) => {
    const r = e.data;
    if (r?.kind !== 'layout') return;
    const w = waiting.get(r.id);
    waiting.delete(r.id);
    if ('error' in r) {
      w?.reject(new Error(r.error));
      return;
    }
    w?.resolve(new Map(r.positions));
    // Read by `npm run bench` (apps/editor/bench): how long elkjs took, on the page's clock.
    performance.measure('skillflow:layout', {
      start: Math.max(0, r.startedAt - performance.timeOrigin),
      duration: r.ms,
    });
  };
  // A worker that cannot start or dies fails what waits for it (the editor says so) instead of
  // leaving it waiting; the next layout starts a new one.
  worker.onerror = (e) => {
    e.preventDefault();
    const failed = [...waiting.values()];
    waiting.clear();
    byVersion.clear();
    worker?.terminate();
    worker = undefined;
    for (const w of failed) w.reject(new Error(`automatic layout failed: ${e.message || 'the layout worker stopped'}`));
  };
  return worker;
}

/**
 * Positions for the nodes of a task (its file data). `version` names the document it came from
 * (`id@version`): a layout already under way for it is reused.
 */
export function arrange(data: TaskFileData, version?: string): Promise<Positions> {
  const known = version ? byVersion.get(version) : undefined;
  if (known) return known;
  const id = ++serial;
  const done = new Promise<Positions>((resolve, reject) => waiting.set(id, { resolve, reject }));
  layoutWorker().postMessage({ kind: 'layout', id, data } satisfies LayoutRequest);
  if (version) byVersion.set(version, done);
  done.catch(() => version && byVersion.delete(version));
  return done;
}

/**
 * Starts the layout worker; on a task's page also fetches that task and, when its file places
 * not every node, lays it out, so that the editor finds the layout done or under way.
 */
export function startLayout(path: string): void {
  layoutWorker();
  const m = /^\/tasks\/([^/]+)$/.exec(path);
  if (!m) return;
  void fetch(`/api/library/${m[1]}`, { credentials: 'same-origin', headers: { accept: 'application/json' } })
    .then((r) => (r.ok ? r.json() : null))
    .then((doc: { id: string; version: string; data: TaskFileData } | null) => {
      const nodes = doc?.data['nodes'];
      const placed =
        nodes &&
        typeof nodes === 'object' &&
        Object.values(nodes).every((n) => n && typeof n === 'object' && 'position' in n);
      if (doc && !placed) void arrange(doc.data, `${doc.id}@${doc.version}`).catch(() => {});
    })
    // The editor fetches the task itself and reports what went wrong; this is only a head start.
    .catch(() => {});
}
