// From the worker's words to the first robot command (issue: "at the speed of speech"): a real
// `skillflow serve` (embedded broker, execution store on disk) and `skillflow sim-robots --speed
// 200` as processes of their own; an MQTT client times each POST of
// /api/dialogue/:session/utterance to the first VDA 5050 `order` on the wire. A worker's session
// on the MRK4.0 scenario: fetching parts, inspections, shipping, gluing — each request waits for
// the previous task to end, as a worker would. Every request counts, the first of each task (its
// simulation and search analysed for the first time) included. References in the same run, taken
// before the session (so that the bench's own HTTP and MQTT clients are past their first use when
// it times the worker): the same server's HTTP round trip for GET /api/health, and a raw MQTT
// round trip through the same broker (publish, and receive it back, on the listening client).
// `LATENCY_TRACE=1` prints each utterance's time and the server's spans for it (TRACE lines);
// SERVE_NODE_ARGS and FLEET_NODE_ARGS (e.g. "--cpu-prof --cpu-prof-dir=/tmp/prof") go to the two processes' node.
import { spawn, type ChildProcess } from 'node:child_process';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { percentile, type BenchRow, type BenchSuite } from '../../../scripts/benchKit.ts';
import { connectMqtt } from '../src/mqtt/client.ts';
import { defaultCredentialsPath, readMqttCredentials } from '../src/mqtt/credentials.ts';
import { startFleetProcess } from './fleetProcess.ts';

const CLI = fileURLToPath(new URL('../bin/skillflow.js', import.meta.url));
const MODELS = fileURLToPath(new URL('../../../models/mrk40', import.meta.url));

/** What a worker says during a shift (each one starts a task; parts are fetched once each). */
const SESSION = [
  'check the EdelGold B-',
  'please bring me the Precise Clock B5',
  'check the Berger Gold A1',
  'bring me the steel band',
  'check the EdelGold B-',
  'can you get me the Crystalclear 40mm',
  'check the Berger Gold A1',
  'bring me the Screw M1.0x4',
  'glue the Crystalclear 45mm to the EdelGold B-',
  'check the EdelGold B-',
  'bring me the EdelSilver C',
  'check the Berger Gold A1',
  'bring me the brown leather band',
  'check the EdelGold B-',
  'ship the Watch 0815',
  'bring me the Screw M1.2x5',
  'check the Berger Gold A1',
  'bring me the Precise Clock A3',
  'check the EdelGold B-',
  'bring me the Screw M1.0x3',
  'check the Berger Gold A1',
  'check the EdelGold B-',
];

/** The server's TRACE lines (LATENCY_TRACE=1), one per utterance. */
const traced: string[] = [];

/** Per span of the TRACE lines, the median of its milliseconds since the span before (what each step costs). */
function spanMedians(lines: readonly string[]): string {
  const gaps = new Map<string, number[]>();
  for (const line of lines) {
    let before = 0;
    for (const m of line.matchAll(/(\w+)=([\d.]+)/g)) {
      const at = Number(m[2]);
      const list = gaps.get(m[1]!) ?? [];
      list.push(at - before);
      gaps.set(m[1]!, list);
      before = at;
    }
  }
  return [...gaps].map(([span, g]) => `${span} +${percentile(g, 50).toFixed(1)}`).join('  ');
}

function serve(data: string): Promise<{ url: string; broker: string; child: ChildProcess; stop(): Promise<void> }> {
  return new Promise((resolve, reject) => {
    const child = spawn(
      process.execPath,
      [
        ...(process.env['SERVE_NODE_ARGS']?.split(' ').filter(Boolean) ?? []),
        CLI,
        'serve',
        '--models',
        MODELS,
        '--port',
        '0',
        '--mqtt-port',
        '0',
        '--data',
        data,
      ],
      { stdio: ['ignore', 'pipe', 'pipe'] },
    );
    let out = '';
    let err = '';
    const timer = setTimeout(() => {
      child.kill('SIGKILL');
      reject(new Error(`serve did not start: ${out}${err}`));
    }, 60_000);
    child.stderr!.on('data', (d) => {
      err += d;
      if (process.env['LATENCY_TRACE']) {
        const lines = String(d)
          .split('\n')
          .filter((l) => l.startsWith('TRACE'));
        traced.push(...lines);
        process.stdout.write(lines.map((l) => `      ${l}\n`).join(''));
      }
    });
    child.stdout!.on('data', (d) => {
      out += d;
      const url = /on (http:\/\/\S+)/.exec(out)?.[1];
      const broker = /robot services: (mqtt:\/\/\S+)/.exec(out)?.[1];
      if (!url || !broker) return;
      clearTimeout(timer);
      resolve({
        url,
        broker,
        child,
        stop: () =>
          new Promise<void>((done) => {
            if (child.exitCode !== null) return done();
            child.once('close', () => done());
            child.kill('SIGTERM');
          }),
      });
    });
  });
}

async function until<T>(f: () => Promise<T | undefined>, what: string, timeoutMs = 60_000): Promise<T> {
  const started = Date.now();
  for (;;) {
    const v = await f();
    if (v !== undefined) return v;
    if (Date.now() - started > timeoutMs) throw new Error(`timed out waiting for ${what}`);
    await new Promise((r) => setTimeout(r, 10));
  }
}

const suite: BenchSuite = {
  name: 'Utterance to first robot command (skillflow serve + sim-robots --speed 200)',
  async run() {
    const data = mkdtempSync(join(tmpdir(), 'skillflow-latency-'));
    const server = await serve(data);
    // The robot services log in with the passwords serve wrote into its data folder.
    const fleet = await startFleetProcess(MODELS, server.broker, 7, 200, ['--data', data]);
    // Only the fleet manager may read every robot's orders (config/mosquitto/acl): listen as it.
    const login = readMqttCredentials(defaultCredentialsPath(data, MODELS));
    const server0 = login.ok && login.value ? login.value.server : undefined;
    const wire = await connectMqtt(server.broker, {
      clientId: 'latency-bench',
      ...(server0 ? { username: server0.username, password: server0.password } : {}),
    });
    try {
      await until(
        async () =>
          ((await (await fetch(`${server.url}/api/robots`)).json()) as { online: boolean }[]).filter((r) => r.online)
            .length === 7 || undefined,
        'seven robots online',
      );
      // A worker's shift starts after the server's warm-ups (a first request during them may wait for a plan of theirs).
      await until(
        async () =>
          ((await (await fetch(`${server.url}/api/health`)).json()) as { warmedUp: boolean }).warmedUp || undefined,
        'the server warmed up',
      );
      const health: number[] = [];
      for (let k = 0; k < 50; k++) {
        const t0 = performance.now();
        await (await fetch(`${server.url}/api/health`)).json();
        health.push(performance.now() - t0);
      }
      // The fleet manager's login may use skillflow/v1/#; nobody else listens on this topic.
      const ping = `skillflow/v1/bench/${process.pid}/ping`;
      let pong: (() => void) | undefined;
      let firstOrder: ((at: number) => void) | undefined;
      wire.on('message', (topic) => {
        if (topic === ping) return void pong?.();
        const f = firstOrder;
        firstOrder = undefined;
        f?.(performance.now());
      });
      await wire.subscribeAsync(ping);
      const mqttTrip: number[] = [];
      for (let k = 0; k < 50; k++) {
        const back = new Promise<void>((r) => (pong = r));
        const t0 = performance.now();
        await wire.publishAsync(ping, JSON.stringify({ k, at: Date.now() }));
        await back;
        mqttTrip.push(performance.now() - t0);
      }
      await wire.subscribeAsync('uagv/v2/+/+/order');
      const latencies: number[] = [];
      let failed = 0;
      for (const [i, text] of SESSION.entries()) {
        const ordered = new Promise<number>((resolve) => (firstOrder = resolve));
        const t0 = performance.now();
        const res = await fetch(`${server.url}/api/dialogue/worker-${i}/utterance`, {
          method: 'POST',
          headers: { 'content-type': 'application/json' },
          body: JSON.stringify({ text, lang: 'en' }),
        });
        const turn = (await res.json()) as { started?: { run: string | null }[]; replies?: { text: string }[] };
        const run = turn.started?.[0]?.run;
        if (!run) throw new Error(`'${text}' started no task: ${JSON.stringify(turn.replies)}`);
        latencies.push((await ordered) - t0);
        if (process.env['LATENCY_TRACE']) console.log(`    ${text.padEnd(48)} ${latencies.at(-1)!.toFixed(1)} ms`);
        const end = await until(async () => {
          const state = ((await (await fetch(`${server.url}/api/tasks/${run}`)).json()) as { state: string }).state;
          return ['done', 'failed', 'blocked', 'cancelled'].includes(state) ? state : undefined;
        }, `'${text}' to end`);
        if (end !== 'done') failed++;
      }
      if (traced.length) console.log(`    server spans, median ms after the span before: ${spanMedians(traced)}`);
      const ref = percentile(health, 50);
      return [
        { name: `HTTP round trip GET /api/health p50 (n=${health.length})`, value: ref, unit: 'ms' },
        {
          name: `raw MQTT round trip through the broker p50 (n=${mqttTrip.length})`,
          value: percentile(mqttTrip, 50),
          unit: 'ms',
        },
        {
          name: `utterance → first command p50 (n=${latencies.length}, ${failed} tasks not done)`,
          value: percentile(latencies, 50),
          unit: 'ms',
          reference: 'HTTP round trip',
          ratio: percentile(latencies, 50) / ref,
        },
        {
          name: 'utterance → first command p95',
          value: percentile(latencies, 95),
          unit: 'ms',
          reference: 'HTTP round trip',
          ratio: percentile(latencies, 95) / ref,
        },
        { name: 'utterance → first command max', value: Math.max(...latencies), unit: 'ms' },
      ] satisfies BenchRow[];
    } finally {
      await wire.endAsync(true);
      await fleet.stop();
      await server.stop();
    }
  },
};

export default suite;
