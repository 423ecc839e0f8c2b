// Execution over MQTT: command round trip (executor → robot service → FINISHED back) and sustained
// actions per second with 100 simulated robots, on the embedded broker and on Mosquitto, each next
// to the raw MQTT QoS 1 ping-pong on the same broker in the same run (the limit to approach).
import { kbOf } from '../../../packages/core/src/task/testing.ts';
import { percentile, type BenchRow, type BenchSuite } from '../../../scripts/bench-kit.ts';
import { FleetGateway } from '../src/execution/fleetGateway.ts';
import { startSimFleet } from '../src/fleet/simFleet.ts';
import { startEmbeddedBroker } from '../src/mqtt/broker.ts';
import { startMosquitto } from '../src/mqtt/mosquitto.ts';
import { pingPong } from './mqtt.bench.ts';

const ROBOTS = 100;

/** 100 stationary press robots, one per station, each with a part to press; presses take no time. */
function pressShop() {
  const locations = Array.from({ length: ROBOTS }, (_, i) => `S${i}: { position: [${i % 10}, ${Math.floor(i / 10)}] }`).join('\n');
  const parts = Array.from({ length: ROBOTS }, (_, i) => `part${i}: { concepts: [Part], properties: { location: S${i} } }`).join('\n');
  const robots = Array.from({ length: ROBOTS }, (_, i) => `p${String(i).padStart(3, '0')}: { concepts: [PressBot], location: S${i}, locations: [S${i}], properties: { manufacturer: Bench, durations: { press: 0 } } }`).join('\n');
  return kbOf({ concepts: 'Part: { parents: [Object, PressableEntity] }\nPressBot: { parents: [Robot, PressSkill] }\n', locations, instances: parts, robots });
}

async function measure(brokerUrl: string, label: string): Promise<BenchRow[]> {
  const kb = pressShop();
  const fleet = await startSimFleet({ kb, brokerUrl, speed: 1e9 });
  const gateway = await FleetGateway.connect(brokerUrl);
  try {
    await gateway.waitForRobots([...kb.getRobots()].map((r) => r.id), 30_000);
    const press = (i: number) => gateway.perform(`p${String(i).padStart(3, '0')}`, { skill: 'press', location: `S${i}`, inputs: { object: `part${i}` } });
    // Round trip of one command at a time, to one robot.
    const rtt: number[] = [];
    for (let k = 0; k < 230; k++) {
      const t0 = performance.now();
      const o = await press(0);
      if (o.outcome !== 'success') throw new Error(`press failed: ${o.outcome} ${o.detail ?? ''}`);
      if (k >= 30) rtt.push(performance.now() - t0);
    }
    // Sustained: every robot runs 10 presses back to back, all robots at once.
    const perRobot = 10;
    const t0 = performance.now();
    await Promise.all(Array.from({ length: ROBOTS }, async (_, i) => {
      for (let k = 0; k < perRobot; k++) await press(i);
    }));
    const seconds = (performance.now() - t0) / 1000;
    const raw = await pingPong(brokerUrl, { noDelay: true, rounds: 500, warmup: 50, maxMs: 20_000 });
    const rawP50 = percentile(raw, 50);
    const rawP99 = percentile(raw, 99);
    return [
      { name: `${label}: raw MQTT QoS 1 ping-pong p50`, value: rawP50, unit: 'ms' },
      { name: `${label}: command round trip p50 (order → FINISHED)`, value: percentile(rtt, 50), unit: 'ms', reference: 'raw ping-pong p50', ratio: percentile(rtt, 50) / rawP50 },
      { name: `${label}: command round trip p99`, value: percentile(rtt, 99), unit: 'ms', reference: 'raw ping-pong p99', ratio: percentile(rtt, 99) / rawP99 },
      { name: `${label}: sustained actions/s, ${ROBOTS} robots`, value: (ROBOTS * perRobot) / seconds, unit: 'actions/s', reference: 'raw ping-pongs/s on one pair', ratio: (ROBOTS * perRobot) / seconds / (1000 / rawP50) },
    ];
  } finally {
    await gateway.close();
    await fleet.stop();
  }
}

const suite: BenchSuite = {
  name: 'Execution over MQTT (100 simulated robots)',
  async run() {
    const rows: BenchRow[] = [];
    const embedded = await startEmbeddedBroker();
    try {
      rows.push(...(await measure(embedded.url, 'embedded')));
    } finally {
      await embedded.close();
    }
    const mosquitto = await startMosquitto();
    try {
      rows.push(...(await measure(mosquitto.url, 'mosquitto')));
    } finally {
      await mosquitto.stop();
    }
    return rows;
  },
};

export default suite;
