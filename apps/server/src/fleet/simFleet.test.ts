// The whole simulated fleet of models/mrk40: coming online (retained connection + factsheet for a
// late subscriber), the same on a real Mosquitto, and the `sim-robots` command in-process and as
// a child process ended by SIGINT. Real brokers and processes; everything is torn down.
import { spawn } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { afterEach, describe, expect, it } from 'vitest';
import { startEmbeddedBroker } from '../mqtt/broker.ts';
import { freePort, startMosquitto } from '../mqtt/mosquitto.ts';
import type { Connection, Factsheet, State } from '../mqtt/vda5050.ts';
import { readSkillflowExtension } from './factsheet.ts';
import { runSimRobotsCommand, startSimFleet } from './simFleet.ts';
import { action, FleetProbe, MRK40_DIR, oneNodeOrder, printed, statusOf } from './testHelpers.ts';

const MODELS = MRK40_DIR;
const SIM_FLEET = fileURLToPath(new URL('./simFleet.ts', import.meta.url));
const ALL = ['Storage', 'YuMiCell', 'KukaCell', 'Workplace', 'Shipping'];
const DRONE_ZONE = ['Storage', 'YuMiCell', 'KukaCell', 'Workplace'];

/** Skills and their locations per robot, as robots.yaml (+ concepts.yaml) define them (thesis Table 4). */
const EXPECTED: Record<string, { manufacturer: string; skills: Record<string, string[]> }> = {
  MobiPick: { manufacturer: 'DFKI', skills: { grab: ALL, move: ALL, store: ALL } },
  YuMi: { manufacturer: 'ABB', skills: { glue: ['YuMiCell'], inspect: ['YuMiCell'] } },
  Mavic2: { manufacturer: 'DJI', skills: { grab: DRONE_ZONE, move: DRONE_ZONE, store: DRONE_ZONE } },
  Sawyer: { manufacturer: 'Rethink Robotics', skills: { grab: ['Shipping'] } },
  Kuka: { manufacturer: 'KUKA', skills: { inspect: ['KukaCell'] } },
  MiR_Toolbox: { manufacturer: 'DFKI', skills: { move: ALL, store: ALL } },
  Baxter: { manufacturer: 'Rethink Robotics', skills: { grab: ALL, move: ALL } },
};

const cleanups: Array<() => Promise<unknown>> = [];
afterEach(async () => {
  // Every cleanup runs even if one fails, so no broker or process outlives a failed test.
  let failure: unknown;
  for (const c of cleanups.splice(0).reverse()) await c().catch((e: unknown) => (failure ??= e));
  if (failure) throw failure;
});

async function lateProbe(url: string): Promise<FleetProbe> {
  const probe = await FleetProbe.connect(url);
  cleanups.push(() => probe.close());
  return probe;
}

async function expectFleetOnline(probe: FleetProbe): Promise<void> {
  for (const id of Object.keys(EXPECTED)) {
    await probe.waitFor((m) => m.topic === 'connection' && m.robot.serialNumber === id, 3000, `connection of ${id}`);
    await probe.waitFor((m) => m.topic === 'factsheet' && m.robot.serialNumber === id, 3000, `factsheet of ${id}`);
  }
  for (const [id, expected] of Object.entries(EXPECTED)) {
    const [connection] = probe.messages(id, 'connection');
    expect(connection!.robot).toEqual({ manufacturer: expected.manufacturer, serialNumber: id });
    expect((connection!.message as Connection).connectionState).toBe('ONLINE');
    const factsheet = probe.messages(id, 'factsheet')[0]!.message as Factsheet;
    const ext = readSkillflowExtension(factsheet)!;
    expect(Object.fromEntries(ext.skills.map((s) => [s.capability, [...s.locations].sort()]))).toEqual(
      Object.fromEntries(Object.entries(expected.skills).map(([c, l]) => [c, [...l].sort()])),
    );
    // One action type per skill except move (travel is nodes and edges), plus queries and predefined instant actions.
    const types = factsheet.protocolFeatures.agvActions.map((a) => a.actionType);
    const skillTypes = Object.keys(expected.skills).filter((c) => c !== 'move');
    expect(types.slice(0, skillTypes.length).sort()).toEqual(skillTypes.sort());
    expect(types.slice(skillTypes.length)).toEqual([
      'canPerform',
      'estimateDuration',
      'cancelOrder',
      'startPause',
      'stopPause',
      'stateRequest',
      'factsheetRequest',
    ]);
    const grab = factsheet.protocolFeatures.agvActions.find((a) => a.actionType === 'grab');
    if (grab)
      expect(grab.actionParameters?.map((p) => [p.key, p.valueDataType])).toEqual([
        ['object', 'STRING'],
        ['location', 'STRING'],
      ]);
  }
  const mavic = probe.messages('Mavic2', 'factsheet')[0]!.message as Factsheet;
  expect(mavic.typeSpecification.maxLoadMass).toBe(0.15);
  expect(readSkillflowExtension(mavic)).toMatchObject({
    payloadKg: 0.15,
    gripper: 'textile',
    skills: [
      { capability: 'move', secondsPerMetre: 0.25 },
      { capability: 'store', durationS: 4 },
      { capability: 'grab', durationS: 8 },
    ],
  });
  expect(probe.invalid).toEqual([]);
}

describe('simulated fleet', () => {
  it('comes online on the embedded broker: a late subscriber sees every retained connection and factsheet', async () => {
    const broker = await startEmbeddedBroker();
    cleanups.push(() => broker.close());
    const fleet = await startSimFleet({ scenarioDir: MODELS, brokerUrl: broker.url, log: () => {} });
    cleanups.push(() => fleet.stop());
    expect([...fleet.robots.keys()].sort()).toEqual(Object.keys(EXPECTED).sort());
    const probe = await lateProbe(broker.url);
    await expectFleetOnline(probe);
    expect(
      probe.received
        .filter((r) => r.valid?.topic === 'connection' || r.valid?.topic === 'factsheet')
        .every((r) => r.payload.length > 0),
    ).toBe(true);

    await fleet.stop();
    const after = await lateProbe(broker.url);
    for (const id of Object.keys(EXPECTED)) {
      const m = await after.waitFor((m) => m.topic === 'connection' && m.robot.serialNumber === id, 3000);
      expect((m.message as Connection).connectionState).toBe('OFFLINE');
    }
  });

  it('rejects unknown robots and faults for them', async () => {
    await expect(
      startSimFleet({ scenarioDir: MODELS, brokerUrl: 'mqtt://127.0.0.1:1', robots: ['R2D2'] }),
    ).rejects.toThrow(/no robot R2D2/);
    await expect(
      startSimFleet({ scenarioDir: MODELS, brokerUrl: 'mqtt://127.0.0.1:1', faults: { R2D2: [{ kind: 'fail' }] } }),
    ).rejects.toThrow(/unknown robot/);
    await expect(startSimFleet({ scenarioDir: '/nonexistent', brokerUrl: 'mqtt://127.0.0.1:1' })).rejects.toThrow(
      /cannot load scenario/,
    );
  });

  it('runs on a real Mosquitto: online, an order, and the last will after a dropped connection', async () => {
    const mosquitto = await startMosquitto();
    cleanups.push(() => mosquitto.stop());
    const fleet = await startSimFleet({ scenarioDir: MODELS, brokerUrl: mosquitto.url, speed: 100, log: () => {} });
    cleanups.push(() => fleet.stop());
    const probe = await lateProbe(mosquitto.url);
    await expectFleetOnline(probe);

    const sawyer = fleet.robots.get('Sawyer')!;
    const grab = action('grab', { object: 'Watch 0815' });
    await probe.sendOrder(sawyer.vda, oneNodeOrder('Shipping', [grab]));
    const done = await probe.state('Sawyer', (s: State) => statusOf(s, grab.actionId) === 'FINISHED');
    expect(done.errors).toEqual([]);

    fleet.injectFault('Sawyer', { kind: 'disconnect' });
    await probe.sendOrder(sawyer.vda, oneNodeOrder('Shipping', [action('grab', { object: 'Watch 0815' })]));
    await probe.waitFor(
      (m) =>
        m.topic === 'connection' &&
        m.robot.serialNumber === 'Sawyer' &&
        (m.message as Connection).connectionState === 'CONNECTIONBROKEN',
      5000,
    );
    const late = await lateProbe(mosquitto.url);
    const retained = await late.waitFor((m) => m.topic === 'connection' && m.robot.serialNumber === 'Sawyer', 3000);
    expect((retained.message as Connection).connectionState).toBe('CONNECTIONBROKEN');
  });
});

describe('simulated fleet after a broker crash', () => {
  it('reconnects and announces itself again (retained messages were lost with the broker)', async () => {
    const mosquitto = await startMosquitto();
    cleanups.push(() => mosquitto.stop());
    const fleet = await startSimFleet({
      scenarioDir: MODELS,
      brokerUrl: mosquitto.url,
      robots: ['Kuka'],
      log: () => {},
    });
    cleanups.push(() => fleet.stop());
    await mosquitto.restart();
    const probe = await lateProbe(mosquitto.url);
    const online = await probe.waitFor(
      (m) => m.topic === 'connection' && (m.message as Connection).connectionState === 'ONLINE',
      5000,
    );
    expect(online.robot.serialNumber).toBe('Kuka');
    await probe.waitFor((m) => m.topic === 'factsheet', 1000);
    const inspect = action('inspect', { object: 'Precise Clock A3' });
    await probe.sendOrder(fleet.robots.get('Kuka')!.vda, oneNodeOrder('KukaCell', [inspect]));
    await probe.state('Kuka', (s: State) => statusOf(s, inspect.actionId) === 'FINISHED', 5000);
  });
});

describe('skillflow sim-robots', () => {
  it('prints one line per robot, runs until aborted, then goes OFFLINE and returns 0', async () => {
    const broker = await startEmbeddedBroker();
    cleanups.push(() => broker.close());
    const out = printed((t) => t.split('\n').length >= 3);
    let err = '';
    const abort = new AbortController();
    const run = runSimRobotsCommand(
      [
        '--models',
        MODELS,
        '--broker',
        broker.url,
        '--speed',
        '50',
        '--fault',
        'Kuka:refuse',
        '--robot',
        'Kuka',
        '--robot',
        'YuMi',
      ],
      {
        stdout: (t) => out.write(t),
        stderr: (t) => (err += t),
        signal: abort.signal,
      },
    );
    cleanups.push(async () => {
      abort.abort();
      await run;
    });
    await Promise.race([out.ready, run]); // a run that ends early fails below, with what it printed
    expect(out.text).toBe(
      `Kuka: online as KUKA/Kuka at KukaCell (inspect) on ${broker.url}\n` +
        `YuMi: online as ABB/YuMi at YuMiCell (glue, inspect) on ${broker.url}\n`,
    );
    const probe = await lateProbe(broker.url);
    await probe.waitFor((m) => m.topic === 'connection' && m.robot.serialNumber === 'YuMi', 3000);
    abort.abort();
    expect(await run).toBe(0);
    expect(out.text).toMatch(/stopped 2 simulated robots\n$/);
    expect(err).toBe('');
    const offline = await probe.waitFor(
      (m) =>
        m.topic === 'connection' &&
        (m.message as Connection).connectionState === 'OFFLINE' &&
        m.robot.serialNumber === 'Kuka',
      3000,
    );
    expect(offline.robot.manufacturer).toBe('KUKA');
  });

  it('exits 2 on bad usage and 1 when the broker is unreachable', async () => {
    const io = { stdout: () => {}, stderr: () => {} };
    expect(await runSimRobotsCommand([], io)).toBe(2);
    expect(await runSimRobotsCommand(['--models', MODELS, '--speed', '0'], io)).toBe(2);
    expect(await runSimRobotsCommand(['--models', MODELS, '--fault', 'Kuka:explode'], io)).toBe(2);
    expect(await runSimRobotsCommand(['--models', MODELS, '--bogus'], io)).toBe(2);
    let err = '';
    const port = await freePort();
    expect(
      await runSimRobotsCommand(['--models', MODELS, '--broker', `mqtt://127.0.0.1:${port}`], {
        stdout: () => {},
        stderr: (t) => (err += t),
      }),
    ).toBe(1);
    expect(err).toMatch(/connection refused/);
  });

  it('as a process: SIGINT stops it cleanly (exit 0, retained OFFLINE)', async () => {
    const broker = await startEmbeddedBroker();
    cleanups.push(() => broker.close());
    const script = `const m = await import(${JSON.stringify(SIM_FLEET)}); process.exitCode = await m.runSimRobotsCommand(process.argv.slice(1));`;
    const child = spawn(
      process.execPath,
      [
        '--import',
        'tsx',
        '--input-type=module',
        '-e',
        script,
        '--',
        '--models',
        MODELS,
        '--broker',
        broker.url,
        '--robot',
        'Sawyer',
      ],
      {
        stdio: ['ignore', 'pipe', 'pipe'],
        cwd: fileURLToPath(new URL('../../../../', import.meta.url)),
      },
    );
    const exited = new Promise<number | null>((resolve) => child.once('exit', (code) => resolve(code)));
    cleanups.push(async () => {
      if (child.exitCode === null && child.signalCode === null) child.kill('SIGKILL');
      await exited;
    });
    const out = printed((t) => t.includes('\n'));
    let err = '';
    child.stdout.on('data', (d: Buffer) => out.write(d.toString()));
    child.stderr.on('data', (d: Buffer) => (err += d.toString()));
    await Promise.race([out.ready, exited]);
    expect(out.text, err).toMatch(/^Sawyer: online as Rethink Robotics\/Sawyer at Shipping \(grab\)/);
    child.kill('SIGINT');
    expect(await exited).toBe(0);
    expect(out.text).toContain('stopped 1 simulated robot\n');
    const probe = await lateProbe(broker.url);
    const m = await probe.waitFor((m) => m.topic === 'connection' && m.robot.serialNumber === 'Sawyer', 3000);
    expect((m.message as Connection).connectionState).toBe('OFFLINE');
  });
});
