import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { hostname, networkInterfaces } from 'node:os';
import {
  entryOf,
  replayChanges,
  workerLocation as workerLocationOf,
  type CoreIssue,
  type KnowledgeBase,
  type Result,
} from '@skillflow/core';
import { createApp } from './http/app.ts';
import { displayPath, loadScenarioDir } from './scenario.ts';
import { LiveTaskLibrary } from './library/liveLibrary.ts';
import { LibraryStore } from './library/libraryStore.ts';
import { watchModelFolder } from './library/libraryWatcher.ts';
import { serveKnowledgeFiles } from './library/kbFiles.ts';
import { startEmbeddedBroker, type EmbeddedBroker } from './mqtt/broker.ts';
import { FleetGateway } from './execution/fleetGateway.ts';
import { FleetAdmission } from './execution/admission.ts';
import { Executor } from './execution/executor.ts';
import type { Resolution } from './execution/run.ts';
import { DEFAULT_ACTION_TIMEOUT, type ActionTimeoutPolicy } from './execution/actionTimeout.ts';
import { warmUpPlanner } from './execution/warmup.ts';
import { dialogueSocket, EventHub, routeUpgrades } from './http/events.ts';
import { DialogueSessions } from './dialogue/sessions.ts';
import { ExecutionStore } from './execution/store.ts';
import { createRequestPolicy, isLoopbackHost } from './http/requestPolicy.ts';
import { createAuth } from './http/auth.ts';
import { UserDirectory } from './http/users.ts';
import { DEFAULT_RATE_LIMITS, type RateLimits } from './http/rateLimits.ts';
import { basename, join } from 'node:path';
import { buildCorpora } from '@skillflow/nlu-export';
import { WorkerNluEngine } from './nluWorker/index.ts';
import { TaskLayout } from './layout/index.ts';
import { RasaHttpEngine } from './nlu/remote.ts';
import type { NluEngine } from './nlu/engine.ts';
import type { MqttTlsOptions } from './mqtt/client.ts';
import {
  CredentialBook,
  defaultCredentialsPath,
  ensureMqttCredentials,
  readMqttCredentials,
  type MqttCredentials,
} from './mqtt/credentials.ts';
import { Acl } from './mqtt/acl.ts';
import { brokerAccess } from './mqtt/auth.ts';

export interface ServerOptions {
  readonly modelsDir: string;
  readonly host: string;
  /** 0 picks a free port (tests). */
  readonly port: number;
  /**
   * The MQTT broker robot services connect to: an embedded one on this port (default), or an
   * external broker URL (Mosquitto, EMQX, HiveMQ …), in which case none is started here. An
   * external broker gets the server's user name and password from the URL or the credentials
   * file, and TLS settings for `mqtts://`.
   */
  readonly mqtt: { readonly port: number } | { readonly url: string; readonly tls?: MqttTlsOptions };
  /** Folder of the execution database (task runs, live KB, event log); none = nothing persists. */
  readonly dataDir?: string;
  /** The NLU engine: embedded (default, trained here) or running Rasa servers, one URL per language. */
  readonly nlu?:
    | { readonly kind: 'embedded' }
    | { readonly kind: 'rasa'; readonly urls: Readonly<Record<string, string>> };
  /** Further names the server is reached under (behind a proxy, a DNS name); loopback names always work on loopback. */
  readonly allowedHosts?: readonly string[];
  /** Further browser origins allowed to use the API (a dev server). */
  readonly allowedOrigins?: readonly string[];
  /**
   * The users file (users.ts). Sign-in is on when it names anyone; a server listening beyond
   * loopback refuses to start without it.
   */
  readonly users?: string;
  /**
   * MQTT credentials (mqtt/credentials.ts): for the embedded broker the file is created or
   * completed here (default `<dataDir>/<scenario>.robots.json`; no data folder = in memory only);
   * for an external broker it is read for the server's own login.
   */
  readonly robotCredentials?: string;
  /** The Mosquitto ACL the embedded broker enforces; default the shipped config/mosquitto/acl. */
  readonly mqttAcl?: string;
  readonly actionTimeout?: Partial<ActionTimeoutPolicy>;
  readonly rateLimits?: Partial<RateLimits>;
}

export interface RunningServer {
  readonly url: string;
  readonly port: number;
  /** URL robot services use; embedded or external. */
  readonly brokerUrl: string;
  readonly embeddedBroker: boolean;
  /** The embedded broker's credentials (what robot services and supervisors log in with). */
  readonly mqttCredentials?: MqttCredentials;
  /** Where those are written, if anywhere. */
  readonly mqttCredentialsFile?: string;
  /** Whether sign-in is on. */
  readonly auth: boolean;
  close(): Promise<void>;
}

const fail = (code: string, message: string): { ok: false; issues: CoreIssue[] } => ({
  ok: false,
  issues: [{ code, message }],
});

/** Loads the scenario and starts HTTP; refuses to start on a scenario with errors, or beyond loopback without sign-in. */
export async function startServer(options: ServerOptions): Promise<Result<RunningServer>> {
  const scenario = loadScenarioDir(options.modelsDir);
  if (!scenario.ok) return scenario;
  const scenarioName = basename(options.modelsDir);

  // Sign-in: on when a users file names anyone; required when the server is reachable from the network.
  let users: UserDirectory | null = null;
  if (options.users) {
    const opened = UserDirectory.open(options.users);
    if (!opened.ok) return opened;
    if (opened.value.configured) users = opened.value;
  }
  if (!isLoopbackHost(options.host) && !users) {
    return fail(
      'credentials_required',
      `listening on ${options.host} makes Skillflow reachable from the network, so it needs sign-in. Create a user first:\n` +
        `  npx skillflow user add NAME --role planner${options.users ? ` --auth ${options.users}` : ''}\n` +
        `and start again (roles: planner, worker, viewer; see SECURITY.md). Without --host the server stays on 127.0.0.1 and needs none.`,
    );
  }

  // One library object for executor, dialogue and editor API; the editor and the file watcher
  // change its tasks while the server runs.
  const library = LiveTaskLibrary.of(scenario.value.library);

  // MQTT: the embedded broker lets in only clients from the credentials file, with the ACL's rights.
  let broker: EmbeddedBroker | undefined;
  let credentials: MqttCredentials | undefined;
  let credentialsFile: string | undefined;
  let serverLogin: { username?: string; password?: string } = {};
  if ('port' in options.mqtt) {
    credentialsFile =
      options.robotCredentials ?? (options.dataDir ? defaultCredentialsPath(options.dataDir, scenarioName) : undefined);
    const ensured = ensureMqttCredentials(
      credentialsFile ?? null,
      [...scenario.value.kb.getRobots()].map((r) => r.id as string),
    );
    if (!ensured.ok) return ensured;
    credentials = ensured.value;
    const acl = Acl.load(options.mqttAcl);
    if (!acl.ok) return acl;
    const access = brokerAccess(new CredentialBook(credentials, credentialsFile ?? null), acl.value);
    serverLogin = { username: credentials.server.username, password: credentials.server.password };
    try {
      broker = await startEmbeddedBroker({ host: options.host, port: options.mqtt.port, access });
    } catch (e) {
      const busy = (e as NodeJS.ErrnoException).code === 'EADDRINUSE';
      return fail(
        'listen_failed',
        `cannot start the embedded MQTT broker on ${options.host}:${options.mqtt.port}: ${busy ? 'port already in use (another broker? use --mqtt-port or --broker URL)' : (e as Error).message}`,
      );
    }
  } else if (options.robotCredentials) {
    const read = readMqttCredentials(options.robotCredentials);
    if (!read.ok) return read;
    if (!read.value) return fail('credentials_missing', `no MQTT credentials file at ${options.robotCredentials}`);
    serverLogin = { username: read.value.server.username, password: read.value.server.password };
  }
  // The embedded NLU engine learns the scenario's corpus before the server answers (well under a
  // second for the bundled scenarios), in its own thread.
  let nlu: NluEngine;
  if (options.nlu?.kind === 'rasa') nlu = new RasaHttpEngine(options.nlu.urls);
  else {
    nlu = new WorkerNluEngine();
    await nlu.train(buildCorpora(scenario.value.kb, library));
  }
  const closeNlu = async () => {
    if (nlu instanceof WorkerNluEngine) await nlu.close();
  };
  const brokerUrl = broker ? broker.url : 'url' in options.mqtt ? options.mqtt.url : '';
  const actionTimeout = { ...DEFAULT_ACTION_TIMEOUT, ...options.actionTimeout };
  let gateway: FleetGateway;
  try {
    // The server's own gateway talks to the embedded broker through memory, not a socket.
    gateway = await FleetGateway.connect(brokerUrl, {
      log: (l) => process.stderr.write(`${l}\n`),
      actionTimeout,
      ...serverLogin,
      ...('url' in options.mqtt && options.mqtt.tls ? { tls: options.mqtt.tls } : {}),
      ...(broker ? { stream: broker.connectInProcess } : {}),
    });
  } catch (e) {
    await broker?.close();
    await closeNlu();
    return fail('broker_unreachable', `cannot connect to the MQTT broker ${brokerUrl}: ${(e as Error).message}`);
  }
  const events = new EventHub();
  let store: ExecutionStore | undefined;
  // The KB as its files say, before execution's changes: what an edit of the files is rebased from.
  const filesKb = scenario.value.kb.fork();
  if (options.dataDir) {
    store = new ExecutionStore(join(options.dataDir, `${scenarioName}.db`));
    // The live KB is the scenario's KB plus every change execution made to it (a change of an
    // instance the files no longer have is skipped: the KB files were edited since).
    const skipped = replayChanges(scenario.value.kb, store.loadKbChanges());
    if (skipped.length)
      process.stderr.write(`${skipped.length} recorded KB change(s) name instances the model no longer has; skipped\n`);
  }
  // The KB every part of the server works on; the KB files service swaps it when the files change.
  let liveKb: KnowledgeBase = scenario.value.kb;
  let kbGeneration = 0;
  // The voice sessions hear every event of the runs they started (issue 11), on the live KB; the
  // worker stands where the scenario says.
  const workerLocation = workerLocationOf(scenario.value.planner, scenario.value.kb);
  const dialogue = new DialogueSessions({
    get kb() {
      return liveKb;
    },
    library,
    nlu,
    workerLocation,
  });
  // The editor's automatic layout, warmed below so the first task a planner opens is laid out fast.
  // Set once the warm-ups below are done; `/api/health` says so (a readiness probe can wait for it).
  let warmedUp = false;
  const layout = new TaskLayout();
  const executor = new Executor({
    kb: scenario.value.kb,
    library,
    planner: scenario.value.planner,
    gateway,
    emit: (e) => {
      events.publish(e);
      dialogue.hearSoon(e);
      // Transfer of control also goes out over MQTT, for software that is not on the WebSocket.
      if (e.type === 'transfer_of_control')
        gateway.announceBlocked(e.task, { reason: e.reason, why: e.why, step: e.step, options: e.options });
      else if (e.type === 'task_state' && e.state !== 'blocked') gateway.announceBlocked(e.task, null);
    },
    ...(workerLocation !== undefined ? { workerLocation } : {}),
    ...(store ? { store } : {}),
  });
  dialogue.attach(executor);
  // Only what the blocked task offers is taken; the broker lets only the server and supervisors publish here.
  await gateway.listenForResolutions((run, action) => {
    if (executor.options(run)?.includes(action as Resolution)) executor.resolve(run, action as Resolution);
    else
      process.stderr.write(
        `ignored MQTT resolution ${JSON.stringify(String(action).slice(0, 40))} for task run ${JSON.stringify(run.slice(0, 80))}: not offered\n`,
      );
  });
  // Only robots the scenario lists, or a planner approved, are part of the fleet.
  const admission = new FleetAdmission({
    get kb() {
      return liveKb;
    },
    ...(store ? { store } : {}),
    joined: (serial) => events.publish({ type: 'robot_joined', robot: serial }),
    log: (l) => process.stderr.write(`${l}\n`),
  });
  gateway.onFactsheet((p) => admission.consider(p));
  for (const p of gateway.robots()) if (p.factsheet) admission.consider(p);
  // Robot services coming online or dropping out go to the event stream as well.
  const online = new Map<string, boolean>();
  gateway.onRobotChange((serial) => {
    const p = gateway.robots().find((r) => r.robot.serialNumber === serial);
    if (!p || online.get(serial) === p.online) return;
    online.set(serial, p.online);
    events.publish({ type: 'robot_presence', robot: serial, online: p.online, location: p.state?.lastNodeId ?? null });
  });
  const auth = createAuth(users);
  const requestPolicy = createRequestPolicy({
    listenHost: options.host,
    allowedHosts: [...(options.allowedHosts ?? []), ...ownNames(options.host)],
    ...(options.allowedOrigins ? { allowedOrigins: options.allowedOrigins } : {}),
  });
  const rateLimits = { ...DEFAULT_RATE_LIMITS, ...options.rateLimits };
  // Saved and changed task files reach open editors over the event stream, and the NLU engine
  // learns changed sentences.
  const log = (line: string) => process.stderr.write(`${line}\n`);
  // Training takes the CPU for a while; only the entry nodes of callable tasks (sentences,
  // parameters) make the corpus, not moving a node or adding a subtask.
  // A KB swap (names, synonyms, enum words edited) counts as a change too.
  const corpusKey = () =>
    JSON.stringify([
      kbGeneration,
      library.tasks().flatMap((t) => (entryOf(t)?.callable ? [[t.id, { ...entryOf(t), position: null }]] : [])),
    ]);
  let trainedFor = corpusKey();
  // One training after the other, each only if the sentences changed since the last one; the
  // promise says when the engine knows the library as it is now (adopt waits for it).
  let training: Promise<void> = Promise.resolve();
  const retrainNlu = (): Promise<void> =>
    (training = training
      .then(async () => {
        const key = corpusKey();
        if (key === trainedFor) return;
        trainedFor = key;
        await nlu.train(buildCorpora(liveKb, library));
      })
      .catch((e: unknown) => void log(`NLU retraining failed: ${(e as Error).message}`)));
  const retrain = () => void retrainNlu();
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
  const taskFolder = watchModelFolder(
    tasksDir,
    (name) => void libraryStore.fileChanged(name).catch((e: Error) => log(`task file ${name}: ${e.message}`)),
    { log },
  );
  // The KB files in the browser (kbFiles.ts): a save or a hand edit swaps the live KB everywhere.
  const knowledge = await serveKnowledgeFiles({
    scenarioDir: options.modelsDir,
    displayPath,
    library,
    store: libraryStore,
    files: filesKb,
    live: () => liveKb,
    swap: (kb) => {
      liveKb = kb;
      executor.replaceKnowledgeBase(kb);
      libraryStore.useKnowledgeBase(kb);
      kbGeneration++;
      retrain();
    },
    ...(store ? { changeLog: store } : {}),
    onEvent: (e) => events.publish(e),
    log,
  });
  const libraryServices = { store: libraryStore, scenarioFiles: knowledge.sources, kbFiles: knowledge.files };
  const app = createApp({
    requestPolicy,
    auth,
    rateLimits,
    scenarioDir: options.modelsDir,
    get kb() {
      return liveKb;
    },
    library,
    planner: scenario.value.planner,
    nlu,
    brokerUrl,
    executor,
    gateway,
    admission,
    libraryServices,
    retrainNlu,
    dialogue,
    layout,
    warmedUp: () => warmedUp,
  });
  const http: Server = createServer(app);
  // Slow or half-open HTTP clients are cut off instead of holding sockets forever.
  http.headersTimeout = 20_000;
  http.requestTimeout = 60_000;
  // An idle keep-alive socket is closed after 65 s, not Node's 5 s: a client that reuses it as the
  // server closes it gets ECONNRESET, and a client whose event loop stalled for a few seconds (a
  // loaded machine) reused it just then (a test's poll of GET /api/tasks/:id did). Clients take the
  // `Keep-Alive: timeout=65` hint and close first.
  http.keepAliveTimeout = 65_000;
  const listening = await new Promise<CoreIssue | null>((done) => {
    http.once('error', (e: NodeJS.ErrnoException) =>
      done({
        code: 'listen_failed',
        message: `cannot listen on ${options.host}:${options.port}: ${e.code === 'EADDRINUSE' ? 'port already in use' : e.message}`,
      }),
    );
    http.listen(options.port, options.host, () => done(null));
  });
  if (listening) {
    taskFolder.close();
    knowledge.close();
    store?.close();
    await gateway.close();
    await broker?.close();
    await closeNlu();
    await layout.close();
    return { ok: false, issues: [listening] };
  }
  // Attached only once listening: the WebSocket server re-emits the HTTP server's errors.
  const dialogueWs = app.dialogueTurn
    ? dialogueSocket(app.dialogueTurn, rateLimits.dialoguePerMinute, app.dialogueListen)
    : undefined;
  routeUpgrades(
    http,
    {
      '/api/events': events.attach(),
      ...(dialogueWs ? { '/api/dialogue/ws': dialogueWs } : {}),
      ...(app.speechSocket ? { '/api/speech/ws': app.speechSocket } : {}),
    },
    requestPolicy,
    auth,
  );
  // Give robot services a moment to report (retained connection, factsheet, state) first; the
  // runs to take up are read now, so that nothing submitted meanwhile is taken for one of them.
  const previous = store?.loadRuns() ?? [];
  // Known (listed, replayable) at once; taken up a moment later.
  executor.remember(previous);
  const restoring = setTimeout(() => executor.restore(previous), 1000);
  // The first plan of each task should not pay for compiling and analysing it (warmup.ts).
  let closing = false;
  const planning = warmUpPlanner(scenario.value.kb, library, scenario.value.planner, () => closing)
    .catch((e: Error) => log(`planner warm-up: ${e.message}`))
    // … and the dialogue's (DialogueSessions.warmUp).
    .then(() => dialogue.warmUp(() => closing))
    .catch((e: Error) => log(`dialogue warm-up: ${e.message}`));
  const laying = layout.warmUp(library, () => closing).catch((e: Error) => log(`layout warm-up: ${e.message}`));
  void Promise.all([planning, laying]).then(() => {
    warmedUp = true;
  });
  const { port } = http.address() as AddressInfo;
  const host = options.host.includes(':') ? `[${options.host}]` : options.host;
  return {
    ok: true,
    value: {
      url: `http://${host}:${port}`,
      port,
      brokerUrl,
      embeddedBroker: broker !== undefined,
      ...(credentials ? { mqttCredentials: credentials } : {}),
      ...(credentialsFile ? { mqttCredentialsFile: credentialsFile } : {}),
      auth: auth.enabled,
      close: async () => {
        closing = true;
        clearTimeout(restoring);
        taskFolder.close();
        knowledge.close();
        await libraryStore.idle();
        events.close();
        for (const c of dialogueWs?.clients ?? []) c.terminate();
        dialogueWs?.close();
        await gateway.close();
        await broker?.close();
        await closeNlu();
        await layout.close();
        await new Promise<void>((done) => {
          http.closeAllConnections();
          http.close(() => done());
        });
        store?.close();
      },
    },
  };
}

/** Listening on every interface: the machine's own names and addresses are names of this server. */
function ownNames(host: string): string[] {
  if (host !== '0.0.0.0' && host !== '::') return [];
  const names = [hostname().toLowerCase()];
  for (const list of Object.values(networkInterfaces()))
    for (const a of list ?? []) names.push(a.family === 'IPv6' ? `[${a.address.split('%')[0]}]` : a.address);
  return names;
}
