// Execution over MQTT, on the embedded broker and on Mosquitto:
// - command round trip (executor → robot service → FINISHED back), one command at a time, next
//   to the raw MQTT QoS 1 ping-pong on the same broker in the same run (the limit to approach);
//   both pairs live in this process, so they are scheduled alike;
// - sustained actions/s with 100 simulated robots: every robot runs presses back to back, all at
//   once; the robots are `skillflow sim-robots` in a process of their own, as in use. Also the
//   server's CPU time per action — what one free core could sustain, whatever else runs here.
import type { Duplex } from 'node:stream';
import { kbOf } from '../../../packages/core/src/task/testing.ts';
import { percentile, type BenchRow, type BenchSuite } from '../../../scripts/benchKit.ts';
import { FleetGateway } from '../src/execution/fleetGateway.ts';
import { startSimFleet } from '../src/fleet/simFleet.ts';
import { startEmbeddedBroker } from '../src/mqtt/broker.ts';
import { startMosquitto } from '../src/mqtt/mosquitto.ts';
import { startFleetProcess, writeScenario } from './fleetProcess.ts';
import { pingPong } from './mqtt.bench.ts';

const ROBOTS = 100;
const PER_ROBOT = 20;

/** 100 stationary press robots, one per station, each with a part to press; presses take no time. */
const PRESS_SHOP = {
  concepts: 'Part: { parents: [Object, PressableEntity] }\nPressBot: { parents: [Robot, PressSkill] }\n',
  locations: Array.from({ length: ROBOTS }, (_, i) => `S${i}: { position: [${i % 10}, ${Math.floor(i / 10)}] }`).join(
    '\n',
  ),
  instances: Array.from(
    { length: ROBOTS },
    (_, i) => `part${i}: { concepts: [Part], properties: { location: S${i} } }`,
  ).join('\n'),
  robots: Array.from(
    { length: ROBOTS },
    (_, i) =>
      `p${String(i).padStart(3, '0')}: { concepts: [PressBot], location: S${i}, locations: [S${i}], properties: { manufacturer: Bench, durations: { press: 0 } } }`,
  ).join('\n'),
};
const ids = Array.from({ length: ROBOTS }, (_, i) => `p${String(i).padStart(3, '0')}`);

async function measure(
  brokerUrl: string,
  label: string,
  scenarioDir: string,
  stream?: () => Duplex,
): Promise<BenchRow[]> {
  const kb = kbOf(PRESS_SHOP);
  // As in `skillflow serve`: the gateway reaches an embedded broker through memory.
  const gateway = await FleetGateway.connect(brokerUrl, stream ? { stream } : {});
  const press = (i: number) =>
    gateway.perform(ids[i]!, { skill: 'press', location: `S${i}`, inputs: { object: `part${i}` } });
  try {
    // Round trip of one command at a time, to one robot of a fleet in this process.
    const local = await startSimFleet({ kb, brokerUrl, speed: 1e9, log: () => {} });
    const rtt: number[] = [];
    try {
      await gateway.waitForRobots(ids, 30_000);
      for (let k = 0; k < 530; k++) {
        const t0 = performance.now();
        const o = await press(0);
        if (o.outcome !== 'success') throw new Error(`press failed: ${o.outcome} ${o.detail ?? ''}`);
        if (k >= 30) rtt.push(performance.now() - t0);
      }
    } finally {
      await local.stop();
    }
    const raw = await pingPong(brokerUrl, { noDelay: true, rounds: 500, warmup: 50, maxMs: 20_000 });
    const rawP50 = percentile(raw, 50);
    const rawP99 = percentile(raw, 99);

    // Sustained: the fleet as its own process; every robot runs its presses back to back.
    const fleet = await startFleetProcess(scenarioDir, brokerUrl, ROBOTS, 1e9);
    let seconds: number;
    let serverCpuUs: number;
    let fleetCpuS: number;
    try {
      await gateway.waitForRobots(ids, 30_000);
      await Promise.all(ids.map((_, i) => press(i)));
      const cpu0 = process.cpuUsage();
      const fleet0 = fleet.cpuSeconds();
      const t0 = performance.now();
      await Promise.all(
        ids.map(async (_, i) => {
          for (let k = 0; k < PER_ROBOT; k++) {
            const o = await press(i);
            if (o.outcome !== 'success') throw new Error(`press failed: ${o.outcome} ${o.detail ?? ''}`);
          }
        }),
      );
      seconds = (performance.now() - t0) / 1000;
      const cpu = process.cpuUsage(cpu0);
      serverCpuUs = (cpu.user + cpu.system) / (ROBOTS * PER_ROBOT);
      fleetCpuS = fleet.cpuSeconds() - fleet0;
    } finally {
      await fleet.stop();
    }
    const actionsPerS = (ROBOTS * PER_ROBOT) / seconds;
    return [
      { name: `${label}: raw MQTT QoS 1 ping-pong p50`, value: rawP50, unit: 'ms' },
      {
        name: `${label}: command round trip p50 (order → FINISHED)`,
        value: percentile(rtt, 50),
        unit: 'ms',
        reference: 'raw ping-pong p50',
        ratio: percentile(rtt, 50) / rawP50,
      },
      {
        name: `${label}: command round trip p99`,
        value: percentile(rtt, 99),
        unit: 'ms',
        reference: 'raw ping-pong p99',
        ratio: percentile(rtt, 99) / rawP99,
      },
      {
        name: `${label}: sustained actions/s, ${ROBOTS} robots (sim-robots process)`,
        value: actionsPerS,
        unit: 'actions/s',
        reference: 'raw ping-pongs/s on one pair',
        ratio: actionsPerS / (1000 / rawP50),
      },
      {
        name: `${label}:   server CPU per action (one core's worth: ${Math.round(1e6 / serverCpuUs)}/s)`,
        value: serverCpuUs,
        unit: 'µs',
      },
      { name: `${label}:   robot fleet CPU per action`, value: (fleetCpuS * 1e6) / (ROBOTS * PER_ROBOT), unit: 'µs' },
    ];
  } finally {
    await gateway.close();
  }
}

const suite: BenchSuite = {
  name: 'Execution over MQTT (100 simulated robots)',
  async run() {
    const rows: BenchRow[] = [];
    const scenarioDir = writeScenario(PRESS_SHOP);
    const embedded = await startEmbeddedBroker();
    try {
      rows.push(...(await measure(embedded.url, 'embedded', scenarioDir, embedded.connectInProcess)));
    } finally {
      await embedded.close();
    }
    const mosquitto = await startMosquitto();
    try {
      rows.push(...(await measure(mosquitto.url, 'mosquitto', scenarioDir)));
    } finally {
      await mosquitto.stop();
    }
    return rows;
  },
};

export default suite;
