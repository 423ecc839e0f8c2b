// MQTT QoS 1 command→status round trip on loopback: embedded Aedes vs Mosquitto (both with
// TCP_NODELAY on broker and clients), and embedded Aedes with Nagle left on as the comparison that
// shows why NODELAY matters (~88 ms per round trip, PROTOCOL-NOTES §2.4).
// The fleet client sends a real instantActions message; the robot client answers each one at once
// with a real state message. Strictly sequential: one command in flight at a time.
// Note: the embedded broker runs in this process, sharing the event loop with both clients, while
// Mosquitto is a separate process — part of any difference is that, not the broker.
import type { BenchRow, BenchSuite } from '../../../scripts/benchKit.ts';
import { percentile } from '../../../scripts/benchKit.ts';
import { startEmbeddedBroker } from '../src/mqtt/broker.ts';
import { connectMqtt } from '../src/mqtt/client.ts';
import { sampleMessages } from '../src/mqtt/fixtures.ts';
import { startMosquitto } from '../src/mqtt/mosquitto.ts';
import { buildTopic, type RobotId } from '../src/mqtt/vda5050.ts';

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
}

/** Round-trip times in ms. */
export async function pingPong(url: string, o: PingPongOptions): Promise<number[]> {
  const robot = o.robot ?? { manufacturer: 'KIT', serialNumber: 'bench-01' };
  const samples = sampleMessages(robot);
  const command = Buffer.from(JSON.stringify(samples.instantActions));
  const reply = Buffer.from(JSON.stringify(samples.state));
  const qos = o.qos ?? 1;
  const cmdTopic = buildTopic(robot, 'instantActions');
  const replyTopic = buildTopic(robot, 'state');
  const common = { noDelay: o.noDelay, reconnectPeriod: 0 } as const;
  const fleet = await connectMqtt(url, { ...common, ...o.fleetLogin, clientId: 'bench-fleet' });
  const agv = await connectMqtt(url, { ...common, ...o.robotLogin, clientId: 'bench-agv' });
  try {
    // Errors only when the connection is ended after the last round; nothing to report then.
    agv.on('message', () => agv.publishAsync(replyTopic, reply, { qos }).catch(() => {}));
    await agv.subscribeAsync(cmdTopic, { qos });
    let onReply: (() => void) | undefined;
    fleet.on('message', () => onReply?.());
    await fleet.subscribeAsync(replyTopic, { qos });

    const times: number[] = [];
    const deadline = performance.now() + o.maxMs;
    for (let i = 0; i < o.warmup + o.rounds && performance.now() < deadline; i++) {
      const t0 = performance.now();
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
    return times;
  } finally {
    await Promise.all([fleet.endAsync(true), agv.endAsync(true)]);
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

const suite: BenchSuite = {
  name: 'MQTT QoS 1 round trip (loopback)',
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
    ];
  },
};

export default suite;
