// The same transport suite against the embedded Aedes broker and a real Mosquitto, plus
// broker-specific lifecycle tests. Real brokers and sockets, no mocks; everything is torn down.
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import net from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import tls from 'node:tls';
import { Aedes } from 'aedes';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { startEmbeddedBroker } from './broker.ts';
import { connectMqtt, MqttConnectError, type ConnectMqttOptions, type MqttClient } from './client.ts';
import { sampleMessages } from './fixtures.ts';
import { startMosquitto } from './mosquitto.ts';
import { selfSignedCert, waitForEvent, waitForMessage } from './testHelpers.ts';
import { buildTopic, TOPIC_PUBLISH, topicFilter, validateIncoming } from './vda5050.ts';

interface RunningBroker {
  readonly url: string;
  stop(): Promise<void>;
}

const brokers: Array<{ name: string; start: () => Promise<RunningBroker> }> = [
  {
    name: 'embedded Aedes',
    start: async () => {
      const b = await startEmbeddedBroker();
      return { url: b.url, stop: b.close };
    },
  },
  {
    name: 'Mosquitto',
    start: async () => {
      const m = await startMosquitto();
      return { url: m.url, stop: m.stop };
    },
  },
];

let unique = 0;
/** A fresh robot id per test: retained messages must not leak between tests on a shared broker. */
const freshRobot = () => ({ manufacturer: 'KIT', serialNumber: `r${process.pid}-${++unique}` });

describe.each(brokers)('MQTT transport on $name', ({ start }) => {
  let broker: RunningBroker | undefined;
  const clients: MqttClient[] = [];
  const connect = async (options: ConnectMqttOptions = {}) => {
    const c = await connectMqtt(broker!.url, { reconnectPeriod: 0, ...options });
    clients.push(c);
    return c;
  };

  beforeAll(async () => {
    broker = await start();
  });
  afterAll(async () => {
    await Promise.all(clients.map((c) => c.endAsync(true)));
    await broker?.stop();
  });

  it('connects with MQTT 3.1.1', async () => {
    const c = await connect();
    expect(c.connected).toBe(true);
    expect(c.options.protocolVersion).toBe(4);
  });

  it('delivers QoS 1 publish/subscribe with the payload intact', async () => {
    const robot = freshRobot();
    const topic = buildTopic(robot, 'state');
    const sub = await connect();
    const pub = await connect();
    const got = waitForMessage(sub, (m) => m.topic === topic);
    await sub.subscribeAsync(topic, { qos: 1 });
    const { state } = sampleMessages(robot);
    await pub.publishAsync(topic, JSON.stringify(state), { qos: 1 });
    const m = await got;
    expect(m.packet.qos).toBe(1);
    expect(validateIncoming(m.topic, m.payload)).toEqual({ ok: true, robot, topic: 'state', message: state });
  });

  // How fast they are (TCP_NODELAY on both ends; Nagle stalls ≥ 40 ms) is measured by `npm run bench`
  // (apps/server/bench/mqtt.bench.ts, against Nagle on in the same run), not asserted on a shared machine.
  it('QoS 1 command→reply round trips: each reply answers its own command, in order', async () => {
    const robot = freshRobot();
    const cmd = buildTopic(robot, 'instantActions');
    const reply = buildTopic(robot, 'state');
    const fleet = await connect();
    const agv = await connect();
    agv.on('message', (_t, payload) => agv.publishAsync(reply, payload, { qos: 1 }).catch(() => {})); // may race the final endAsync
    await agv.subscribeAsync(cmd, { qos: 1 });
    await fleet.subscribeAsync(reply, { qos: 1 });
    const replies: string[] = [];
    fleet.on('message', (topic, payload) => topic === reply && replies.push(payload.toString()));
    for (let i = 0; i < 30; i++) {
      const back = waitForMessage(fleet, (m) => m.topic === reply && m.payload.toString() === String(i));
      await fleet.publishAsync(cmd, String(i), { qos: 1 });
      expect((await back).packet.qos).toBe(1);
    }
    // One reply per command, none lost or doubled, none overtaking another.
    expect(replies).toEqual(Array.from({ length: 30 }, (_, i) => String(i)));
  });

  it('keeps `connection` retained and delivers the CONNECTIONBROKEN last will when the socket dies', async () => {
    const robot = freshRobot();
    const topic = buildTopic(robot, 'connection');
    const { connection: online, brokenConnection } = sampleMessages(robot);
    const { qos, retain } = TOPIC_PUBLISH.connection;
    const agv = await connect({ will: { topic, payload: JSON.stringify(brokenConnection), qos, retain } });
    await agv.publishAsync(topic, JSON.stringify(online), { qos, retain });

    const fleet = await connect();
    const sawOnline = waitForMessage(fleet, (m) => m.topic === topic);
    await fleet.subscribeAsync(topic, { qos: 1 });
    const first = await sawOnline;
    expect(first.packet.retain).toBe(true); // retained copy, sent because we subscribed after the publish
    expect(validateIncoming(first.topic, first.payload)).toMatchObject({
      ok: true,
      message: { connectionState: 'ONLINE' },
    });

    const sawWill = waitForMessage(fleet, (m) => m.topic === topic);
    agv.stream.destroy(); // no DISCONNECT packet: the broker must publish the will
    const will = await sawWill;
    expect(validateIncoming(will.topic, will.payload)).toMatchObject({
      ok: true,
      message: { connectionState: 'CONNECTIONBROKEN' },
    });

    // The will replaced the retained ONLINE for anyone subscribing later.
    const late = await connect();
    const sawRetained = waitForMessage(late, (m) => m.topic === topic);
    await late.subscribeAsync(topic, { qos: 1 });
    const retained = await sawRetained;
    expect(retained.packet.retain).toBe(true);
    expect(validateIncoming(retained.topic, retained.payload)).toMatchObject({
      ok: true,
      message: { connectionState: 'CONNECTIONBROKEN' },
    });
  });

  it('shows a retained factsheet to a subscriber that arrives later', async () => {
    const robot = freshRobot();
    const topic = buildTopic(robot, 'factsheet');
    const { factsheet } = sampleMessages(robot);
    const agv = await connect();
    const { qos, retain } = TOPIC_PUBLISH.factsheet; // QoS 0: no ack to wait for …
    await agv.publishAsync(topic, JSON.stringify(factsheet), { qos, retain });
    // … so use a QoS 1 publish on the same connection as a barrier: brokers handle one
    // connection's packets in order, hence the factsheet is stored once this PUBACK is back.
    await agv.publishAsync(buildTopic(robot, 'state'), 'barrier', { qos: 1 });
    await agv.endAsync();

    const fleet = await connect();
    const got = waitForMessage(fleet, (m) => m.topic === topic);
    await fleet.subscribeAsync(topicFilter({ manufacturer: robot.manufacturer, topic: 'factsheet' }), { qos: 0 });
    const m = await got;
    expect(m.packet.retain).toBe(true);
    const r = validateIncoming(m.topic, m.payload);
    expect(r.ok && r.topic === 'factsheet' && r.message.protocolFeatures.agvActions.map((a) => a.actionType)).toContain(
      'glue',
    );
  });

  it('rejects a connection to a closed port with connection_refused', async () => {
    const port = await new Promise<number>((resolve) => {
      const s = net.createServer().listen(0, '127.0.0.1', () => {
        const p = (s.address() as net.AddressInfo).port;
        s.close(() => resolve(p));
      });
    });
    await expect(connectMqtt(`mqtt://127.0.0.1:${port}`, { connectTimeout: 3000 })).rejects.toMatchObject({
      code: 'connection_refused',
    });
  });
});

describe('embedded broker lifecycle and auth', () => {
  it('close() ends clients and releases the port', async () => {
    const broker = await startEmbeddedBroker();
    const c = await connectMqtt(broker.url, { reconnectPeriod: 0 });
    const half = net.connect({ host: '127.0.0.1', port: broker.port }); // connected, never sends CONNECT
    half.on('error', () => {});
    try {
      const closed = waitForEvent(c, 'close');
      await new Promise((r) => half.once('connect', r));
      await broker.close();
      await closed;
      await new Promise<void>((resolve, reject) => {
        const s = net.createServer().once('error', reject);
        s.listen(broker.port, '127.0.0.1', () => s.close(() => resolve()));
      });
      await expect(connectMqtt(broker.url, { connectTimeout: 3000 })).rejects.toMatchObject({
        code: 'connection_refused',
      });
    } finally {
      await c.endAsync(true);
      half.destroy();
      await broker.close(); // idempotent
    }
  });

  it('passes username/password (options or URL) and maps a refusal to bad_credentials', async () => {
    const broker = await startEmbeddedBroker({
      aedes: {
        authenticate: (_client, username, password, done) => {
          const ok = username === 'arm-01' && password?.toString() === 's3cret';
          done(ok ? null : Object.assign(new Error('bad login'), { returnCode: 4 }), ok);
        },
      },
    });
    try {
      const a = await connectMqtt(broker.url, { username: 'arm-01', password: 's3cret', reconnectPeriod: 0 });
      const b = await connectMqtt(broker.url.replace('mqtt://', 'mqtt://arm-01:s3cret@'), { reconnectPeriod: 0 });
      expect(a.connected && b.connected).toBe(true);
      await Promise.all([a.endAsync(), b.endAsync()]);
      const err = await connectMqtt(broker.url, { username: 'arm-01', password: 'nope', reconnectPeriod: 0 }).catch(
        (e: unknown) => e,
      );
      expect(err).toBeInstanceOf(MqttConnectError);
      expect(err).toMatchObject({ code: 'bad_credentials' });
    } finally {
      await broker.close();
    }
  });

  it('rejects unsupported URLs as data', async () => {
    await expect(connectMqtt('ws://127.0.0.1:1')).rejects.toMatchObject({ code: 'unsupported_protocol' });
    await expect(connectMqtt('not a url')).rejects.toMatchObject({ code: 'bad_url' });
  });
});

describe('mqtts:// with ca/cert/key', () => {
  const dir = mkdtempSync(join(tmpdir(), 'skillflow-tls-'));
  let server: tls.Server | undefined;
  let aedes: Aedes | undefined;
  let port = 0;
  const clientAuthorized: boolean[] = [];
  let cert = '';
  let key = '';

  beforeAll(async () => {
    // Self-signed cert valid for 127.0.0.1, used as server cert, client cert and CA.
    const files = selfSignedCert(dir);
    cert = readFileSync(files.certFile, 'utf8');
    key = readFileSync(files.keyFile, 'utf8');
    aedes = await Aedes.createBroker();
    server = tls.createServer({ key, cert, ca: cert, requestCert: true, rejectUnauthorized: false }, (socket) => {
      clientAuthorized.push(socket.authorized);
      socket.setNoDelay(true);
      aedes!.handle(socket);
    });
    await new Promise<void>((r) => server!.listen(0, '127.0.0.1', () => r()));
    port = (server.address() as net.AddressInfo).port;
  });
  afterAll(async () => {
    await new Promise<void>((r) => (aedes ? aedes.close(() => r()) : r()));
    await new Promise<void>((r) => (server ? server.close(() => r()) : r()));
    rmSync(dir, { recursive: true, force: true });
  });

  it('connects over TLS with a CA and a client certificate', async () => {
    const c = await connectMqtt(`mqtts://127.0.0.1:${port}`, { tls: { ca: cert, cert, key }, reconnectPeriod: 0 });
    try {
      const got = waitForMessage(c, (m) => m.topic === 'uagv/v2/KIT/tls/state');
      await c.subscribeAsync('uagv/v2/KIT/tls/state', { qos: 1 });
      await c.publishAsync('uagv/v2/KIT/tls/state', 'x', { qos: 1 });
      await got;
      expect(clientAuthorized.at(-1)).toBe(true); // the server verified our client certificate
    } finally {
      await c.endAsync(true);
    }
  });

  it('refuses an untrusted server certificate with tls_error', async () => {
    await expect(
      connectMqtt(`mqtts://127.0.0.1:${port}`, { reconnectPeriod: 0, connectTimeout: 5000 }),
    ).rejects.toMatchObject({ code: 'tls_error' });
  });
});

describe('Mosquitto harness', () => {
  it('restart() kills and restarts on the same port; a reconnecting client comes back', async () => {
    const m = await startMosquitto();
    const c = await connectMqtt(m.url, { reconnectPeriod: 100 });
    try {
      await c.subscribeAsync('uagv/v2/KIT/restart/state', { qos: 1 });
      const offline = waitForEvent(c, 'close');
      const back = offline.then(() => waitForEvent(c, 'connect', 10_000));
      // The client resubscribes on its own after the reconnect; the broker's SUBACK says it took it.
      const resubscribed = back.then(() => waitForEvent(c, 'packetreceive', 10_000, (p) => p.cmd === 'suback'));
      await m.restart();
      await resubscribed;
      // The new broker process delivers to the resubscribed client.
      const got = waitForMessage(c, (msg) => msg.topic === 'uagv/v2/KIT/restart/state');
      const pub = await connectMqtt(m.url, { reconnectPeriod: 0 });
      await pub.publishAsync('uagv/v2/KIT/restart/state', 'hello', { qos: 1 });
      expect((await got).payload.toString()).toBe('hello');
      await pub.endAsync();
    } finally {
      await c.endAsync(true);
      await m.stop();
    }
    await expect(connectMqtt(m.url, { connectTimeout: 3000 })).rejects.toMatchObject({ code: 'connection_refused' });
  });

  it('says what to install when the binary is missing', async () => {
    const err = await startMosquitto({ binary: '/nonexistent/mosquitto' }).catch((e: unknown) => e as Error);
    expect(err).toBeInstanceOf(Error);
    expect((err as Error).message).toContain('apt-get install mosquitto');
    expect((err as Error).message).toContain('brew install mosquitto');
  });

  it('fails with the broker log when mosquitto cannot start', async () => {
    const err = await startMosquitto({ aclFile: '/nonexistent/acl' }).catch((e: unknown) => e as Error);
    expect((err as Error).message).toMatch(/mosquitto exited/);
  });
});
