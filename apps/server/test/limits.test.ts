// Issue 9, "a broken robot must not stop work": a robot that hangs is given up after a limit derived
// from its own estimate, a robot that is gone with nobody to take over blocks the task for a
// decision — and "retry" sends the step again once the robot is back.
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import WebSocket from 'ws';
import { startServer, type RunningServer } from '../src/server.ts';
import { startSimFleet, type SimFleet } from '../src/fleet/simFleet.ts';
import { REPO } from './helpers.ts';
import { untilReady } from './runHelpers.ts';

const MODELS = join(REPO, 'models/mrk40');
const ROBOTS = ['MobiPick', 'Mavic2', 'Sawyer', 'Kuka', 'MiR_Toolbox', 'Baxter'];

interface Event {
  type: string;
  task?: string;
  reason?: string;
  options?: string[];
  text?: string;
  state?: string;
}
interface RunView {
  state: string;
  reason: string | null;
  steps: { robot: string; skill: string; status: string }[];
}

describe('limits that keep a broken robot from stopping work', () => {
  let server: RunningServer;
  let fleet: SimFleet;
  let yumi: SimFleet;
  let ws: WebSocket;
  const events: Event[] = [];
  const waiters = new Set<() => void>();
  /** Resolves with the first event (already seen or coming) that satisfies `ok`. */
  const event = (ok: (e: Event) => boolean) =>
    new Promise<Event>((resolve) => {
      const check = () => {
        const e = events.find(ok);
        if (!e) return;
        waiters.delete(check);
        resolve(e);
      };
      waiters.add(check);
      check();
    });
  const post = (path: string, body: unknown) =>
    fetch(server.url + path, {
      method: 'POST',
      headers: { 'content-type': 'application/json' },
      body: JSON.stringify(body),
    });
  const run = async (id: string) => (await (await fetch(`${server.url}/api/tasks/${id}`)).json()) as RunView;
  const online = (n: number) => untilReady(server.url, n);

  beforeAll(async () => {
    // A small floor, so the limit that applies is the one derived from the robots' estimates.
    const r = await startServer({
      modelsDir: MODELS,
      host: '127.0.0.1',
      port: 0,
      mqtt: { port: 0 },
      actionTimeout: { floorS: 0.5 },
    });
    if (!r.ok) throw new Error(JSON.stringify(r.issues));
    server = r.value;
    ws = new WebSocket(`${server.url.replace('http', 'ws')}/api/events`);
    ws.on('message', (d) => {
      events.push(JSON.parse(String(d)) as Event);
      for (const w of [...waiters]) w();
    });
    await new Promise((r) => ws.once('open', r));
    fleet = await startSimFleet({
      scenarioDir: MODELS,
      brokerUrl: server.brokerUrl,
      credentials: server.mqttCredentials!,
      robots: ROBOTS,
      speed: 40,
      log: () => {},
    });
    yumi = await startSimFleet({
      scenarioDir: MODELS,
      brokerUrl: server.brokerUrl,
      credentials: server.mqttCredentials!,
      robots: ['YuMi'],
      speed: 40,
      log: () => {},
    });
    await online(7);
  }, 60_000);
  afterAll(async () => {
    ws?.close();
    await fleet?.stop();
    await yumi?.stop();
    await server?.close();
  });

  it('a robot that hangs is given up after 3 × its own estimate, and the task asks what to do', async () => {
    const planned = (await (
      await post('/api/plan', { task: 'bring_object', args: { object: 'Precise Clock A3' } })
    ).json()) as { steps: { robot: string; skill: string }[] };
    const grabber = planned.steps.find((s) => s.skill === 'grab')!.robot;
    fleet.injectFault(grabber, { kind: 'hang', skill: 'grab' });
    const { id } = (await (
      await post('/api/tasks', { task: 'bring_object', args: { object: 'Precise Clock A3' } })
    ).json()) as { id: string };
    const blocked = await event((e) => e.type === 'transfer_of_control' && e.task === id);
    // The robot said how long it takes (its model estimate at 40× speed); three times that passed.
    expect(blocked.reason).toMatch(
      new RegExp(
        `^${grabber} could not grab Precise Clock A3 at \\w+: timeout \\(${grabber} did not finish grab at \\w+ within [\\d.]+ s \\(3 × [\\d.]+ s, its own estimate\\)\\)$`,
      ),
    );
    expect(blocked.options).toEqual(['retry', 'skip', 'replan', 'abort']);
    expect((await run(id)).state).toBe('blocked');
    // The hanging action was cancelled on the robot; a retry sends it again (the fault is used up).
    expect((await post(`/api/tasks/${id}/resolve`, { action: 'retry' })).status).toBe(200);
    await event((e) => e.type === 'task_state' && e.task === id && (e.state === 'done' || e.state === 'failed'));
    expect((await run(id)).state).toBe('done');
  });

  it('a robot lost mid-action with nobody to take over blocks for a decision; retry waits until it is back', async () => {
    // Only YuMi glues. Its connection dies half-way through gluing and stays down.
    yumi.injectFault('YuMi', { kind: 'disconnect', skill: 'glue' });
    const { id } = (await (
      await post('/api/tasks', { task: 'glue_objects', args: { part: 'Crystalclear 45mm', workpiece: 'EdelGold B-' } })
    ).json()) as { id: string };
    const blocked = await event((e) => e.type === 'transfer_of_control' && e.task === id);
    expect(blocked.reason).toMatch(
      /^YuMi could not glue Crystalclear 45mm at YuMiCell: disconnected \(no other robot can take over: /,
    );
    // A step whose robot is gone can be retried (once it is back), re-planned, or the task ended — not skipped.
    expect(blocked.options).toEqual(['retry', 'replan', 'abort']);
    const view = await run(id);
    expect(view.state).toBe('blocked');
    expect((await post(`/api/tasks/${id}/resolve`, { action: 'skip' })).status).toBe(409);
    // Retry now: the task waits for YuMi, says so, and sends nothing meanwhile.
    expect((await post(`/api/tasks/${id}/resolve`, { action: 'retry' })).status).toBe(200);
    await event((e) => e.type === 'speech' && e.task === id && e.text === 'Waiting for YuMi to come back.');
    expect((await run(id)).reason).toBe('waiting for YuMi to come back');
    // YuMi's service is restarted.
    await yumi.stop();
    yumi = await startSimFleet({
      scenarioDir: MODELS,
      brokerUrl: server.brokerUrl,
      credentials: server.mqttCredentials!,
      robots: ['YuMi'],
      speed: 40,
      log: () => {},
    });
    await event((e) => e.type === 'task_state' && e.task === id && (e.state === 'done' || e.state === 'failed'));
    const done = await run(id);
    expect(done.state).toBe('done');
    expect(done.steps.filter((s) => s.skill === 'glue').map((s) => [s.robot, s.status])).toEqual([
      ['YuMi', 'finished'],
    ]);
  });
});
