// What the run tests share: a server with its simulated fleet as a user starts them
// (`skillflow serve`, then `skillflow sim-robots --data <serve's data folder>`), and reading runs
// and their events through the HTTP API.
import { spawn, type ChildProcess } from 'node:child_process';
import { afterAll, beforeAll } from 'vitest';
import WebSocket from 'ws';
import { startSimFleet } from '../src/fleet/simFleet.ts';
import { startServer, type RunningServer } from '../src/server.ts';
import { CLI, REPO, type startServe } from './helpers.ts';
import { until, within, type UntilOptions } from './support/until.ts';

export interface RunEvent {
  readonly type: string;
  readonly seq: number;
  readonly at: string;
  readonly task: string;
  readonly [field: string]: unknown;
}

export interface RunView {
  id: string;
  state: string;
  reason: string | null;
  /** The reason as data (a run message: key and params), or null. */
  why: { key: string; params: Record<string, unknown> } | null;
  startedBy: Record<string, unknown>;
  createdAt: string;
  endedAt?: string;
  durationSeconds?: number;
  plan: {
    visits: { key: string; kind: string; after: string[]; task: string; node: string }[];
    steps: { key: string; robot: string }[];
  } | null;
  steps: { key: string; robot: string; skill: string; status: string; orderId?: string }[];
  nodes: { key: string; kind: string; state: string; worker?: { state?: string } }[];
}

export type Serve = Awaited<ReturnType<typeof startServe>>;

export const post = (url: string, body?: unknown) =>
  fetch(url, {
    method: 'POST',
    headers: { 'content-type': 'application/json' },
    ...(body === undefined ? {} : { body: JSON.stringify(body) }),
  });

export async function getJson<T>(url: string): Promise<T> {
  const r = await fetch(url);
  if (r.status !== 200) throw new Error(`GET ${url}: ${r.status} ${await r.text()}`);
  return (await r.json()) as T;
}

/** `skillflow sim-robots` against a running serve, logging in with the credentials serve wrote; resolves once `count` robots are ready. */
export async function startRobots(
  serve: Serve,
  models: string,
  count: number,
  speed = 200,
): Promise<{ child: ChildProcess; stop(): Promise<void> }> {
  const broker = /robot services: (\S+)/.exec(serve.output)![1]!;
  const child = spawn(
    process.execPath,
    [CLI, 'sim-robots', '--models', models, '--broker', broker, '--data', serve.dataDir!, '--speed', String(speed)],
    { cwd: REPO, stdio: ['ignore', 'pipe', 'pipe'] },
  );
  let output = '';
  child.stdout!.on('data', (d) => (output += d));
  child.stderr!.on('data', (d) => (output += d));
  await untilReady(serve.url, count, () => (child.exitCode !== null ? `sim-robots exited: ${output}` : undefined));
  return {
    child,
    stop: () =>
      new Promise<void>((done) => {
        if (child.exitCode !== null) return done();
        child.once('close', () => done());
        child.kill('SIGTERM');
      }),
  };
}

/** Until the server plans with `count` robots (online, factsheet arrived); fails naming how many are. */
export async function untilReady(
  url: string,
  count: number,
  broken: () => string | undefined = () => undefined,
): Promise<void> {
  let ready: string[] = [];
  await until(
    () => `${count} robots ready at ${url} (ready: ${ready.join(', ') || 'none'})`,
    async () => {
      const why = broken();
      if (why) throw new Error(why);
      ready = (await getJson<{ id: string; ready: boolean }[]>(`${url}/api/robots`))
        .filter((x) => x.ready)
        .map((x) => x.id);
      return ready.length >= count;
    },
    { everyMs: 50 },
  );
}

/** Until run `id` is in one of `states` (and `what` holds); fails naming the state it is in. */
export async function untilRun(
  url: string,
  id: string,
  states: readonly string[],
  what: (run: RunView) => boolean = () => true,
  options: UntilOptions = {},
): Promise<RunView> {
  let last: RunView | undefined;
  return until(
    () =>
      `run ${id} to be ${states.join('/')} (it is ${last ? `${last.state}${last.reason ? `: ${last.reason}` : ''}` : 'not found'})`,
    async () => {
      const r = await fetch(`${url}/api/tasks/${id}`);
      last = r.status === 200 ? ((await r.json()) as RunView) : undefined;
      return last && states.includes(last.state) && what(last) && last;
    },
    { everyMs: 40, ...options },
  );
}

export async function start(
  url: string,
  task: string,
  args: Record<string, string>,
  startedBy?: unknown,
): Promise<string> {
  const res = await post(`${url}/api/tasks`, { task, args, ...(startedBy ? { startedBy } : {}) });
  if (res.status !== 202) throw new Error(`POST /api/tasks: ${res.status} ${await res.text()}`);
  return ((await res.json()) as { id: string }).id;
}

/** Every event of one run, page after page, from `GET /api/tasks/:id/events`. */
export async function runEvents(url: string, id: string, after = 0): Promise<RunEvent[]> {
  const out: RunEvent[] = [];
  for (;;) {
    const page = await getJson<{ events: RunEvent[]; last: number; more: boolean }>(
      `${url}/api/tasks/${id}/events?after=${after}`,
    );
    out.push(...page.events);
    after = page.last;
    if (!page.more) return out;
  }
}

/** The `/api/events` WebSocket, collecting what it receives. */
export async function listen(url: string): Promise<{
  events: RunEvent[];
  close(): Promise<void>;
  next(match: (e: RunEvent) => boolean, what?: string): Promise<RunEvent>;
}> {
  const ws = new WebSocket(`${url.replace('http', 'ws')}/api/events`);
  const events: RunEvent[] = [];
  const waiters: { match: (e: RunEvent) => boolean; done: (e: RunEvent) => void }[] = [];
  ws.on('message', (d) => {
    const e = JSON.parse(String(d)) as RunEvent;
    events.push(e);
    for (const w of [...waiters])
      if (w.match(e)) {
        waiters.splice(waiters.indexOf(w), 1);
        w.done(e);
      }
  });
  await new Promise((r) => ws.once('open', r));
  return {
    events,
    close: () =>
      new Promise<void>((done) => {
        if (ws.readyState === ws.CLOSED) return done();
        ws.once('close', () => done());
        ws.close();
      }),
    next: (match, what = 'a matching event on /api/events') => {
      const seen = events.find(match);
      return seen ? Promise.resolve(seen) : within(what, new Promise((done) => waiters.push({ match, done })));
    },
  };
}

/**
 * A server in this process on `models` (embedded broker) with the scenario's simulated fleet, every
 * robot ready before the file's first test and both stopped after its last.
 */
export function inProcessServerWithFleet(models: string, speed: number): { readonly url: string } {
  let server: RunningServer | undefined;
  let fleet: Awaited<ReturnType<typeof startSimFleet>> | undefined;
  beforeAll(async () => {
    const r = await startServer({ modelsDir: models, host: '127.0.0.1', port: 0, mqtt: { port: 0 } });
    if (!r.ok) throw new Error(JSON.stringify(r.issues));
    server = r.value;
    fleet = await startSimFleet({
      scenarioDir: models,
      brokerUrl: server.brokerUrl,
      credentials: server.mqttCredentials!,
      speed,
    });
    await untilReady(server.url, fleet.robots.size);
  }, 30_000);
  afterAll(async () => {
    await fleet?.stop();
    await server?.close();
  });
  return {
    get url() {
      if (!server) throw new Error('the server is not started yet (use it inside a test)');
      return server.url;
    },
  };
}
