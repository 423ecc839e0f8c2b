// MQTT QoS 1 command→status round trip on loopback: embedded Aedes vs Mosquitto (both with
// TCP_NODELAY on broker and clients), and embedded Aedes with Nagle left on as the comparison that
// shows why NODELAY matters (~88 ms per round trip, PROTOCOL-NOTES §2.4).
// The fleet client sends a real instantActions message; the robot client answers each one at once
// with a real state message. Strictly sequential: one command in flight at a time.
// Note: the embedded broker runs in this process, sharing the event loop with both clients, while
// Mosquitto is a separate process — part of any difference is that, not the broker.
//
// Then the command round trip of the product, as `skillflow serve` runs it (every client logged
// in with its own password, the shipped ACL deciding, the gateway on the embedded broker's
// in-process stream): FleetGateway.perform of a press on a simulated robot, from the call to the
// outcome, one at a time. Its reference is measured on the same broker with the same logins, the
// same QoS (0: orders and states go at QoS 0, VDA 5050 2.1 §6.2) and the same bytes: the order
// and states the product put on the wire, replayed by two bare mqtt.js clients that neither
// validate nor decide anything. The protocol needs one message more than a ping-pong by design:
// the robot reports the action RUNNING and then FINISHED (a fleet believes the end only of an
// action it saw under way), two states in the same tick, so the like-for-like reference answers
// the order with those two states. The one-reply QoS 0 and QoS 1 ping-pongs are shown too.
// The reference's fleet side connects as the gateway does (on the embedded broker, through its
// in-process stream). The robots run where robot services run, in a process of their own
// (`skillflow sim-robots`; the reference's bare robot likewise), and once more in the server's
// process, which shows what one event loop pays for both sides of every message. Product and
// references run in alternating blocks, so a busy neighbour on this shared machine slows both alike; the gateway is gone while a reference runs. Every robot, the product's and the
// references' (each on a login and topics of its own), is started once and stays up, idle while
// the other side measures: a robot process started per block would be measured before its JIT
// has warmed up (about 570 µs instead of 240 per round trip after 300 presses).
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Duplex } from 'node:stream';
import { kbOf } from '../../../packages/core/src/task/testing.ts';
import type { BenchRow, BenchSuite } from '../../../scripts/benchKit.ts';
import { percentile } from '../../../scripts/benchKit.ts';
import { FleetGateway } from '../src/execution/fleetGateway.ts';
import { startSimFleet } from '../src/fleet/simFleet.ts';
import { Acl, SHIPPED_ACL } from '../src/mqtt/acl.ts';
import { brokerAccess } from '../src/mqtt/auth.ts';
import { startEmbeddedBroker } from '../src/mqtt/broker.ts';
import { connectMqtt } from '../src/mqtt/client.ts';
import { CredentialBook, ensureMqttCredentials, type MqttCredentials } from '../src/mqtt/credentials.ts';
import { sampleMessages } from '../src/mqtt/fixtures.ts';
import { startMosquitto, writePasswordFile } from '../src/mqtt/mosquitto.ts';
import { buildTopic, type RobotId } from '../src/mqtt/vda5050.ts';
import { startBareRobot, startBareRobotProcess } from './bareRobot.ts';
import { startFleetProcess, writeScenario } from './fleetProcess.ts';

interface Login {
  readonly username: string;
  readonly password: string;
}

interface PingPongOptions {
  readonly noDelay: boolean;
  readonly rounds: number;
  readonly warmup: number;
  /** Stop early (fewer samples) rather than run unbounded. */
  readonly maxMs: number;
  /** QoS of both messages (and of both subscriptions); default 1. */
  readonly qos?: 0 | 1;
  /** The robot whose topics carry the ping-pong; default KIT/bench-01. */
  readonly robot?: RobotId;
  /** Logins on a broker that wants them: the fleet's and the robot's (username = its serialNumber). */
  readonly fleetLogin?: Login;
  readonly robotLogin?: Login;
  /**
   * What goes over the wire: the command (on the robot's `commandTopic`) and the replies the robot
   * sends at once, all on its `state` topic; a round ends with the last reply. Default: the sample
   * instantActions message answered by one sample state.
   */
  readonly exchange?: Exchange;
  /** The fleet side's connection, when it is not TCP (the embedded broker's in-process stream). */
  readonly fleetStream?: () => Duplex;
  /** Told the CPU time of this process per measured round, in µs. */
  readonly onCpu?: (us: number) => void;
  /** The robot side is already answering (started by the caller, maybe in a process of its own). */
  readonly answeredElsewhere?: boolean;
}

export interface Exchange {
  readonly commandTopic: 'order' | 'instantActions';
  readonly command: Buffer;
  readonly replies: readonly Buffer[];
}

/** Round-trip times in ms. */
export async function pingPong(url: string, o: PingPongOptions): Promise<number[]> {
  const robot = o.robot ?? { manufacturer: 'KIT', serialNumber: 'bench-01' };
  const samples = sampleMessages(robot);
  const { command, replies, commandTopic } = o.exchange ?? {
    command: Buffer.from(JSON.stringify(samples.instantActions)),
    replies: [Buffer.from(JSON.stringify(samples.state))],
    commandTopic: 'instantActions',
  };
  const qos = o.qos ?? 1;
  const cmdTopic = buildTopic(robot, commandTopic);
  const replyTopic = buildTopic(robot, 'state');
  const fleet = await connectMqtt(url, {
    noDelay: o.noDelay,
    reconnectPeriod: 0,
    ...o.fleetLogin,
    clientId: 'bench-fleet',
    ...(o.fleetStream ? { stream: o.fleetStream } : {}),
  });
  const agv = o.answeredElsewhere
    ? undefined
    : await startBareRobot({
        url,
        robot,
        ...(o.robotLogin ? { login: o.robotLogin } : {}),
        commandTopic,
        replies,
        qos,
        noDelay: o.noDelay,
      });
  try {
    let onReply: (() => void) | undefined;
    let pending = 0;
    fleet.on('message', () => {
      if (--pending === 0) onReply?.();
    });
    await fleet.subscribeAsync(replyTopic, { qos });

    const times: number[] = [];
    const deadline = performance.now() + o.maxMs;
    let cpu0 = process.cpuUsage();
    for (let i = 0; i < o.warmup + o.rounds && performance.now() < deadline; i++) {
      if (i === o.warmup) cpu0 = process.cpuUsage();
      const t0 = performance.now();
      pending = replies.length;
      const replied = new Promise<void>((resolve, reject) => {
        const timer = setTimeout(() => reject(new Error(`no reply within 5 s on ${url}`)), 5000);
        onReply = () => {
          clearTimeout(timer);
          resolve();
        };
      });
      await fleet.publishAsync(cmdTopic, command, { qos });
      await replied;
      if (i >= o.warmup) times.push(performance.now() - t0);
    }
    const cpu = process.cpuUsage(cpu0);
    if (times.length) o.onCpu?.((cpu.user + cpu.system) / times.length);
    return times;
  } finally {
    await Promise.all([fleet.endAsync(true), agv?.endAsync(true)]);
  }
}

async function onEmbedded(o: PingPongOptions): Promise<number[]> {
  const broker = await startEmbeddedBroker({ noDelay: o.noDelay });
  try {
    return await pingPong(broker.url, o);
  } finally {
    await broker.close();
  }
}

async function onMosquitto(o: PingPongOptions): Promise<number[]> {
  // Throws with the install command if mosquitto is missing: a bench must not silently skip.
  const broker = await startMosquitto({ tcpNoDelay: o.noDelay });
  try {
    return await pingPong(broker.url, o);
  } finally {
    await broker.stop();
  }
}

/** A small press shop: presses take no time, so a round trip is all messaging and checking. */
const PRESSES = 4;
const PRESS_IDS = Array.from({ length: PRESSES }, (_, i) => `press${i}`);
const PRESS_SHOP = {
  concepts: 'Part: { parents: [Object, PressableEntity] }\nPressBot: { parents: [Robot, PressSkill] }\n',
  locations: PRESS_IDS.map((_, i) => `S${i}: { position: [${i}, 0] }`).join('\n'),
  instances: PRESS_IDS.map((_, i) => `part${i}: { concepts: [Part], properties: { location: S${i} } }`).join('\n'),
  robots: PRESS_IDS.map(
    (id, i) =>
      `${id}: { concepts: [PressBot], location: S${i}, locations: [S${i}], properties: { manufacturer: Bench, durations: { press: 0 } } }`,
  ).join('\n'),
};
const PRESS_ROBOT: RobotId = { manufacturer: 'Bench', serialNumber: PRESS_IDS[0]! };
/** The references' robots: logins of their own, not in the press shop, serials as long as press0. */
const REFERENCE_IDS = ['press7', 'press8', 'press9'] as const;
const BLOCKS = 8;
const PER_BLOCK = 300;
/**
 * Every block connects anew (the gateway must be gone while a reference runs: it listens to every
 * robot's states), and a new connection is slow for a while: a gateway connected after another had
 * made 3,200 presses took 1,400–2,600 presses to come down from 400–670 to about 250 µs per round
 * trip (V8 re-learns the new client's and streams' object shapes), and a new reference client the
 * same. A running server has one connection for days: each block warms its own up this long, the
 * references' likewise.
 */
const WARMUP = 2500;
/** The first block warms up longer: V8 compiles the product's many functions fully only after thousands of calls. */
const FIRST_WARMUP = 4000;

interface Site {
  readonly url: string;
  readonly credentials: MqttCredentials;
  /** The embedded broker's in-process connection, for the gateway (as in `skillflow serve`). */
  readonly stream?: () => Duplex;
  /** Where the robots' passwords are, for `skillflow sim-robots --robot-credentials`. */
  readonly credentialsFile: string;
  /** The press shop as a scenario folder, for `skillflow sim-robots --models`. */
  readonly scenarioDir: string;
}

/**
 * Where the robot services run: in a process of their own, as `skillflow sim-robots` runs next to
 * `skillflow serve` (the figure the goal is about), or in the server's process, which shows what
 * the server's event loop pays for every message of both sides.
 */
type Placement = 'own process' | 'one process';

/** The product's round trips of one block (ms), and on the first call the order and states it sent. */
async function productBlock(
  site: Site,
  capture: boolean,
): Promise<{ times: number[]; cpuUs: number; exchange?: Exchange }> {
  const gateway = await FleetGateway.connect(site.url, {
    ...site.credentials.server,
    ...(site.stream ? { stream: site.stream } : {}),
  });
  const press = async () => {
    const o = await gateway.perform(PRESS_ROBOT.serialNumber, {
      skill: 'press',
      location: 'S0',
      inputs: { object: 'part0' },
    });
    if (o.outcome !== 'success') throw new Error(`press failed: ${o.outcome} ${o.detail ?? ''}`);
  };
  try {
    await gateway.waitForRobots(PRESS_IDS, 30_000);
    let exchange: Exchange | undefined;
    // The first press also asks the robot how long it takes (the answer is remembered).
    await press();
    if (capture) {
      // A listener of its own (the server's login may read both topics) records one command's bytes.
      const tap = await connectMqtt(site.url, { ...site.credentials.server, reconnectPeriod: 0 });
      const seen: { topic: string; payload: Buffer }[] = [];
      tap.on('message', (topic, payload) => seen.push({ topic, payload }));
      await tap.subscribeAsync([buildTopic(PRESS_ROBOT, 'order'), buildTopic(PRESS_ROBOT, 'state')], { qos: 0 });
      await press();
      // The order's two states: its action RUNNING, then FINISHED. Other states may come by too
      // (answers to the state requests the gateway sends when it connects), and are left out.
      const order = () => seen.find((m) => m.topic.endsWith('/order'));
      const withStatus = (status: string) => {
        const o = order();
        const id = o && (JSON.parse(o.payload.toString('utf8')) as { orderId: string }).orderId;
        return seen.find(
          (m) =>
            id !== undefined &&
            m.topic.endsWith('/state') &&
            m.payload.includes(`"orderId":"${id}"`) &&
            m.payload.includes(`"actionStatus":"${status}"`),
        );
      };
      const until = performance.now() + 2000;
      while (!withStatus('FINISHED') && performance.now() < until) await new Promise((r) => setImmediate(r));
      await tap.endAsync(true);
      const sent = order();
      const states = [withStatus('RUNNING'), withStatus('FINISHED')];
      if (!sent || !states[0] || !states[1])
        throw new Error(
          `expected an order, then its action RUNNING and FINISHED, saw ${seen.map((m) => m.topic).join(', ')}`,
        );
      exchange = { commandTopic: 'order', command: sent.payload, replies: [states[0].payload, states[1].payload] };
    }
    for (let k = 0; k < (capture ? FIRST_WARMUP : WARMUP); k++) await press();
    const times: number[] = [];
    const cpu0 = process.cpuUsage();
    for (let k = 0; k < PER_BLOCK; k++) {
      const t0 = performance.now();
      await press();
      times.push(performance.now() - t0);
    }
    const cpu = process.cpuUsage(cpu0);
    const cpuUs = (cpu.user + cpu.system) / PER_BLOCK;
    return exchange ? { times, cpuUs, exchange } : { times, cpuUs };
  } finally {
    await gateway.close();
  }
}

/**
 * The same bytes for a reference robot of its own (a serial of the same length, so that topics and
 * payloads keep their sizes): the product's robots stay up and warm between blocks, and must not
 * answer the reference's orders.
 */
function forRobot(exchange: Exchange, serial: string): Exchange {
  const swap = (b: Buffer) =>
    Buffer.from(b.toString('utf8').replaceAll(`"${PRESS_ROBOT.serialNumber}"`, `"${serial}"`));
  return { ...exchange, command: swap(exchange.command), replies: exchange.replies.map(swap) };
}

async function commandRoundTrip(broker: string, site: Site, placement: Placement): Promise<BenchRow[]> {
  const label = placement === 'own process' ? broker : `${broker}, robots in the server's process`;
  const product: number[] = [];
  const twoStates: number[] = [];
  /** Per block: the product's p50 over the like-for-like reference's p50 of the same block. */
  const paired: number[] = [];
  const oneState: number[] = [];
  const qos1: number[] = [];
  const productCpu: number[] = [];
  const twoStatesCpu: number[] = [];
  const ownProcess = placement === 'own process';
  // Started once and kept for every block, so that both sides' robots are as warm as the server.
  const fleet = ownProcess
    ? await startFleetProcess(site.scenarioDir, site.url, PRESSES, 1e9, ['--robot-credentials', site.credentialsFile])
    : await startSimFleet({
        kb: kbOf(PRESS_SHOP),
        brokerUrl: site.url,
        speed: 1e9,
        credentials: site.credentials,
        log: () => {},
      });
  const references: { stop(): Promise<void> }[] = [];
  try {
    const first = await productBlock(site, true);
    product.push(...first.times);
    productCpu.push(first.cpuUs);
    const exchange = first.exchange!;
    const finished = { ...exchange, replies: exchange.replies.slice(-1) };
    const kinds = [
      { serial: REFERENCE_IDS[0], exchange: exchange, qos: 0 as const, times: twoStates, cpu: twoStatesCpu },
      { serial: REFERENCE_IDS[1], exchange: finished, qos: 0 as const, times: oneState, cpu: [] as number[] },
      { serial: REFERENCE_IDS[2], exchange: finished, qos: 1 as const, times: qos1, cpu: [] as number[] },
    ].map((k) => ({
      ...k,
      exchange: forRobot(k.exchange, k.serial),
      robot: { ...PRESS_ROBOT, serialNumber: k.serial },
    }));
    for (const k of kinds) {
      const spec = {
        url: site.url,
        robot: k.robot,
        login: { username: k.serial, password: site.credentials.robots[k.serial]! },
        commandTopic: k.exchange.commandTopic,
        replies: k.exchange.replies,
        qos: k.qos,
        noDelay: true,
      };
      references.push(
        ownProcess
          ? await startBareRobotProcess(spec)
          : await startBareRobot(spec).then((c) => ({ stop: () => c.endAsync(true) })),
      );
    }
    for (let b = 0; b < BLOCKS; b++) {
      const block = b === 0 ? first : await productBlock(site, false);
      const ours = block.times;
      if (b > 0) {
        product.push(...ours);
        productCpu.push(block.cpuUs);
      }
      for (const k of kinds) {
        const times = await pingPong(site.url, {
          noDelay: true,
          rounds: PER_BLOCK,
          warmup: WARMUP,
          maxMs: 20_000,
          robot: k.robot,
          fleetLogin: site.credentials.server,
          // The same way in as the gateway's: on the embedded broker, its in-process stream.
          ...(site.stream ? { fleetStream: site.stream } : {}),
          qos: k.qos,
          exchange: k.exchange,
          answeredElsewhere: true,
          onCpu: (us) => k.cpu.push(us),
        });
        k.times.push(...times);
        if (k.times === twoStates) paired.push(percentile(ours, 50) / percentile(times, 50));
      }
    }
  } finally {
    await Promise.all([fleet.stop(), ...references.map((r) => r.stop())]);
  }
  const p50 = percentile(product, 50);
  const p99 = percentile(product, 99);
  const ref = {
    two: `${label}: raw QoS 0 order → 2 states p50`,
    one: `${label}: raw QoS 0 order → state p50`,
    qos1: `${label}: raw QoS 1 order → state p50`,
  };
  const n = `n=${product.length}`;
  return [
    { name: ref.two, value: percentile(twoStates, 50), unit: 'ms' },
    { name: ref.one, value: percentile(oneState, 50), unit: 'ms' },
    { name: ref.qos1, value: percentile(qos1, 50), unit: 'ms' },
    {
      name: `${label}: command round trip p50 (${n}), like for like`,
      value: p50,
      unit: 'ms',
      reference: ref.two,
      ratio: p50 / percentile(twoStates, 50),
    },
    {
      // The same ratio block by block (each product block against the reference block right after it):
      // how far it moves while this shared machine's load changes during the run.
      name: `${label}:   like for like, block by block: ${Math.min(...paired).toFixed(2)}–${Math.max(...paired).toFixed(2)}×, median`,
      value: percentile(paired, 50),
      unit: '×',
    },
    {
      name: `${label}: command round trip p50 against one reply`,
      value: p50,
      unit: 'ms',
      reference: ref.one,
      ratio: p50 / percentile(oneState, 50),
    },
    {
      name: `${label}: command round trip p50 against QoS 1`,
      value: p50,
      unit: 'ms',
      reference: ref.qos1,
      ratio: p50 / percentile(qos1, 50),
    },
    {
      name: `${label}:   CPU in this process per command round trip`,
      value: percentile(productCpu, 50),
      unit: 'µs',
      reference: `${label}: CPU per raw order → 2 states`,
      ratio: percentile(productCpu, 50) / percentile(twoStatesCpu, 50),
    },
    {
      name: `${label}: command round trip p99, like for like`,
      value: p99,
      unit: 'ms',
      reference: `${label}: raw QoS 0 order → 2 states p99`,
      ratio: p99 / percentile(twoStates, 99),
    },
  ];
}

/** The command round trip on both brokers, each set up as `skillflow serve` runs it. */
async function commandRoundTrips(): Promise<BenchRow[]> {
  const dir = mkdtempSync(join(tmpdir(), 'skillflow-bench-rtt-'));
  const credentialsFile = join(dir, 'press.robots.json');
  const ensured = ensureMqttCredentials(credentialsFile, [...PRESS_IDS, ...REFERENCE_IDS]);
  if (!ensured.ok) throw new Error(JSON.stringify(ensured.issues));
  const credentials = ensured.value;
  const acl = Acl.load();
  if (!acl.ok) throw new Error(JSON.stringify(acl.issues));
  const rows: BenchRow[] = [];
  const scenarioDir = writeScenario(PRESS_SHOP);
  const embedded = await startEmbeddedBroker({
    access: brokerAccess(new CredentialBook(credentials, credentialsFile), acl.value),
  });
  try {
    const site = { url: embedded.url, credentials, credentialsFile, scenarioDir, stream: embedded.connectInProcess };
    rows.push(...(await commandRoundTrip('embedded', site, 'own process')));
    rows.push(...(await commandRoundTrip('embedded', site, 'one process')));
  } finally {
    await embedded.close();
  }
  const passwordFile = join(dir, 'passwd');
  writePasswordFile(passwordFile, {
    [credentials.server.username]: credentials.server.password,
    ...credentials.robots,
  });
  const mosquitto = await startMosquitto({ passwordFile, aclFile: SHIPPED_ACL });
  try {
    const site = { url: mosquitto.url, credentials, credentialsFile, scenarioDir };
    rows.push(...(await commandRoundTrip('mosquitto', site, 'own process')));
    rows.push(...(await commandRoundTrip('mosquitto', site, 'one process')));
  } finally {
    await mosquitto.stop();
  }
  return rows;
}

const suite: BenchSuite = {
  name: 'MQTT round trips (loopback): raw, and the command round trip against it',
  async run(): Promise<BenchRow[]> {
    const fast = { noDelay: true, rounds: 2000, warmup: 200, maxMs: 60_000 };
    // ~88 ms per round with Nagle: 40 rounds ≈ 4 s is enough to show the stall.
    const nagle = { noDelay: false, rounds: 40, warmup: 3, maxMs: 15_000 };

    const mosq = await onMosquitto(fast);
    const emb = await onEmbedded(fast);
    const embNagle = await onEmbedded(nagle);

    const mosqP50 = percentile(mosq, 50);
    const mosqP99 = percentile(mosq, 99);
    const embP50 = percentile(emb, 50);
    const embP99 = percentile(emb, 99);
    const nagleP50 = percentile(embNagle, 50);
    const names = {
      mosqP50: `mosquitto NODELAY p50 (n=${mosq.length})`,
      mosqP99: `mosquitto NODELAY p99 (n=${mosq.length})`,
      embP50: `embedded NODELAY p50 (n=${emb.length})`,
      embP99: `embedded NODELAY p99 (n=${emb.length})`,
    };
    return [
      { name: names.mosqP50, value: mosqP50, unit: 'ms' },
      { name: names.mosqP99, value: mosqP99, unit: 'ms' },
      { name: names.embP50, value: embP50, unit: 'ms', reference: names.mosqP50, ratio: embP50 / mosqP50 },
      { name: names.embP99, value: embP99, unit: 'ms', reference: names.mosqP99, ratio: embP99 / mosqP99 },
      {
        name: `embedded Nagle on p50 (n=${embNagle.length})`,
        value: nagleP50,
        unit: 'ms',
        reference: names.embP50,
        ratio: nagleP50 / embP50,
      },
      {
        name: `embedded Nagle on p99 (n=${embNagle.length})`,
        value: percentile(embNagle, 99),
        unit: 'ms',
        reference: names.embP99,
        ratio: percentile(embNagle, 99) / embP99,
      },
      ...(await commandRoundTrips()),
    ];
  },
};

export default suite;
