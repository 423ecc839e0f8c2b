// Automatic layout, asked of the server: elkjs runs there in a warm thread of its own
// (apps/server/src/layout), as Eclipse Sprotty runs ELK in its server. In a fresh page elkjs
// took most of a second for its first layout of a large task (1.5 MB of compiled Java to load,
// then run unoptimized), warm it takes a tenth of that. A page opened on a task (/tasks/:id)
// asks for that task's layout right away, from the page's tiny entry, while the app's own bundle
// is still loading. Kept free of the app's modules (core included), so that the entry stays small.
import type { TaskFileData } from '../api/client.ts';

export type Positions = ReadonlyMap<string, { readonly x: number; readonly y: number }>;

/** Layouts asked for by document (task id and version), so the prefetch and the editor share one. */
const byVersion = new Map<string, Promise<Positions>>();

async function layoutOnServer(data: TaskFileData): Promise<Positions> {
  const asked = performance.now();
  let response: Response;
  try {
    response = await fetch('/api/layout', {
      method: 'POST',
      credentials: 'same-origin',
      headers: { accept: 'application/json', 'content-type': 'application/json' },
      body: JSON.stringify({ data }),
    });
  } catch (e) {
    throw new Error(`automatic layout failed: the server cannot be reached (${(e as Error).message})`);
  }
  const body = (await response.json().catch(() => null)) as {
    positions?: Record<string, { x: number; y: number }>;
    ms?: number;
    message?: string;
  } | null;
  if (!response.ok || !body?.positions)
    throw new Error(body?.message ?? `automatic layout failed (HTTP ${response.status})`);
  // Read by `npm run bench` (apps/editor/bench): the request, and elkjs's share of it on the server.
  performance.measure('skillflow:layout', { start: asked, end: performance.now() });
  performance.mark('skillflow:layout.elk', { detail: { ms: body.ms ?? Number.NaN } });
  return new Map(Object.entries(body.positions));
}

/**
 * Positions for the nodes of a task (its file data). `version` names the document it came from
 * (`id@version`): a layout already under way for it is reused.
 */
export function arrange(data: TaskFileData, version?: string): Promise<Positions> {
  const known = version ? byVersion.get(version) : undefined;
  if (known) return known;
  const done = layoutOnServer(data);
  if (version) {
    byVersion.set(version, done);
    done.catch(() => byVersion.delete(version));
  }
  return done;
}

/**
 * On a task's page, fetches that task and, when its file places not every node, asks for its
 * layout, so that the editor finds the layout done or under way.
 */
export function startLayout(path: string): void {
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
