// Load on the real server with the simulated fleet (issue 9): 30 workers talking at once (3 turns
// each, ending in a task) plus 10 tasks submitted at once, all carried out to the end; /api/health
// probed throughout. Then 5 utterances adopted back to back (each retrains the NLU engine, in its
// worker thread) while health is probed again. Every latency is also given against the same
// measurement on the idle server in this run.
import { cpSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { percentile, type BenchRow, type BenchSuite } from '../../../scripts/benchKit.ts';
import { startServer } from '../src/server.ts';
import { startSimFleet } from '../src/fleet/simFleet.ts';
import { loadScenarioDir } from '../src/scenario.ts';

const REPO = fileURLToPath(new URL('../../../', import.meta.url));
const SESSIONS = 30;
const TASKS = 10;

/** Probes GET /api/health every 20 ms until stopped; the latencies it saw. */
function probeHealth(url: string): { stop(): Promise<number[]> } {
  const times: number[] = [];
  let running = true;
  const loop = (async () => {
    while (running) {
      const t0 = performance.now();
      await fetch(`${url}/api/health`);
      times.push(performance.now() - t0);
      await new Promise((r) => setTimeout(r, 20));
    }
  })();
  return {
    stop: async () => {
      running = false;
      await loop;
      return times;
    },
  };
}

const suite: BenchSuite = {
  name: 'Load: 30 dialogue sessions × 3 turns + 10 tasks at once, health throughout',
  async run() {
    const models = mkdtempSync(join(tmpdir(), 'skillflow-load-'));
    cpSync(join(REPO, 'models/mrk40'), models, { recursive: true });
    const scenario = loadScenarioDir(models);
    if (!scenario.ok) throw new Error('scenario');
    const objects = scenario.value.kb
      .instancesOf('GraspableEntity')
      .filter((i) => scenario.value.kb.locationOf(i.id) === 'Storage')
      .map((i) => i.id);
    const started = await startServer({
      modelsDir: models,
      host: '127.0.0.1',
      port: 0,
      mqtt: { port: 0 },
      dataDir: mkdtempSync(join(tmpdir(), 'skillflow-load-data-')),
    });
    if (!started.ok) throw new Error(JSON.stringify(started.issues));
    const server = started.value;
    const fleet = await startSimFleet({
      scenarioDir: models,
      brokerUrl: server.brokerUrl,
      credentials: server.mqttCredentials!,
      speed: 400,
      log: () => {},
    });
    const post = (path: string, body: unknown) =>
      fetch(server.url + path, {
        method: 'POST',
        headers: { 'content-type': 'application/json' },
        body: JSON.stringify(body),
      });
    const turn = async (session: string, text: string) => {
      const t0 = performance.now();
      const r = (await (await post(`/api/dialogue/${session}/utterance`, { text, lang: 'en' })).json()) as {
        started: { run: string | null }[];
      };
      return { ms: performance.now() - t0, runs: r.started.map((s) => s.run!).filter(Boolean) };
    };
    const finished = async (ids: readonly string[]) => {
      for (;;) {
        const runs = (await (await fetch(`${server.url}/api/tasks`)).json()) as { id: string; state: string }[];
        const open = runs.filter(
          (r) => ids.includes(r.id) && !['done', 'failed', 'cancelled', 'blocked'].includes(r.state),
        );
        if (!open.length) return runs.filter((r) => ids.includes(r.id));
        await new Promise((r) => setTimeout(r, 50));
      }
    };
    try {
      for (let i = 0; i < 200; i++) {
        const robots = (await (await fetch(`${server.url}/api/robots`)).json()) as { online: boolean }[];
        if (robots.filter((r) => r.online).length === 7) break;
        await new Promise((r) => setTimeout(r, 25));
      }
      // Idle reference: health alone, and a three-turn conversation alone.
      const idleProbe = probeHealth(server.url);
      await new Promise((r) => setTimeout(r, 1000));
      const idleHealth = await idleProbe.stop();
      const idleTurns: number[] = [];
      for (let i = 0; i < 5; i++)
        for (const text of ['can you bring me something', 'yes', 'thanks'])
          idleTurns.push((await turn(`idle-${i}`, text)).ms);

      const probe = probeHealth(server.url);
      const t0 = performance.now();
      const turns: number[] = [];
      const runs: string[] = [];
      const talk = async (i: number) => {
        // Ask vaguely, confirm, name the part: the third turn starts bring_object.
        for (const text of ['can you bring me something', 'yes', `the ${objects[i % objects.length]}`]) {
          const r = await turn(`worker-${i}`, text);
          turns.push(r.ms);
          runs.push(...r.runs);
        }
      };
      const submit = async (i: number) => {
        const r = await post('/api/tasks', {
          task: 'bring_object',
          args: { object: objects[(i + SESSIONS) % objects.length] },
        });
        runs.push(((await r.json()) as { id: string }).id);
      };
      await Promise.all([
        ...Array.from({ length: SESSIONS }, (_, i) => talk(i)),
        ...Array.from({ length: TASKS }, (_, i) => submit(i)),
      ]);
      const ended = await finished(runs);
      const allDoneS = (performance.now() - t0) / 1000;
      const loadHealth = await probe.stop();
      const done = ended.filter((r) => r.state === 'done').length;

      // Adopting utterances retrains the NLU engine: off the event loop, health stays quick.
      const adoptProbe = probeHealth(server.url);
      for (let i = 0; i < 5; i++)
        await post('/api/dialogue/utterances/adopt', {
          text: `would you please fetch number ${i} of the Precise Clock A3`,
          lang: 'en',
          task: 'bring_object',
        });
      const adoptHealth = await adoptProbe.stop();

      const idleP50 = percentile(idleHealth, 50);
      const idleTurnP50 = percentile(idleTurns, 50);
      return [
        { name: 'idle: health p50', value: idleP50, unit: 'ms' },
        { name: 'idle: dialogue turn p50', value: idleTurnP50, unit: 'ms' },
        {
          name: `load: dialogue turn p50 (${SESSIONS} sessions × 3 turns)`,
          value: percentile(turns, 50),
          unit: 'ms',
          reference: 'idle turn p50',
          ratio: percentile(turns, 50) / idleTurnP50,
        },
        {
          name: 'load: dialogue turn p95',
          value: percentile(turns, 95),
          unit: 'ms',
          reference: 'idle turn p50',
          ratio: percentile(turns, 95) / idleTurnP50,
        },
        {
          name: 'load: health p50',
          value: percentile(loadHealth, 50),
          unit: 'ms',
          reference: 'idle health p50',
          ratio: percentile(loadHealth, 50) / idleP50,
        },
        {
          name: 'load: health max (should stay under 100 ms)',
          value: Math.max(...loadHealth),
          unit: 'ms',
          reference: 'idle health p50',
          ratio: Math.max(...loadHealth) / idleP50,
        },
        {
          name: `load: tasks done of ${runs.length} (${SESSIONS} by voice + ${TASKS} posted)`,
          value: done,
          unit: 'tasks',
        },
        { name: 'load: wall time until every task ended', value: allDoneS, unit: 's' },
        {
          name: 'adopt ×5 (retraining): health max',
          value: Math.max(...adoptHealth),
          unit: 'ms',
          reference: 'idle health p50',
          ratio: Math.max(...adoptHealth) / idleP50,
        },
      ] satisfies BenchRow[];
    } finally {
      await fleet.stop();
      await server.close();
    }
  },
};

export default suite;
