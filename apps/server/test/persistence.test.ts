// Nothing lost on restart: the server is killed with SIGKILL in the middle of a task and started
// again on the same data folder; the task finishes, no action is sent twice, the KB is right.
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { connectMqtt, type MqttClient } from '../src/mqtt/client.ts';
import { startMosquitto, writePasswordFile } from '../src/mqtt/mosquitto.ts';
import { ensureMqttCredentials, type MqttCredentials } from '../src/mqtt/credentials.ts';
import { loadScenarioDir } from '../src/scenario.ts';
import { SHIPPED_ACL } from '../src/mqtt/acl.ts';
import { startSimFleet } from '../src/fleet/simFleet.ts';
import { REPO, startServe } from './helpers.ts';
import { untilReady, untilRun } from './runHelpers.ts';
import { until } from './support/until.ts';

/**
 * Mosquitto as a factory would run it: no anonymous clients, the shipped ACL, one password per
 * robot and one for the server, all from the credentials file the server and sim-robots read.
 */
async function securedMosquitto(): Promise<{
  broker: Awaited<ReturnType<typeof startMosquitto>>;
  credentials: MqttCredentials;
  file: string;
}> {
  const dir = mkdtempSync(join(tmpdir(), 'skillflow-mosq-auth-'));
  const scenario = loadScenarioDir(join(REPO, 'models/mrk40'));
  if (!scenario.ok) throw new Error('scenario');
  const file = join(dir, 'mrk40.robots.json');
  const c = ensureMqttCredentials(
    file,
    [...scenario.value.kb.getRobots()].map((r) => r.id as string),
  );
  if (!c.ok) throw new Error(JSON.stringify(c.issues));
  const passwordFile = join(dir, 'passwd');
  writePasswordFile(passwordFile, { [c.value.server.username]: c.value.server.password, ...c.value.robots });
  const broker = await startMosquitto({ passwordFile, aclFile: SHIPPED_ACL });
  return { broker, credentials: c.value, file };
}

interface RunView {
  state: string;
  reason: string | null;
  steps: { key: string; status: string }[];
}

describe('server crash (SIGKILL) mid-task, robots and server logged in to Mosquitto with the shipped ACL', () => {
  let mosquitto: Awaited<ReturnType<typeof startMosquitto>>;
  let fleet: Awaited<ReturnType<typeof startSimFleet>>;
  let listener: MqttClient;
  let credentialsFile: string;
  const orders = new Map<string, number>();

  beforeAll(async () => {
    const secured = await securedMosquitto();
    mosquitto = secured.broker;
    credentialsFile = secured.file;
    fleet = await startSimFleet({
      scenarioDir: join(REPO, 'models/mrk40'),
      brokerUrl: mosquitto.url,
      credentials: secured.credentials,
      speed: 40,
    });
    listener = await connectMqtt(mosquitto.url, {
      clientId: 'order-listener',
      username: secured.credentials.server.username,
      password: secured.credentials.server.password,
    });
    await listener.subscribeAsync('uagv/v2/+/+/order', { qos: 1 });
    listener.on('message', (_t, p) => {
      const id = (JSON.parse(String(p)) as { orderId: string }).orderId;
      orders.set(id, (orders.get(id) ?? 0) + 1);
    });
  }, 60_000);

  afterAll(async () => {
    await listener?.endAsync();
    await fleet?.stop();
    await mosquitto?.stop();
  });

  it('resumes the task: confirmed actions are not sent again, the KB survives', async () => {
    const data = mkdtempSync(join(tmpdir(), 'skillflow-crash-'));
    const args = ['--broker', mosquitto.url, '--robot-credentials', credentialsFile, '--data', data];
    const first = await startServe(args);
    const get = async (url: string, path: string) => (await fetch(url + path)).json();
    await untilReady(first.url, 7);
    const res = await fetch(`${first.url}/api/tasks`, {
      method: 'POST',
      headers: { 'content-type': 'application/json' },
      body: JSON.stringify({ task: 'ship_object', args: { x: 'Watch 0815' } }),
    });
    const { id } = (await res.json()) as { id: string };
    // Kill while an action is in flight, after some were confirmed.
    await until(
      `run ${id} to have an action in flight after three were confirmed`,
      async () => {
        const before = (await get(first.url, `/api/tasks/${id}`)) as RunView;
        if (['done', 'failed', 'blocked'].includes(before.state))
          throw new Error(`ended before the crash: ${before.state} ${before.reason}`);
        return (
          before.steps.filter((s) => s.status === 'finished').length >= 3 &&
          before.steps.some((s) => s.status === 'sent')
        );
      },
      { everyMs: 20 },
    );
    first.child.kill('SIGKILL');
    await new Promise((r) => first.child.once('close', r));

    const second = await startServe(args);
    try {
      const after = await untilRun(second.url, id, ['done', 'failed', 'blocked'], () => true, { timeoutMs: 60_000 });
      expect(after.reason).toBeNull();
      expect(after.state).toBe('done');
      // Every step was sent under exactly one order id, and each order exactly once: nothing was
      // sent twice after the restart, neither under a new id nor again under its own.
      expect(orders.size).toBe(after.steps.length);
      expect([...orders.values()]).toEqual(after.steps.map(() => 1));
      const watch = (await get(second.url, `/api/kb/instances/${encodeURIComponent('Watch 0815')}`)) as {
        location: string;
      };
      expect(watch.location).toBe('Shipping');
    } finally {
      await second.stop();
    }
  }, 120_000);
});

describe('broker restart mid-task', () => {
  it('robot services and the server reconnect; the task finishes with no action lost or sent twice', async () => {
    const { broker: mosquitto, credentials, file } = await securedMosquitto();
    const fleet = await startSimFleet({
      scenarioDir: join(REPO, 'models/mrk40'),
      brokerUrl: mosquitto.url,
      credentials,
      speed: 40,
    });
    const server = await startServe(['--broker', mosquitto.url, '--robot-credentials', file, '--data', '']);
    const orders = new Map<string, number>();
    let listener: MqttClient | undefined;
    try {
      await untilReady(server.url, 7);
      const res = await fetch(`${server.url}/api/tasks`, {
        method: 'POST',
        headers: { 'content-type': 'application/json' },
        body: JSON.stringify({ task: 'bring_object', args: { object: 'Precise Clock B5' } }),
      });
      const { id } = (await res.json()) as { id: string };
      const atRestart = await untilRun(server.url, id, ['running'], (r) => r.steps.some((s) => s.status === 'sent'), {
        everyMs: 10,
      });
      await mosquitto.restart();
      const waiting = atRestart.steps.filter((s) => s.status === 'waiting').length;
      const inFlight = atRestart.steps.filter((s) => s.status === 'sent').length;
      // Count orders from here on: a step sent again would show up under a second order id.
      listener = await connectMqtt(mosquitto.url, {
        clientId: 'order-listener-2',
        username: credentials.server.username,
        password: credentials.server.password,
      });
      await listener.subscribeAsync('uagv/v2/+/+/order', { qos: 1 });
      listener.on('message', (_t, p) => {
        const oid = (JSON.parse(String(p)) as { orderId: string }).orderId;
        orders.set(oid, (orders.get(oid) ?? 0) + 1);
      });
      const run = await untilRun(server.url, id, ['done', 'failed', 'blocked'], () => true, { timeoutMs: 60_000 });
      expect(run.reason).toBeNull();
      expect(run.state).toBe('done');
      // Every step still waiting went out under one new order id, once; the one in flight maybe
      // again under its own id, never under a new one: resent until the robot's state shows it
      // (asyncapi.yaml, Reliability; how often depends on how late that state is), and a robot
      // ignores an exact repeat. What the worker would notice, an action run twice, is checked on
      // the robots: no robot took any order twice.
      const inFlightIds = new Set(atRestart.steps.filter((s) => s.status === 'sent').map((s) => s.orderId));
      const fresh = [...orders].filter(([oid]) => !inFlightIds.has(oid));
      expect(fresh.length).toBe(waiting);
      expect(fresh.every(([, n]) => n === 1)).toBe(true);
      expect(orders.size).toBeLessThanOrEqual(waiting + inFlight);
      const taken = [...fleet.robots.values()].flatMap((r) => r.takenOrders());
      expect(taken.length).toBe(new Set(taken).size);
      for (const oid of orders.keys()) expect(taken.filter((t) => t === oid)).toHaveLength(1);
      const part = (await (
        await fetch(`${server.url}/api/kb/instances/${encodeURIComponent('Precise Clock B5')}`)
      ).json()) as { location: string };
      expect(part.location).toBe('Workplace');
    } finally {
      await listener?.endAsync();
      await server.stop();
      await fleet.stop();
      await mosquitto.stop();
    }
  }, 120_000);
});
