// A simulated robot service: one robot of the scenario speaking VDA 5050 2.1 over MQTT. It is the
// reference a developer of a real robot service reads to learn the protocol, so each rule says
// where it comes from. The rules in short (README.md next to this file has the full picture):
//
// - Connect with a last will (connection CONNECTIONBROKEN, QoS 1, retained); subscribe to its own
//   `order` and `instantActions`; publish the factsheet (retained), a state, and last connection
//   ONLINE (QoS 1, retained). ONLINE comes last: once the fleet sees it, the robot is listening.
// - One order at a time. A new order while the previous one still runs is rejected with an
//   `orderError` warning (2.1 §6.6.2 Figure 8 step 3), not queued: the fleet decides what runs next.
// - The actions of an order run one after another: WAITING → INITIALIZING → RUNNING (⇄ PAUSED) →
//   FINISHED | FAILED, and each change is published as a state. Travel (along edges, or on the
//   robot's own path to the first node) sets `driving`. Arriving updates lastNodeId,
//   lastNodeSequenceId and agvPosition.
// - A failure aborts the rest of the order: the remaining actions become FAILED and the node and
//   edge states are cleared. The error's errorType is the skill's outcome (navigation_error,
//   not_found, …), or actionFailed when the failure is no modelled outcome.
// - canPerform / estimateDuration are answered at once from the model. The robot uses its own fork
//   of the KB: its own view of where it is and what it carries.
import type { KnowledgeBase } from '@skillflow/core';
import { connectMqtt, type MqttClient, type MqttTlsOptions } from '../mqtt/client.ts';
import {
  buildTopic,
  createHeaderFactory,
  DEFAULT_MAX_PAYLOAD_BYTES,
  formatQueryResult,
  MOVE_QUERY_TYPE,
  TOPIC_PUBLISH,
  validateIncoming,
  type Action,
  type ActionState,
  type ActionStatus,
  type AgvPosition,
  type EdgeState,
  type Header,
  type HeaderFactory,
  type InstantActions,
  type NodeState,
  type Order,
  type RobotId,
  type State,
  type TopicMessageMap,
  type TopicOptions,
  type ValidateOptions,
  type VdaError,
} from '../mqtt/vda5050.ts';
import { applyEffect, assessAction, inputsOf, travelSeconds } from './assess.ts';
import { realClock, type Clock, type Timer } from './clock.ts';
import { buildFactsheet, type SkillflowFactsheet } from './factsheet.ts';
import { FaultBook, type Fault } from './faults.ts';
import { checkOrderCapabilities, checkOrderShape, ERROR_TYPES, ref, warning } from './orders.ts';
import { robotProfile, type RobotProfile } from './profile.ts';
import { answerQuery, isQueryAction } from './queries.ts';

/** Simulated time runs this many times faster than the robots' own estimates. */
export const DEFAULT_SPEED = 20;
/** VDA 5050 asks for a state at least every 30 s (2.1 §6.10); events publish in between. */
export const DEFAULT_STATE_INTERVAL_MS = 10_000;
/** Instant-action states (query answers) kept until the next order, newest last. */
export const MAX_INSTANT_ACTION_STATES = 100;
/** Active errors kept; older ones are dropped so a fleet spamming bad orders cannot grow the state. */
export const MAX_ERRORS = 50;

export interface SimRobotOptions {
  /** The scenario KB. The robot works on its own fork and never writes to this one. */
  readonly kb: KnowledgeBase;
  readonly robotId: string;
  readonly brokerUrl: string;
  /** Default DEFAULT_SPEED. 1 = real time. */
  readonly speed?: number;
  readonly clock?: Clock;
  readonly faults?: readonly Fault[];
  /** One line per notable event (ignored messages, injected faults). Default: stderr. */
  readonly log?: (line: string) => void;
  /** mapId in agvPosition; positions are the scenario's location positions. Default "skillflow". */
  readonly mapId?: string;
  readonly stateIntervalMs?: number;
  readonly topic?: TopicOptions;
  /** Default `skillflow-sim-<serialNumber>`. */
  readonly clientId?: string;
  /** Default: the serialNumber, as config/mosquitto/acl expects of robots. */
  readonly username?: string;
  readonly password?: string;
  /** For mqtts:// brokers. */
  readonly tls?: MqttTlsOptions;
  /** ms between reconnect attempts after the broker went away; default 1000. */
  readonly reconnectPeriodMs?: number;
  /** Larger incoming messages are dropped unparsed; default 256 KiB (declared in the factsheet). */
  readonly maxPayloadBytes?: number;
}

/** One unit of execution: reach a node (travel, possibly zero-length) or run one node action. */
type Step =
  | {
      readonly kind: 'travel';
      readonly nodeId: string;
      readonly sequenceId: number;
      readonly edge?: { readonly edgeId: string; readonly sequenceId: number };
    }
  | { readonly kind: 'action'; readonly action: Action; readonly nodeId: string };

interface Running {
  readonly step: Step;
  /** Action type, or "move" for travel. */
  readonly skill: string;
  /** Simulated ms; Infinity = never finishes (hang fault). */
  readonly durationMs: number;
  readonly fault: Fault | undefined;
  readonly from?: string;
  /** Progress in simulated ms up to `resumedAt`. */
  elapsedMs: number;
  /** Clock time progress last (re)started; undefined while paused. */
  resumedAt: number | undefined;
  timer: Timer | undefined;
  faultFired: boolean;
}

type StateBody = Omit<State, keyof Header>;

const BATTERY = { batteryCharge: 100, charging: false } as const;
const SAFETY = { eStop: 'NONE', fieldViolation: false } as const;

export class SimulatedRobot {
  readonly id: string;
  readonly vda: RobotId;
  readonly profile: RobotProfile;

  readonly #kb: KnowledgeBase;
  readonly #clock: Clock;
  readonly #speed: number;
  readonly #log: (line: string) => void;
  readonly #headers: HeaderFactory;
  readonly #faults = new FaultBook();
  readonly #options: SimRobotOptions;
  #client: MqttClient | undefined;
  readonly #topics: Partial<Record<keyof TopicMessageMap, string>> = {};
  readonly #validation: ValidateOptions;

  // What `state` reports.
  #orderId = '';
  /** The latest orders taken as new (ids), oldest first: a resend taken again would run its actions twice. */
  readonly #taken: string[] = [];
  #orderUpdateId = 0;
  #lastNodeId: string;
  #lastNodeSequenceId = 0;
  #nodeStates: NodeState[] = [];
  #edgeStates: EdgeState[] = [];
  readonly #actionStates = new Map<string, ActionState>();
  #instantIds: string[] = [];
  #errors: VdaError[] = [];
  #paused = false;
  /** Heading of the last travel, kept after arriving. */
  #theta = 0;

  // Execution of the current order.
  #steps: Step[] = [];
  #running: Running | undefined;
  /** Last released node of the current order: where an order update must stitch (2.1 §6.6.2). */
  #decision: { nodeId: string; sequenceId: number } | undefined;
  /** Actions on horizon nodes, replaced by an order update. */
  #horizonActionIds = new Set<string>();
  /** A cancelled or aborted order takes no updates. */
  #closedOrderId: string | undefined;

  #heartbeat: Timer | undefined;
  /** A state is due at the end of the current job (see #publishState). */
  #statePending = false;
  #reconnectTimer: NodeJS.Timeout | undefined;
  #stopping: Promise<void> | undefined;

  constructor(options: SimRobotOptions) {
    this.#options = options;
    this.#kb = options.kb.fork();
    this.profile = robotProfile(this.#kb, options.robotId);
    this.id = this.profile.id;
    this.vda = this.profile.vda;
    this.#clock = options.clock ?? realClock;
    this.#speed = options.speed ?? DEFAULT_SPEED;
    if (!(this.#speed > 0) || !Number.isFinite(this.#speed))
      throw new RangeError(`speed must be a positive number, got ${this.#speed}`);
    this.#log = options.log ?? ((line) => process.stderr.write(`${line}\n`));
    this.#headers = createHeaderFactory({ now: () => new Date(this.#clock.now()) });
    this.#lastNodeId = this.#kb.locationOf(this.id) ?? '';
    for (const f of options.faults ?? []) this.#faults.add(f);
    this.#validation = { ...options.topic, maxPayloadBytes: options.maxPayloadBytes ?? DEFAULT_MAX_PAYLOAD_BYTES };
  }

  // ── public API ────────────────────────────────────────────────────────────────────────────────

  /** Connects, subscribes and announces itself; resolves once connection ONLINE is acknowledged by the broker. */
  async start(): Promise<void> {
    if (this.#client) throw new Error(`${this.id} already started`);
    const will = this.#headers.stamp(this.vda, 'connection', { connectionState: 'CONNECTIONBROKEN' });
    const client = await connectMqtt(this.#options.brokerUrl, {
      clientId: this.#options.clientId ?? `skillflow-sim-${this.vda.serialNumber}`,
      username: this.#options.username ?? this.vda.serialNumber,
      ...(this.#options.password !== undefined ? { password: this.#options.password } : {}),
      ...(this.#options.tls ? { tls: this.#options.tls } : {}),
      will: { topic: this.#topic('connection'), payload: JSON.stringify(will), qos: 1, retain: true },
      reconnectPeriod: this.#options.reconnectPeriodMs ?? 1000,
    });
    this.#client = client;
    client.on('message', (topic, payload) => this.#onMessage(topic, payload));
    // Fires only on reconnects: the first CONNACK came before connectMqtt resolved. mqtt.js
    // resubscribes by itself; the robot announces itself again, as after any connect.
    client.on('connect', () => void this.#announce());
    await client.subscribeAsync({ [this.#topic('order')]: { qos: 0 }, [this.#topic('instantActions')]: { qos: 0 } });
    await this.#announce();
    this.#scheduleHeartbeat();
  }

  /** Clean shutdown (2.1 §6.14): connection OFFLINE, then DISCONNECT, so the broker sends no will. Idempotent. */
  stop(): Promise<void> {
    this.#stopping ??= (async () => {
      this.#heartbeat?.cancel();
      this.#running?.timer?.cancel();
      clearTimeout(this.#reconnectTimer);
      const client = this.#client;
      if (!client) return;
      if (client.connected) {
        const offline = this.#headers.stamp(this.vda, 'connection', { connectionState: 'OFFLINE' });
        await withTimeout(
          client.publishAsync(this.#topic('connection'), JSON.stringify(offline), { qos: 1, retain: true }),
          2000,
        ).catch(() => {});
        await withTimeout(client.endAsync(), 2000).catch(() => client.endAsync(true));
      } else {
        await client.endAsync(true);
      }
    })();
    return this.#stopping;
  }

  injectFault(fault: Fault): void {
    this.#log(`sim ${this.id}: fault injected: ${JSON.stringify(fault)}`);
    this.#faults.add(fault);
  }

  clearFaults(): void {
    this.#faults.clear();
  }

  getFaults(): Fault[] {
    return this.#faults.list();
  }

  /**
   * Ids of the orders this robot took as new, oldest first (the last 256): what it ran. An exact
   * repeat of its current order is not taken again (2.1 §6.6.4.3).
   */
  takenOrders(): readonly string[] {
    return this.#taken;
  }

  /** What the next state message would say (without header). */
  getState(): StateBody {
    return structuredClone(this.#body());
  }

  /** The robot's own belief of where it is (a location id). */
  getLocation(): string | undefined {
    return this.#kb.locationOf(this.id);
  }

  getFactsheet(): SkillflowFactsheet {
    return this.#factsheet();
  }

  isConnected(): boolean {
    return this.#client?.connected ?? false;
  }

  // ── MQTT ──────────────────────────────────────────────────────────────────────────────────────

  #topic(topic: keyof TopicMessageMap): string {
    this.#topics[topic] ??= buildTopic(this.vda, topic, this.#options.topic);
    return this.#topics[topic];
  }

  #factsheet(): SkillflowFactsheet {
    return buildFactsheet(this.profile, this.#headers, {
      maxPayloadBytes: this.#options.maxPayloadBytes ?? DEFAULT_MAX_PAYLOAD_BYTES,
      stateIntervalS: (this.#options.stateIntervalMs ?? DEFAULT_STATE_INTERVAL_MS) / 1000,
    });
  }

  /** Publishes with the topic's QoS/retain from TOPIC_PUBLISH. Offline: dropped, and no headerId is used up. */
  #send(topic: 'state' | 'factsheet', body: () => object): void {
    const client = this.#client;
    if (!client?.connected) return;
    // With a callback mqtt.js reports a publish while disconnecting to it instead of throwing.
    client.publish(this.#topic(topic), JSON.stringify(body()), TOPIC_PUBLISH[topic], ignore);
  }

  /**
   * A state after every event (2.1 §6.10) — a message handled, a step that starts, a step that
   * ends — with everything that changed in it in one message: an order accepted, its node reached
   * and its action initialized and RUNNING are one state; the action's end is the next. The
   * event's handler publishes it when it is done (#flushState); anything else that changes the
   * state is published at the end of the current job.
   */
  #publishState(): void {
    if (this.#statePending) return;
    this.#statePending = true;
    queueMicrotask(this.#flushLater);
  }

  /** Made once: a closure per state would cost more than the state (tsx names each one). */
  readonly #flushLater = (): void => this.#flushState();

  #flushState(): void {
    if (!this.#statePending) return;
    this.#statePending = false;
    this.#publishStateNow();
  }

  #publishStateNow(): void {
    this.#send('state', () => Object.assign(this.#headers.next(this.vda, 'state'), this.#body()));
  }

  async #announce(): Promise<void> {
    const client = this.#client;
    if (!client?.connected) return;
    this.#send('factsheet', () => this.#factsheet());
    this.#publishStateNow();
    const online = this.#headers.stamp(this.vda, 'connection', { connectionState: 'ONLINE' });
    // QoS 1 and awaited: the broker handles one connection's packets in order, so the PUBACK also
    // proves the retained factsheet before it is stored — a subscriber that sees ONLINE sees both.
    await client
      .publishAsync(this.#topic('connection'), JSON.stringify(online), { qos: 1, retain: true })
      .catch((err: Error) => {
        this.#log(`sim ${this.id}: could not publish ONLINE: ${err.message}`);
      });
  }

  #scheduleHeartbeat(): void {
    this.#heartbeat = this.#clock.schedule(this.#options.stateIntervalMs ?? DEFAULT_STATE_INTERVAL_MS, () => {
      this.#publishState();
      this.#scheduleHeartbeat();
    });
  }

  #onMessage(topic: string, payload: Buffer): void {
    const v = validateIncoming(topic, payload, this.#validation);
    if (!v.ok) {
      // Not taken into the buffer (2.1 §6.6.4.1); reported as warning until the next accepted order.
      this.#log(`sim ${this.id}: ignored message on ${topic}: ${v.code}: ${v.message.slice(0, 300)}`);
      this.#errors = this.#errors.filter((e) => e.errorType !== ERROR_TYPES.validation);
      this.#reject(
        warning(ERROR_TYPES.validation, `${v.code}: ${v.message.slice(0, 300)}`, [ref('topic', topic.slice(0, 200))]),
      );
      this.#flushState();
      return;
    }
    try {
      if (v.topic === 'order') this.#onOrder(v.message);
      else if (v.topic === 'instantActions') this.#onInstantActions(v.message);
    } catch (err) {
      // A bug in the simulator must not take the process (and the whole fleet) down.
      this.#log(`sim ${this.id}: internal error on ${v.topic}: ${(err as Error).stack ?? String(err)}`);
    }
    this.#flushState();
  }

  /** Simulates losing the network: the broker sees the socket close without DISCONNECT and publishes the will. */
  #dropConnection(fault: Fault): void {
    const client = this.#client;
    if (!client?.connected) return;
    this.#log(
      `sim ${this.id}: fault: dropping the connection${fault.reconnectAfterMs !== undefined ? `, back in ${fault.reconnectAfterMs} ms` : ''}`,
    );
    client.options.reconnectPeriod = 0; // mqtt.js reads it when the socket closes: no automatic reconnect
    client.stream.destroy();
    if (fault.reconnectAfterMs === undefined) return;
    this.#reconnectTimer = setTimeout(() => {
      if (this.#stopping) return;
      client.options.reconnectPeriod = this.#options.reconnectPeriodMs ?? 1000;
      client.reconnect();
    }, fault.reconnectAfterMs);
  }

  // ── orders (2.1 §6.6.2 Figure 8) ──────────────────────────────────────────────────────────────

  #onOrder(order: Order): void {
    if (this.#orderId !== '' && order.orderId === this.#orderId) {
      this.#onOrderUpdate(order);
      return;
    }
    const shape = checkOrderShape(order); // Figure 8 step 1 comes before "is it new?"
    if (shape) {
      this.#reject(shape);
      return;
    }
    if (this.#isBusy()) {
      const why = `still executing order ${this.#orderId}; send the new order after it ended or cancel it`;
      this.#reject(warning(ERROR_TYPES.order, why, [ref('orderId', order.orderId)]));
      return;
    }
    const problems = checkOrderCapabilities(this.profile, order, 0, this.#lastNodeId);
    if (problems.length) {
      this.#reject(...problems);
      return;
    }

    // Accept: the previous order's states go, including answered queries (2.1 §6.11: "kept until a new order").
    this.#actionStates.clear();
    this.#instantIds = [];
    this.#errors = [];
    this.#orderId = order.orderId;
    this.#orderUpdateId = order.orderUpdateId;
    this.#closedOrderId = undefined;
    this.#taken.push(order.orderId);
    if (this.#taken.length > 256) this.#taken.shift();
    this.#nodeStates = [];
    this.#edgeStates = [];
    this.#horizonActionIds = new Set();
    this.#addOrderStates(order, 0);
    this.#steps = buildSteps(order, 0);
    this.#decision = decisionPoint(order);
    this.#publishState();
    this.#advance();
  }

  #onOrderUpdate(order: Order): void {
    const refs = [ref('orderId', order.orderId), ref('orderUpdateId', String(order.orderUpdateId))];
    if (order.orderUpdateId < this.#orderUpdateId) {
      this.#reject(
        warning(
          ERROR_TYPES.orderUpdate,
          `orderUpdateId ${order.orderUpdateId} is older than ${this.#orderUpdateId}`,
          refs,
        ),
      );
      return;
    }
    if (order.orderUpdateId === this.#orderUpdateId) {
      // 2.1 §6.6.4.3: a repeat is ignored. The state goes out again, because the fleet resends only
      // when it has not seen one that reflects the order.
      this.#publishState();
      return;
    }
    if (this.#closedOrderId === order.orderId) {
      this.#reject(warning(ERROR_TYPES.orderUpdate, `order ${order.orderId} was cancelled or aborted`, refs));
      return;
    }
    const shape = checkOrderShape(order);
    if (shape) {
      this.#reject(shape);
      return;
    }
    const first = order.nodes[0]!;
    const d = this.#decision;
    if (!d || first.nodeId !== d.nodeId || first.sequenceId !== d.sequenceId) {
      const at = d ? `${d.nodeId} (sequenceId ${d.sequenceId})` : 'nothing';
      this.#reject(
        warning(ERROR_TYPES.orderUpdate, `an update must start at the last released node ${at}`, [
          ...refs,
          ref('nodeId', first.nodeId),
        ]),
      );
      return;
    }
    const problems = checkOrderCapabilities(this.profile, order, 1, d.nodeId);
    if (problems.length) {
      this.#reject(...problems);
      return;
    }

    // Accept: the horizon is replaced; the stitching node keeps what the first message said.
    this.#nodeStates = this.#nodeStates.filter((n) => n.released);
    this.#edgeStates = this.#edgeStates.filter((e) => e.released);
    for (const id of this.#horizonActionIds) this.#actionStates.delete(id);
    this.#horizonActionIds = new Set();
    this.#orderUpdateId = order.orderUpdateId;
    this.#addOrderStates(order, 1);
    this.#steps.push(...buildSteps(order, 1));
    this.#decision = decisionPoint(order);
    this.#publishState();
    this.#advance();
  }

  #addOrderStates(order: Order, fromIndex: number): void {
    for (let i = fromIndex; i < order.nodes.length; i++) {
      const node = order.nodes[i]!;
      const edge = i > 0 ? order.edges[i - 1] : undefined;
      if (edge) this.#edgeStates.push({ edgeId: edge.edgeId, sequenceId: edge.sequenceId, released: edge.released });
      this.#nodeStates.push({ nodeId: node.nodeId, sequenceId: node.sequenceId, released: node.released });
      for (const a of node.actions) {
        this.#actionStates.set(a.actionId, { actionId: a.actionId, actionType: a.actionType, actionStatus: 'WAITING' });
        if (!node.released) this.#horizonActionIds.add(a.actionId);
      }
    }
  }

  /** Figure 8 step 3: node states left, or actions neither FINISHED nor FAILED. */
  #isBusy(): boolean {
    if (this.#running || this.#steps.length > 0 || this.#nodeStates.length > 0) return true;
    for (const s of this.#actionStates.values())
      if (s.actionStatus !== 'FINISHED' && s.actionStatus !== 'FAILED') return true;
    return false;
  }

  #reject(...errors: VdaError[]): void {
    for (const e of errors) this.#log(`sim ${this.id}: ${e.errorType}: ${e.errorDescription ?? ''}`);
    this.#addErrors(...errors);
    this.#publishState();
  }

  #addErrors(...errors: VdaError[]): void {
    this.#errors.push(...errors);
    if (this.#errors.length > MAX_ERRORS) this.#errors.splice(0, this.#errors.length - MAX_ERRORS);
  }

  // ── execution ─────────────────────────────────────────────────────────────────────────────────

  /** Starts steps until one takes time (or the order is done, failed, or the robot paused). */
  #advance(): void {
    while (!this.#running && !this.#paused && !this.#stopping) {
      const step = this.#steps.shift();
      if (!step) return;
      if (step.kind === 'travel') this.#startTravel(step);
      else this.#startAction(step);
    }
  }

  #startTravel(step: Step & { kind: 'travel' }): void {
    const from = this.#lastNodeId;
    if (from === step.nodeId) {
      this.#arrive(step);
      return;
    } // already there: the node counts as traversed (2.1 §6.6.1)
    const fault = this.#faults.take({ step: 'travel', skill: MOVE_QUERY_TYPE });
    if (fault) this.#log(`sim ${this.id}: fault ${fault.kind} triggers on travel to ${step.nodeId}`);
    const seconds = travelSeconds(this.#kb, this.profile, from, step.nodeId);
    this.#run({
      step,
      skill: MOVE_QUERY_TYPE,
      durationMs: fault?.kind === 'hang' ? Infinity : this.#ms(seconds),
      fault,
      from,
    });
  }

  #startAction(step: Step & { kind: 'action' }): void {
    const { action } = step;
    this.#setStatus(action.actionId, 'INITIALIZING');
    this.#publishState();
    const a = assessAction(this.#kb, this.profile, {
      skill: action.actionType,
      location: step.nodeId,
      inputs: inputsOf(action.actionParameters),
    });
    if (!a.feasible) {
      this.#fail(step, a.reason, a.detail);
      return;
    }
    const fault = this.#faults.take({ step: 'action', skill: action.actionType });
    if (fault) this.#log(`sim ${this.id}: fault ${fault.kind} triggers on ${action.actionType} ${action.actionId}`);
    this.#setStatus(action.actionId, 'RUNNING');
    this.#run({
      step,
      skill: action.actionType,
      durationMs: fault?.kind === 'hang' ? Infinity : this.#ms(a.durationS),
      fault,
    });
  }

  #run(r: Omit<Running, 'elapsedMs' | 'resumedAt' | 'timer' | 'faultFired'>): void {
    // Field by field, not `{ ...r, … }`: V8 takes a slow path for the spread (4.6 µs of every action).
    this.#running = {
      step: r.step,
      skill: r.skill,
      durationMs: r.durationMs,
      fault: r.fault,
      ...(r.from !== undefined ? { from: r.from } : {}),
      elapsedMs: 0,
      resumedAt: undefined,
      timer: undefined,
      faultFired: false,
    };
    // The start is shown before anything can end it, even a step that takes no time: a fleet
    // believes an end only of what it saw under way. (Published now, with anything pending.)
    this.#statePending = false;
    this.#publishStateNow();
    this.#arm();
  }

  /** Schedules the running step's next event: its fault (fail/disconnect at `at`) or its end. */
  #arm(): void {
    const r = this.#running;
    if (!r || this.#paused) return;
    r.resumedAt = this.#clock.now();
    const faultAt =
      r.fault && !r.faultFired && (r.fault.kind === 'fail' || r.fault.kind === 'disconnect')
        ? clamp01(r.fault.at ?? 0.5) * r.durationMs
        : Infinity;
    const event = faultAt <= r.durationMs ? 'fault' : 'end';
    const at = Math.min(faultAt, r.durationMs);
    if (!Number.isFinite(at)) return; // hang: nothing will happen until cancelOrder
    const wait = at - r.elapsedMs;
    // Something due now happens now: a timer, even of 0 ms, would wait at least a millisecond.
    if (wait <= 0) {
      this.#fire(r, at, event);
      return;
    }
    r.timer = this.#clock.schedule(wait, () => {
      this.#fire(r, at, event);
      this.#flushState();
    });
  }

  #fire(r: Running, at: number, event: 'fault' | 'end'): void {
    if (this.#running !== r) return;
    r.timer = undefined;
    r.elapsedMs = at;
    if (event === 'end') {
      this.#complete(r);
      return;
    }
    r.faultFired = true;
    const fault = r.fault!;
    if (fault.kind === 'disconnect') {
      this.#dropConnection(fault);
      this.#arm(); // keep going offline, as a robot that loses the broker does (2.1 §6.14)
      return;
    }
    const outcome = fault.outcome ?? (r.step.kind === 'travel' ? 'navigation_error' : ERROR_TYPES.actionFailed);
    if (r.step.kind === 'action' && r.skill === 'inspect' && outcome === 'defect') {
      this.#complete(r, '{"verdict":"fail"}');
      return;
    }
    this.#fail(r.step, outcome, fault.description ?? `injected fault: ${outcome}`);
  }

  #progressMs(r: Running): number {
    return r.elapsedMs + (r.resumedAt === undefined ? 0 : this.#clock.now() - r.resumedAt);
  }

  #complete(r: Running, resultDescription?: string): void {
    this.#running = undefined;
    if (r.step.kind === 'travel') {
      this.#arrive(r.step);
    } else {
      const { action, nodeId } = r.step;
      applyEffect(this.#kb, this.profile, action.actionType, nodeId, inputsOf(action.actionParameters));
      const result = resultDescription ?? (action.actionType === 'inspect' ? '{"verdict":"pass"}' : undefined);
      this.#setStatus(action.actionId, 'FINISHED', result);
      this.#publishState();
    }
    this.#advance();
  }

  #arrive(step: Step & { kind: 'travel' }): void {
    if (step.nodeId !== this.#lastNodeId) {
      this.#theta = this.#position(step.nodeId, 0)?.theta ?? this.#theta;
      applyEffect(this.#kb, this.profile, MOVE_QUERY_TYPE, step.nodeId, {});
    }
    this.#lastNodeId = step.nodeId;
    this.#lastNodeSequenceId = step.sequenceId;
    this.#nodeStates = this.#nodeStates.filter((n) => n.sequenceId !== step.sequenceId);
    if (step.edge) this.#edgeStates = this.#edgeStates.filter((e) => e.sequenceId !== step.edge!.sequenceId);
    this.#publishState();
  }

  /**
   * Ends the step FAILED and aborts the rest of the order. The sim does not model stopping between
   * nodes: a robot whose travel fails is reported back at its last node.
   */
  #fail(step: Step, errorType: string, description: string): void {
    this.#running?.timer?.cancel();
    this.#running = undefined;
    const refs = [ref('orderId', this.#orderId)];
    if (step.kind === 'action') {
      this.#setStatus(step.action.actionId, 'FAILED');
      refs.push(ref('actionId', step.action.actionId), ref('nodeId', step.nodeId));
    } else {
      refs.push(ref('nodeId', step.nodeId), ...(step.edge ? [ref('edgeId', step.edge.edgeId)] : []));
    }
    this.#log(`sim ${this.id}: ${errorType}: ${description}`);
    this.#addErrors(warning(errorType, description, refs));
    this.#abortOrder();
    this.#publishState();
  }

  /** Remaining actions FAILED, no node/edge states left: the robot can take a new order. */
  #abortOrder(resultDescription?: string): void {
    for (const s of this.#actionStates.values())
      if (s.actionStatus === 'WAITING') this.#setStatus(s.actionId, 'FAILED', resultDescription);
    this.#steps = [];
    this.#nodeStates = [];
    this.#edgeStates = [];
    this.#horizonActionIds = new Set();
    this.#closedOrderId = this.#orderId;
  }

  #setStatus(actionId: string, actionStatus: ActionStatus, resultDescription?: string): void {
    const s = this.#actionStates.get(actionId);
    if (!s) return;
    this.#actionStates.set(actionId, {
      ...s,
      actionStatus,
      ...(resultDescription !== undefined ? { resultDescription } : {}),
    });
  }

  #ms(seconds: number): number {
    return (seconds * 1000) / this.#speed;
  }

  // ── instant actions (2.1 §6.8.2) ──────────────────────────────────────────────────────────────

  #onInstantActions(message: InstantActions): void {
    for (const action of message.actions) {
      // A resent instantActions message must not run its actions twice.
      if (this.#actionStates.has(action.actionId)) continue;
      this.#instantAction(action);
    }
    this.#publishState();
    this.#advance();
  }

  #instantAction(action: Action): void {
    const done = (status: 'FINISHED' | 'FAILED', resultDescription?: string) =>
      this.#recordInstant(action, status, resultDescription);
    const failWith = (errorType: string, why: string) => {
      done('FAILED');
      this.#addErrors(warning(errorType, why, [ref('actionId', action.actionId)]));
    };
    if (isQueryAction(action.actionType)) {
      const subject = action.actionParameters?.find((p) => p.key === 'actionType')?.value;
      const fault = this.#faults.take({ step: 'query', skill: typeof subject === 'string' ? subject : '' });
      if (fault) {
        done(
          'FINISHED',
          formatQueryResult({
            feasible: false,
            reason: 'refused',
            detail: fault.description ?? 'injected fault: refuse',
          }),
        );
        return;
      }
      const answer = answerQuery(this.#kb, this.profile, action, this.getLocation());
      if (!answer.ok) {
        failWith(ERROR_TYPES.instantAction, answer.message);
        return;
      }
      // Durations in the robot's own time: a simulation N times faster says so, since the fleet
      // derives its action timeouts from this answer.
      const result =
        answer.result.feasible && answer.result.durationS !== undefined
          ? { ...answer.result, durationS: answer.result.durationS / this.#speed }
          : answer.result;
      done('FINISHED', formatQueryResult(result));
      return;
    }
    switch (action.actionType) {
      case 'cancelOrder':
        if (!this.#isBusy()) {
          failWith(ERROR_TYPES.noOrderToCancel, 'there is no order to cancel');
          return;
        } // 2.1 §6.6.3.2
        this.#cancelOrder();
        done('FINISHED');
        return;
      case 'startPause':
        this.#pause();
        done('FINISHED');
        return;
      case 'stopPause':
        this.#resume();
        done('FINISHED');
        return;
      case 'stateRequest':
        done('FINISHED'); // the state that follows every instantActions message is the answer
        return;
      case 'factsheetRequest':
        this.#send('factsheet', () => this.#factsheet());
        done('FINISHED');
        return;
      default:
        failWith(
          ERROR_TYPES.instantAction,
          `'${action.actionType}' is not an instant action of ${this.id} (see its factsheet)`,
        );
        return;
    }
  }

  #recordInstant(action: Action, actionStatus: 'FINISHED' | 'FAILED', resultDescription?: string): void {
    this.#actionStates.set(action.actionId, {
      actionId: action.actionId,
      actionType: action.actionType,
      actionStatus,
      ...(resultDescription !== undefined ? { resultDescription } : {}),
    });
    this.#instantIds.push(action.actionId);
    if (this.#instantIds.length > MAX_INSTANT_ACTION_STATES) this.#actionStates.delete(this.#instantIds.shift()!);
  }

  /**
   * 2.1 §6.6.3: stop; running and waiting actions FAILED; node and edge states deleted; orderId and
   * orderUpdateId kept. The sim can stop at once, so cancelOrder is FINISHED right away. Like a
   * failed travel, a robot stopped between nodes is reported at its last node.
   */
  #cancelOrder(): void {
    const r = this.#running;
    if (r) {
      r.timer?.cancel();
      this.#running = undefined;
      if (r.step.kind === 'action') this.#setStatus(r.step.action.actionId, 'FAILED', 'cancelled');
    }
    this.#log(`sim ${this.id}: order ${this.#orderId} cancelled`);
    this.#abortOrder('cancelled');
  }

  /** startPause: the running action PAUSED, no driving; progress is kept for stopPause. */
  #pause(): void {
    if (this.#paused) return;
    this.#paused = true;
    const r = this.#running;
    if (!r) return;
    r.timer?.cancel();
    r.timer = undefined;
    r.elapsedMs = this.#progressMs(r);
    r.resumedAt = undefined;
    if (r.step.kind === 'action') this.#setStatus(r.step.action.actionId, 'PAUSED');
  }

  #resume(): void {
    if (!this.#paused) return;
    this.#paused = false;
    const r = this.#running;
    if (!r) return;
    if (r.step.kind === 'action') this.#setStatus(r.step.action.actionId, 'RUNNING');
    this.#arm();
  }

  // ── state ─────────────────────────────────────────────────────────────────────────────────────

  /**
   * What the next state says (without header). It is serialized at once, so it shares the robot's
   * own lists instead of copying them; getState() hands out a copy.
   */
  #body(): StateBody {
    const r = this.#running;
    const travel = r?.step.kind === 'travel' ? (r as Running & { step: Step & { kind: 'travel' } }) : undefined;
    const fraction = travel ? Math.min(1, this.#progressMs(travel) / travel.durationMs) : 0;
    const position = this.#position(travel?.step.nodeId, fraction);
    const distance =
      travel?.from !== undefined ? this.#kb.distance(travel.from, travel.step.nodeId) * fraction : undefined;
    const body: StateBody = {
      orderId: this.#orderId,
      orderUpdateId: this.#orderUpdateId,
      lastNodeId: this.#lastNodeId,
      lastNodeSequenceId: this.#lastNodeSequenceId,
      driving: travel !== undefined && !this.#paused,
      paused: this.#paused,
      operatingMode: 'AUTOMATIC',
      nodeStates: this.#nodeStates,
      edgeStates: this.#edgeStates,
      actionStates: [...this.#actionStates.values()],
      batteryState: BATTERY,
      errors: this.#errors,
      safetyState: SAFETY,
    };
    if (position) body.agvPosition = position;
    if (distance !== undefined && Number.isFinite(distance)) body.distanceSinceLastNode = distance;
    return body;
  }

  /** Position on the scenario map: at lastNodeId, or `fraction` of the way to `towards` while driving. */
  #position(towards: string | undefined, fraction: number): AgvPosition | undefined {
    const from = this.#kb.getLocation(this.#lastNodeId)?.position;
    if (!from) return undefined;
    const to = towards !== undefined ? (this.#kb.getLocation(towards)?.position ?? from) : from;
    const dx = to[0] - from[0];
    const dy = to[1] - from[1];
    return {
      x: from[0] + dx * fraction,
      y: from[1] + dy * fraction,
      theta: dx === 0 && dy === 0 ? this.#theta : Math.atan2(dy, dx),
      mapId: this.#options.mapId ?? 'skillflow',
      positionInitialized: true,
    };
  }
}

/** The released part of `order` from node `fromIndex` on, as steps: reach node, run its actions, next edge… */
function buildSteps(order: Order, fromIndex: number): Step[] {
  const steps: Step[] = [];
  for (let i = fromIndex; i < order.nodes.length; i++) {
    const node = order.nodes[i]!;
    const edge = i > 0 ? order.edges[i - 1] : undefined;
    if (!node.released || (edge && !edge.released)) break;
    steps.push({
      kind: 'travel',
      nodeId: node.nodeId,
      sequenceId: node.sequenceId,
      ...(edge ? { edge: { edgeId: edge.edgeId, sequenceId: edge.sequenceId } } : {}),
    });
    for (const action of node.actions) steps.push({ kind: 'action', action, nodeId: node.nodeId });
  }
  return steps;
}

function decisionPoint(order: Order): { nodeId: string; sequenceId: number } {
  const last = order.nodes.filter((n) => n.released).at(-1)!;
  return { nodeId: last.nodeId, sequenceId: last.sequenceId };
}

function ignore(): void {}

function clamp01(x: number): number {
  return Math.min(1, Math.max(0, x));
}

function withTimeout<T>(p: Promise<T>, ms: number): Promise<T> {
  return new Promise<T>((resolve, reject) => {
    const t = setTimeout(() => reject(new Error(`timed out after ${ms} ms`)), ms);
    p.then(
      (v) => {
        clearTimeout(t);
        resolve(v);
      },
      (e: unknown) => {
        clearTimeout(t);
        reject(e instanceof Error ? e : new Error(String(e)));
      },
    );
  });
}
