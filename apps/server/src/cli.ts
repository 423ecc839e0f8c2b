import { parseArgs } from 'node:util';
import { resolve } from 'node:path';
import { formatIssue } from '@skillflow/core';
import { DEFAULT_MODELS, loadScenarioDir } from './scenario.ts';
import { startServer } from './server.ts';
import { planCommand } from './planCommand.ts';
import { exportCommand } from './exportCommand.ts';
import { fmtCommand } from './fmtCommand.ts';
import { runSimRobotsCommand } from './fleet/simFleet.ts';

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
                                                   start the server (default ${DEFAULT_MODELS}, ${DEFAULT_HOST}:${DEFAULT_PORT})
                                                   with an embedded MQTT broker on port ${DEFAULT_MQTT_PORT}, or use an external broker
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
    options: { models: { type: 'string' }, host: { type: 'string' }, port: { type: 'string' }, 'mqtt-port': { type: 'string' }, broker: { type: 'string' }, data: { type: 'string' }, nlu: { type: 'string' } },
    strict: true,
  });
  const mqttPort = values['mqtt-port'] === undefined ? DEFAULT_MQTT_PORT : Number(values['mqtt-port']);
  if (!Number.isInteger(mqttPort) || mqttPort < 0 || mqttPort > 65535) {
    process.stderr.write(`skillflow serve: --mqtt-port must be an integer 0–65535, got '${values['mqtt-port']}'\n`);
    return 2;
  }
  if (values.broker !== undefined && !/^(mqtts?|wss?):\/\//.test(values.broker)) {
    process.stderr.write(`skillflow serve: --broker must be an mqtt://, mqtts://, ws:// or wss:// URL, got '${values.broker}'\n`);
    return 2;
  }
  const port = values.port === undefined ? DEFAULT_PORT : Number(values.port);
  if (!Number.isInteger(port) || port < 0 || port > 65535) {
    process.stderr.write(`skillflow serve: --port must be an integer 0–65535, got '${values.port}'\n`);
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
  const server = await startServer({
    modelsDir: resolve(models),
    host: values.host ?? DEFAULT_HOST,
    port,
    mqtt: values.broker !== undefined ? { url: values.broker } : { port: mqttPort },
    nlu,
    // Task runs, the live KB and the event log survive restarts in this folder ('' = nowhere).
    ...((values.data ?? DEFAULT_DATA_DIR) ? { dataDir: resolve(values.data ?? DEFAULT_DATA_DIR) } : {}),
  });
  if (!server.ok) {
    for (const issue of server.issues) process.stderr.write(`${formatIssue(issue)}\n`);
    return 1;
  }
  process.stdout.write(`MQTT broker for robot services: ${server.value.brokerUrl}${server.value.embeddedBroker ? ' (embedded)' : ''}\n`);
  process.stdout.write(`Skillflow serving ${models} on ${server.value.url}\n`);
  await new Promise<void>((done) => {
    const stop = () => {
      void server.value.close().then(done);
    };
    process.once('SIGINT', stop);
    process.once('SIGTERM', stop);
  });
  return 0;
}
