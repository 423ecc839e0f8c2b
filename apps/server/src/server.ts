import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { entryOf, type CoreIssue, type Result } from '@skillflow/core';
import { createApp } from './http/app.ts';
import { displayPath, loadScenarioDir } from './scenario.ts';
import { LiveTaskLibrary } from './library/liveLibrary.ts';
import { LibraryStore } from './library/libraryStore.ts';
import { watchTaskFolder } from './library/libraryWatcher.ts';
import { readScenarioSources } from './library/scenarioSources.ts';
import { latestOnly } from './library/serialQueue.ts';
import { startEmbeddedBroker, type EmbeddedBroker } from './mqtt/broker.ts';
import { FleetGateway, type RobotPresence } from './execution/fleetGateway.ts';
import { joinFleet } from './execution/joinFleet.ts';
import { Executor } from './execution/executor.ts';
import { EventHub, routeUpgrades } from './http/events.ts';
import { DialogueSessions } from './dialogue/sessions.ts';
import { dialogueSocket } from './dialogue/socket.ts';
import { workerLocationOf } from './dialogue/workerLocation.ts';
import { ExecutionStore } from './execution/store.ts';
import { createRequestPolicy } from './http/requestPolicy.ts';
import { basename, join } from 'node:path';
import { buildCorpora } from '@skillflow/nlu-export';
import { EmbeddedNluEngine } from './nlu/embedded/index.ts';
import { RasaHttpEngine } from './nlu/remote.ts';
import type { NluEngine } from './nlu/engine.ts';

export interface ServerOptions {
  readonly modelsDir: string;
  readonly host: string;
  /** 0 picks a free port (tests). */
  readonly port: number;
  /**
   * The MQTT broker robot services connect to: an embedded one on this port (default), or an
   * external broker URL (Mosquitto, EMQX, HiveMQ …), in which case none is started here.
   */
  readonly mqtt: { readonly port: number } | { readonly url: string };
  /** Folder of the execution database (task runs, live KB, event log); none = nothing persists. */
  readonly dataDir?: string;
  /** The NLU engine: embedded (default, trained here) or running Rasa servers, one URL per language. */
  readonly nlu?: { readonly kind: 'embedded' } | { readonly kind: 'rasa'; readonly urls: Readonly<Record<string, string>> };
  /** Further names the server is reached under (behind a proxy, a DNS name); loopback names always work on loopback. */
  readonly allowedHosts?: readonly string[];
  /** Further browser origins allowed to use the API (a dev server). */
  readonly allowedOrigins?: readonly string[];
}

export interface RunningServer {
  readonly url: string;
  readonly port: number;
  /** URL robot services use; embedded or external. */
  readonly brokerUrl: string;
  readonly embeddedBroker: boolean;
  close(): Promise<void>;
}

/** Loads the scenario and starts HTTP; refuses to start on a scenario with errors. */
export async function startServer(options: ServerOptions): Promise<Result<RunningServer>> {
  const scenario = loadScenarioDir(options.modelsDir);
  if (!scenario.ok) return scenario;
  // One library object for executor, dialogue and editor API; the editor and the file watcher
  // change its tasks while the server runs.
  const library = LiveTaskLibrary.of(scenario.value.library);
  let broker: EmbeddedBroker | undefined;
  if ('port' in options.mqtt) {
    try {
      broker = await startEmbeddedBroker({ host: options.host, port: options.mqtt.port });
    } catch (e) {
      const busy = (e as NodeJS.ErrnoException).code === 'EADDRINUSE';
      return { ok: false, issues: [{ code: 'listen_failed', message: `cannot start the embedded MQTT broker on ${options.host}:${options.mqtt.port}: ${busy ? 'port already in use (another broker? use --mqtt-port or --broker URL)' : (e as Error).message}` }] };
    }
  }
  // The embedded NLU engine learns the scenario's corpus before the server answers (well under a
  // second for the bundled scenarios).
  let nlu: NluEngine;
  if (options.nlu?.kind === 'rasa') nlu = new RasaHttpEngine(options.nlu.urls);
  else {
    nlu = new EmbeddedNluEngine();
    await nlu.train(buildCorpora(scenario.value.kb, library));
  }
  const brokerUrl = broker ? broker.url : 'url' in options.mqtt ? options.mqtt.url : '';
  let gateway: FleetGateway;
  try {
    gateway = await FleetGateway.connect(brokerUrl, { log: (l) => process.stderr.write(`${l}\n`) });
  } catch (e) {
    await broker?.close();
    return { ok: false, issues: [{ code: 'broker_unreachable', message: `cannot connect to the MQTT broker ${brokerUrl}: ${(e as Error).message}` }] };
  }
  const events = new EventHub();
  let store: ExecutionStore | undefined;
  if (options.dataDir) {
    store = new ExecutionStore(join(options.dataDir, `${basename(options.modelsDir)}.db`));
    // The live KB is the scenario's KB plus every change execution made to it.
    scenario.value.kb.applyChanges(store.loadKbChanges());
  }
  // The voice sessions hear every event of the runs they started (issue 11); the worker stands
  // where the scenario says.
  const workerLocation = workerLocationOf(scenario.value.planner, scenario.value.kb);
  const dialogue = new DialogueSessions({ kb: scenario.value.kb, library, nlu, workerLocation });
  const executor = new Executor({
    kb: scenario.value.kb,
    library,
    planner: scenario.value.planner,
    gateway,
    emit: (e) => {
      events.publish(e);
      dialogue.hear(e);
      // Transfer of control also goes out over MQTT, for software that is not on the WebSocket.
      if (e.type === 'transfer_of_control') gateway.announceBlocked(e.task, { reason: e.reason, step: e.step, options: e.options });
      else if (e.type === 'task_state' && e.state !== 'blocked') gateway.announceBlocked(e.task, null);
    },
    ...(workerLocation !== undefined ? { workerLocation } : {}),
    ...(store ? { store } : {}),
  });
  dialogue.attach(executor);
  await gateway.listenForResolutions((run, action) => {
    if (['retry', 'skip', 'replan', 'abort'].includes(action)) executor.resolve(run, action as 'retry');
  });
  // A robot service the scenario does not model joins the fleet with its factsheet.
  const joinRobot = (p: RobotPresence) => {
    const why = joinFleet(scenario.value.kb, p);
    if (why === null) events.publish({ type: 'robot_joined', robot: p.robot.serialNumber });
    else if (why !== 'known') process.stderr.write(`${why}\n`);
  };
  gateway.onFactsheet(joinRobot);
  for (const p of gateway.robots()) joinRobot(p);
  // Robot services coming online or dropping out go to the event stream as well.
  const online = new Map<string, boolean>();
  gateway.onRobotChange((serial) => {
    const p = gateway.robots().find((r) => r.robot.serialNumber === serial);
    if (!p || online.get(serial) === p.online) return;
    online.set(serial, p.online);
    events.publish({ type: 'robot_presence', robot: serial, online: p.online, location: p.state?.lastNodeId ?? null });
  });
  const requestPolicy = createRequestPolicy({ listenHost: options.host, ...(options.allowedHosts ? { allowedHosts: options.allowedHosts } : {}), ...(options.allowedOrigins ? { allowedOrigins: options.allowedOrigins } : {}) });
  // Saved and changed task files reach open editors over the event stream, and the NLU engine
  // learns changed sentences.
  const log = (line: string) => process.stderr.write(`${line}\n`);
  // Training takes the CPU for a while; only the entry nodes of callable tasks (sentences,
  // parameters) make the corpus, not moving a node or adding a subtask.
  const corpusKey = () => JSON.stringify(library.tasks().flatMap((t) => (entryOf(t)?.callable ? [[t.id, { ...entryOf(t), position: null }]] : [])));
  let trainedFor = corpusKey();
  const retrain = latestOnly(
    async () => {
      const key = corpusKey();
      if (key === trainedFor) return;
      trainedFor = key;
      await nlu.train(buildCorpora(scenario.value.kb, library));
    },
    (e) => log(`NLU retraining failed: ${(e as Error).message}`),
  );
  const tasksDir = join(options.modelsDir, 'tasks');
  const libraryStore = await LibraryStore.open({
    tasksDir,
    kb: scenario.value.kb,
    library,
    displayPath,
    onEvent: (e) => {
      events.publish(e);
      if (e.type === 'library_changed') retrain();
    },
  });
  const taskFolder = watchTaskFolder(tasksDir, (name) => void libraryStore.fileChanged(name).catch((e: Error) => log(`task file ${name}: ${e.message}`)), { log });
  const libraryServices = { store: libraryStore, scenarioFiles: await readScenarioSources(options.modelsDir, displayPath) };
  const app = createApp({ requestPolicy, scenarioDir: options.modelsDir, kb: scenario.value.kb, library, planner: scenario.value.planner, nlu, brokerUrl, executor, gateway, libraryServices, dialogue });
  const http: Server = createServer(app);
  const listening = await new Promise<CoreIssue | null>((done) => {
    http.once('error', (e: NodeJS.ErrnoException) =>
      done({ code: 'listen_failed', message: `cannot listen on ${options.host}:${options.port}: ${e.code === 'EADDRINUSE' ? 'port already in use' : e.message}` }),
    );
    http.listen(options.port, options.host, () => done(null));
  });
  if (listening) {
    taskFolder.close();
    store?.close();
    await gateway.close();
    await broker?.close();
    return { ok: false, issues: [listening] };
  }
  // Attached only once listening: the WebSocket server re-emits the HTTP server's errors.
  const dialogueWs = dialogueSocket(app.dialogue);
  routeUpgrades(http, { '/api/events': events.attach(), '/api/dialogue/ws': dialogueWs }, requestPolicy);
  // Give robot services a moment to report (retained connection, factsheet, state) first; the
  // runs to take up are read now, so that nothing submitted meanwhile is taken for one of them.
  const previous = store?.loadRuns() ?? [];
  const restoring = setTimeout(() => executor.restore(previous), 1000);
  const { port } = http.address() as AddressInfo;
  const host = options.host.includes(':') ? `[${options.host}]` : options.host;
  return {
    ok: true,
    value: {
      url: `http://${host}:${port}`,
      port,
      brokerUrl,
      embeddedBroker: broker !== undefined,
      close: async () => {
        clearTimeout(restoring);
        taskFolder.close();
        await libraryStore.idle();
        events.close();
        for (const c of dialogueWs.clients) c.terminate();
        dialogueWs.close();
        await gateway.close();
        await broker?.close();
        await new Promise<void>((done) => {
          http.closeAllConnections();
          http.close(() => done());
        });
        store?.close();
      },
    },
  };
}
