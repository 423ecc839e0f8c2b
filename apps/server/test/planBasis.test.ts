// "Try" and "run" plan alike when asked to (POST /api/plan {oracle}), say what they rest on, count
// the work already queued on busy robots, and learn skill usage from finished actions (kept in the
// store across restarts).
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { buildFleet, type Plan } from '@skillflow/core';
import { startServer, type RunningServer } from '../src/server.ts';
import { startSimFleet } from '../src/fleet/simFleet.ts';
import { startEmbeddedBroker } from '../src/mqtt/broker.ts';
import { FleetGateway } from '../src/execution/fleetGateway.ts';
import { Executor } from '../src/execution/executor.ts';
import type { ExecutionEvent } from '../src/execution/run.ts';
import { ExecutionStore } from '../src/execution/store.ts';
import { loadScenarioDir } from '../src/scenario.ts';
import { REPO } from './helpers.ts';
import { getJson, untilRun } from './runHelpers.ts';
import { until } from './support/until.ts';

const MODELS = join(REPO, 'models/mrk40');
const ALL = ['Baxter', 'Kuka', 'Mavic2', 'MiR_Toolbox', 'MobiPick', 'Sawyer', 'YuMi'];
const post = (url: string, body: unknown) =>
  fetch(url, { method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify(body) });

/** Until exactly `n` robots are online (also after one went offline). */
const online = (url: string, n: number) =>
  until(
    `exactly ${n} robots online at ${url}`,
    async () => (await getJson<{ online: boolean }[]>(`${url}/api/robots`)).filter((r) => r.online).length === n,
  );

describe('POST /api/plan: which oracle and robots, and the work queued on them', () => {
  let server: RunningServer;
  let fleet: Awaited<ReturnType<typeof startSimFleet>>;

  beforeAll(async () => {
    const r = await startServer({ modelsDir: MODELS, host: '127.0.0.1', port: 0, mqtt: { port: 0 } });
    if (!r.ok) throw new Error(JSON.stringify(r.issues));
    server = r.value;
    // Slow robots (real time), so that a run is still busy while another plan is made.
    fleet = await startSimFleet({
      scenarioDir: MODELS,
      brokerUrl: server.brokerUrl,
      speed: 1,
      log: () => {},
      ...(server.mqttCredentials ? { credentials: server.mqttCredentials } : {}),
    });
    await online(server.url, 7);
  }, 60_000);
  afterAll(async () => {
    await fleet?.stop();
    await server?.close();
  });

  it('plans with the model against all robots by default, with the fleet online when asked, and says so', async () => {
    const call = { task: 'inspect_object', args: { object: 'Watch 0815' } };
    const model = (await (await post(`${server.url}/api/plan`, call)).json()) as Plan;
    expect(model.basis.oracle).toBe('model');
    expect(model.basis.robots).toEqual(ALL);
    await fleet.robots.get('Kuka')!.stop();
    await online(server.url, 6);
    const tried = (await (await post(`${server.url}/api/plan`, { ...call, oracle: 'model' })).json()) as Plan;
    const run = (await (await post(`${server.url}/api/plan`, { ...call, oracle: 'fleet' })).json()) as Plan;
    // Try and run now differ — Kuka is offline — and each plan says why.
    expect(tried.basis.robots).toContain('Kuka');
    expect(run.basis).toMatchObject({ oracle: 'fleet' });
    expect(run.basis.robots).not.toContain('Kuka');
    expect(run.steps.some((s) => s.robot === 'Kuka')).toBe(false);
    const bad = await post(`${server.url}/api/plan`, { ...call, oracle: 'crystal ball' });
    expect(bad.status).toBe(400);
    expect(await bad.json()).toMatchObject({ code: 'bad_request', message: "'oracle' must be 'model' or 'fleet'" });
  }, 60_000);

  it('a robot busy with another run is as dear as the work queued on it', async () => {
    const { id } = (await (
      await post(`${server.url}/api/tasks`, { task: 'bring_object', args: { object: 'Precise Clock A3' } })
    ).json()) as { id: string };
    const busy = (
      await untilRun(server.url, id, ['running'], (r) => r.steps.some((s) => s.status === 'sent'))
    ).steps.find((s) => s.status === 'sent')!.robot;
    const plan = (await (
      await post(`${server.url}/api/plan`, {
        task: 'bring_object',
        args: { object: 'Crystalclear 40mm' },
        oracle: 'fleet',
      })
    ).json()) as Plan;
    expect(plan.basis.queuedS[busy!]).toBeGreaterThan(0);
    const used = plan.cost.perRobot.find((r) => r.robot === busy);
    if (used) expect(used.runtimeS).toBeGreaterThanOrEqual(plan.basis.queuedS[busy!]!);
    expect((await post(`${server.url}/api/tasks/${id}/cancel`, {})).status).toBe(200);
  }, 60_000);
});

describe('usage is learned from finished actions and kept', () => {
  it('each finished action counts for its skill, robot costs follow, and a new executor on the store knows it', async () => {
    const scenario = loadScenarioDir(MODELS);
    if (!scenario.ok) throw new Error('mrk40');
    const { kb, library, planner } = scenario.value;
    const path = join(mkdtempSync(join(tmpdir(), 'usage-run-')), 'mrk40.db');
    const broker = await startEmbeddedBroker();
    const fleet = await startSimFleet({ kb, brokerUrl: broker.url, speed: 400, log: () => {} });
    const gateway = await FleetGateway.connect(broker.url);
    const store = new ExecutionStore(path);
    try {
      await gateway.waitForRobots(ALL);
      let finished: () => void = () => {};
      const done = new Promise<void>((resolve) => (finished = resolve));
      const emit = (e: ExecutionEvent) => {
        if (e.type === 'task_state' && ['done', 'failed', 'blocked'].includes(e.state)) finished();
      };
      const executor = new Executor({ kb, library, planner, gateway, store, emit });
      const before = buildFleet(kb, executor.planContext('model').config!);
      const run = executor.submit({ task: 'bring_object', args: { object: 'Precise Clock A3' } });
      await done;
      expect(run.state).toBe('done');
      const learned = executor.usage.counts();
      const byskill = (skill: string) => run.steps.filter((s) => s.skill === skill && s.status === 'finished').length;
      for (const skill of new Set(run.steps.map((s) => s.skill))) expect(learned[skill]).toBe(byskill(skill));
      const config = executor.planContext('model').config!;
      for (const [skill, n] of Object.entries(learned))
        expect(config.usage[skill]).toBe((planner.usage[skill] ?? 0) + n);
      // Robot costs follow the learned demand.
      const after = buildFleet(kb, config);
      expect(after.map((r) => r.staticCost)).not.toEqual(before.map((r) => r.staticCost));
      store.close();
      const reopened = new ExecutionStore(path);
      expect(new Executor({ kb, library, planner, gateway, store: reopened }).usage.counts()).toEqual(learned);
      reopened.close();
    } finally {
      await gateway.close();
      await fleet.stop();
      await broker.close();
    }
  }, 60_000);
});
