// Simulated robots of models/mrk40 on a real embedded broker, driven the way the executor drives
// them: orders and instant actions over MQTT, answers read from published states. No mocks; every
// broker, fleet and client is closed after each test.
import { afterEach, describe, expect, it } from 'vitest';
import { startEmbeddedBroker, type EmbeddedBroker } from '../mqtt/broker.ts';
import { connectMqtt } from '../mqtt/client.ts';
import { buildTopic, queryAction, queryAnswer, type Connection, type State } from '../mqtt/vda5050.ts';
import { ManualClock } from './clock.ts';
import { startSimFleet, type SimFleet, type SimFleetOptions } from './simFleet.ts';
import { action, FleetProbe, loadMrk40, oneNodeOrder, params, pathOrder, statusOf } from './testHelpers.ts';

const kb = loadMrk40();

let broker: EmbeddedBroker | undefined;
let fleet: SimFleet | undefined;
let probe: FleetProbe | undefined;
let logs: string[] = [];

afterEach(async () => {
  // Everything any robot published during the test was schema-valid VDA 5050.
  const invalid = probe?.invalid ?? [];
  const closing = [probe?.close(), fleet?.stop()];
  probe = fleet = undefined;
  const results = await Promise.allSettled(closing);
  await broker?.close(); // after the clients, and even if one of them failed to close
  broker = undefined;
  const failure = results.find((r): r is PromiseRejectedResult => r.status === 'rejected');
  if (failure) throw failure.reason;
  logs = [];
  expect(invalid).toEqual([]);
});

async function setup(options: Partial<SimFleetOptions> = {}) {
  broker = await startEmbeddedBroker();
  fleet = await startSimFleet({
    kb,
    brokerUrl: broker.url,
    speed: 100,
    log: (l) => logs.push(l),
    mapId: 'mrk40',
    ...options,
  });
  probe = await FleetProbe.connect(broker.url);
  const robot = (id: string) => fleet!.robots.get(id)!;
  return { fleet, probe, robot };
}

const finished = (actionId: string) => (s: State) => statusOf(s, actionId) === 'FINISHED';
const failed = (actionId: string) => (s: State) => statusOf(s, actionId) === 'FAILED';

describe('simulated robot: queries', () => {
  it('answers canPerform from the model, correlated by actionId, in its own (simulated, 100× faster) time', async () => {
    const { probe, robot } = await setup({ robots: ['Mavic2', 'MobiPick'] });
    const store = (object: string) => params({ object, location: 'shelf' });
    const heavy = queryAction('canPerform', { actionType: 'store', actionParameters: store('EdelGold B-') });
    const light = queryAction('canPerform', { actionType: 'store', actionParameters: store('Precise Clock A3') });
    const fly = queryAction('estimateDuration', { actionType: 'move', actionParameters: params({ to: 'YuMiCell' }) });
    const shipping = queryAction('canPerform', { actionType: 'move', actionParameters: params({ to: 'Shipping' }) });
    const mobi = queryAction('canPerform', { actionType: 'store', actionParameters: store('EdelGold B-') });
    await probe.sendInstantActions(robot('Mavic2').vda, [heavy, light, fly, shipping]);
    await probe.sendInstantActions(robot('MobiPick').vda, [mobi]);

    const mavic = await probe.state('Mavic2', (s) => queryAnswer(s, shipping.actionId)?.status === 'answered');
    const answer = (s: State, id: string) => {
      const a = queryAnswer(s, id);
      return a?.status === 'answered' ? a.result : a;
    };
    expect(answer(mavic, heavy.actionId)).toEqual({
      feasible: false,
      reason: 'too_heavy',
      detail: 'EdelGold B- weighs 0.35 kg, more than the 0.15 kg Mavic2 can carry',
      // The model's reason as data too: a fleet can say it in its planner's language.
      refusal: { code: 'too_heavy', object: 'EdelGold B-', weightKg: 0.35, payloadKg: 0.15 },
    });
    expect(answer(mavic, light.actionId)).toEqual({ feasible: true, durationS: 4 / 100 });
    expect(answer(mavic, fly.actionId)).toEqual({ feasible: true, durationS: (Math.hypot(7, 1) * 0.25) / 100 });
    expect(answer(mavic, shipping.actionId)).toMatchObject({ feasible: false, reason: 'out_of_reach' });
    const mp = await probe.state('MobiPick', (s) => queryAnswer(s, mobi.actionId)?.status === 'answered');
    expect(answer(mp, mobi.actionId)).toEqual({ feasible: true, durationS: 10 / 100 });
    expect(probe.invalid).toEqual([]);
  });

  it('a query it cannot read is FAILED with an error referencing it; an unknown skill is a FINISHED "no"', async () => {
    const { probe, robot } = await setup({ robots: ['YuMi'] });
    const bad = { actionType: 'canPerform', actionId: 'q-bad', blockingType: 'NONE' as const, actionParameters: [] };
    const unknown = queryAction('canPerform', {
      actionType: 'paint',
      actionParameters: params({ object: 'EdelGold B-', colour: 'red' }),
    });
    await probe.sendInstantActions(robot('YuMi').vda, [bad, unknown]);
    const s = await probe.state('YuMi', (s) => statusOf(s, unknown.actionId) === 'FINISHED');
    expect(statusOf(s, 'q-bad')).toBe('FAILED');
    expect(s.errors).toContainEqual(
      expect.objectContaining({
        errorType: 'instantActionError',
        errorReferences: [{ referenceKey: 'actionId', referenceValue: 'q-bad' }],
      }),
    );
    expect(queryAnswer(s, unknown.actionId)).toMatchObject({
      status: 'answered',
      result: { feasible: false, reason: 'unknown_action' },
    });
  });
});

describe('simulated robot: orders', () => {
  it('runs a one-node grab order to FINISHED, one state per event: accepted and RUNNING, then FINISHED', async () => {
    const { probe, robot } = await setup({ robots: ['MobiPick'] });
    const grab = action('grab', { object: 'Precise Clock A3' });
    const order = oneNodeOrder('Storage', [grab]);
    await probe.sendOrder(robot('MobiPick').vda, order);
    await probe.state('MobiPick', finished(grab.actionId));
    const states = probe.states('MobiPick').filter((s) => s.orderId === order.orderId);
    const sequence = states.map((s) => statusOf(s, grab.actionId)).filter((x, i, all) => x !== all[i - 1]);
    // 2.1 §6.10: a state on every event. The order's arrival is one event (the robot takes it,
    // is at its node, initializes and starts the grab at once: one state shows all of it, the
    // action RUNNING); the grab's end is the next.
    expect(sequence).toEqual(['RUNNING', 'FINISHED']);
    expect(states.length).toBe(2);
    const ids = states.map((s) => s.headerId);
    expect(ids).toEqual([...ids].sort((a, b) => a - b));
    expect(new Set(ids).size).toBe(ids.length);
    const last = states.at(-1)!;
    expect(last).toMatchObject({
      orderId: order.orderId,
      orderUpdateId: 0,
      lastNodeId: 'Storage',
      nodeStates: [],
      edgeStates: [],
      errors: [],
      driving: false,
    });
    expect(last.manufacturer).toBe('DFKI');
    expect(last.serialNumber).toBe('MobiPick');
    expect(probe.invalid).toEqual([]);
    // The grab's KB effect is in the robot's own view: the part now rides on MobiPick.
    const store = queryAction('canPerform', {
      actionType: 'store',
      actionParameters: params({ object: 'Precise Clock A3', location: 'shelf' }),
      nodeId: 'Workplace',
    });
    await probe.sendInstantActions(robot('MobiPick').vda, [store]);
    const s = await probe.state('MobiPick', (s) => queryAnswer(s, store.actionId)?.status === 'answered');
    expect(queryAnswer(s, store.actionId)).toMatchObject({ result: { feasible: true } });
  });

  it('moves along an edge: driving while travelling, then lastNodeId and agvPosition are the target', async () => {
    const { probe, robot } = await setup({ robots: ['MobiPick'] });
    const order = pathOrder(['Storage', 'Workplace']);
    await probe.sendOrder(robot('MobiPick').vda, order);
    const driving = await probe.state('MobiPick', (s) => s.orderId === order.orderId && s.driving);
    expect(driving).toMatchObject({
      lastNodeId: 'Storage',
      nodeStates: [{ nodeId: 'Workplace', sequenceId: 2, released: true }],
      edgeStates: [{ edgeId: 'Storage->Workplace' }],
    });
    const there = await probe.state('MobiPick', (s) => s.orderId === order.orderId && s.lastNodeId === 'Workplace');
    expect(there).toMatchObject({
      lastNodeSequenceId: 2,
      driving: false,
      nodeStates: [],
      edgeStates: [],
      agvPosition: { x: 8, y: 6, mapId: 'mrk40', positionInitialized: true },
    });
    expect(there.agvPosition!.theta).toBeCloseTo(Math.atan2(6 - 12, 8 - 2));
    expect(robot('MobiPick').getLocation()).toBe('Workplace');
  });

  it('plans its own path for a one-node order elsewhere, and acts there', async () => {
    const { probe, robot } = await setup({ robots: ['Baxter'] });
    const grab = action('grab', { object: 'EdelSilver C' });
    await probe.sendOrder(robot('Baxter').vda, oneNodeOrder('Shipping', []));
    await probe.state('Baxter', (s) => s.lastNodeId === 'Shipping' && s.nodeStates.length === 0);
    await probe.sendOrder(robot('Baxter').vda, oneNodeOrder('Workplace', [grab]));
    const s = await probe.state('Baxter', finished(grab.actionId));
    expect(s.lastNodeId).toBe('Workplace');
  });

  it('rejects a new order while busy (orderError), keeps the running one, and takes it when resent later', async () => {
    const { probe, robot } = await setup({ robots: ['MobiPick'] });
    const grab = action('grab', { object: 'Precise Clock A3' });
    const first = oneNodeOrder('Storage', [grab]);
    const second = oneNodeOrder('Storage', [action('store', { object: 'Precise Clock A3', location: 'shelf' })]);
    await probe.sendOrder(robot('MobiPick').vda, first);
    await probe.state('MobiPick', (s) => statusOf(s, grab.actionId) === 'RUNNING');
    await probe.sendOrder(robot('MobiPick').vda, second);
    const rejected = await probe.state('MobiPick', (s) => s.errors.some((e) => e.errorType === 'orderError'));
    expect(rejected.orderId).toBe(first.orderId);
    expect(rejected.errors).toEqual([
      expect.objectContaining({
        errorLevel: 'WARNING',
        errorReferences: [{ referenceKey: 'orderId', referenceValue: second.orderId }],
      }),
    ]);
    await probe.state('MobiPick', finished(grab.actionId));
    await probe.sendOrder(robot('MobiPick').vda, second);
    const taken = await probe.state(
      'MobiPick',
      (s) => s.orderId === second.orderId && s.actionStates.every((a) => a.actionStatus === 'FINISHED'),
    );
    expect(taken.errors).toEqual([]);
  });

  it('rejects what it cannot do (orderError with references) and ignores an exact repeat', async () => {
    const { probe, robot } = await setup({ robots: ['YuMi'] });
    const move = action('move', { to: 'Storage' });
    await probe.sendOrder(robot('YuMi').vda, oneNodeOrder('YuMiCell', [move]));
    let s = await probe.state('YuMi', (s) => s.errors.length > 0);
    expect(s.errors[0]).toMatchObject({
      errorType: 'orderError',
      errorDescription: expect.stringContaining('move is not an action'),
    });
    expect(s.orderId).toBe('');
    await probe.sendOrder(robot('YuMi').vda, oneNodeOrder('KukaCell', []));
    s = await probe.nextState('YuMi', (s) => s.errors.some((e) => e.errorDescription?.includes('does not move')));
    const glue = action('glue', { object: 'Crystalclear 45mm', colour: 'red' });
    await probe.sendOrder(robot('YuMi').vda, oneNodeOrder('YuMiCell', [glue]));
    s = await probe.nextState('YuMi', (s) =>
      s.errors.some((e) => e.errorReferences?.some((r) => r.referenceValue === 'colour')),
    );
    expect(s.errors.at(-1)).toMatchObject({
      errorType: 'orderError',
      errorReferences: expect.arrayContaining([{ referenceKey: 'actionId', referenceValue: glue.actionId }]),
    });

    const inspect = action('inspect', { object: 'Precise Clock A3' });
    const order = oneNodeOrder('YuMiCell', [inspect]);
    await probe.sendOrder(robot('YuMi').vda, order);
    s = await probe.state('YuMi', finished(inspect.actionId));
    expect(s.actionStates[0]!.resultDescription).toBe('{"verdict":"pass"}');
    const count = probe.states('YuMi').length;
    await probe.sendOrder(robot('YuMi').vda, order);
    s = await probe.nextState('YuMi', () => true);
    expect(probe.states('YuMi').length).toBe(count + 1);
    expect(s).toMatchObject({ orderId: order.orderId, errors: [] });
    // Taken, and run, once: neither the rejected orders nor the repeat count.
    expect(robot('YuMi').takenOrders()).toEqual([order.orderId]);
  });

  it('holds at the decision point until an order update releases the horizon', async () => {
    const clock = new ManualClock();
    const { probe, robot } = await setup({ robots: ['MobiPick'], clock });
    const grab = action('grab', { object: 'Watch 0815' });
    const order = pathOrder(['Storage', 'Workplace'], [[], [grab]], { releasedUpTo: 0 });
    await probe.sendOrder(robot('MobiPick').vda, order);
    const held = await probe.state('MobiPick', (s) => s.orderId === order.orderId && s.nodeStates.length === 1);
    expect(held).toMatchObject({
      lastNodeId: 'Storage',
      driving: false,
      nodeStates: [{ nodeId: 'Workplace', released: false }],
      edgeStates: [{ released: false }],
    });
    expect(statusOf(held, grab.actionId)).toBe('WAITING');
    // However long it waits (ten simulated minutes), it does not drive into the unreleased part.
    clock.advance(600_000);
    expect(robot('MobiPick').getState()).toMatchObject({ lastNodeId: 'Storage', driving: false });

    // A new order now is rejected: the robot is waiting for an update (Figure 8 step 3).
    await probe.sendOrder(robot('MobiPick').vda, oneNodeOrder('Storage', []));
    await probe.state('MobiPick', (s) => s.errors.some((e) => e.errorType === 'orderError'));
    const update = {
      ...pathOrder(['Storage', 'Workplace'], [[], [grab]], { orderId: order.orderId }),
      orderUpdateId: 1,
    };
    await probe.sendOrder(robot('MobiPick').vda, update);
    await probe.state('MobiPick', (s) => s.orderUpdateId === 1);
    clock.advance(600_000);
    const done = await probe.state('MobiPick', finished(grab.actionId));
    expect(done).toMatchObject({ orderUpdateId: 1, lastNodeId: 'Workplace', nodeStates: [], edgeStates: [] });
    await probe.sendOrder(robot('MobiPick').vda, { ...update, orderUpdateId: 0 });
    await probe.state('MobiPick', (s) => s.errors.some((e) => e.errorType === 'orderUpdateError'));
  });

  it('ignores invalid messages (schema violation, 1 MB, not JSON), logs them, and keeps working', async () => {
    const { probe, robot } = await setup({ robots: ['Sawyer'] });
    const topic = buildTopic(robot('Sawyer').vda, 'order');
    await probe.client.publishAsync(topic, JSON.stringify({ headerId: 1, orderId: 'x' }));
    await probe.client.publishAsync(topic, Buffer.alloc(1024 * 1024, 0x7b));
    await probe.client.publishAsync(topic, 'not json at all');
    const header = {
      headerId: 1,
      timestamp: '2025-01-02T03:04:05.678Z',
      version: '2.1.0',
      manufacturer: 'Rethink Robotics',
      serialNumber: 'Sawyer',
    };
    await probe.client.publishAsync(
      buildTopic(robot('Sawyer').vda, 'instantActions'),
      JSON.stringify({ ...header, actions: 5 }),
    );
    await probe.state('Sawyer', (s) => s.errors.some((e) => e.errorDescription?.startsWith('invalid_json')));
    await probe.state('Sawyer', (s) => s.errors.some((e) => e.errorDescription?.startsWith('wrong_type')));
    expect(logs.filter((l) => l.includes('ignored message'))).toHaveLength(4);
    expect(logs.some((l) => l.includes('payload_too_large'))).toBe(true);
    expect(logs.some((l) => l.includes('missing_field'))).toBe(true);
    expect(robot('Sawyer').isConnected()).toBe(true);

    const grab = action('grab', { object: 'Watch 0815' });
    await probe.sendOrder(robot('Sawyer').vda, oneNodeOrder('Shipping', [grab]));
    const s = await probe.state('Sawyer', finished(grab.actionId));
    expect(s.errors).toEqual([]);
  });
});

describe('simulated robot: instant actions', () => {
  it('cancelOrder mid-action: the action FAILED (cancelled), cancelOrder FINISHED, no node states; a new order runs', async () => {
    const { probe, robot } = await setup({ robots: ['MobiPick'], speed: 5 });
    const grab = action('grab', { object: 'Precise Clock A3' });
    const order = oneNodeOrder('Storage', [grab, action('store', { object: 'Precise Clock A3', location: 'shelf' })]);
    await probe.sendOrder(robot('MobiPick').vda, order);
    await probe.state('MobiPick', (s) => statusOf(s, grab.actionId) === 'RUNNING');
    const cancel = action('cancelOrder', {}, 'cancel-1');
    await probe.sendInstantActions(robot('MobiPick').vda, [cancel]);
    const s = await probe.state('MobiPick', (s) => statusOf(s, 'cancel-1') === 'FINISHED', 1000);
    expect(s.actionStates.map((a) => [a.actionType, a.actionStatus, a.resultDescription])).toEqual([
      ['grab', 'FAILED', 'cancelled'],
      ['store', 'FAILED', 'cancelled'],
      ['cancelOrder', 'FINISHED', undefined],
    ]);
    expect(s).toMatchObject({ orderId: order.orderId, nodeStates: [], edgeStates: [], driving: false });

    await probe.sendInstantActions(robot('MobiPick').vda, [action('cancelOrder', {}, 'cancel-2')]);
    const again = await probe.state('MobiPick', (s) => statusOf(s, 'cancel-2') === 'FAILED');
    expect(again.errors).toContainEqual(
      expect.objectContaining({
        errorType: 'noOrderToCancel',
        errorLevel: 'WARNING',
        errorReferences: [{ referenceKey: 'actionId', referenceValue: 'cancel-2' }],
      }),
    );

    const next = oneNodeOrder('Storage', []);
    await probe.sendOrder(robot('MobiPick').vda, next);
    await probe.state('MobiPick', (s) => s.orderId === next.orderId && s.errors.length === 0);
  });

  it('startPause / stopPause: PAUSED keeps progress, deterministic with a manual clock', async () => {
    const clock = new ManualClock();
    const { probe, robot } = await setup({ robots: ['MobiPick'], speed: 20, clock });
    const mp = robot('MobiPick');
    const grab = action('grab', { object: 'Precise Clock A3' }); // 20 s / 20 = 1000 simulated ms
    await probe.sendOrder(mp.vda, oneNodeOrder('Storage', [grab]));
    await probe.state('MobiPick', (s) => statusOf(s, grab.actionId) === 'RUNNING');
    clock.advance(400);
    await probe.sendInstantActions(mp.vda, [action('startPause', {}, 'p1')]);
    const paused = await probe.state('MobiPick', (s) => statusOf(s, 'p1') === 'FINISHED');
    expect(paused.paused).toBe(true);
    expect(statusOf(paused, grab.actionId)).toBe('PAUSED');
    clock.advance(60_000);
    expect(statusOf(mp.getState() as State, grab.actionId)).toBe('PAUSED');
    await probe.sendInstantActions(mp.vda, [action('stopPause', {}, 'p2')]);
    const resumed = await probe.state('MobiPick', (s) => statusOf(s, 'p2') === 'FINISHED');
    expect(resumed.paused).toBe(false);
    expect(statusOf(resumed, grab.actionId)).toBe('RUNNING');
    clock.advance(599);
    expect(statusOf(mp.getState() as State, grab.actionId)).toBe('RUNNING');
    clock.advance(1);
    expect(statusOf(mp.getState() as State, grab.actionId)).toBe('FINISHED');
    const done = await probe.state('MobiPick', finished(grab.actionId));
    expect(Date.parse(done.timestamp)).toBe(clock.now());
  });
});

describe('simulated robot: faults', () => {
  it('an injected failure ends the action FAILED with an error referencing it; the robot goes on', async () => {
    const { fleet, probe, robot } = await setup({ robots: ['MobiPick', 'Mavic2'] });
    fleet.injectFault('MobiPick', { kind: 'fail', skill: 'grab' });
    const grab = action('grab', { object: 'Precise Clock A3' });
    const store = action('store', { object: 'Precise Clock A3', location: 'shelf' });
    const order = oneNodeOrder('Storage', [grab, store]);
    await probe.sendOrder(robot('MobiPick').vda, order);
    const s = await probe.state('MobiPick', failed(grab.actionId));
    expect(statusOf(s, store.actionId)).toBe('FAILED');
    expect(s.errors).toEqual([
      {
        errorType: 'actionFailed',
        errorLevel: 'WARNING',
        errorDescription: 'injected fault: actionFailed',
        errorReferences: [
          { referenceKey: 'orderId', referenceValue: order.orderId },
          { referenceKey: 'actionId', referenceValue: grab.actionId },
          { referenceKey: 'nodeId', referenceValue: 'Storage' },
        ],
      },
    ]);
    // Consumed: the same order again succeeds.
    const retry = oneNodeOrder('Storage', [action('grab', { object: 'Precise Clock A3' })]);
    await probe.sendOrder(robot('MobiPick').vda, retry);
    await probe.state('MobiPick', (s) => s.orderId === retry.orderId && s.actionStates[0]?.actionStatus === 'FINISHED');

    // What the model rules out fails at run time too, with the query's reason as errorType.
    const heavy = action('store', { object: 'EdelGold B-', location: 'shelf' });
    await probe.sendOrder(robot('Mavic2').vda, oneNodeOrder('Storage', [heavy]));
    const m = await probe.state('Mavic2', failed(heavy.actionId));
    expect(m.errors[0]).toMatchObject({ errorType: 'too_heavy', errorDescription: expect.stringContaining('0.35 kg') });
  });

  it('a failed move reports navigation_error on the target node and leaves the robot where it was', async () => {
    const { fleet, probe, robot } = await setup({ robots: ['Baxter'] });
    fleet.injectFault('Baxter', { kind: 'fail', skill: 'move' });
    const grab = action('grab', { object: 'EdelGold B-' });
    const order = pathOrder(['Workplace', 'Storage'], [[], [grab]]);
    await probe.sendOrder(robot('Baxter').vda, order);
    const s = await probe.state('Baxter', failed(grab.actionId));
    expect(s).toMatchObject({ lastNodeId: 'Workplace', driving: false, nodeStates: [], edgeStates: [] });
    expect(s.errors).toEqual([
      expect.objectContaining({
        errorType: 'navigation_error',
        errorReferences: [
          { referenceKey: 'orderId', referenceValue: order.orderId },
          { referenceKey: 'nodeId', referenceValue: 'Storage' },
          { referenceKey: 'edgeId', referenceValue: 'Workplace->Storage' },
        ],
      }),
    ]);
    expect(robot('Baxter').getLocation()).toBe('Workplace');
  });

  it('hang: accepted, RUNNING and never finished, until cancelOrder', async () => {
    const clock = new ManualClock();
    const { fleet, probe, robot } = await setup({ robots: ['Kuka'], clock });
    fleet.injectFault('Kuka', { kind: 'hang' });
    const inspect = action('inspect', { object: 'Precise Clock A3' }); // 25 s / 100 = 250 ms if it ran
    await probe.sendOrder(robot('Kuka').vda, oneNodeOrder('KukaCell', [inspect]));
    await probe.state('Kuka', (s) => statusOf(s, inspect.actionId) === 'RUNNING');
    clock.advance(60_000);
    expect(statusOf(robot('Kuka').getState() as State, inspect.actionId)).toBe('RUNNING');
    await probe.sendInstantActions(robot('Kuka').vda, [action('cancelOrder')]);
    await probe.state('Kuka', failed(inspect.actionId));
  });

  it('refuse: feasibility queries are answered "no" while the fault is armed', async () => {
    const { fleet, probe, robot } = await setup({
      robots: ['YuMi'],
      faults: { YuMi: [{ kind: 'refuse', skill: 'glue' }] },
    });
    const glue = queryAction('canPerform', {
      actionType: 'glue',
      actionParameters: params({ object: 'Crystalclear 45mm' }),
    });
    const inspect = queryAction('canPerform', {
      actionType: 'inspect',
      actionParameters: params({ object: 'Precise Clock A3' }),
    });
    await probe.sendInstantActions(robot('YuMi').vda, [glue, inspect]);
    let s = await probe.state('YuMi', (s) => queryAnswer(s, inspect.actionId)?.status === 'answered');
    expect(queryAnswer(s, glue.actionId)).toMatchObject({ result: { feasible: false, reason: 'refused' } });
    expect(queryAnswer(s, inspect.actionId)).toMatchObject({ result: { feasible: true, durationS: 30 / 100 } });
    fleet.clearFaults('YuMi');
    const again = queryAction('canPerform', {
      actionType: 'glue',
      actionParameters: params({ object: 'Crystalclear 45mm' }),
    });
    await probe.sendInstantActions(robot('YuMi').vda, [again]);
    s = await probe.state('YuMi', (s) => queryAnswer(s, again.actionId)?.status === 'answered');
    expect(queryAnswer(s, again.actionId)).toMatchObject({ result: { feasible: true, durationS: 45 / 100 } });
  });

  it('disconnect mid-action: the broker publishes the retained CONNECTIONBROKEN will; a late subscriber sees it', async () => {
    const { fleet, probe, robot } = await setup({ robots: ['MobiPick'], speed: 20 });
    fleet.injectFault('MobiPick', { kind: 'disconnect', skill: 'grab' });
    const grab = action('grab', { object: 'Precise Clock A3' });
    await probe.sendOrder(robot('MobiPick').vda, oneNodeOrder('Storage', [grab]));
    const will = await probe.waitFor(
      (m) => m.topic === 'connection' && (m.message as Connection).connectionState === 'CONNECTIONBROKEN',
      3000,
    );
    expect(will.robot).toEqual({ manufacturer: 'DFKI', serialNumber: 'MobiPick' });
    const late = await connectMqtt(broker!.url, { reconnectPeriod: 0 });
    try {
      const topic = buildTopic(robot('MobiPick').vda, 'connection');
      const got = new Promise<{ retain: boolean; payload: Connection }>((resolve) =>
        late.on(
          'message',
          (t, payload, packet) =>
            t === topic && resolve({ retain: packet.retain, payload: JSON.parse(payload.toString()) as Connection }),
        ),
      );
      await late.subscribeAsync(topic, { qos: 1 });
      expect(await got).toMatchObject({
        retain: true,
        payload: { connectionState: 'CONNECTIONBROKEN', serialNumber: 'MobiPick' },
      });
    } finally {
      await late.endAsync(true);
    }
    expect(robot('MobiPick').isConnected()).toBe(false);
  });

  it('disconnect with reconnect: the robot keeps its order, comes back ONLINE and reports it finished', async () => {
    const { fleet, probe, robot } = await setup({ robots: ['MobiPick'], speed: 20 });
    fleet.injectFault('MobiPick', { kind: 'disconnect', at: 0.1, reconnectAfterMs: 200 });
    const grab = action('grab', { object: 'Precise Clock A3' }); // 1000 ms; offline from 100 ms to ~300 ms
    await probe.sendOrder(robot('MobiPick').vda, oneNodeOrder('Storage', [grab]));
    await probe.waitFor(
      (m) => m.topic === 'connection' && (m.message as Connection).connectionState === 'CONNECTIONBROKEN',
      3000,
    );
    const back = await probe.waitFor(
      (m) => m.topic === 'connection' && (m.message as Connection).connectionState === 'ONLINE',
      3000,
      'ONLINE',
      probe.received.length,
    );
    expect(back.robot.serialNumber).toBe('MobiPick');
    await probe.state('MobiPick', finished(grab.actionId), 3000);
    // Subscriptions survived the reconnect: a new order is taken.
    const next = oneNodeOrder('Storage', []);
    await probe.sendOrder(robot('MobiPick').vda, next);
    await probe.state('MobiPick', (s) => s.orderId === next.orderId);
  });
});
