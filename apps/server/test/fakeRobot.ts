// A robot service written by hand for tests that need a robot to say exactly what the test wants —
// including things a correct robot never says (a FINISHED it never started, another order's id).
// It announces itself like the simulated robots (factsheet, state, ONLINE), answers every
// feasibility question "yes", and by default carries out orders at once and correctly.
import type { KnowledgeBase } from '@skillflow/core';
import { connectMqtt, type MqttClient } from '../src/mqtt/client.ts';
import { buildFactsheet } from '../src/fleet/factsheet.ts';
import { robotProfile } from '../src/fleet/profile.ts';
import {
  buildTopic,
  createHeaderFactory,
  formatQueryResult,
  validateIncoming,
  type ActionState,
  type InstantActions,
  type Order,
  type RobotId,
  type State,
} from '../src/mqtt/vda5050.ts';

export type StateBody = Omit<State, 'headerId' | 'timestamp' | 'version' | 'manufacturer' | 'serialNumber'>;

export class FakeRobot {
  readonly vda: RobotId;
  readonly client: MqttClient;
  readonly orders: Order[] = [];
  /** Called for each order; the default carries it out. Return true when the test handled it. */
  onOrder: (order: Order) => boolean | Promise<boolean> = () => false;
  #headers = createHeaderFactory();
  #state: StateBody;
  readonly #kb: KnowledgeBase;
  readonly #id: string;

  private constructor(kb: KnowledgeBase, id: string, client: MqttClient, vda: RobotId, at: string | undefined) {
    this.#kb = kb;
    this.#id = id;
    this.client = client;
    this.vda = vda;
    this.#state = {
      orderId: '',
      orderUpdateId: 0,
      lastNodeId: at ?? kb.locationOf(id) ?? '',
      lastNodeSequenceId: 0,
      driving: false,
      paused: false,
      operatingMode: 'AUTOMATIC',
      nodeStates: [],
      edgeStates: [],
      actionStates: [],
      batteryState: { batteryCharge: 100, charging: false },
      errors: [],
      safetyState: { eStop: 'NONE', fieldViolation: false },
    };
    client.on('message', (topic, payload) => void this.#receive(topic, payload));
  }

  /** `at`: where it says it is (default where the KB has it). */
  static async start(
    kb: KnowledgeBase,
    id: string,
    brokerUrl: string,
    password: string,
    at?: string,
  ): Promise<FakeRobot> {
    const profile = robotProfile(kb, id);
    const headers = createHeaderFactory();
    const will = headers.stamp(profile.vda, 'connection', { connectionState: 'CONNECTIONBROKEN' });
    const client = await connectMqtt(brokerUrl, {
      clientId: `fake-${id}`,
      username: profile.vda.serialNumber,
      password,
      reconnectPeriod: 0,
      will: { topic: buildTopic(profile.vda, 'connection'), payload: JSON.stringify(will), qos: 1, retain: true },
    });
    const robot = new FakeRobot(kb, id, client, profile.vda, at);
    robot.#headers = headers;
    await client.subscribeAsync([buildTopic(profile.vda, 'order'), buildTopic(profile.vda, 'instantActions')], {
      qos: 0,
    });
    const factsheet = buildFactsheet(profile, headers, { maxPayloadBytes: 256 * 1024, stateIntervalS: 10 });
    await client.publishAsync(buildTopic(profile.vda, 'factsheet'), JSON.stringify(factsheet), {
      qos: 1,
      retain: true,
    });
    await robot.publish();
    await client.publishAsync(
      buildTopic(profile.vda, 'connection'),
      JSON.stringify(headers.stamp(profile.vda, 'connection', { connectionState: 'ONLINE' })),
      { qos: 1, retain: true },
    );
    return robot;
  }

  get state(): StateBody {
    return this.#state;
  }

  /** Publishes a state: the current one changed by `change`, which stays. */
  async publish(change: Partial<StateBody> = {}): Promise<void> {
    this.#state = { ...this.#state, ...change };
    const message = { ...this.#headers.next(this.vda, 'state'), ...this.#state };
    await this.client.publishAsync(buildTopic(this.vda, 'state'), JSON.stringify(message), { qos: 1 });
  }

  /** Publishes a state exactly as given (header included), e.g. a replay. */
  async publishRaw(message: object): Promise<void> {
    await this.client.publishAsync(buildTopic(this.vda, 'state'), JSON.stringify(message), { qos: 1 });
  }

  /** A state header as the robot would stamp it now (for tests that forge around it). */
  header() {
    return this.#headers.next(this.vda, 'state');
  }

  /** Carries out an order correctly: accepted, its actions run one by one, the robot at its node. */
  async carryOut(order: Order): Promise<void> {
    const node = order.nodes.at(-1)!;
    const actions = node.actions.map(
      (a): ActionState => ({ actionId: a.actionId, actionType: a.actionType, actionStatus: 'WAITING' }),
    );
    await this.publish({
      orderId: order.orderId,
      orderUpdateId: order.orderUpdateId,
      nodeStates: order.nodes.map((n) => ({ nodeId: n.nodeId, sequenceId: n.sequenceId, released: true })),
      actionStates: actions,
      errors: [],
    });
    await this.publish({ lastNodeId: node.nodeId, lastNodeSequenceId: node.sequenceId, nodeStates: [] });
    for (const a of actions) {
      a.actionStatus = 'RUNNING';
      await this.publish({ actionStates: actions.map((x) => ({ ...x })) });
      a.actionStatus = 'FINISHED';
      if (a.actionType === 'inspect') a.resultDescription = '{"verdict":"pass"}';
      await this.publish({ actionStates: actions.map((x) => ({ ...x })) });
    }
  }

  async stop(): Promise<void> {
    await this.client
      .publishAsync(
        buildTopic(this.vda, 'connection'),
        JSON.stringify(this.#headers.stamp(this.vda, 'connection', { connectionState: 'OFFLINE' })),
        { qos: 1, retain: true },
      )
      .catch(() => {});
    await this.client.endAsync(true);
  }

  async #receive(topic: string, payload: Buffer): Promise<void> {
    const v = validateIncoming(topic, payload);
    if (!v.ok) return;
    if (v.topic === 'order') {
      const order = v.message as Order;
      if (this.orders.some((o) => o.orderId === order.orderId)) return; // a resend
      this.orders.push(order);
      if (!(await this.onOrder(order))) await this.carryOut(order);
      return;
    }
    if (v.topic !== 'instantActions') return;
    const answers = [...this.#state.actionStates];
    for (const a of (v.message as InstantActions).actions) {
      if (a.actionType === 'canPerform' || a.actionType === 'estimateDuration')
        answers.push({
          actionId: a.actionId,
          actionType: a.actionType,
          actionStatus: 'FINISHED',
          resultDescription: formatQueryResult({ feasible: true, durationS: 0.1 }),
        });
      else answers.push({ actionId: a.actionId, actionType: a.actionType, actionStatus: 'FINISHED' });
    }
    await this.publish({ actionStates: answers });
  }

  get id(): string {
    return this.#id;
  }

  get kb(): KnowledgeBase {
    return this.#kb;
  }
}
