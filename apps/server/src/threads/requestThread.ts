import { parentPort, Worker } from 'node:worker_threads';

/** What a thread answers to one request: its value, or why it could not. */
type Reply =
  | { readonly id: number; readonly ok: true; readonly value: unknown }
  | { readonly id: number; readonly ok: false; readonly message: string };

/**
 * Work that takes long enough to stall the event loop (NLU training, automatic layout) runs in a
 * thread of its own, asked by numbered messages, so that `/api/health`, the executor and MQTT stay
 * responsive meanwhile. A thread that dies fails what waits for it with the reason and is started
 * again on the next request; `lost` lets the owner restore what the thread knew.
 */
export class RequestThread<Request, Value> {
  readonly #entry: URL;
  readonly #name: string;
  readonly #lost: (() => void) | undefined;
  #worker: Worker | undefined;
  #next = 0;
  readonly #pending = new Map<number, { resolve: (v: Value) => void; reject: (e: Error) => void }>();
  #closed = false;

  /** `entry`: the thread's module, which answers with `serveRequests`. */
  constructor(entry: URL, name: string, lost?: () => void) {
    this.#entry = entry;
    this.#name = name;
    this.#lost = lost;
  }

  /**
   * `timeoutMs`: a request that takes longer ends the thread (everything waiting on it fails, saying
   * why) so that one pathological request cannot hold the thread for everyone after it.
   */
  call(request: Request, timeoutMs?: number): Promise<Value> {
    if (this.#closed) return Promise.reject(new Error(`the ${this.#name} was closed`));
    const worker = this.#worker ?? this.#start();
    const id = ++this.#next;
    const answered = new Promise<Value>((resolve, reject) => {
      this.#pending.set(id, { resolve, reject });
      worker.postMessage({ id, request });
    });
    if (timeoutMs === undefined) return answered;
    const timer = setTimeout(() => {
      if (!this.#pending.has(id)) return;
      this.#pending.get(id)!.reject(new Error(`the ${this.#name} took longer than ${timeoutMs} ms and was stopped`));
      this.#pending.delete(id);
      this.#lose(worker, `a request took longer than ${timeoutMs} ms`);
      void worker.terminate();
    }, timeoutMs);
    timer.unref();
    return answered.finally(() => clearTimeout(timer));
  }

  async close(): Promise<void> {
    this.#closed = true;
    const w = this.#worker;
    this.#worker = undefined;
    await w?.terminate();
  }

  #start(): Worker {
    const worker = new Worker(new URL('./boot.mjs', import.meta.url), { workerData: { entry: this.#entry.href } });
    // The HTTP server keeps the process alive; an idle thread must not.
    worker.unref();
    worker.on('message', (m: Reply) => {
      const p = this.#pending.get(m.id);
      if (!p) return;
      this.#pending.delete(m.id);
      if (m.ok) p.resolve(m.value as Value);
      else p.reject(new Error(m.message));
    });
    worker.on('error', (e) => this.#lose(worker, e.message));
    worker.on('exit', (code) => this.#lose(worker, `exit ${code}`));
    this.#worker = worker;
    return worker;
  }

  /** `worker` is gone (or given up): what waits on it fails, and the next request starts a new one. */
  #lose(worker: Worker, why: string): void {
    if (this.#worker !== worker) return;
    this.#worker = undefined;
    for (const p of this.#pending.values()) p.reject(new Error(`the ${this.#name} stopped: ${why}`));
    this.#pending.clear();
    if (!this.#closed) this.#lost?.();
  }
}

/** The thread's side: answers each request of its `RequestThread` with `handle`'s value or error message. */
export function serveRequests<Request>(handle: (request: Request) => unknown): void {
  const port = parentPort;
  if (!port) throw new Error('serveRequests runs in a worker thread');
  port.on('message', (m: { id: number; request: Request }) => {
    void (async () => {
      let reply: Reply;
      try {
        reply = { id: m.id, ok: true, value: await handle(m.request) };
      } catch (e) {
        reply = { id: m.id, ok: false, message: (e as Error).message };
      }
      port.postMessage(reply);
    })();
  });
}
