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

  call(request: Request): Promise<Value> {
    if (this.#closed) return Promise.reject(new Error(`the ${this.#name} was closed`));
    const worker = this.#worker ?? this.#start();
    const id = ++this.#next;
    return new Promise<Value>((resolve, reject) => {
      this.#pending.set(id, { resolve, reject });
      worker.postMessage({ id, request });
    });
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
    const lost = (why: string) => {
      if (this.#worker !== worker) return;
      this.#worker = undefined;
      for (const p of this.#pending.values()) p.reject(new Error(`the ${this.#name} stopped: ${why}`));
      this.#pending.clear();
      if (!this.#closed) this.#lost?.();
    };
    worker.on('error', (e) => lost(e.message));
    worker.on('exit', (code) => lost(`exit ${code}`));
    this.#worker = worker;
    return worker;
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
