// Execution over MQTT, on the embedded broker and on Mosquitto, each set up as `skillflow serve`
// runs it: every client logs in with its own name and password, and the shipped ACL decides what
// it may publish and receive (the embedded broker's hooks; Mosquitto's password file and acl_file).
// (The command round trip, one command at a time against raw MQTT, is measured in mqtt.bench.ts.)
// - sustained actions/s with 100 simulated robots: every robot runs presses back to back, all at
//   once; the robots are `skillflow sim-robots` in a process of their own, as in use. Measured
//   after a warm-up run of the same load (a process just started runs its first thousands of
//   actions in the interpreter), so it is the rate the fleet keeps up, not its start. Also the
//   server's CPU time per action — what one free core could sustain, whatever else runs here.
// - the same robots through the executor, as `skillflow serve` runs tasks: 100 runs at once (one
//   per press robot, each a task of 20 presses in a row), planned, persisted in the execution
//   store on disk (each order's ids committed before it goes out), effects applied to the KB.
//   FLEET_NODE_ARGS (e.g. "--cpu-prof --cpu-prof-dir=/tmp/prof") goes to the fleet process's node.
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Duplex } from 'node:stream';
import { DEFAULT_PLANNER_CONFIG, type KnowledgeBase } from '@skillflow/core';
import { kbOf, libraryOf } from '../../../packages/core/src/task/testing.ts';
import { percentile, type BenchRow, type BenchSuite } from '../../../scripts/benchKit.ts';
import { Executor } from '../src/execution/executor.ts';
import { FleetGateway } from '../src/execution/fleetGateway.ts';
import type { ExecutionEvent } from '../src/execution/run.ts';
import { ExecutionStore } from '../src/execution/store.ts';
import { Acl, SHIPPED_ACL } from '../src/mqtt/acl.ts';
import { brokerAccess } from '../src/mqtt/auth.ts';
import { startEmbeddedBroker } from '../src/mqtt/broker.ts';
import { CredentialBook, ensureMqttCredentials, type MqttCredentials } from '../src/mqtt/credentials.ts';
import { startMosquitto, writePasswordFile } from '../src/mqtt/mosquitto.ts';
import { startFleetProcess, writeScenario } from './fleetProcess.ts';
import { pingPong } from './mqtt.bench.ts';

const ROBOTS = 100;
/** Presses per robot in the warm-up run, then in the measured one. */
const WARMUP_PER_ROBOT = 20;
const PER_ROBOT = 100;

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
/** Presses per run through the executor. */
const PRESSES = 20;
/** A task of PRESSES presses in a row on the part the caller names, where it lies. */
const PRESS_TASK = [
  'id: press_part',
  'nodes:',
  '  start: { type: entry, callable: true, parameters: { part: { type: object, concepts: [PressableEntity] } }, next: locate }',
  '  locate: { type: computation, steps: [{ set: A, value: part.location }], next: p0 }',
  ...Array.from(
    { length: PRESSES },
    (_, k) =>
      `  p${k}: { type: robot, skill: press, location: $A, inputs: { object: part }, next: ${k + 1 < PRESSES ? `p${k + 1}` : 'done'} }`,
  ),
  '  done: { type: end }',
].join('\n');

/** One run per robot through the executor, all at once, until every one is done; returns seconds and server CPU µs per action. */
async function throughExecutor(kb: KnowledgeBase, gateway: FleetGateway, rounds: number) {
  const store = new ExecutionStore(join(mkdtempSync(join(tmpdir(), 'skillflow-bench-store-')), 'press.db'));
  let ended = 0;
  let failure: string | undefined;
  let allEnded = () => {};
  const emit = (e: ExecutionEvent) => {
    if (e.type !== 'task_state' || !['done', 'failed', 'blocked'].includes(e.state)) return;
    if (e.state !== 'done') failure ??= `a press run ended ${e.state}: ${e.reason ?? ''}`;
    if (++ended === ROBOTS) allEnded();
  };
  const library = libraryOf(kb, { press_part: PRESS_TASK });
  const executor = new Executor({ kb, library, planner: DEFAULT_PLANNER_CONFIG, gateway, store, emit });
  let last = { seconds: 0, cpuUs: 0 };
  try {
    for (let r = 0; r < rounds; r++) {
      ended = 0;
      const all = new Promise<void>((resolve) => (allEnded = resolve));
      const cpu0 = process.cpuUsage();
      const t0 = performance.now();
      for (let i = 0; i < ROBOTS; i++) executor.submit({ task: 'press_part', args: { part: `part${i}` } });
      await all;
      if (failure) throw new Error(failure);
      const cpu = process.cpuUsage(cpu0);
      last = { seconds: (performance.now() - t0) / 1000, cpuUs: (cpu.user + cpu.system) / (ROBOTS * PRESSES) };
    }
  } finally {
    store.close();
  }
  return last;
}

interface Site {
  readonly label: string;
  readonly brokerUrl: string;
  readonly scenarioDir: string;
  readonly credentials: MqttCredentials;
  readonly credentialsFile: string;
  /** The embedded broker's in-process connection, for the gateway (as in `skillflow serve`). */
  readonly stream?: () => Duplex;
}

async function measure(site: Site): Promise<BenchRow[]> {
  const { label, brokerUrl, scenarioDir, credentials, stream } = site;
  const kb = kbOf(PRESS_SHOP);
  const gateway = await FleetGateway.connect(brokerUrl, { ...credentials.server, ...(stream ? { stream } : {}) });
  const press = (i: number) =>
    gateway.perform(ids[i]!, { skill: 'press', location: `S${i}`, inputs: { object: `part${i}` } });
  try {
    // The reference: a raw QoS 1 ping-pong on robot p000's own topics, logged in as the server and as p000.
    const ping = {
      noDelay: true,
      rounds: 1000,
      warmup: 200,
      maxMs: 20_000,
      robot: { manufacturer: 'Bench', serialNumber: ids[0]! },
      fleetLogin: credentials.server,
      robotLogin: { username: ids[0]!, password: credentials.robots[ids[0]!]! },
    } as const;
    const rawP50 = percentile(await pingPong(brokerUrl, ping), 50);

    // Sustained: the fleet as its own process; every robot runs its presses back to back.
    const fleet = await startFleetProcess(scenarioDir, brokerUrl, ROBOTS, 1e9, [
      '--robot-credentials',
      site.credentialsFile,
    ]);
    const run = (perRobot: number) =>
      Promise.all(
        ids.map(async (_, i) => {
          for (let k = 0; k < perRobot; k++) {
            const o = await press(i);
            if (o.outcome !== 'success') throw new Error(`press failed: ${o.outcome} ${o.detail ?? ''}`);
          }
        }),
      );
    let seconds: number;
    let serverCpuUs: number;
    let fleetCpuS: number;
    let executed: { seconds: number; cpuUs: number };
    try {
      await gateway.waitForRobots(ids, 30_000);
      await run(WARMUP_PER_ROBOT);
      const cpu0 = process.cpuUsage();
      const fleet0 = fleet.cpuSeconds();
      const t0 = performance.now();
      await run(PER_ROBOT);
      seconds = (performance.now() - t0) / 1000;
      const cpu = process.cpuUsage(cpu0);
      serverCpuUs = (cpu.user + cpu.system) / (ROBOTS * PER_ROBOT);
      fleetCpuS = fleet.cpuSeconds() - fleet0;
      // The first round is the warm-up.
      executed = await throughExecutor(kb, gateway, 2);
    } finally {
      await fleet.stop();
    }
    const actionsPerS = (ROBOTS * PER_ROBOT) / seconds;
    return [
      { name: `${label}: raw MQTT QoS 1 ping-pong p50`, value: rawP50, unit: 'ms' },
      {
        name: `${label}: sustained actions/s, ${ROBOTS} robots (sim-robots process)`,
        value: actionsPerS,
        unit: 'actions/s',
        reference: 'raw QoS 1 ping-pongs/s on one pair',
        ratio: actionsPerS / (1000 / rawP50),
      },
      {
        name: `${label}:   server CPU per action (one core's worth: ${Math.round(1e6 / serverCpuUs)}/s)`,
        value: serverCpuUs,
        unit: 'µs',
      },
      { name: `${label}:   robot fleet CPU per action`, value: (fleetCpuS * 1e6) / (ROBOTS * PER_ROBOT), unit: 'µs' },
      {
        name: `${label}: through the executor, actions/s (${ROBOTS} runs × ${PRESSES} presses, store on disk)`,
        value: (ROBOTS * PRESSES) / executed.seconds,
        unit: 'actions/s',
        reference: 'sustained actions/s (gateway only)',
        ratio: (ROBOTS * PRESSES) / executed.seconds / actionsPerS,
      },
      {
        name: `${label}:   server CPU per action through the executor`,
        value: executed.cpuUs,
        unit: 'µs',
      },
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
    // The robots' logins, as serve writes them next to its database; sim-robots reads the file.
    const credentialsFile = join(scenarioDir, 'press.robots.json');
    const ensured = ensureMqttCredentials(credentialsFile, ids);
    if (!ensured.ok) throw new Error(JSON.stringify(ensured.issues));
    const credentials = ensured.value;
    const acl = Acl.load();
    if (!acl.ok) throw new Error(JSON.stringify(acl.issues));
    const site = { scenarioDir, credentials, credentialsFile };

    const embedded = await startEmbeddedBroker({
      access: brokerAccess(new CredentialBook(credentials, credentialsFile), acl.value),
    });
    try {
      rows.push(
        ...(await measure({ ...site, label: 'embedded', brokerUrl: embedded.url, stream: embedded.connectInProcess })),
      );
    } finally {
      await embedded.close();
    }
    const passwordFile = join(scenarioDir, 'passwd');
    writePasswordFile(passwordFile, {
      [credentials.server.username]: credentials.server.password,
      ...credentials.robots,
    });
    const mosquitto = await startMosquitto({ passwordFile, aclFile: SHIPPED_ACL });
    try {
      rows.push(...(await measure({ ...site, label: 'mosquitto', brokerUrl: mosquitto.url })));
    } finally {
      await mosquitto.stop();
    }
    return rows;
  },
};

export default suite;
