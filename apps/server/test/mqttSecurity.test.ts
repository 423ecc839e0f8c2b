// Issue 9, MQTT rows, on the real server and its embedded broker: only clients with credentials get
// in, each robot speaks only for itself, only the server (and supervisors) command and resolve,
// garbage cannot replace a retained factsheet, and states that do not follow from an order the
// server sent are ignored.
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { loadScenarioDir } from '../src/scenario.ts';
import { startServer, type RunningServer } from '../src/server.ts';
import { connectMqtt, type MqttClient } from '../src/mqtt/client.ts';
import { buildTopic, createHeaderFactory } from '../src/mqtt/vda5050.ts';
import { FakeRobot } from './fakeRobot.ts';
import { REPO } from './helpers.ts';
import { until as waitUntil } from './support/until.ts';

const MODELS = join(REPO, 'models/mrk40');
const kb = (() => {
  const s = loadScenarioDir(MODELS);
  if (!s.ok) throw new Error('scenario');
  return s.value.kb;
})();
const MOBIPICK = { manufacturer: 'DFKI', serialNumber: 'MobiPick' };
const KUKA = { manufacturer: 'KUKA', serialNumber: 'Kuka' };

interface RunView {
  state: string;
  reason: string | null;
  steps: { key: string; robot: string; skill: string; status: string }[];
}

/** Resolves when the broker closes this client's connection (a forbidden publish does that). */
const closed = (c: MqttClient) => new Promise<void>((resolve) => c.once('close', () => resolve()));

describe('the embedded broker and the fleet', () => {
  let server: RunningServer;
  const clients: MqttClient[] = [];
  const login = async (username: string, password: string, clientId = `${username}-${clients.length}`) => {
    const c = await connectMqtt(server.brokerUrl, { clientId, username, password, reconnectPeriod: 0 });
    clients.push(c);
    return c;
  };
  const get = async <T>(path: string): Promise<T> => (await (await fetch(server.url + path)).json()) as T;
  const post = (path: string, body: unknown) =>
    fetch(server.url + path, {
      method: 'POST',
      headers: { 'content-type': 'application/json' },
      body: JSON.stringify(body),
    });
  const until = async <T>(what: () => Promise<T>, ok: (v: T) => boolean, label: string): Promise<T> =>
    waitUntil(label, async () => {
      const v = await what();
      return ok(v) ? { v } : undefined;
    }).then((x) => x.v);

  beforeAll(async () => {
    const r = await startServer({
      modelsDir: MODELS,
      host: '127.0.0.1',
      port: 0,
      mqtt: { port: 0 },
      dataDir: mkdtempSync(join(tmpdir(), 'skillflow-mqttsec-')),
    });
    if (!r.ok) throw new Error(JSON.stringify(r.issues));
    server = r.value;
  }, 30_000);
  afterAll(async () => {
    await Promise.all(clients.map((c) => c.endAsync(true)));
    await server?.close();
  });

  it('refuses clients without credentials, with a wrong password, or under a name not their own', async () => {
    const creds = server.mqttCredentials!;
    expect(server.mqttCredentialsFile).toMatch(/mrk40\.robots\.json$/);
    await expect(connectMqtt(server.brokerUrl, { clientId: 'anon', reconnectPeriod: 0 })).rejects.toMatchObject({
      code: 'bad_credentials',
    });
    await expect(
      connectMqtt(server.brokerUrl, { clientId: 'guess', username: 'MobiPick', password: 'wrong', reconnectPeriod: 0 }),
    ).rejects.toMatchObject({ code: 'bad_credentials' });
    await expect(
      connectMqtt(server.brokerUrl, {
        clientId: 'fake',
        username: 'Fake',
        password: creds.robots['MobiPick']!,
        reconnectPeriod: 0,
      }),
    ).rejects.toMatchObject({ code: 'bad_credentials' });
    // No robot of the scenario has joined from any of that.
    expect((await get<{ id: string }[]>('/api/robots')).map((r) => r.id)).not.toContain('Fake');
  });

  it('lets a robot publish only its own topics and receive only its own commands', async () => {
    const creds = server.mqttCredentials!;
    const kuka = await login('Kuka', creds.robots['Kuka']!);
    // Its own command topics, yes; everybody's or another robot's, no (SUBACK 0x80).
    expect(
      (await kuka.subscribeAsync([buildTopic(KUKA, 'order'), buildTopic(KUKA, 'instantActions')])).map((g) => g.qos),
    ).toEqual([0, 0]);
    for (const filter of [
      'uagv/v2/+/+/order',
      buildTopic(MOBIPICK, 'instantActions'),
      buildTopic(MOBIPICK, 'state'),
      'skillflow/v1/tasks/+/blocked',
      '#',
    ]) {
      await expect(kuka.subscribeAsync(filter), filter).rejects.toMatchObject({ packet: { granted: [128] } });
    }
    const headers = createHeaderFactory();
    // Each forbidden publish ends that client's connection; the server and everyone else go on.
    for (const [topic, payload] of [
      [buildTopic(MOBIPICK, 'state'), headers.stamp(MOBIPICK, 'state', {} as never)],
      [buildTopic(MOBIPICK, 'connection'), headers.stamp(MOBIPICK, 'connection', { connectionState: 'OFFLINE' })],
      [buildTopic(MOBIPICK, 'factsheet'), { garbage: true }],
      [
        buildTopic(MOBIPICK, 'instantActions'),
        headers.stamp(MOBIPICK, 'instantActions', {
          actions: [{ actionType: 'cancelOrder', actionId: 'x', blockingType: 'HARD' }],
        }),
      ],
      [buildTopic(KUKA, 'order'), {}],
      ['skillflow/v1/tasks/some-run/resolve', { action: 'abort' }],
      ['uagv/v2/DFKI/Ghost/factsheet', { garbage: true }],
    ] as const) {
      const c = await login('Kuka', creds.robots['Kuka']!);
      const gone = closed(c);
      c.publish(topic, JSON.stringify(payload), { qos: 1 });
      await gone;
    }
    expect((await fetch(`${server.url}/api/health`)).status).toBe(200);
  });

  it('keeps the real retained factsheet when garbage is published over it', async () => {
    const creds = server.mqttCredentials!;
    const robot = await FakeRobot.start(kb, 'MobiPick', server.brokerUrl, creds.robots['MobiPick']!);
    try {
      await until(
        () => get<{ id: string; online: boolean }[]>('/api/robots'),
        (rs) => rs.some((r) => r.id === 'MobiPick' && r.online),
        'MobiPick online',
      );
      // The robot's own broken software: accepted live (and dropped by the server), not retained.
      const own = await login('MobiPick', creds.robots['MobiPick']!, 'mobipick-broken');
      await own.publishAsync(buildTopic(MOBIPICK, 'factsheet'), '{"not":"a factsheet"}', { qos: 1, retain: true });
      await until(
        () => get<{ id: string; ignoredMessages: number }[]>('/api/robots'),
        (rs) => rs.find((r) => r.id === 'MobiPick')!.ignoredMessages > 0,
        'the garbage to be dropped',
      );
      const fleet = await login(creds.server.username, creds.server.password, 'late-subscriber');
      const retained = new Promise<{ skillflow?: { robotId?: string } }>((resolve) =>
        fleet.on('message', (t, p) => t === buildTopic(MOBIPICK, 'factsheet') && resolve(JSON.parse(String(p)))),
      );
      await fleet.subscribeAsync(buildTopic(MOBIPICK, 'factsheet'), { qos: 1 });
      expect((await retained).skillflow?.robotId).toBe('MobiPick');
    } finally {
      await robot.stop();
    }
  });

  it('ignores states that do not follow from the order it sent, and believes the ones that do', async () => {
    const creds = server.mqttCredentials!;
    // It reports itself away from the storage, so the plan's first order is a real travel there.
    const robot = await FakeRobot.start(kb, 'MobiPick', server.brokerUrl, creds.robots['MobiPick']!, 'Workplace');
    const ignored = async () =>
      (await get<{ id: string; ignoredMessages: number }[]>('/api/robots')).find((r) => r.id === 'MobiPick')!
        .ignoredMessages;
    try {
      await until(
        () => get<{ id: string; online: boolean }[]>('/api/robots'),
        (rs) => rs.some((r) => r.id === 'MobiPick' && r.online),
        'MobiPick online',
      );
      // The first travel and the first action of the run are each met with forged states first.
      const forgedKinds = new Set<string>();
      const forged = new Promise<void>((done) => {
        robot.onOrder = async (order) => {
          const node = order.nodes.at(-1)!;
          const action = node.actions[0];
          const kind = action ? 'action' : 'travel';
          if (forgedKinds.has(kind)) return false;
          forgedKinds.add(kind);
          const before = await ignored();
          const finished = (actionId: string) =>
            action ? [{ actionId, actionType: action.actionType, actionStatus: 'FINISHED' as const }] : [];
          // Another order's id, another action's id: not about this step at all.
          await robot.publish({
            orderId: 'not-an-order-we-sent',
            nodeStates: [],
            lastNodeId: node.nodeId,
            actionStates: finished(action?.actionId ?? ''),
          });
          if (action) await robot.publish({ orderId: order.orderId, actionStates: finished('another-action') });
          // Our order, but done without ever having been started (no WAITING/RUNNING action, no
          // node ahead, no driving): not believed.
          await robot.publish({
            orderId: order.orderId,
            nodeStates: [],
            lastNodeId: node.nodeId,
            actionStates: finished(action?.actionId ?? ''),
          });
          // A replay of an old state (old header id and time): ignored as well.
          await robot.publishRaw({
            ...robot.state,
            headerId: 0,
            timestamp: new Date(Date.now() - 60_000).toISOString(),
            version: '2.1.0',
            ...MOBIPICK,
            orderId: order.orderId,
          });
          await until(ignored, (n) => n >= before + 2, `the forged states of the ${kind} to be ignored`);
          const run = (await get<{ id: string }[]>('/api/tasks')).at(-1)!;
          const view = await get<RunView>(`/api/tasks/${run.id}`);
          const step = view.steps.find((s) => s.status === 'sent');
          expect(step?.skill === 'move').toBe(kind === 'travel');
          // Now honestly: accepted, under way, done.
          await robot.carryOut(order);
          if (forgedKinds.size === 2) done();
          return true;
        };
      });
      const res = await post('/api/tasks', { task: 'bring_object', args: { object: 'Precise Clock A3' } });
      expect(res.status).toBe(202);
      const { id } = (await res.json()) as { id: string };
      await forged;
      const run = await until(
        () => get<RunView>(`/api/tasks/${id}`),
        (r) => ['done', 'failed', 'blocked'].includes(r.state),
        'the run to end',
      );
      expect(run.reason).toBeNull();
      expect(run.state).toBe('done');
      expect(run.steps.every((s) => s.robot === 'MobiPick' && s.status === 'finished')).toBe(true);
    } finally {
      await robot.stop();
    }
  });

  it('takes transfer-of-control answers only from the server and supervisors', async () => {
    const creds = server.mqttCredentials!;
    const robot = await FakeRobot.start(kb, 'MobiPick', server.brokerUrl, creds.robots['MobiPick']!);
    try {
      await until(
        () => get<{ id: string; online: boolean }[]>('/api/robots'),
        (rs) => rs.some((r) => r.id === 'MobiPick' && r.online),
        'MobiPick online',
      );
      // The robot fails its first action: the run blocks for a decision.
      robot.onOrder = async (order) => {
        const a = order.nodes.at(-1)!.actions[0];
        if (!a) return false; // travel goes fine; the first action fails

        await robot.publish({
          orderId: order.orderId,
          nodeStates: [],
          lastNodeId: order.nodes.at(-1)!.nodeId,
          actionStates: [{ actionId: a.actionId, actionType: a.actionType, actionStatus: 'RUNNING' }],
          errors: [],
        });
        await robot.publish({
          actionStates: [{ actionId: a.actionId, actionType: a.actionType, actionStatus: 'FAILED' }],
          errors: [
            {
              errorType: 'actionFailed',
              errorLevel: 'WARNING',
              errorReferences: [{ referenceKey: 'actionId', referenceValue: a.actionId }],
            },
          ],
        });
        return true;
      };
      const { id } = (await (
        await post('/api/tasks', { task: 'bring_object', args: { object: 'Precise Clock B5' } })
      ).json()) as { id: string };
      await until(
        () => get<RunView>(`/api/tasks/${id}`),
        (r) => r.state === 'blocked',
        'the run to block',
      );
      const kuka = await login('Kuka', creds.robots['Kuka']!);
      const gone = closed(kuka);
      kuka.publish(`skillflow/v1/tasks/${id}/resolve`, JSON.stringify({ action: 'abort' }), { qos: 1 });
      await gone;
      expect((await get<RunView>(`/api/tasks/${id}`)).state).toBe('blocked');
      // The server's own user may (that is how the control room's software is configured by default).
      const fleet = await login(creds.server.username, creds.server.password, 'control');
      await fleet.publishAsync(`skillflow/v1/tasks/${id}/resolve`, JSON.stringify({ action: 'abort' }), { qos: 1 });
      expect(
        (
          await until(
            () => get<RunView>(`/api/tasks/${id}`),
            (r) => r.state !== 'blocked',
            'the abort',
          )
        ).state,
      ).toBe('failed');
    } finally {
      await robot.stop();
    }
  });
});
