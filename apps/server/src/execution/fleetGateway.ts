import type { RunMessage } from './runMessages.ts';
import { randomUUID } from 'node:crypto';
import type { Duplex } from 'node:stream';
import type { ActionAssessment, ActionQuery, FeasibilityOracle, PropertyValue } from '@skillflow/core';
import { realClock, type Clock, type Timer } from '../fleet/clock.ts';
import { connectMqtt, type MqttClient, type MqttTlsOptions } from '../mqtt/client.ts';
import { actionLimit, DEFAULT_ACTION_TIMEOUT, type ActionLimit, type ActionTimeoutPolicy } from './actionTimeout.ts';
import {
  buildTopic,
  createHeaderFactory,
  parseTopic,
  queryAction,
  queryAnswer,
  topicFilter,
  validateIncoming,
  type Connection,
  type Factsheet,
  type Header,
  type Order,
  type RobotId,
  type State,
} from '../mqtt/vda5050.ts';
import { protocolParameters } from './actionMapping.ts';

/** What the master knows of one robot service from its retained and live messages. */
export interface RobotPresence {
  readonly robot: RobotId;
  online: boolean;
  factsheet?: Factsheet;
  state?: State;
  /** Invalid messages received from it (logged and dropped). */
  rejected: number;
  /** Connection messages seen: a robot that announced itself again may have lost states meanwhile. */
  announcements?: number;
}

/** How one robot action ended, in the task model's outcome names (success, navigation_error, defect, error…). */
export interface ActionOutcome {
  readonly outcome: string;
  readonly detail?: string;
}

export interface ActionRequest {
  readonly skill: string;
  readonly location: string;
  readonly inputs: Readonly<Record<string, PropertyValue>>;
  /** Seconds before the action is given up (the robot node's timeout); default derived from the robot's estimate (actionTimeout.ts). */
  readonly timeoutS?: number;
  /** The plan's estimate for this step, for a robot that gives none itself. */
  readonly estimateS?: number;
}

export interface FleetGatewayOptions {
  /** How long an action may take when its node sets no timeout. */
  readonly actionTimeout?: ActionTimeoutPolicy;
  /**
   * When an order the robot's state does not show yet is sent again (VDA 5050 on QoS 0: resend
   * until the state reflects it, with backoff): at once on evidence that it was lost — the robot
   * announces itself again (it may have lost the order while away; the broker may have
   * restarted), or its state answers a question sent after the order without showing the order —
   * and otherwise after `firstMs`, then twice as long each time, at most `maxMs` apart. Default
   * 2 s and 30 s.
   */
  readonly resend?: { readonly firstMs?: number; readonly maxMs?: number };
  /** Time source of the resend backoff and the action limits; default the wall clock. */
  readonly clock?: Clock;
  /** How long a feasibility question may wait for its answer. */
  readonly queryTimeoutMs?: number;
  readonly log?: (line: string) => void;
}

/**
 * The master side of the robot-service protocol: keeps track of which robot services are online
 * (retained `connection`, `factsheet`, live `state`), and asks them whether they can do an action
 * ("can you store EdelGold B- at the Workplace?") with the `canPerform` instant action, whose answer
 * comes back in `state.actionStates[].resultDescription`, correlated by actionId (works on MQTT
 * 3.1.1, so on the embedded Aedes broker too). Every incoming message is validated; an invalid or
 * unknown one is logged and dropped.
 */
export class FleetGateway {
  readonly #client: MqttClient;
  readonly #robots = new Map<string, RobotPresence>();
  readonly #headers = createHeaderFactory();
  /** Questions waiting for their answer, per robot by actionId (answers come in that robot's state). */
  readonly #waiting = new Map<string, Map<string, (a: ActionAssessment) => void>>();
  readonly #timeoutMs: number;
  readonly #log: (line: string) => void;
  readonly #actionTimeout: ActionTimeoutPolicy;
  readonly #resend: { readonly firstMs: number; readonly maxMs: number };
  readonly #clock: Clock;
  readonly #watchers = new Set<(robot: string) => void>();
  /** The actions in flight, per robot: a state of one robot concerns only its own. */
  readonly #tracking = new Map<string, Set<Tracked>>();
  readonly #factsheetListeners = new Set<(p: RobotPresence) => void>();
  /** The robots' latest "yes, it takes this long" answers, by question (bounded). */
  readonly #estimates = new Map<string, number>();
  /** How often the fleet's own connection to the broker came back: states may have been lost meanwhile. */
  #reconnects = 0;
  /** Robots we sent cancelOrder to, until they take a new order. */
  readonly #cancelled = new Set<string>();
  /** Each robot's last connection message, by serial number. */
  readonly #lastConnection = new Map<string, Connection>();
  /** Counts the orders and questions this gateway sends: which of two went out later. */
  #sent = 0;
  /** When each question still waiting for its answer went out (#sent), by actionId. */
  readonly #askedAt = new Map<string, number>();
  /** Per robot: the latest question its latest state answers (#sent), 0 for none. */
  readonly #answeredUpTo = new Map<string, number>();

  private constructor(client: MqttClient, options: FleetGatewayOptions) {
    this.#client = client;
    this.#timeoutMs = options.queryTimeoutMs ?? 2000;
    const log = options.log ?? (() => {});
    // Log lines quote what robots sent: control characters are escaped, so no message can forge a line.
    this.#log = (line) =>
      log(line.replace(/[\p{Cc}\u2028\u2029]/gu, (c) => `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`));
    this.#actionTimeout = options.actionTimeout ?? DEFAULT_ACTION_TIMEOUT;
    const firstMs = options.resend?.firstMs ?? 2000;
    this.#resend = { firstMs, maxMs: Math.max(firstMs, options.resend?.maxMs ?? 30_000) };
    this.#clock = options.clock ?? realClock;
    client.on('message', (topic, payload) => this.#receive(topic, payload));
    // Fires on reconnects only (the first CONNACK came before connect() resolved).
    client.on('connect', () => this.#reconnects++);
  }

  static async connect(
    url: string,
    options: FleetGatewayOptions & {
      clientId?: string;
      username?: string;
      password?: string;
      tls?: MqttTlsOptions;
      stream?: () => Duplex;
    } = {},
  ): Promise<FleetGateway> {
    const client = await connectMqtt(url, {
      clientId: options.clientId ?? `skillflow-master-${randomUUID().slice(0, 8)}`,
      ...(options.username !== undefined ? { username: options.username } : {}),
      ...(options.password !== undefined ? { password: options.password } : {}),
      ...(options.tls ? { tls: options.tls } : {}),
      ...(options.stream ? { stream: options.stream } : {}),
    });
    const gateway = new FleetGateway(client, options);
    for (const topic of ['connection', 'factsheet', 'state'] as const)
      await client.subscribeAsync(topicFilter({ topic }), { qos: 1 });
    return gateway;
  }

  robots(): RobotPresence[] {
    return [...this.#robots.values()];
  }

  /** Serial numbers of the robots whose services are online with a factsheet. */
  onlineRobots(): string[] {
    return this.robots()
      .filter((r) => r.online && r.factsheet)
      .map((r) => r.robot.serialNumber);
  }

  /** Resolves once every robot in `serials` is online with its factsheet (or rejects after `timeoutMs`, naming those missing). */
  waitForRobots(serials: readonly string[], timeoutMs = 10_000): Promise<void> {
    const missing = () => serials.filter((s) => !this.onlineRobots().includes(s));
    return new Promise((resolve, reject) => {
      // Checked on every connection, factsheet or state message: no polling.
      const check = () => {
        if (missing().length > 0) return;
        finish();
        resolve();
      };
      const timer = setTimeout(() => {
        finish();
        reject(new Error(`robot services not online after ${timeoutMs} ms: ${missing().join(', ')}`));
      }, timeoutMs);
      const off = this.onRobotChange(check);
      const finish = () => {
        clearTimeout(timer);
        off();
      };
      check();
    });
  }

  /** Resolves true once `serial` is online, or false when `signal` aborts first (told by events: no polling). */
  whenOnline(serial: string, signal?: AbortSignal): Promise<boolean> {
    return new Promise((resolve) => {
      if (signal?.aborted) return resolve(false);
      const check = (robot: string) => {
        if (robot === serial && this.#robots.get(serial)?.online) finish(true);
      };
      const abort = () => finish(false);
      const off = this.onRobotChange(check);
      signal?.addEventListener('abort', abort, { once: true });
      const finish = (v: boolean) => {
        off();
        signal?.removeEventListener('abort', abort);
        resolve(v);
      };
      check(serial);
    });
  }

  /**
   * Feasibility over MQTT: the robot service itself answers, with its own estimate of how long the
   * action takes; no answer in time counts as "no". Many questions go out as one instantActions
   * message per robot (VDA 5050 carries a list of actions), answered in one state.
   */
  oracle(): FeasibilityOracle {
    return { name: 'fleet', assess: async (q) => (await this.#askAll([q]))[0]!, assessAll: (qs) => this.#askAll(qs) };
  }

  /**
   * Sends one action as a one-node VDA 5050 order (a mobile robot away from the node drives there
   * first; `move` is travel only) and resolves with its outcome: success when the action is
   * FINISHED (inspect with a failing verdict is `defect`), the error type when it FAILED, and
   * `disconnected`, `timeout` or `rejected` otherwise. The order is resent until the robot's state
   * shows it (see `FleetGatewayOptions.resend`), so a lost message or a broker restart does not
   * lose the command.
   */
  perform(serial: string, request: ActionRequest): Promise<ActionOutcome> {
    return this.dispatch(serial, request).outcome;
  }

  /** Like `perform`, with the order and action ids given (persisted by the executor before), or new ones. */
  dispatch(
    serial: string,
    request: ActionRequest,
    ids: { orderId: string; actionId: string } = { orderId: randomUUID(), actionId: randomUUID() },
  ): { orderId: string; actionId: string; outcome: Promise<ActionOutcome> } {
    const { orderId, actionId } = ids;
    return { orderId, actionId, outcome: this.#track(serial, request, orderId, actionId, true) };
  }

  /**
   * After a restart: waits for the outcome of an action sent before, from the robot's state
   * (never sends it again). `interrupted` when the robot's state shows another order — it never
   * got ours or lost it — so a person decides (retry sends it anew).
   */
  resume(serial: string, request: ActionRequest, orderId: string, actionId: string): Promise<ActionOutcome> {
    return this.#track(serial, request, orderId, actionId, false);
  }

  #track(
    serial: string,
    request: ActionRequest,
    orderId: string,
    actionId: string,
    sendIt: boolean,
  ): Promise<ActionOutcome> {
    const presence = this.#robots.get(serial);
    if (sendIt) this.#cancelled.delete(serial);
    if (sendIt && !presence?.online)
      return Promise.resolve({ outcome: 'disconnected', detail: `${serial} is not online` });
    const actions =
      request.skill === 'move'
        ? []
        : [
            {
              actionType: request.skill,
              actionId,
              blockingType: 'HARD' as const,
              actionParameters: protocolParameters(request.skill, request.location, request.inputs),
            },
          ];
    // A fresh order counts as started only once the robot's state shows it under way (actions
    // WAITING…RUNNING, or the travel's node still ahead): a FINISHED, FAILED or arrival it never
    // reported starting is not believed. A resumed order was seen under way before the restart.
    // Unless states may have been lost since (the robot or the fleet reconnected): then the first
    // state after the gap may rightly be the last one.
    const t: Tracked = {
      serial,
      request,
      orderId,
      actionId,
      sendIt,
      body: {
        orderId,
        orderUpdateId: 0,
        nodes: [{ nodeId: request.location, sequenceId: 0, released: true, actions }],
        edges: [],
      },
      wasAt: presence?.state?.lastNodeId,
      gapSince: { fleet: this.#reconnects, robot: presence?.announcements ?? 0 },
      waitedSince: Date.now(),
      accepted: false,
      started: !sendIt,
      ended: false,
      sentUnder: presence?.announcements ?? 0,
      sentAt: 0,
      resendInMs: this.#resend.firstMs,
      resend: undefined,
      timer: undefined,
      resolve: undefined!,
    };
    const outcome = new Promise<ActionOutcome>((resolve) => {
      t.resolve = resolve;
    });
    let tracking = this.#tracking.get(serial);
    if (!tracking) {
      tracking = new Set();
      this.#tracking.set(serial, tracking);
    }
    tracking.add(t);
    this.#sendOrder(t);
    if (sendIt) this.#armResend(t);
    // The limit runs from when the robot's own estimate is in (it is asked as the order goes out).
    const limit = this.#limitFor(serial, request);
    if (limit instanceof Promise) void limit.then((l) => this.#armLimit(t, l));
    else this.#armLimit(t, limit);
    // Resuming: decide from the state the robot has already reported, if any.
    if (!sendIt) this.#judge(t);
    return outcome;
  }

  /** The backoff: the next resend of an order not shown yet, unless evidence brings it forward. */
  #armResend(t: Tracked): void {
    t.resend?.cancel();
    t.resend = this.#clock.schedule(t.resendInMs, () => {
      t.resend = undefined;
      if (t.ended || t.accepted) return;
      t.resendInMs = Math.min(t.resendInMs * 2, this.#resend.maxMs);
      this.#sendOrder(t);
      this.#armResend(t);
    });
  }

  /**
   * The robot announced itself again: what it had not taken before may never have reached it
   * (it was away, or the broker restarted). Resent once per announcement; the backoff starts over.
   */
  #resendOnAnnouncement(serial: string): void {
    const tracking = this.#tracking.get(serial);
    if (!tracking?.size) return;
    const presence = this.#robots.get(serial);
    const announcements = presence?.announcements ?? 0;
    let underWay = false;
    for (const t of tracking) {
      if (t.ended) continue;
      if (t.accepted || !t.sendIt) {
        underWay = true;
        continue;
      }
      if (t.sentUnder === announcements) continue;
      this.#sendOrder(t);
      this.#armResend(t);
    }
    // What it took before, it may have finished while this gateway did not hear it (the broker
    // restarted; the state it published on coming back went out before the fleet listened again):
    // ask now rather than wait for its next heartbeat, which comes as late as an action's limit.
    if (underWay && presence) this.#requestState(presence);
  }

  /** VDA 5050 stateRequest: the robot answers with its state now. */
  #requestState(presence: RobotPresence): void {
    const message = this.#headers.stamp(presence.robot, 'instantActions', {
      actions: [{ actionType: 'stateRequest', actionId: randomUUID(), blockingType: 'NONE' }],
    });
    this.#client.publish(buildTopic(presence.robot, 'instantActions'), JSON.stringify(message), { qos: 0 });
  }

  readonly #timeUp = (t: Tracked, limit: ActionLimit): void => {
    this.cancel(t.serial);
    this.#finish(t, {
      outcome: 'timeout',
      detail: `${t.serial} did not finish ${t.request.skill} at ${t.request.location} within ${limit.seconds} s (${limit.basis})`,
    });
  };

  #armLimit(t: Tracked, limit: ActionLimit): void {
    if (!t.ended) t.timer = this.#clock.schedule(limit.seconds * 1000, () => this.#timeUp(t, limit));
  }

  #sendOrder(t: Tracked): void {
    const p = this.#robots.get(t.serial);
    if (!t.sendIt || !p) return;
    t.sentUnder = p.announcements ?? 0;
    t.sentAt = ++this.#sent;
    const message = this.#headers.stamp(p.robot, 'order', t.body);
    this.#client.publish(buildTopic(p.robot, 'order'), JSON.stringify(message), { qos: 0 });
  }

  #finish(t: Tracked, o: ActionOutcome): void {
    if (t.ended) return;
    t.ended = true;
    t.resend?.cancel();
    t.timer?.cancel();
    this.#tracking.get(t.serial)?.delete(t);
    t.resolve(o);
  }

  /** What the robot's latest state says about the tracked action: under way, over (how), or nothing yet. */
  #judge(t: Tracked): void {
    const { serial, request, orderId, actionId, sendIt } = t;
    const p = this.#robots.get(serial);
    if (!p) return;
    if (!p.online) {
      if (sendIt || Date.now() - t.waitedSince > 5000)
        this.#finish(t, { outcome: 'disconnected', detail: `the connection to ${serial} broke` });
      return;
    }
    const st = p.state;
    if (!st) return;
    if (!sendIt && st.orderId !== orderId) {
      this.#finish(t, {
        outcome: 'interrupted',
        detail: `${serial} is not working on the order sent before the restart`,
      });
      return;
    }
    if (st.orderId !== orderId) {
      const rejection = st.errors.find((e) => refersTo(e, 'orderId', orderId));
      if (rejection)
        this.#finish(t, { outcome: 'rejected', detail: rejection.errorDescription ?? rejection.errorType });
      // A state that answers a question sent after the order but shows nothing of it: the robot
      // read what came later (one connection's messages arrive in order), so the order was lost.
      else if (!t.accepted && (this.#answeredUpTo.get(serial) ?? 0) > t.sentAt) {
        this.#sendOrder(t);
        this.#armResend(t);
      }
      return;
    }
    if (!t.accepted) {
      t.accepted = true;
      t.resend?.cancel();
      t.resend = undefined;
    }
    if (request.skill === 'move') {
      if (
        st.driving ||
        st.nodeStates.some((n) => n.nodeId === request.location) ||
        t.wasAt === request.location ||
        this.#gap(t)
      )
        t.started = true;
      if (!t.started) {
        this.#distrust(serial, 'reports the end of a travel it never started');
        return;
      }
      const failed = st.errors.find((e) => refersTo(e, 'orderId', orderId) && e.errorLevel === 'FATAL');
      if (failed) {
        this.#finish(t, { outcome: failed.errorType, detail: failed.errorDescription ?? '' });
        return;
      }
      if (!st.driving && st.nodeStates.length === 0) {
        // The order is over: arrived, or stopped short (cancelOrder, or a failed travel).
        if (st.lastNodeId === request.location) this.#finish(t, { outcome: 'success' });
        else
          this.#finish(
            t,
            this.#cancelled.has(serial)
              ? { outcome: 'cancelled' }
              : { outcome: 'navigation_error', detail: `${serial} stopped at ${st.lastNodeId}` },
          );
      }
      return;
    }
    const as = st.actionStates.find((a) => a.actionId === actionId);
    if (!as) return;
    if (as.actionStatus !== 'FINISHED' && as.actionStatus !== 'FAILED') {
      t.started = true;
      return;
    }
    if (!t.started && !this.#gap(t)) {
      this.#distrust(serial, `reports ${request.skill} ${as.actionStatus} without having started it`);
      return;
    }
    if (as.actionStatus === 'FINISHED') {
      const verdict = parseVerdict(as.resultDescription);
      this.#finish(
        t,
        verdict === 'fail' ? { outcome: 'defect', detail: as.resultDescription ?? '' } : { outcome: 'success' },
      );
    } else {
      const e = st.errors.find((x) => refersTo(x, 'actionId', actionId));
      const type = e?.errorType === 'actionFailed' || !e ? 'error' : e.errorType;
      this.#finish(t, {
        outcome: as.resultDescription === 'cancelled' ? 'cancelled' : type,
        detail: e?.errorDescription ?? as.resultDescription ?? '',
      });
    }
  }

  /** Whether states may have been lost since the order went out: the fleet or the robot reconnected. */
  #gap(t: Tracked): boolean {
    return (
      this.#reconnects !== t.gapSince.fleet || (this.#robots.get(t.serial)?.announcements ?? 0) !== t.gapSince.robot
    );
  }

  /**
   * How long this action may take: from the robot's own estimate for it (and for the travel
   * there) — the answer it gave when the planner asked, or, if it was never asked, a new question
   * (then the limit comes later; known answers give it at once).
   */
  #limitFor(serial: string, request: ActionRequest): ActionLimit | Promise<ActionLimit> {
    if (request.timeoutS !== undefined && request.timeoutS > 0)
      return actionLimit(this.#actionTimeout, request.timeoutS, undefined, undefined);
    const here = this.#robots.get(serial)?.state?.lastNodeId;
    const travelQuery: ActionQuery | undefined =
      here && here !== request.location
        ? { robot: serial, skill: 'move', location: request.location, from: here, inputs: {} }
        : undefined;
    const actionQuery: ActionQuery | undefined =
      request.skill === 'move'
        ? undefined
        : { robot: serial, skill: request.skill, location: request.location, inputs: request.inputs };
    const knownTravel = travelQuery ? this.#estimates.get(estimateKey(travelQuery)) : 0;
    const knownAction = actionQuery ? this.#estimates.get(estimateKey(actionQuery)) : 0;
    if (knownTravel !== undefined && knownAction !== undefined)
      return this.#limitOf(request, knownTravel, actionQuery ? knownAction : undefined);
    const ask = (q: ActionQuery) => {
      const known = this.#estimates.get(estimateKey(q));
      if (known !== undefined) return Promise.resolve(known);
      return this.#ask(q).then((a) => (a.feasible ? a.durationS : undefined));
    };
    return (async () => {
      const travel = travelQuery ? await ask(travelQuery) : 0;
      const action = actionQuery ? await ask(actionQuery) : undefined;
      return this.#limitOf(request, travel, action);
    })();
  }

  /** The limit from the robot's estimates: of the travel (undefined: none given), and of the action (undefined for a move). */
  #limitOf(request: ActionRequest, travel: number | undefined, action: number | undefined): ActionLimit {
    // A stationary robot has no travel to estimate; its action is the whole order.
    const estimate = request.skill === 'move' ? travel : action === undefined ? undefined : action + (travel ?? 0);
    return actionLimit(this.#actionTimeout, undefined, estimate, request.estimateS);
  }

  #remember(q: ActionQuery, durationS: number): void {
    const key = estimateKey(q);
    this.#estimates.delete(key);
    this.#estimates.set(key, durationS);
    if (this.#estimates.size > MAX_ESTIMATES) this.#estimates.delete(this.#estimates.keys().next().value!);
  }

  /** A state the fleet did not ask for: counted, logged and ignored. */
  #distrust(serial: string, what: string): void {
    const p = this.#robots.get(serial);
    if (p) p.rejected++;
    this.#log(`ignored state of ${serial}: it ${what}`);
  }

  /** VDA 5050 cancelOrder: the robot stops its running action and reports it FAILED (cancelled). */
  cancel(serial: string): void {
    const presence = this.#robots.get(serial);
    if (!presence) return;
    this.#cancelled.add(serial);
    const message = this.#headers.stamp(presence.robot, 'instantActions', {
      actions: [{ actionType: 'cancelOrder', actionId: randomUUID(), blockingType: 'HARD' }],
    });
    this.#client.publish(buildTopic(presence.robot, 'instantActions'), JSON.stringify(message), { qos: 0 });
  }

  #requestFactsheet(presence: RobotPresence): void {
    const message = this.#headers.stamp(presence.robot, 'instantActions', {
      actions: [{ actionType: 'factsheetRequest', actionId: randomUUID(), blockingType: 'NONE' }],
    });
    this.#client.publish(buildTopic(presence.robot, 'instantActions'), JSON.stringify(message), { qos: 0 });
  }

  /**
   * Transfer of control over MQTT (thesis §1.2, §6.4.3): a blocked task is announced, retained, on
   * `skillflow/v1/tasks/<run>/blocked` so external software or a person's app can see it, and an
   * answer `{"action": "retry" | "skip" | "replan" | "abort"}` on `skillflow/v1/tasks/<run>/resolve`
   * reaches `onResolve`. Clearing the retained message when the task moves on is `announceBlocked(run, null)`.
   */
  async listenForResolutions(onResolve: (run: string, action: string) => void): Promise<void> {
    this.#client.on('message', (topic, payload) => {
      const m = /^skillflow\/v1\/tasks\/([^/]+)\/resolve$/.exec(topic);
      if (!m) return;
      try {
        const action = (JSON.parse(String(payload)) as { action?: unknown }).action;
        if (typeof action === 'string') onResolve(m[1]!, action);
        else this.#log(`ignored resolution on ${topic}: no action`);
      } catch {
        this.#log(`ignored resolution on ${topic}: not JSON`);
      }
    });
    await this.#client.subscribeAsync('skillflow/v1/tasks/+/resolve', { qos: 1 });
  }

  /**
   * `why` is the reason as data (a run message's key and parameters, display names in them), for
   * software that says it in its user's language; `reason` is its English text.
   */
  announceBlocked(
    run: string,
    blocked: { reason: string; why: RunMessage; step: string; options: readonly string[] } | null,
  ): void {
    const topic = `skillflow/v1/tasks/${run}/blocked`;
    this.#client.publish(
      topic,
      blocked ? JSON.stringify({ run, ...blocked, timestamp: new Date().toISOString() }) : '',
      { qos: 1, retain: true },
    );
  }

  /** Called with every factsheet a robot service publishes (how robots join the fleet). */
  onFactsheet(listener: (presence: RobotPresence) => void): () => void {
    this.#factsheetListeners.add(listener);
    return () => this.#factsheetListeners.delete(listener);
  }

  /** Called with a robot's serial number whenever its connection or state changes. */
  onRobotChange(listener: (robot: string) => void): () => void {
    this.#watchers.add(listener);
    return () => this.#watchers.delete(listener);
  }

  async close(): Promise<void> {
    for (const w of this.#waiting.values())
      for (const done of w.values()) done({ feasible: false, reason: 'the fleet connection was closed' });
    this.#waiting.clear();
    this.#askedAt.clear();
    await this.#client.endAsync();
  }

  #ask(q: ActionQuery): Promise<ActionAssessment> {
    return this.#askAll([q]).then((answers) => answers[0]!);
  }

  #askAll(queries: readonly ActionQuery[]): Promise<ActionAssessment[]> {
    const byRobot = new Map<string, { action: ReturnType<typeof queryAction>; index: number }[]>();
    const out: Promise<ActionAssessment>[] = [];
    queries.forEach((q, index) => {
      const request =
        q.skill === 'move'
          ? {
              actionType: 'move',
              actionParameters: [{ key: 'to', value: q.location }, ...(q.from ? [{ key: 'from', value: q.from }] : [])],
            }
          : {
              actionType: q.skill,
              actionParameters: protocolParameters(q.skill, q.location, q.inputs),
              nodeId: q.location,
            };
      const action = queryAction('canPerform', request);
      const list = byRobot.get(q.robot) ?? [];
      list.push({ action, index });
      byRobot.set(q.robot, list);
      out.push(Promise.resolve({ feasible: false, reason: `${q.robot} is not online` }));
    });
    for (const [robot, list] of byRobot) {
      const presence = this.#robots.get(robot);
      if (!presence?.online) continue;
      const waiting = this.#waiting.get(robot) ?? new Map<string, (a: ActionAssessment) => void>();
      this.#waiting.set(robot, waiting);
      const askedAt = ++this.#sent;
      for (const { action, index } of list) {
        this.#askedAt.set(action.actionId, askedAt);
        out[index] = new Promise<ActionAssessment>((resolve) => {
          const timer = setTimeout(() => {
            waiting.delete(action.actionId);
            this.#askedAt.delete(action.actionId);
            resolve({ feasible: false, reason: `${robot} did not answer within ${this.#timeoutMs} ms` });
          }, this.#timeoutMs);
          waiting.set(action.actionId, (a) => {
            clearTimeout(timer);
            if (a.feasible && a.durationS !== undefined) this.#remember(queries[index]!, a.durationS);
            resolve(a);
          });
        });
      }
      // A robot keeps the last 100 instant-action states: ask at most 50 at once.
      for (let i = 0; i < list.length; i += 50) {
        const message = this.#headers.stamp(presence.robot, 'instantActions', {
          actions: list.slice(i, i + 50).map((x) => x.action),
        });
        this.#client.publish(buildTopic(presence.robot, 'instantActions'), JSON.stringify(message), { qos: 0 });
      }
    }
    return Promise.all(out);
  }

  #notify(robot: string): void {
    const tracking = this.#tracking.get(robot);
    if (tracking?.size) for (const t of [...tracking]) this.#judge(t);
    for (const w of [...this.#watchers]) w(robot);
  }

  #receive(topic: string, payload: Buffer): void {
    // Transfer-of-control answers have their own listener (listenForResolutions).
    if (topic.startsWith('skillflow/')) return;
    const v = validateIncoming(topic, payload);
    if (!v.ok) {
      if (v.code === 'empty_payload') return;
      this.#log(`dropped message on ${topic.slice(0, 200)}: ${v.message} [${v.code}]`);
      const t = parseTopic(topic);
      const known = t.ok ? this.#robots.get(t.robot.serialNumber) : undefined;
      if (known) known.rejected++;
      return;
    }
    if (v.topic !== 'connection' && v.topic !== 'factsheet' && v.topic !== 'state') return;
    const key = v.robot.serialNumber;
    let presence = this.#robots.get(key);
    if (!presence) {
      presence = { robot: v.robot, online: false, rejected: 0 };
      this.#robots.set(key, presence);
    }
    if (v.topic === 'connection') {
      const connection = v.message as Connection;
      // The same message again (a retained copy after the live one, on resubscribing) is no news.
      const seen = this.#lastConnection.get(key);
      if (seen && seen.headerId === connection.headerId && seen.timestamp === connection.timestamp) return;
      this.#lastConnection.set(key, connection);
      presence.online = connection.connectionState === 'ONLINE';
      presence.announcements = (presence.announcements ?? 0) + 1;
      if (presence.online) this.#resendOnAnnouncement(key);
      // A robot that comes online while we listen published its retained factsheet just before.
      // Aedes 1.2 does not forward a retained QoS 0 publish to existing subscribers (measured), so
      // subscribe to that robot's factsheet topic as well: a new subscription gets the retained
      // copy from any broker. factsheetRequest covers robots that do not retain it.
      if (presence.online && !presence.factsheet) {
        this.#client.subscribe(buildTopic(presence.robot, 'factsheet'), { qos: 1 });
        this.#requestFactsheet(presence);
      }
    } else if (v.topic === 'factsheet') {
      presence.factsheet = v.message as Factsheet;
      for (const l of [...this.#factsheetListeners]) l(presence);
    }
    if (v.topic !== 'state') {
      this.#notify(key);
      return;
    }
    {
      const state = v.message as State;
      // A state older than the last one (a replay, or reordered delivery) does not follow from
      // anything the robot did since: ignore it. A restarted robot counts headerIds from 0 again,
      // but with a newer timestamp.
      const last = presence.state;
      const at = Date.parse(state.timestamp);
      // Nor does one from the future (beyond clock skew): it would make every real state after it look old.
      if (
        at > Date.now() + MAX_CLOCK_SKEW_MS ||
        (last && state.headerId <= last.headerId && at <= Date.parse(last.timestamp))
      ) {
        presence.rejected++;
        return;
      }
      presence.state = state;
      const waiting = this.#waiting.get(key);
      let answeredUpTo = 0;
      if (waiting?.size) {
        for (const as of state.actionStates) {
          const done = waiting.get(as.actionId);
          if (!done) continue;
          const answer = queryAnswer(state, as.actionId);
          if (!answer || answer.status === 'pending') continue;
          waiting.delete(as.actionId);
          answeredUpTo = Math.max(answeredUpTo, this.#askedAt.get(as.actionId) ?? 0);
          this.#askedAt.delete(as.actionId);
          if (answer.status === 'failed') done({ feasible: false, reason: answer.message });
          // The robot's own estimate, when it gives one, is what the planner counts (thesis §6.3.2).
          else if (answer.result.feasible)
            done(
              answer.result.durationS !== undefined
                ? { feasible: true, durationS: answer.result.durationS }
                : { feasible: true },
            );
          else
            done({
              feasible: false,
              reason: answer.result.detail ?? answer.result.reason,
              ...(answer.result.refusal ? { refusal: answer.result.refusal } : {}),
            });
        }
      }
      if (answeredUpTo > 0 || this.#answeredUpTo.has(key)) this.#answeredUpTo.set(key, answeredUpTo);
      this.#notify(key);
    }
  }
}

const MAX_ESTIMATES = 10_000;

/** One action in flight, for `#judge` to decide from the robot's states. */
interface Tracked {
  readonly serial: string;
  readonly request: ActionRequest;
  readonly orderId: string;
  readonly actionId: string;
  /** false: an order sent before a restart, watched but never sent again. */
  readonly sendIt: boolean;
  readonly body: Omit<Order, keyof Header>;
  /** Where the robot was when the order went out: a travel to there needs no driving. */
  readonly wasAt: string | undefined;
  /** Reconnects of the fleet and announcements of the robot until then (states may be lost across either). */
  readonly gapSince: { readonly fleet: number; readonly robot: number };
  readonly waitedSince: number;
  /** The robot's state shows the order. */
  accepted: boolean;
  /** … and it under way. */
  started: boolean;
  ended: boolean;
  /** The robot's announcements when the order last went out: a later one may mean it never got it. */
  sentUnder: number;
  /** When it last went out (FleetGateway #sent): a state answering a later question shows it lost. */
  sentAt: number;
  /** The backoff until the next resend. */
  resendInMs: number;
  resend: Timer | undefined;
  timer: Timer | undefined;
  resolve: (o: ActionOutcome) => void;
}

function refersTo(
  e: { errorReferences?: { referenceKey: string; referenceValue: string }[] },
  key: string,
  value: string,
): boolean {
  return (e.errorReferences ?? []).some((r) => r.referenceKey === key && r.referenceValue === value);
}

function estimateKey(q: ActionQuery): string {
  return JSON.stringify([
    q.robot,
    q.skill,
    q.location,
    q.from ?? null,
    Object.entries(q.inputs).sort(([a], [b]) => (a < b ? -1 : 1)),
  ]);
}

/** How far ahead of ours a robot's clock may be. */
const MAX_CLOCK_SKEW_MS = 5 * 60 * 1000;

function parseVerdict(text: string | undefined): string | undefined {
  if (!text) return undefined;
  try {
    const v = JSON.parse(text) as { verdict?: unknown };
    return typeof v.verdict === 'string' ? v.verdict : undefined;
  } catch {
    return undefined;
  }
}
