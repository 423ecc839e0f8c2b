// A minimal fleet-manager side for tests of the simulated fleet (and a sketch of what the executor
// does): records and validates everything robots publish, sends orders and instant actions, and
// waits, always with a time limit, for a state that satisfies a condition.
import { randomUUID } from 'node:crypto';
import { fileURLToPath } from 'node:url';
import type { KnowledgeBase } from '@skillflow/core';
import { connectMqtt, type MqttClient } from '../mqtt/client.ts';
import { loadScenarioDir } from '../scenario.ts';
import {
  buildTopic,
  createHeaderFactory,
  topicFilter,
  validateIncoming,
  type Action,
  type ActionParameter,
  type Header,
  type Order,
  type OrderNode,
  type RobotId,
  type State,
  type ValidMessage,
} from '../mqtt/vda5050.ts';

export type OrderBody = Omit<Order, keyof Header>;

export interface Recorded {
  readonly topic: string;
  readonly payload: Buffer;
  /** The validated message, or undefined when validation failed (see `invalid`). */
  readonly valid: ValidMessage | undefined;
}

export class FleetProbe {
  readonly client: MqttClient;
  readonly received: Recorded[] = [];
  /** Robot messages that failed validation: a simulated robot must never send one. */
  readonly invalid: Array<{ topic: string; message: string }> = [];
  readonly #headers = createHeaderFactory();
  readonly #waiters = new Set<() => void>();

  private constructor(client: MqttClient) {
    this.client = client;
    client.on('message', (topic, payload) => {
      if (topic.endsWith('/order') || topic.endsWith('/instantActions')) return; // our own
      const v = validateIncoming(topic, payload, { maxPayloadBytes: 4 * 1024 * 1024 });
      if (!v.ok && !(v.code === 'empty_payload')) this.invalid.push({ topic, message: v.message });
      this.received.push({ topic, payload, valid: v.ok ? v : undefined });
      for (const w of [...this.#waiters]) w();
    });
  }

  /** Connects and subscribes to every robot topic (`uagv/v2/+/+/+`), retained messages included. */
  static async connect(url: string): Promise<FleetProbe> {
    const client = await connectMqtt(url, { reconnectPeriod: 0, clientId: `probe-${randomUUID()}` });
    const probe = new FleetProbe(client);
    await client.subscribeAsync(topicFilter({}), { qos: 1 });
    return probe;
  }

  messages(serialNumber: string, topic: ValidMessage['topic']): ValidMessage[] {
    return this.received.flatMap((r) =>
      r.valid && r.valid.topic === topic && r.valid.robot.serialNumber === serialNumber ? [r.valid] : [],
    );
  }

  states(serialNumber: string): State[] {
    return this.messages(serialNumber, 'state').map((m) => m.message as State);
  }

  /** Resolves with the first message recorded at index ≥ `fromIndex` (past or future) that matches. */
  waitFor(
    match: (m: ValidMessage) => boolean,
    timeoutMs = 5000,
    what = 'message',
    fromIndex = 0,
  ): Promise<ValidMessage> {
    return new Promise((resolve, reject) => {
      let seen = fromIndex;
      const check = () => {
        for (; seen < this.received.length; seen++) {
          const v = this.received[seen]!.valid;
          if (v && match(v)) {
            done();
            resolve(v);
            return;
          }
        }
      };
      const timer = setTimeout(() => {
        done();
        reject(new Error(`no ${what} within ${timeoutMs} ms`));
      }, timeoutMs);
      const done = () => {
        clearTimeout(timer);
        this.#waiters.delete(check);
      };
      this.#waiters.add(check);
      check();
    });
  }

  /** The first state of `serialNumber` that satisfies `match`, recorded from now on. */
  nextState(
    serialNumber: string,
    match: (s: State) => boolean,
    timeoutMs = 5000,
    what = 'matching state',
  ): Promise<State> {
    return this.#state(serialNumber, match, timeoutMs, what, this.received.length);
  }

  /** The first state of `serialNumber` that satisfies `match`, recorded so far or from now on. */
  state(serialNumber: string, match: (s: State) => boolean, timeoutMs = 5000, what = 'matching state'): Promise<State> {
    return this.#state(serialNumber, match, timeoutMs, what, 0);
  }

  async #state(
    serialNumber: string,
    match: (s: State) => boolean,
    timeoutMs: number,
    what: string,
    from: number,
  ): Promise<State> {
    const m = await this.waitFor(
      (v) => v.topic === 'state' && v.robot.serialNumber === serialNumber && match(v.message as State),
      timeoutMs,
      `${what} from ${serialNumber}`,
      from,
    );
    return m.message as State;
  }

  async sendOrder(robot: RobotId, body: OrderBody): Promise<void> {
    await this.client.publishAsync(
      buildTopic(robot, 'order'),
      JSON.stringify(this.#headers.stamp(robot, 'order', body)),
    );
  }

  async sendInstantActions(robot: RobotId, actions: Action[]): Promise<void> {
    await this.client.publishAsync(
      buildTopic(robot, 'instantActions'),
      JSON.stringify(this.#headers.stamp(robot, 'instantActions', { actions })),
    );
  }

  async close(): Promise<void> {
    await this.client.endAsync(true);
  }
}

export const params = (p: Record<string, ActionParameter['value']>): ActionParameter[] =>
  Object.entries(p).map(([key, value]) => ({ key, value }));

export function action(
  actionType: string,
  parameters: Record<string, ActionParameter['value']> = {},
  actionId: string = randomUUID(),
): Action {
  return { actionType, actionId, blockingType: 'HARD', actionParameters: params(parameters) };
}

/** A one-node order: actions at `nodeId` (a robot away from it drives there first, on its own path). */
export function oneNodeOrder(nodeId: string, actions: Action[], orderId: string = randomUUID()): OrderBody {
  return { orderId, orderUpdateId: 0, nodes: [{ nodeId, sequenceId: 0, released: true, actions }], edges: [] };
}

/** A path order: nodes[0] → nodes[1] → … along edges, `actions[i]` at node i; released up to `releasedUpTo` (node index). */
export function pathOrder(
  nodeIds: string[],
  actions: Action[][] = [],
  options: { orderId?: string; releasedUpTo?: number } = {},
): OrderBody {
  const released = options.releasedUpTo ?? nodeIds.length - 1;
  const nodes: OrderNode[] = nodeIds.map((nodeId, i) => ({
    nodeId,
    sequenceId: 2 * i,
    released: i <= released,
    actions: actions[i] ?? [],
  }));
  const edges = nodeIds.slice(1).map((to, i) => ({
    edgeId: `${nodeIds[i]}->${to}`,
    sequenceId: 2 * i + 1,
    released: i + 1 <= released,
    startNodeId: nodeIds[i]!,
    endNodeId: to,
    actions: [],
  }));
  return { orderId: options.orderId ?? randomUUID(), orderUpdateId: 0, nodes, edges };
}

export const statusOf = (s: State, actionId: string) =>
  s.actionStates.find((a) => a.actionId === actionId)?.actionStatus;

/** The bundled scenario folder. */
export const MRK40_DIR = fileURLToPath(new URL('../../../../models/mrk40', import.meta.url));

/** The KB of models/mrk40; throws if it does not load (every fleet test depends on it). */
export function loadMrk40(): KnowledgeBase {
  const scenario = loadScenarioDir(MRK40_DIR);
  if (!scenario.ok) throw new Error(`models/mrk40 does not load: ${scenario.issues.map((i) => i.message).join('; ')}`);
  return scenario.value.kb;
}

/**
 * A command's printed text as it arrives, and a promise for the moment it first holds `enough`
 * (tests wait for output, not for time).
 */
export function printed(enough: (text: string) => boolean) {
  let text = '';
  let reached!: () => void;
  const ready = new Promise<void>((resolve) => (reached = resolve));
  return {
    write(chunk: string) {
      text += chunk;
      if (enough(text)) reached();
    },
    ready,
    get text() {
      return text;
    },
  };
}
