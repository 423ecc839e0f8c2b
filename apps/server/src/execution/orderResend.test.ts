// The resend of an order the robot has not taken yet (VDA 5050 on QoS 0: resend until the state
// reflects it, with backoff): after the backoff and not before, never once the state shows the
// order, and once — not once per copy of the news — when the robot comes back after a broker
// restart. The robot is a bare MQTT client played by the test, so it takes an order only when the
// test says; the backoff runs on a ManualClock, so nothing here waits for time to pass.
import { afterEach, describe, expect, it } from 'vitest';
import { ManualClock } from '../fleet/clock.ts';
import { startEmbeddedBroker } from '../mqtt/broker.ts';
import { connectMqtt, type MqttClient } from '../mqtt/client.ts';
import { startMosquitto } from '../mqtt/mosquitto.ts';
import { waitForMessage } from '../mqtt/testHelpers.ts';
import {
  buildTopic,
  createHeaderFactory,
  formatQueryResult,
  type ActionState,
  type Order,
  type RobotId,
} from '../mqtt/vda5050.ts';
import { FleetGateway, type ActionOutcome } from './fleetGateway.ts';

const ROBOT: RobotId = { manufacturer: 'KIT', serialNumber: 'Hand01' };
/** A press with its own limit, so the gateway asks the robot nothing before the order goes out. */
const PRESS = { skill: 'press', location: 'Bench', inputs: { object: 'part7' }, timeoutS: 3600 } as const;

/** The robot's side, by hand: announces itself, records what it is sent, reports what it is told to. */
class HandRobot {
  readonly orders: Order[] = [];
  /** cancelOrder instant actions received: the gateway's marker that all it sent before has arrived. */
  markers = 0;
  /** stateRequest instant actions received. */
  stateRequests = 0;
  /** Answer canPerform questions ("yes, at once"), in a state that shows no order: as one that lost it. */
  answersQuestions = false;
  readonly #headers = createHeaderFactory();
  private constructor(readonly client: MqttClient) {}

  static async connect(url: string): Promise<HandRobot> {
    const client = await connectMqtt(url, { clientId: 'hand-robot', reconnectPeriod: 50 });
    const robot = new HandRobot(client);
    client.on('message', (topic, payload) => {
      const message = JSON.parse(String(payload)) as Order & { actions?: { actionType: string }[] };
      if (topic.endsWith('/order')) robot.orders.push(message);
      else if (message.actions?.some((a) => a.actionType === 'cancelOrder')) robot.markers++;
      else if (message.actions?.some((a) => a.actionType === 'stateRequest')) robot.stateRequests++;
      else if (robot.answersQuestions) void robot.answer(message.actions ?? []);
    });
    await client.subscribeAsync([buildTopic(ROBOT, 'order'), buildTopic(ROBOT, 'instantActions')], { qos: 0 });
    await robot.announce();
    return robot;
  }

  /** connection ONLINE, as a robot service publishes it after every connect. */
  announce(): Promise<unknown> {
    const online = this.#headers.stamp(ROBOT, 'connection', { connectionState: 'ONLINE' });
    return this.client.publishAsync(buildTopic(ROBOT, 'connection'), JSON.stringify(online), { qos: 1, retain: true });
  }

  /** A state showing `order`'s action in `status`. */
  report(order: Order, status: 'RUNNING' | 'FINISHED'): Promise<unknown> {
    const action = order.nodes[0]!.actions[0]!;
    return this.publishState(order.orderId, [
      { actionId: action.actionId, actionType: action.actionType, actionStatus: status },
    ]);
  }

  /** The answers to questions, in a state of a robot that has no order. */
  answer(questions: readonly { actionId?: string; actionType: string }[]): Promise<unknown> {
    const yes = formatQueryResult({ feasible: true, durationS: 1 });
    return this.publishState(
      '',
      questions.map((q) => ({
        actionId: q.actionId!,
        actionType: q.actionType,
        actionStatus: 'FINISHED',
        resultDescription: yes,
      })),
    );
  }

  publishState(orderId: string, actionStates: ActionState[]): Promise<unknown> {
    const state = this.#headers.stamp(ROBOT, 'state', {
      orderId,
      orderUpdateId: 0,
      lastNodeId: 'Bench',
      lastNodeSequenceId: 0,
      driving: false,
      paused: false,
      operatingMode: 'AUTOMATIC',
      nodeStates: [],
      edgeStates: [],
      actionStates,
      batteryState: { batteryCharge: 90, charging: false },
      errors: [],
      safetyState: { eStop: 'NONE', fieldViolation: false },
    });
    return this.client.publishAsync(buildTopic(ROBOT, 'state'), JSON.stringify(state), { qos: 0 });
  }

  /** Resolves when `n` orders have arrived. */
  async untilOrders(n: number): Promise<void> {
    if (this.orders.length >= n) return;
    await waitForMessage(this.client, (m) => m.topic.endsWith('/order') && this.orders.length >= n, 10_000);
  }
}

/**
 * How many orders the robot has received once everything the gateway published until now has
 * arrived: MQTT keeps one client's messages in order, so a cancelOrder sent now comes after them.
 */
async function ordersSoFar(gateway: FleetGateway, robot: HandRobot): Promise<number> {
  const markers = robot.markers;
  const marked = waitForMessage(robot.client, () => robot.markers > markers, 10_000);
  gateway.cancel(ROBOT.serialNumber);
  await marked;
  return robot.orders.length;
}

/** An order sent, taken and reported RUNNING, once the gateway has seen that state. */
async function orderUnderWay(gateway: FleetGateway, robot: HandRobot) {
  const outcome = gateway.perform(ROBOT.serialNumber, PRESS);
  await robot.untilOrders(1);
  const order = robot.orders[0]!;
  const seen = new Promise<void>((resolve) => {
    const off = gateway.onRobotChange(() => {
      if (gateway.robots().find((r) => r.robot.serialNumber === ROBOT.serialNumber)?.state?.orderId !== order.orderId)
        return;
      off();
      resolve();
    });
  });
  await robot.report(order, 'RUNNING');
  await seen;
  return { outcome, order };
}

const cleanups: (() => Promise<unknown>)[] = [];
afterEach(async () => {
  for (const c of cleanups.splice(0).reverse()) await c();
});

async function setUp(url: string, clock: ManualClock) {
  const gateway = await FleetGateway.connect(url, { clock, resend: { firstMs: 2000, maxMs: 8000 } });
  cleanups.push(() => gateway.close());
  const robot = await HandRobot.connect(url);
  cleanups.push(() => robot.client.endAsync(true));
  if (!(await gateway.whenOnline(ROBOT.serialNumber))) throw new Error('robot not online');
  return { gateway, robot };
}

/** A gateway on the manual clock and the hand-driven robot, on an embedded broker of their own. */
async function onEmbeddedBroker() {
  const broker = await startEmbeddedBroker();
  cleanups.push(() => broker.close());
  const clock = new ManualClock();
  return { ...(await setUp(broker.url, clock)), clock };
}

describe('resending an order the robot has not taken', () => {
  it('resends it after the backoff and not before, each time twice as late, up to the cap', async () => {
    const { gateway, robot, clock } = await onEmbeddedBroker();

    const outcome = gateway.perform(ROBOT.serialNumber, PRESS);
    await robot.untilOrders(1);
    clock.advance(1999);
    expect(await ordersSoFar(gateway, robot)).toBe(1);
    clock.advance(1);
    expect(await ordersSoFar(gateway, robot)).toBe(2);
    clock.advance(3999);
    expect(await ordersSoFar(gateway, robot)).toBe(2);
    clock.advance(1);
    expect(await ordersSoFar(gateway, robot)).toBe(3);
    // 8 s is the cap: the next ones come 8 s apart, not 16.
    clock.advance(8000);
    expect(await ordersSoFar(gateway, robot)).toBe(4);
    clock.advance(8000);
    expect(await ordersSoFar(gateway, robot)).toBe(5);
    // Every resend is the same order: the robot ignores a repeat (2.1 §6.6.4.3).
    expect(new Set(robot.orders.map((o) => JSON.stringify({ ...o, headerId: 0, timestamp: '' }))).size).toBe(1);

    const order = robot.orders[0]!;
    await robot.report(order, 'RUNNING');
    await robot.report(order, 'FINISHED');
    expect(await outcome).toEqual<ActionOutcome>({ outcome: 'success' });
  });

  it('never resends an order the robot’s state shows, however long it runs or whoever reconnects', async () => {
    const { gateway, robot, clock } = await onEmbeddedBroker();

    const { outcome, order } = await orderUnderWay(gateway, robot);
    clock.advance(60 * 60 * 1000 - 1);
    await robot.announce();
    expect(await ordersSoFar(gateway, robot)).toBe(1);

    await robot.report(order, 'FINISHED');
    expect(await outcome).toEqual<ActionOutcome>({ outcome: 'success' });
  });

  it('asks a robot that comes back for its state: an end it reported while nobody listened is not waited for until its heartbeat', async () => {
    const { gateway, robot } = await onEmbeddedBroker();

    const { outcome, order } = await orderUnderWay(gateway, robot);
    expect(robot.stateRequests).toBe(0);
    // The action ended while the broker was away: that state is lost. The robot announces itself
    // again, and is asked for its state; its answer shows the end.
    const asked = waitForMessage(robot.client, () => robot.stateRequests > 0, 10_000);
    await robot.announce();
    await asked;
    await robot.report(order, 'FINISHED');
    expect(await outcome).toEqual<ActionOutcome>({ outcome: 'success' });
    // Asked, not sent again.
    expect(await ordersSoFar(gateway, robot)).toBe(1);
  });

  it('resends it at once when the robot’s state answers a later question and shows nothing of the order', async () => {
    const { gateway, robot } = await onEmbeddedBroker();

    const outcome = gateway.perform(ROBOT.serialNumber, PRESS);
    await robot.untilOrders(1);
    // A state that answers nothing sent after the order proves nothing (it may have crossed it).
    await robot.publishState('', []);
    expect(await ordersSoFar(gateway, robot)).toBe(1);
    robot.answersQuestions = true;
    const answer = await gateway
      .oracle()
      .assess({ robot: ROBOT.serialNumber, skill: 'press', location: 'Bench', inputs: { object: 'part7' } });
    expect(answer).toEqual({ feasible: true, durationS: 1 });
    expect(await ordersSoFar(gateway, robot)).toBe(2);
    expect(robot.orders[1]!.orderId).toBe(robot.orders[0]!.orderId);

    const order = robot.orders[0]!;
    await robot.report(order, 'RUNNING');
    await robot.report(order, 'FINISHED');
    expect(await outcome).toEqual<ActionOutcome>({ outcome: 'success' });
  });

  it('resends it once when the robot comes back after a broker restart, without waiting for the backoff', async () => {
    const mosquitto = await startMosquitto();
    cleanups.push(() => mosquitto.stop());
    const clock = new ManualClock();
    const { gateway, robot } = await setUp(mosquitto.url, clock);
    // A robot service announces itself after every connect (the ONLINE of before is gone with the broker).
    robot.client.on('connect', () => void robot.announce());

    const outcome = gateway.perform(ROBOT.serialNumber, PRESS);
    await robot.untilOrders(1);
    await mosquitto.restart();
    await robot.untilOrders(2);
    expect(await ordersSoFar(gateway, robot)).toBe(2);
    expect(robot.orders[1]!.orderId).toBe(robot.orders[0]!.orderId);

    // The backoff runs on from the resend: the next one is 2 s after it, if the robot still shows nothing.
    clock.advance(1999);
    expect(await ordersSoFar(gateway, robot)).toBe(2);
    const order = robot.orders[0]!;
    await robot.report(order, 'RUNNING');
    await robot.report(order, 'FINISHED');
    expect(await outcome).toEqual<ActionOutcome>({ outcome: 'success' });
    clock.advance(60_000);
    expect(await ordersSoFar(gateway, robot)).toBe(2);
  }, 30_000);
});
