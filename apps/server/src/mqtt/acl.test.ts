// The shipped Mosquitto ACL (config/mosquitto/acl) on a real Mosquitto with a password file:
// robots (username = serialNumber) write only their own status topics and read only their own commands.
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { connectMqtt, type MqttClient } from './client.ts';
import { startMosquitto, writePasswordFile, type MosquittoHandle } from './mosquitto.ts';
import { recordMessages, waitForMessage } from './testHelpers.ts';
import { buildTopic, topicFilter } from './vda5050.ts';

const ACL = fileURLToPath(new URL('../../config/mosquitto/acl', import.meta.url));
const r1 = { manufacturer: 'KIT', serialNumber: 'AMR-0001' };
const r2 = { manufacturer: 'KIT', serialNumber: 'AMR-0002' };
const passwords = { skillflow: 'master-pw', [r1.serialNumber]: 'pw-1', [r2.serialNumber]: 'pw-2' };

describe('Mosquitto ACL for robots', () => {
  const dir = mkdtempSync(join(tmpdir(), 'skillflow-acl-'));
  let broker: MosquittoHandle | undefined;
  const clients: MqttClient[] = [];
  const login = async (username: string, password = passwords[username]) => {
    const c = await connectMqtt(broker!.url, {
      username,
      ...(password === undefined ? {} : { password }),
      reconnectPeriod: 0,
      connectTimeout: 5000,
    });
    clients.push(c);
    return c;
  };

  beforeAll(async () => {
    const passwordFile = join(dir, 'passwd');
    writePasswordFile(passwordFile, passwords);
    broker = await startMosquitto({ aclFile: ACL, passwordFile });
  });
  afterAll(async () => {
    await Promise.all(clients.map((c) => c.endAsync(true)));
    await broker?.stop();
    rmSync(dir, { recursive: true, force: true });
  });

  it("lets a robot publish its own state but not another robot's", async () => {
    const fleet = await login('skillflow');
    const seen = recordMessages(fleet);
    await fleet.subscribeAsync(topicFilter({ topic: 'state' }), { qos: 1 });
    const agv = await login(r1.serialNumber);

    // MQTT 3.1.1 has no negative PUBACK: the broker acks and silently drops the forbidden publish.
    await agv.publishAsync(buildTopic(r2, 'state'), 'forged', { qos: 1 });
    const own = waitForMessage(fleet, (m) => m.topic === buildTopic(r1, 'state'));
    await agv.publishAsync(buildTopic(r1, 'state'), 'mine', { qos: 1 });
    // Published after the forged one on the same connection and delivered in order (MQTT §4.6):
    // had the broker routed the forged one, it would be here by now.
    await own;
    expect(seen.map((m) => [m.topic, m.payload.toString()])).toEqual([[buildTopic(r1, 'state'), 'mine']]);
  });

  it('lets a robot publish its own connection, factsheet and visualization', async () => {
    const fleet = await login('skillflow');
    const seen = recordMessages(fleet);
    await fleet.subscribeAsync(topicFilter({ serialNumber: r1.serialNumber }), { qos: 1 });
    const agv = await login(r1.serialNumber);
    const topics = (['connection', 'factsheet', 'visualization'] as const).map((t) => buildTopic(r1, t));
    const last = waitForMessage(fleet, (m) => m.topic === topics.at(-1));
    for (const t of topics) await agv.publishAsync(t, 'x', { qos: 1 });
    await last;
    expect(seen.map((m) => m.topic)).toEqual(topics);
    await agv.publishAsync(topics[0]!, '', { qos: 1, retain: true }); // clear the retained test message
  });

  it('delivers orders and instant actions only to the robot they address', async () => {
    const fleet = await login('skillflow');
    const agv1 = await login(r1.serialNumber);
    const agv2 = await login(r2.serialNumber);
    const seen1 = recordMessages(agv1);
    // A wildcard subscription is accepted, but the broker filters every delivery through the ACL.
    await agv1.subscribeAsync(
      [topicFilter({ topic: 'order' }), topicFilter({ topic: 'instantActions' }), topicFilter({ topic: 'state' })],
      { qos: 1 },
    );
    const got2 = waitForMessage(agv2, (m) => m.topic === buildTopic(r2, 'order'));
    await agv2.subscribeAsync(buildTopic(r2, 'order'), { qos: 1 });

    await fleet.publishAsync(buildTopic(r2, 'order'), 'for r2', { qos: 1 });
    await fleet.publishAsync(buildTopic(r2, 'instantActions'), 'for r2', { qos: 1 });
    await agv2.publishAsync(buildTopic(r2, 'state'), 'r2 state', { qos: 1 }); // robots cannot read each other's state either
    expect((await got2).payload.toString()).toBe('for r2');
    const got1 = waitForMessage(agv1, (m) => m.topic === buildTopic(r1, 'instantActions'));
    await fleet.publishAsync(buildTopic(r1, 'instantActions'), 'for r1', { qos: 1 });
    // Every forbidden delivery was routed before 'for r1' was published (each publish above was
    // acknowledged first) and would reach agv1 ahead of it: none did.
    await got1;
    expect(seen1.map((m) => [m.topic, m.payload.toString()])).toEqual([[buildTopic(r1, 'instantActions'), 'for r1']]);
  });

  it('refuses anonymous clients and wrong passwords', async () => {
    await expect(connectMqtt(broker!.url, { reconnectPeriod: 0, connectTimeout: 5000 })).rejects.toMatchObject({
      code: expect.stringMatching(/^(not_authorized|bad_credentials)$/),
    });
    await expect(
      connectMqtt(broker!.url, {
        username: r1.serialNumber,
        password: 'wrong',
        reconnectPeriod: 0,
        connectTimeout: 5000,
      }),
    ).rejects.toMatchObject({ code: expect.stringMatching(/^(not_authorized|bad_credentials)$/) });
  });
});
