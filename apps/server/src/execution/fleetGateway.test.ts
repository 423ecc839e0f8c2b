// Feasibility over MQTT: the planner asks the (simulated) robot services themselves.
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { modelOracle, planTask } from '@skillflow/core';
import { startEmbeddedBroker, type EmbeddedBroker } from '../mqtt/broker.ts';
import { connectMqtt } from '../mqtt/client.ts';
import { startSimFleet } from '../fleet/simFleet.ts';
import { loadScenarioDir } from '../scenario.ts';
import { FleetGateway } from './fleetGateway.ts';
import { until } from '../../test/support/until.ts';

const dir = join(new URL('../../../../', import.meta.url).pathname, 'models/mrk40');
const scenario = loadScenarioDir(dir);
if (!scenario.ok) throw new Error('mrk40');
const { library, planner } = scenario.value;
const kb = scenario.value.kb.fork();
kb.setProperty('EdelGold B-', 'location', 'Workplace');

describe('planning with feasibility asked over MQTT', () => {
  let broker: EmbeddedBroker;
  let fleet: Awaited<ReturnType<typeof startSimFleet>>;
  let gateway: FleetGateway;
  const all = ['Baxter', 'Kuka', 'Mavic2', 'MiR_Toolbox', 'MobiPick', 'Sawyer', 'YuMi'];
  /** What the gateway logged: every message it drops is logged. */
  const logged: string[] = [];

  beforeAll(async () => {
    broker = await startEmbeddedBroker();
    fleet = await startSimFleet({ kb: scenario.value.kb, brokerUrl: broker.url, speed: 50 });
    gateway = await FleetGateway.connect(broker.url, { log: (line) => logged.push(line) });
    await gateway.waitForRobots(all);
  });
  afterAll(async () => {
    await gateway?.close();
    await fleet?.stop();
    await broker?.close();
  });

  it('sees the fleet come online from retained connection and factsheet messages', () => {
    expect(gateway.onlineRobots().sort()).toEqual(all);
  });

  it('makes the same plan as with the robot models, and the drone itself refuses the housing', async () => {
    const call = { task: 'inspect_object', args: { object: 'EdelGold B-' } };
    const overMqtt = await planTask(
      { kb, library, config: planner, oracle: gateway.oracle(), robots: gateway.onlineRobots() },
      call,
    );
    const offline = await planTask({ kb, library, config: planner, oracle: modelOracle(kb) }, call);
    if (!overMqtt.ok || !offline.ok) throw new Error('no plan');
    expect(overMqtt.plan.segments.map((s) => s.robot)).toEqual(offline.plan.segments.map((s) => s.robot));
    expect(overMqtt.plan.bindings).toEqual(offline.plan.bindings);
    expect(overMqtt.plan.stats.feasibilityQueries).toBeGreaterThan(0);
    expect(
      overMqtt.plan.infeasible
        .flatMap((c) => c.reasons)
        .some((r) => r.startsWith('Mavic2: ') && /heavy|weighs/.test(r)),
    ).toBe(true);
    // The drone's own answer over MQTT carries its reason as data too, for the planner's language.
    const asked = await gateway
      .oracle()
      .assess({ robot: 'Mavic2', skill: 'grab', location: 'Storage', inputs: { object: 'EdelGold B-' } });
    expect(asked).toEqual({
      feasible: false,
      reason: 'EdelGold B- weighs 0.35 kg, more than the 0.15 kg Mavic2 can carry',
      refusal: { code: 'too_heavy', object: 'EdelGold B-', weightKg: 0.35, payloadKg: 0.15 },
    });
  });

  it('waits for a robot to come online until told to stop', async () => {
    // Online already: at once. Never online: until the signal aborts (an event, not a poll).
    expect(await gateway.whenOnline('Mavic2', new AbortController().signal)).toBe(true);
    const stop = new AbortController();
    const waiting = gateway.whenOnline('Mavic3', stop.signal);
    stop.abort();
    expect(await waiting).toBe(false);
    expect(await gateway.whenOnline('Mavic3', stop.signal)).toBe(false);
  });

  it('drops invalid messages and keeps working', async () => {
    const mavic = () => gateway.robots().find((r) => r.robot.serialNumber === 'Mavic2')!;
    const rejectedBefore = mavic().rejected;
    const rogue = await connectMqtt(broker.url, { clientId: 'rogue' });
    await rogue.publishAsync('uagv/v2/DJI/Mavic2/state', Buffer.from('{"not": "a state"'));
    await rogue.publishAsync('uagv/v2/Nobody/ghost/connection', Buffer.alloc(1024 * 1024, 120));
    await rogue.endAsync();
    // Both reached the gateway and were dropped (each drop is logged), before anything is asserted about them.
    const dropped = (topic: string) => logged.some((l) => l.startsWith(`dropped message on ${topic}: `));
    await until(
      () => `the gateway to drop both rogue messages (logged: ${logged.join(' | ') || 'nothing'})`,
      () => dropped('uagv/v2/DJI/Mavic2/state') && dropped('uagv/v2/Nobody/ghost/connection'),
    );
    expect(mavic().rejected).toBe(rejectedBefore + 1);
    expect(gateway.onlineRobots()).toContain('Mavic2');
    const p = await planTask(
      { kb, library, config: planner, oracle: gateway.oracle(), robots: gateway.onlineRobots() },
      { task: 'bring_object', args: { object: 'Precise Clock A3' } },
    );
    expect(p.ok).toBe(true);
    expect(gateway.onlineRobots()).not.toContain('ghost');
  });
});

describe('planning when a robot service goes offline', () => {
  let broker: EmbeddedBroker;
  let fleet: Awaited<ReturnType<typeof startSimFleet>>;
  let gateway: FleetGateway;

  // A fleet of its own: stopping Kuka must not change what the other tests plan with.
  beforeAll(async () => {
    broker = await startEmbeddedBroker();
    fleet = await startSimFleet({ kb: scenario.value.kb, brokerUrl: broker.url, speed: 50 });
    gateway = await FleetGateway.connect(broker.url);
    await gateway.waitForRobots([...scenario.value.kb.getRobots()].map((r) => r.id));
  });
  afterAll(async () => {
    await gateway?.close();
    await fleet?.stop();
    await broker?.close();
  });

  it('plans without a robot whose service went offline', async () => {
    const call = { task: 'inspect_object', args: { object: 'EdelGold B-' } };
    // With Kuka online it is Kuka's inspection (as with the robot models)…
    const before = await planTask(
      { kb, library, config: planner, oracle: gateway.oracle(), robots: gateway.onlineRobots() },
      call,
    );
    if (!before.ok) throw new Error(before.issue.message);
    expect(before.plan.steps.find((s) => s.skill === 'inspect')!.robot).toBe('Kuka');
    // …and once its service says it is gone (its OFFLINE connection message), YuMi's.
    await fleet.robots.get('Kuka')!.stop();
    await until('the gateway to see Kuka offline', () => !gateway.onlineRobots().includes('Kuka'));
    const p = await planTask(
      { kb, library, config: planner, oracle: gateway.oracle(), robots: gateway.onlineRobots() },
      call,
    );
    if (!p.ok) throw new Error(p.issue.message);
    expect(p.plan.steps.find((s) => s.skill === 'inspect')!.robot).toBe('YuMi');
    expect(p.plan.bindings['$location_B']).toBe('YuMiCell');
  });
});

describe('the robots’ own estimates over MQTT', () => {
  let broker: EmbeddedBroker;
  let fleet: Awaited<ReturnType<typeof startSimFleet>>;
  let gateway: FleetGateway;

  beforeAll(async () => {
    broker = await startEmbeddedBroker();
    // The robot services know better than the scenario file: Kuka's inspection takes 100 s, not 25.
    const robotsOwn = scenario.value.kb.fork();
    robotsOwn.setProperty('Kuka', 'durations', { inspect: 100 });
    fleet = await startSimFleet({ kb: robotsOwn, brokerUrl: broker.url, speed: 50 });
    gateway = await FleetGateway.connect(broker.url);
    await gateway.waitForRobots([...scenario.value.kb.getRobots()].map((r) => r.id));
  });
  afterAll(async () => {
    await gateway?.close();
    await fleet?.stop();
    await broker?.close();
  });

  it('are the durations of the plan, where the model would say otherwise', async () => {
    const call = { task: 'inspect_object', args: { object: 'EdelGold B-' } };
    const asked = await planTask(
      { kb, library, config: planner, oracle: gateway.oracle(), robots: gateway.onlineRobots() },
      call,
    );
    const model = await planTask({ kb, library, config: planner, oracle: modelOracle(kb) }, call);
    if (!asked.ok || !model.ok) throw new Error('no plan');
    const duration = (p: typeof asked.plan, robot: string) =>
      p.steps.filter((s) => s.robot === robot && s.skill === 'inspect').map((s) => s.endS - s.startS);
    // With its real 100 s (+2 s command overhead), Kuka loses the inspection to YuMi (30 s).
    expect(duration(model.plan, 'Kuka')).toEqual([27]);
    expect(asked.plan.steps.find((s) => s.skill === 'inspect')!.robot).toBe('YuMi');
    expect(asked.plan.basis).toMatchObject({ oracle: 'fleet' });
    expect(model.plan.basis).toMatchObject({ oracle: 'model' });
  });

  it('asks all of a plan’s questions to a robot in one message', async () => {
    const watcher = await connectMqtt(broker.url, { clientId: 'watcher' });
    let messages = 0;
    let questions = 0;
    let seen: (n: number) => void = () => {};
    watcher.on('message', (_t, payload) => {
      messages++;
      questions += (JSON.parse(String(payload)) as { actions: unknown[] }).actions.length;
      seen(questions);
    });
    await watcher.subscribeAsync('uagv/v2/+/+/instantActions');
    const p = await planTask(
      { kb, library, config: planner, oracle: gateway.oracle(), robots: gateway.onlineRobots() },
      { task: 'glue_objects', args: { part: 'Crystalclear 45mm', workpiece: 'EdelGold B-' } },
    );
    if (!p.ok) throw new Error(p.issue.message);
    // The watcher sees the questions too (it may see them after the answers came back).
    const asked = p.plan.stats.feasibilityQueries;
    await new Promise<void>((done) => {
      if (questions >= asked) done();
      else seen = (n) => n >= asked && done();
    });
    // One round trip per robot: no more messages than robots asked (7), for dozens of questions.
    expect(questions).toBe(asked);
    expect(questions).toBeGreaterThan(20);
    expect(messages).toBeLessThanOrEqual(7);
    await watcher.endAsync();
  });
});
