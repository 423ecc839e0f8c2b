import { randomUUID } from 'node:crypto';
import type { ActionAssessment, ActionQuery, FeasibilityOracle } from '@skillflow/core';
import { connectMqtt, type MqttClient } from '../mqtt/client.ts';
import {
  buildTopic,
  createHeaderFactory,
  queryAction,
  queryAnswer,
  topicFilter,
  validateIncoming,
  type Connection,
  type Factsheet,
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
}

export interface FleetGatewayOptions {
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
  readonly #waiting = new Map<string, { robot: string; done: (a: ActionAssessment) => void }>();
  readonly #timeoutMs: number;
  readonly #log: (line: string) => void;

  private constructor(client: MqttClient, options: FleetGatewayOptions) {
    this.#client = client;
    this.#timeoutMs = options.queryTimeoutMs ?? 2000;
    this.#log = options.log ?? (() => {});
    client.on('message', (topic, payload) => this.#receive(topic, payload));
  }

  static async connect(url: string, options: FleetGatewayOptions & { clientId?: string } = {}): Promise<FleetGateway> {
    const client = await connectMqtt(url, { clientId: options.clientId ?? `skillflow-master-${randomUUID().slice(0, 8)}` });
    const gateway = new FleetGateway(client, options);
    for (const topic of ['connection', 'factsheet', 'state'] as const) await client.subscribeAsync(topicFilter({ topic }), { qos: 1 });
    return gateway;
  }

  robots(): RobotPresence[] {
    return [...this.#robots.values()];
  }

  /** Serial numbers of the robots whose services are online with a factsheet. */
  onlineRobots(): string[] {
    return this.robots().filter((r) => r.online && r.factsheet).map((r) => r.robot.serialNumber);
  }

  /** Resolves once every robot in `serials` is online (or rejects after `timeoutMs`). */
  async waitForRobots(serials: readonly string[], timeoutMs = 10_000): Promise<void> {
    const started = Date.now();
    while (!serials.every((s) => this.onlineRobots().includes(s))) {
      if (Date.now() - started > timeoutMs) {
        const missing = serials.filter((s) => !this.onlineRobots().includes(s));
        throw new Error(`robot services not online after ${timeoutMs} ms: ${missing.join(', ')}`);
      }
      await new Promise((r) => setTimeout(r, 25));
    }
  }

  /** Feasibility over MQTT: the robot service itself answers; no answer in time counts as "no". */
  oracle(): FeasibilityOracle {
    return { assess: (q) => this.#ask(q) };
  }

  async close(): Promise<void> {
    for (const w of this.#waiting.values()) w.done({ feasible: false, reason: 'the fleet connection was closed', durationS: 0 });
    this.#waiting.clear();
    await this.#client.endAsync();
  }

  #ask(q: ActionQuery): Promise<ActionAssessment> {
    const presence = this.#robots.get(q.robot);
    if (!presence?.online) return Promise.resolve({ feasible: false, reason: `${q.robot} is not online`, durationS: 0 });
    const request =
      q.skill === 'move'
        ? { actionType: 'move', actionParameters: [{ key: 'to', value: q.location }, ...(q.from ? [{ key: 'from', value: q.from }] : [])] }
        : { actionType: q.skill, actionParameters: protocolParameters(q.skill, q.location, q.inputs), nodeId: q.location };
    const action = queryAction('canPerform', request);
    return new Promise<ActionAssessment>((resolve) => {
      const timer = setTimeout(() => {
        this.#waiting.delete(action.actionId);
        resolve({ feasible: false, reason: `${q.robot} did not answer within ${this.#timeoutMs} ms`, durationS: 0 });
      }, this.#timeoutMs);
      this.#waiting.set(action.actionId, {
        robot: q.robot,
        done: (a) => {
          clearTimeout(timer);
          resolve(a);
        },
      });
      const message = this.#headers.stamp(presence.robot, 'instantActions', { actions: [action] });
      this.#client.publish(buildTopic(presence.robot, 'instantActions'), JSON.stringify(message), { qos: 0 });
    });
  }

  #receive(topic: string, payload: Buffer): void {
    const v = validateIncoming(topic, payload);
    if (!v.ok) {
      if (v.code !== 'empty_payload') this.#log(`dropped message on ${topic}: ${v.message} [${v.code}]`);
      return;
    }
    if (v.topic !== 'connection' && v.topic !== 'factsheet' && v.topic !== 'state') return;
    const key = v.robot.serialNumber;
    let presence = this.#robots.get(key);
    if (!presence) {
      presence = { robot: v.robot, online: false, rejected: 0 };
      this.#robots.set(key, presence);
    }
    if (v.topic === 'connection') presence.online = (v.message as Connection).connectionState === 'ONLINE';
    else if (v.topic === 'factsheet') presence.factsheet = v.message as Factsheet;
    else {
      presence.state = v.message as State;
      for (const [actionId, w] of [...this.#waiting]) {
        if (w.robot !== key) continue;
        const answer = queryAnswer(presence.state, actionId);
        if (!answer || answer.status === 'pending') continue;
        this.#waiting.delete(actionId);
        if (answer.status === 'failed') w.done({ feasible: false, reason: answer.message, durationS: 0 });
        else if (answer.result.feasible) w.done({ feasible: true, durationS: answer.result.durationS ?? 0 });
        else w.done({ feasible: false, reason: answer.result.detail ?? answer.result.reason, durationS: 0 });
      }
    }
  }
}
