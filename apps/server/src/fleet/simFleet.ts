// The simulated fleet: one SimulatedRobot per robot of a scenario, all on one broker, plus the
// `skillflow sim-robots` command that runs it until SIGINT/SIGTERM. Developers run it next to
// `skillflow serve` to execute plans without hardware; tests start it in-process.
import { basename, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { formatIssue, type KnowledgeBase } from '@skillflow/core';
import { loadScenarioDir } from '../scenario.ts';
import type { Clock } from './clock.ts';
import { parseFaultSpec, type Fault } from './faults.ts';
import { SimulatedRobot, DEFAULT_SPEED } from './simRobot.ts';
import { defaultCredentialsPath, readMqttCredentials, type MqttCredentials } from '../mqtt/credentials.ts';
import { readTlsFiles } from '../mqtt/tlsFiles.ts';
import type { MqttTlsOptions } from '../mqtt/client.ts';

export const DEFAULT_BROKER_URL = 'mqtt://127.0.0.1:1883';
/** Where `skillflow serve` writes the robots' broker credentials by default (its data folder). */
const DEFAULT_DATA_DIR = '.data';

export interface SimFleetOptions {
  /** Scenario folder (models/<name>); or give `kb`. */
  readonly scenarioDir?: string;
  readonly kb?: KnowledgeBase;
  /** Default DEFAULT_BROKER_URL. */
  readonly brokerUrl?: string;
  /** Default DEFAULT_SPEED (20× faster than the robots' own estimates). */
  readonly speed?: number;
  /** Faults per robot id, armed from the start. */
  readonly faults?: Readonly<Record<string, readonly Fault[]>>;
  /** Only these robot ids; default all robots of the scenario. */
  readonly robots?: readonly string[];
  readonly clock?: Clock;
  readonly log?: (line: string) => void;
  readonly stateIntervalMs?: number;
  /** agvPosition.mapId; default the scenario folder's name, else "skillflow". */
  readonly mapId?: string;
  /** Broker logins: each robot uses its own entry (username = serialNumber); none = no password. */
  readonly credentials?: MqttCredentials;
  /** For mqtts:// brokers. */
  readonly tls?: MqttTlsOptions;
}

export interface SimFleet {
  readonly robots: ReadonlyMap<string, SimulatedRobot>;
  /** Arms a fault on one robot. Throws RangeError for a robot that is not in the fleet. */
  injectFault(robotId: string, fault: Fault): void;
  /** Removes the pending faults of one robot, or of all. */
  clearFaults(robotId?: string): void;
  /** Every robot publishes OFFLINE and disconnects. Idempotent. */
  stop(): Promise<void>;
}

/** Starts the robots; if one cannot connect, stops those already started and rejects. */
export async function startSimFleet(options: SimFleetOptions): Promise<SimFleet> {
  const kb = options.kb ?? loadKb(options.scenarioDir);
  const all = [...kb.getRobots()].map((r) => r.id as string);
  const unknown = (options.robots ?? []).filter((id) => !all.includes(id));
  if (unknown.length)
    throw new RangeError(`no robot ${unknown.join(', ')} in the scenario (robots: ${all.join(', ')})`);
  for (const id of Object.keys(options.faults ?? {}))
    if (!all.includes(id)) throw new RangeError(`fault for unknown robot '${id}'`);
  const ids = options.robots ?? all;
  const mapId = options.mapId ?? (options.scenarioDir ? basename(resolve(options.scenarioDir)) : 'skillflow');

  const robots = new Map<string, SimulatedRobot>();
  for (const robotId of ids) {
    robots.set(
      robotId,
      new SimulatedRobot({
        kb,
        robotId,
        brokerUrl: options.brokerUrl ?? DEFAULT_BROKER_URL,
        speed: options.speed ?? DEFAULT_SPEED,
        faults: options.faults?.[robotId] ?? [],
        mapId,
        ...(options.credentials?.robots[robotId] !== undefined
          ? { password: options.credentials.robots[robotId] }
          : {}),
        ...(options.tls ? { tls: options.tls } : {}),
        ...(options.clock ? { clock: options.clock } : {}),
        ...(options.log ? { log: options.log } : {}),
        ...(options.stateIntervalMs !== undefined ? { stateIntervalMs: options.stateIntervalMs } : {}),
      }),
    );
  }
  let stopping: Promise<void> | undefined;
  const stop = () => (stopping ??= Promise.all([...robots.values()].map((r) => r.stop())).then(() => {}));
  const started = await Promise.allSettled([...robots.values()].map((r) => r.start()));
  const failed = started.find((s): s is PromiseRejectedResult => s.status === 'rejected');
  if (failed) {
    await stop();
    throw failed.reason;
  }
  const robot = (id: string) => {
    const r = robots.get(id);
    if (!r) throw new RangeError(`no robot '${id}' in the fleet (robots: ${[...robots.keys()].join(', ')})`);
    return r;
  };
  return {
    robots,
    injectFault: (id, fault) => robot(id).injectFault(fault),
    clearFaults: (id) =>
      id === undefined
        ? robots.forEach((r) => {
            r.clearFaults();
          })
        : robot(id).clearFaults(),
    stop,
  };
}

function loadKb(dir: string | undefined): KnowledgeBase {
  if (dir === undefined) throw new TypeError('startSimFleet needs scenarioDir or kb');
  const scenario = loadScenarioDir(dir);
  if (!scenario.ok) throw new Error(`cannot load scenario ${dir}:\n${scenario.issues.map(formatIssue).join('\n')}`);
  return scenario.value.kb;
}

export interface CommandIo {
  readonly stdout?: (text: string) => void;
  readonly stderr?: (text: string) => void;
  /** Ends the command like SIGINT does (for tests and embedding). */
  readonly signal?: AbortSignal;
}

export const SIM_ROBOTS_USAGE = `Usage: skillflow sim-robots --models DIR [--broker URL] [--speed N] [--robot ID]… [--fault ROBOT:KIND[:SKILL[:OUTCOME]]]…
                            [--robot-credentials FILE | --data DIR] [--broker-ca FILE] [--broker-cert FILE --broker-key FILE]

Runs one simulated VDA 5050 robot service per robot of the scenario until SIGINT/SIGTERM.
  --broker URL   MQTT broker (default ${DEFAULT_BROKER_URL})
  --robot-credentials FILE
                 the robots' broker passwords; default ${DEFAULT_DATA_DIR}/<scenario>.robots.json, which
                 skillflow serve writes for its embedded broker (--data DIR: look in DIR instead)
  --speed N      simulated time runs N times faster than the robots' estimates (default ${DEFAULT_SPEED})
  --robot ID     only this robot (repeatable)
  --fault SPEC   arm a fault, e.g. Mavic2:fail:move:navigation_error, MobiPick:disconnect,
                 YuMi:hang:glue, Kuka:refuse (kinds: fail, disconnect, hang, refuse)
`;

function parseSimRobotsArgs(args: string[]) {
  return parseArgs({
    args,
    options: {
      models: { type: 'string' },
      broker: { type: 'string' },
      speed: { type: 'string' },
      robot: { type: 'string', multiple: true },
      fault: { type: 'string', multiple: true },
      'robot-credentials': { type: 'string' },
      data: { type: 'string' },
      'broker-ca': { type: 'string' },
      'broker-cert': { type: 'string' },
      'broker-key': { type: 'string' },
      help: { type: 'boolean', short: 'h' },
    },
    strict: true,
  }).values;
}

/** `skillflow sim-robots …`; resolves to the exit code: 0 after a clean stop, 1 on failure, 2 on bad usage. */
export async function runSimRobotsCommand(args: string[], io: CommandIo = {}): Promise<number> {
  const out = io.stdout ?? ((t: string) => void process.stdout.write(t));
  const err = io.stderr ?? ((t: string) => void process.stderr.write(t));
  let values: ReturnType<typeof parseSimRobotsArgs>;
  try {
    values = parseSimRobotsArgs(args);
  } catch (e) {
    err(`skillflow sim-robots: ${(e as Error).message}\n\n${SIM_ROBOTS_USAGE}`);
    return 2;
  }
  if (values.help) {
    out(SIM_ROBOTS_USAGE);
    return 0;
  }
  if (!values.models) {
    err(`skillflow sim-robots: --models DIR is required\n\n${SIM_ROBOTS_USAGE}`);
    return 2;
  }
  const speed = values.speed === undefined ? DEFAULT_SPEED : Number(values.speed);
  if (!(speed > 0) || !Number.isFinite(speed)) {
    err(`skillflow sim-robots: --speed must be a positive number, got '${values.speed}'\n`);
    return 2;
  }
  const faults: Record<string, Fault[]> = {};
  for (const spec of values.fault ?? []) {
    const f = parseFaultSpec(spec);
    if (!f.ok) {
      err(`skillflow sim-robots: ${f.message}\n`);
      return 2;
    }
    const list = faults[f.robot] ?? [];
    faults[f.robot] = list;
    list.push(f.fault);
  }
  const brokerUrl = values.broker ?? DEFAULT_BROKER_URL;
  // The robots' passwords: the file serve writes next to its database, unless told otherwise.
  const credentialsFile =
    values['robot-credentials'] ?? defaultCredentialsPath(values.data ?? DEFAULT_DATA_DIR, resolve(values.models));
  const read = readMqttCredentials(credentialsFile);
  if (!read.ok) {
    err(`skillflow sim-robots: ${read.issues.map(formatIssue).join('; ')}\n`);
    return 1;
  }
  if (!read.value && values['robot-credentials']) {
    err(`skillflow sim-robots: no credentials file at ${credentialsFile}\n`);
    return 1;
  }
  const tls = readTlsFiles({ ca: values['broker-ca'], cert: values['broker-cert'], key: values['broker-key'] });
  if (!tls.ok) {
    err(`skillflow sim-robots: ${tls.issues.map(formatIssue).join('; ')}\n`);
    return 2;
  }

  let fleet: SimFleet;
  try {
    fleet = await startSimFleet({
      scenarioDir: values.models,
      brokerUrl,
      speed,
      faults,
      ...(values.robot ? { robots: values.robot } : {}),
      ...(read.value ? { credentials: read.value } : {}),
      ...(tls.value ? { tls: tls.value } : {}),
      log: (line) => err(`${line}\n`),
    });
  } catch (e) {
    const code = (e as { code?: string }).code;
    const hint =
      code === 'bad_credentials' || code === 'not_authorized'
        ? read.value
          ? ` (the broker refused the passwords in ${credentialsFile}: is it the file of the server on ${brokerUrl}?)`
          : ` (the broker wants passwords: skillflow serve writes them to ${credentialsFile}; start it first, or pass --robot-credentials FILE / --data DIR)`
        : '';
    err(`skillflow sim-robots: ${(e as Error).message}${hint}\n`);
    return 1;
  }
  // Listening for the stop before saying "online": whoever reads that line may stop us at once
  // (a test, a supervisor script), and a signal with no listener would kill the process unclean.
  const stopped = new Promise<void>((done) => {
    const finish = () => {
      process.off('SIGINT', finish);
      process.off('SIGTERM', finish);
      io.signal?.removeEventListener('abort', finish);
      done();
    };
    process.once('SIGINT', finish);
    process.once('SIGTERM', finish);
    if (io.signal?.aborted) finish();
    else io.signal?.addEventListener('abort', finish, { once: true });
  });
  for (const r of fleet.robots.values()) {
    const skills = [...r.profile.skills.keys()].join(', ');
    out(
      `${r.id}: online as ${r.vda.manufacturer}/${r.vda.serialNumber} at ${r.getLocation() ?? '?'} (${skills}) on ${brokerUrl}\n`,
    );
  }
  await stopped;
  await fleet.stop();
  out(`stopped ${fleet.robots.size} simulated robot${fleet.robots.size === 1 ? '' : 's'}\n`);
  return 0;
}
