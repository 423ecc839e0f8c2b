import { parseArgs } from 'node:util';
import { join, resolve } from 'node:path';
import { formatIssue } from '@skillflow/core';
import { DEFAULT_MODELS, loadScenarioDir } from './scenario.ts';
import { startServer } from './server.ts';
import { planCommand } from './planCommand.ts';
import { exportCommand } from './exportCommand.ts';
import { fmtCommand } from './fmtCommand.ts';
import { runSimRobotsCommand } from './fleet/simFleet.ts';
import { DEFAULT_USERS_FILE, mqttClientCommand, userCommand } from './userCommand.ts';
import { readTlsFiles } from './mqtt/tlsFiles.ts';
import { isLoopbackHost } from './http/requestPolicy.ts';

export { DEFAULT_MODELS };
export const DEFAULT_HOST = '127.0.0.1';
/** Fixed so the README's link works; change with --port. */
export const DEFAULT_PORT = 8740;
/** The standard MQTT port; robot services connect here unless --broker names another broker. */
export const DEFAULT_MQTT_PORT = 1883;
/** Where serve keeps its execution database by default (relative to the working directory). */
export const DEFAULT_DATA_DIR = '.data';

const USAGE = `Usage: skillflow <command> [options]

Commands:
  serve     [--models DIR] [--host H] [--port N] [--mqtt-port N | --broker URL] [--data DIR] [--nlu embedded|rasa:LANG=URL,…]
            [--auth FILE] [--allow-host NAME]… [--allow-origin URL]… [--robot-credentials FILE] [--mqtt-acl FILE]
            [--broker-ca FILE] [--broker-cert FILE] [--broker-key FILE] [--action-timeout-factor N] [--action-timeout-floor S]
                                                   start the server (default ${DEFAULT_MODELS}, ${DEFAULT_HOST}:${DEFAULT_PORT})
                                                   with an embedded MQTT broker on port ${DEFAULT_MQTT_PORT}, or use an external broker;
                                                   beyond loopback (--host 0.0.0.0) it needs users (skillflow user add)
  user      add NAME --role planner|worker|viewer | remove NAME | list   [--auth FILE]
                                                   who may sign in (default ${DEFAULT_DATA_DIR}/${DEFAULT_USERS_FILE}); the password is asked for
  token     add NAME --role planner|worker|viewer | remove NAME | list   [--auth FILE]
                                                   bearer tokens for software (printed once)
  mqtt-client add NAME [--supervisor] [--robot-credentials FILE]
                                                   broker credentials for a robot service the scenario does not list, or a supervisor
  validate  --models DIR                           load and check a scenario; prints every error, exits 1 if any
  fmt       --models DIR [--check]                 rewrite task files in canonical form (--check: print the diff only)
  export    rasa|mix --models DIR --out PATH       training data for Rasa 3.x or Cerence Mix (TRSX), validated
  sim-robots --models DIR [--broker URL] [--speed N] [--robot ID]… [--fault robot:kind[:skill[:outcome]]]…
                                                   one simulated VDA 5050 robot service per robot of the scenario
  plan      --models DIR --task T [--arg k=v]… [--at instance=location]… [--json] [--exhaustive] [--planner-cmd CMD] [--broker URL]
                                                   plan a task call: robots per step, costs, runners-up
  help                                             show this text
`;

/** Runs one CLI command and resolves to the process exit code. */
export async function main(argv: readonly string[]): Promise<number> {
  const [command, ...rest] = argv;
  try {
    switch (command) {
      case 'serve':
        return await serve(rest);
      case 'validate':
        return validate(rest);
      case 'fmt':
        return fmtCommand(rest);
      case 'plan':
        return await planCommand(rest);
      case 'export':
        return exportCommand(rest);
      case 'sim-robots':
        return await runSimRobotsCommand(rest);
      case 'user':
      case 'token':
        return await userCommand(command, rest, DEFAULT_DATA_DIR);
      case 'mqtt-client':
        return mqttClientCommand(rest, DEFAULT_DATA_DIR, DEFAULT_MODELS);
      case undefined:
      case 'help':
      case '--help':
      case '-h':
        process.stdout.write(USAGE);
        return command === undefined ? 1 : 0;
      default:
        process.stderr.write(`skillflow: unknown command '${command}'\n\n${USAGE}`);
        return 2;
    }
  } catch (e) {
    // parseArgs throws for unknown options; say so in one line instead of a stack trace.
    process.stderr.write(`skillflow ${command}: ${(e as Error).message}\n`);
    return 2;
  }
}

function validate(args: readonly string[]): number {
  const { values } = parseArgs({ args: [...args], options: { models: { type: 'string' } }, strict: true });
  if (!values.models) {
    process.stderr.write('skillflow validate: --models DIR is required\n');
    return 2;
  }
  const r = loadScenarioDir(resolve(values.models));
  if (!r.ok) {
    for (const issue of r.issues) process.stderr.write(`${formatIssue(issue)}\n`);
    process.stderr.write(`${r.issues.length} error${r.issues.length === 1 ? '' : 's'} in ${values.models}\n`);
    return 1;
  }
  const { kb, library, warnings } = r.value;
  for (const w of warnings) process.stderr.write(`warning: ${formatIssue(w)}\n`);
  const concepts = [...kb.tbox.getConcepts()].filter((c) => !c.builtin).length;
  process.stdout.write(
    `${values.models}: ok — ${concepts} concepts, ${kb.getInstanceCount()} instances, ${[...kb.getRobots()].length} robots, ${[...kb.getLocations()].length} locations, ${library.ids().length} tasks\n`,
  );
  return 0;
}

async function serve(args: readonly string[]): Promise<number> {
  const { values } = parseArgs({
    args: [...args],
    options: {
      models: { type: 'string' },
      host: { type: 'string' },
      port: { type: 'string' },
      'mqtt-port': { type: 'string' },
      broker: { type: 'string' },
      data: { type: 'string' },
      nlu: { type: 'string' },
      auth: { type: 'string' },
      'allow-host': { type: 'string', multiple: true },
      'allow-origin': { type: 'string', multiple: true },
      'robot-credentials': { type: 'string' },
      'mqtt-acl': { type: 'string' },
      'broker-ca': { type: 'string' },
      'broker-cert': { type: 'string' },
      'broker-key': { type: 'string' },
      'action-timeout-factor': { type: 'string' },
      'action-timeout-floor': { type: 'string' },
    },
    strict: true,
  });
  const mqttPort = values['mqtt-port'] === undefined ? DEFAULT_MQTT_PORT : Number(values['mqtt-port']);
  if (!Number.isInteger(mqttPort) || mqttPort < 0 || mqttPort > 65535) {
    process.stderr.write(`skillflow serve: --mqtt-port must be an integer 0–65535, got '${values['mqtt-port']}'\n`);
    return 2;
  }
  if (values.broker !== undefined && !/^(mqtts?|wss?):\/\//.test(values.broker)) {
    process.stderr.write(
      `skillflow serve: --broker must be an mqtt://, mqtts://, ws:// or wss:// URL, got '${values.broker}'\n`,
    );
    return 2;
  }
  const port = values.port === undefined ? DEFAULT_PORT : Number(values.port);
  if (!Number.isInteger(port) || port < 0 || port > 65535) {
    process.stderr.write(`skillflow serve: --port must be an integer 0–65535, got '${values.port}'\n`);
    return 2;
  }
  const timeout: { factor?: number; floorS?: number } = {};
  for (const [flag, key] of [
    ['action-timeout-factor', 'factor'],
    ['action-timeout-floor', 'floorS'],
  ] as const) {
    if (values[flag] === undefined) continue;
    const n = Number(values[flag]);
    if (!(n > 0) || !Number.isFinite(n)) {
      process.stderr.write(`skillflow serve: --${flag} must be a positive number, got '${values[flag]}'\n`);
      return 2;
    }
    timeout[key] = n;
  }
  const tls = readTlsFiles({ ca: values['broker-ca'], cert: values['broker-cert'], key: values['broker-key'] });
  if (!tls.ok) {
    for (const issue of tls.issues) process.stderr.write(`skillflow serve: ${formatIssue(issue)}\n`);
    return 2;
  }
  if (tls.value && values.broker === undefined) {
    process.stderr.write(
      'skillflow serve: --broker-ca/--broker-cert/--broker-key are for an external broker (--broker mqtts://…)\n',
    );
    return 2;
  }
  const models = values.models ?? DEFAULT_MODELS;
  // --nlu rasa:en=http://localhost:5005,de=http://localhost:5006 uses running Rasa servers.
  let nlu: { kind: 'embedded' } | { kind: 'rasa'; urls: Record<string, string> } = { kind: 'embedded' };
  if (values.nlu && values.nlu !== 'embedded') {
    const m = /^rasa:(.+)$/.exec(values.nlu);
    const urls = m ? Object.fromEntries(m[1]!.split(',').map((p) => p.split('=') as [string, string])) : {};
    if (!m || Object.entries(urls).some(([l, u]) => !l || !/^https?:\/\//.test(u ?? ''))) {
      process.stderr.write(`skillflow serve: --nlu is 'embedded' or 'rasa:LANG=URL[,LANG=URL]', got '${values.nlu}'\n`);
      return 2;
    }
    nlu = { kind: 'rasa', urls };
  }
  const data = values.data ?? DEFAULT_DATA_DIR;
  // Sign-in is on when the users file names anyone (skillflow user add writes .data/users.yaml).
  const users = values.auth ?? (data ? join(data, DEFAULT_USERS_FILE) : undefined);
  const server = await startServer({
    modelsDir: resolve(models),
    host: values.host ?? DEFAULT_HOST,
    port,
    mqtt:
      values.broker !== undefined
        ? { url: values.broker, ...(tls.value ? { tls: tls.value } : {}) }
        : { port: mqttPort },
    nlu,
    // Task runs, the live KB and the event log survive restarts in this folder ('' = nowhere).
    ...(data ? { dataDir: resolve(data) } : {}),
    ...(users ? { users: resolve(users) } : {}),
    ...(values['robot-credentials'] ? { robotCredentials: resolve(values['robot-credentials']) } : {}),
    ...(values['mqtt-acl'] ? { mqttAcl: resolve(values['mqtt-acl']) } : {}),
    ...(values['allow-host'] ? { allowedHosts: values['allow-host'] } : {}),
    ...(values['allow-origin'] ? { allowedOrigins: values['allow-origin'] } : {}),
    actionTimeout: timeout,
  });
  if (!server.ok) {
    for (const issue of server.issues) process.stderr.write(`${formatIssue(issue)}\n`);
    return 1;
  }
  process.stdout.write(
    `MQTT broker for robot services: ${server.value.brokerUrl}${server.value.embeddedBroker ? ' (embedded)' : ''}\n`,
  );
  if (server.value.embeddedBroker) {
    process.stdout.write(
      server.value.mqttCredentialsFile
        ? `Robot services log in with the credentials in ${server.value.mqttCredentialsFile} (sim-robots reads them from there)\n`
        : "Robot credentials are kept in memory only (--data ''): pass --robot-credentials FILE to write them for sim-robots\n",
    );
  }
  if (server.value.auth) process.stdout.write('Sign-in is on: users from the users file (skillflow user add)\n');
  if (server.value.embeddedBroker && !isLoopbackHost(values.host ?? DEFAULT_HOST)) {
    process.stderr.write(
      'warning: the embedded MQTT broker listens on the network without TLS: robot passwords and commands travel in clear text. On a network you do not trust, use Mosquitto with TLS (--broker mqtts://… --broker-ca FILE; SECURITY.md).\n',
    );
  }
  // Listening for the stop before saying where we serve: whoever reads that line may stop us at once.
  const stopped = new Promise<void>((done) => {
    const stop = () => {
      void server.value.close().then(done);
    };
    process.once('SIGINT', stop);
    process.once('SIGTERM', stop);
  });
  process.stdout.write(`Skillflow serving ${models} on ${server.value.url}\n`);
  await stopped;
  return 0;
}
