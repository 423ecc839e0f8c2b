// The layout thread: task file data in, node positions out, with elkjs kept compiled and warm
// between requests (see index.ts).
import { layoutOfFile, type TaskFileData } from '@skillflow/editor/layout';
import { serveRequests } from '../threads/requestThread.ts';
import type { LaidOut } from './index.ts';

serveRequests<{ readonly data: TaskFileData }>(async ({ data }): Promise<LaidOut> => {
  const started = performance.now();
  const r = await layoutOfFile(data);
  const ms = performance.now() - started;
  return r.ok ? { ok: true, positions: Object.fromEntries(r.positions), ms } : { ok: false, issues: r.issues };
});
