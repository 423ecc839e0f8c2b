/// <reference lib="webworker" />
// The automatic layout's own thread: task file data in, node positions out (see layoutService.ts).
import { fromFileData } from '../model/fileData.ts';
import { elkEngine } from './elkEngine.ts';
import { layoutTask } from './layout.ts';
import type { LayoutReply, LayoutRequest } from './layoutService.ts';

declare const self: DedicatedWorkerGlobalScope;

self.addEventListener('message', async (e: MessageEvent<LayoutRequest>) => {
  if (e.data?.kind !== 'layout') return;
  const { id, data } = e.data;
  const startedAt = performance.timeOrigin + performance.now();
  let reply: LayoutReply;
  try {
    const parsed = fromFileData(data);
    if (!parsed.ok) throw new Error(parsed.issues.map((i) => i.message).join('\n'));
    const positions = await layoutTask(parsed.task);
    const ms = performance.timeOrigin + performance.now() - startedAt;
    reply = { kind: 'layout', id, positions: [...positions], startedAt, ms };
  } catch (err) {
    reply = { kind: 'layout', id, error: (err as Error).message };
  }
  self.postMessage(reply);
});

// Load elkjs as soon as the worker starts, not when the first task arrives. Loaded into a worker,
// elkjs takes `self.onmessage` for a protocol of its own (it expects to be the worker); this worker
// speaks its own, so that is undone.
void elkEngine().then(() => {
  self.onmessage = null;
});
