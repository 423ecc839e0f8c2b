// End to end: plan and execute MRK4.0 tasks on the simulated fleet over MQTT, on the embedded
// broker and on a real Mosquitto.
import { join } from 'node:path';
import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import WebSocket from 'ws';
import { startServer, type RunningServer } from '../src/server.ts';
import { startSimFleet } from '../src/fleet/simFleet.ts';
import { startMosquitto } from '../src/mqtt/mosquitto.ts';
import { connectMqtt } from '../src/mqtt/client.ts';
import { addMqttClient } from '../src/mqtt/credentials.ts';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { REPO } from './helpers.ts';
import { kbOf } from '../../../packages/core/src/task/testing.ts';

const MODELS = join(REPO, 'models/mrk40');

interface RunView {
  id: string;
  state: string;
  reason: string | null;
  steps: { key: string; robot: string; skill: string; status: string }[];
}

async function until(url: string, id: string, states: string[], timeoutMs = 30_000): Promise<RunView> {
  const started = Date.now();
  for (;;) {
    const run = (await (await fetch(`${url}/api/tasks/${id}`)).json()) as RunView;
    if (states.includes(run.state)) return run;
    if (Date.now() - started > timeoutMs) throw new Error(`task ${id} is ${run.state}, not ${states.join('/')} after ${timeoutMs} ms`);
    await new Promise((r) => setTimeout(r, 50));
  }
}

const post = (url: string, body: unknown) => fetch(url, { method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify(body) });

function suite(name: string, brokerFor: () => Promise<{ mqtt: { port: number } | { url: string }; stop(): Promise<void> }>) {
  describe(name, () => {
    let server: RunningServer;
    let fleet: Awaited<ReturnType<typeof startSimFleet>>;
    let stopBroker: () => Promise<void>;
    const events: { type: string; text?: string; state?: string }[] = [];
    let ws: WebSocket;
    let supervisorPassword: ReturnType<typeof addMqttClient>;

    let credentialsFile: string;
    beforeAll(async () => {
      const b = await brokerFor();
      stopBroker = b.stop;
      // A supervisor (the control room's software) may see blocked tasks and answer them over MQTT.
      credentialsFile = join(mkdtempSync(join(tmpdir(), 'skillflow-creds-')), 'mrk40.robots.json');
      supervisorPassword = addMqttClient(credentialsFile, 'control-room', 'supervisor');
      const r = await startServer({ modelsDir: MODELS, host: '127.0.0.1', port: 0, mqtt: b.mqtt, robotCredentials: credentialsFile });
      if (!r.ok) throw new Error(JSON.stringify(r.issues));
      server = r.value;
      ws = new WebSocket(server.url.replace('http', 'ws') + '/api/events');
      ws.on('message', (d) => events.push(JSON.parse(String(d))));
      await new Promise((r) => ws.once('open', r));
      fleet = await startSimFleet({ scenarioDir: MODELS, brokerUrl: server.brokerUrl, ...(server.mqttCredentials ? { credentials: server.mqttCredentials } : {}), speed: 400 });
      // Wait until the server sees all seven robot services.
      for (let i = 0; i < 200; i++) {
        const robots = (await (await fetch(server.url + '/api/robots')).json()) as { online: boolean }[];
        if (robots.filter((x) => x.online).length === 7) break;
        await new Promise((r) => setTimeout(r, 25));
      }
    }, 60_000);

    afterAll(async () => {
      ws?.close();
      await fleet?.stop();
      await server?.close();
      await stopBroker?.();
    });

    it('ships the finished watch: every action runs, the KB follows, the worker hears it', async () => {
      const res = await post(server.url + '/api/tasks', { task: 'ship_object', args: { x: 'Watch 0815' } });
      expect(res.status).toBe(202);
      const { id } = (await res.json()) as { id: string };
      const run = await until(server.url, id, ['done', 'failed', 'blocked']);
      expect(run.reason).toBeNull();
      expect(run.state).toBe('done');
      expect(run.steps.every((s) => s.status === 'finished')).toBe(true);
      expect(run.steps.some((s) => s.skill === 'inspect')).toBe(true);
      const watch = (await (await fetch(server.url + '/api/kb/instances/' + encodeURIComponent('Watch 0815'))).json()) as { location: string };
      expect(watch.location).toBe('Shipping');
      const types = new Set(events.map((e) => e.type));
      for (const t of ['task_created', 'task_planned', 'action_sent', 'action_state', 'kb_change', 'speech']) expect(types).toContain(t);
      // The fleet came online after the stream opened: each robot announced itself.
      expect(new Set(events.filter((e) => e.type === 'robot_presence').map((e) => (e as { robot?: string }).robot)).size).toBe(7);
      expect(events.filter((e) => e.type === 'speech').map((e) => e.text)).toContain('Done: ship object.');
    }, 60_000);

    it('a failed inspection reaches the worker as speech and waits for a decision', async () => {
      // The watch is at Shipping now; both inspecting robots will fail their inspection.
      fleet.injectFault('Kuka', { kind: 'fail', skill: 'inspect' });
      fleet.injectFault('YuMi', { kind: 'fail', skill: 'inspect' });
      const { id } = (await (await post(server.url + '/api/tasks', { task: 'inspect_object', args: { object: 'Watch 0815' } })).json()) as { id: string };
      const blocked = await until(server.url, id, ['blocked', 'done', 'failed']);
      expect(blocked.state).toBe('blocked');
      expect(blocked.reason).toMatch(/could not inspect Watch 0815/);
      expect(events.some((e) => e.type === 'speech' && /Problem: .*inspect Watch 0815/.test(e.text ?? ''))).toBe(true);
      expect(events.some((e) => e.type === 'transfer_of_control')).toBe(true);
      // The same transfer of control is on MQTT, retained, and an answer there is heard.
      const client = await connectMqtt(server.brokerUrl, { clientId: 'control-room', ...(server.embeddedBroker && supervisorPassword.ok ? { username: 'control-room', password: supervisorPassword.value } : {}) });
      const announced = new Promise<{ reason: string; options: string[] }>((resolve) => {
        client.on('message', (topic, payload) => {
          if (topic === `skillflow/v1/tasks/${id}/blocked` && payload.length) resolve(JSON.parse(String(payload)));
        });
      });
      await client.subscribeAsync(`skillflow/v1/tasks/${id}/blocked`, { qos: 1 });
      const blockedMessage = await announced;
      expect(blockedMessage.reason).toMatch(/could not inspect Watch 0815/);
      expect(blockedMessage.options).toEqual(['retry', 'skip', 'replan', 'abort']);
      await client.publishAsync(`skillflow/v1/tasks/${id}/resolve`, JSON.stringify({ action: 'abort' }), { qos: 1 });
      expect((await until(server.url, id, ['failed'])).state).toBe('failed');
      await client.endAsync();
      expect((await post(server.url + `/api/tasks/${id}/resolve`, { action: 'abort' })).status).toBe(409);
      fleet.clearFaults();
    }, 60_000);

    it('a defect found by the inspection follows the model: the watch is brought back, not shipped, and the worker hears why', async () => {
      fleet.injectFault('Kuka', { kind: 'fail', skill: 'inspect', outcome: 'defect' });
      fleet.injectFault('YuMi', { kind: 'fail', skill: 'inspect', outcome: 'defect' });
      const before = ((await (await fetch(server.url + '/api/kb/instances/' + encodeURIComponent('Watch 0815'))).json()) as { location: string }).location;
      const { id } = (await (await post(server.url + '/api/tasks', { task: 'ship_object', args: { x: 'Watch 0815' } })).json()) as { id: string };
      const run = await until(server.url, id, ['done', 'failed', 'blocked']);
      fleet.clearFaults();
      // ship_object's on_error catches inspect_object's exception (thesis Fig. 88): the task ends
      // normally after telling the worker, and nothing goes to shipping.
      expect(run.state).toBe('done');
      expect(run.steps.some((s) => s.key.startsWith('ship:'))).toBe(false);
      expect(run.steps.find((s) => s.skill === 'inspect')).toMatchObject({ status: 'finished', outcome: 'defect' });
      const said = events.filter((e) => e.type === 'speech').map((e) => e.text);
      expect(said).toContain('The inspection found a defect on Watch 0815.');
      expect(said).toContain('The inspection of Watch 0815 failed, so it was not shipped. Please have a look at it.');
      const after = ((await (await fetch(server.url + '/api/kb/instances/' + encodeURIComponent('Watch 0815'))).json()) as { location: string }).location;
      expect(after).toBe(before);
    }, 60_000);

    it('pauses: actions in flight finish, nothing new starts until it resumes', async () => {
      const { id } = (await (await post(server.url + '/api/tasks', { task: 'bring_object', args: { object: 'Precise Clock A3' } })).json()) as { id: string };
      let run: RunView;
      do run = (await (await fetch(`${server.url}/api/tasks/${id}`)).json()) as RunView;
      while (!run.steps.some((s) => s.status === 'sent') && !['done', 'failed'].includes(run.state));
      expect((await post(`${server.url}/api/tasks/${id}/pause`, {})).status).toBe(200);
      await new Promise((r) => setTimeout(r, 400));
      const held = (await (await fetch(`${server.url}/api/tasks/${id}`)).json()) as RunView;
      await new Promise((r) => setTimeout(r, 400));
      const still = (await (await fetch(`${server.url}/api/tasks/${id}`)).json()) as RunView;
      expect(still.steps.map((s) => s.status)).toEqual(held.steps.map((s) => s.status));
      expect(held.steps.some((s) => s.status === 'sent')).toBe(false);
      expect((await post(`${server.url}/api/tasks/${id}/resume`, {})).status).toBe(200);
      expect((await until(server.url, id, ['done', 'failed', 'blocked'])).state).toBe('done');
    }, 60_000);

    it('cancels: robots stop cleanly and the KB reflects only what was finished', async () => {
      const { id } = (await (await post(server.url + '/api/tasks', { task: 'bring_object', args: { object: 'brown leather band' } })).json()) as { id: string };
      let run: RunView;
      do run = (await (await fetch(`${server.url}/api/tasks/${id}`)).json()) as RunView;
      while (!run.steps.some((s) => s.status === 'sent') && !['done', 'failed'].includes(run.state));
      expect((await post(`${server.url}/api/tasks/${id}/cancel`, {})).status).toBe(200);
      const ended = await until(server.url, id, ['cancelled']);
      await new Promise((r) => setTimeout(r, 300));
      const final = (await (await fetch(`${server.url}/api/tasks/${id}`)).json()) as RunView;
      expect(ended.state).toBe('cancelled');
      expect(final.steps.some((s) => s.status === 'sent')).toBe(false);
      // Not at the workplace: the last unload never ran.
      const band = (await (await fetch(server.url + '/api/kb/instances/' + encodeURIComponent('brown leather band'))).json()) as { location: string };
      expect(band.location).not.toBe('Workplace');
    }, 60_000);

    it('a robot that drops mid-action is planned around', async () => {
      const planned = (await (await post(server.url + '/api/plan', { task: 'bring_object', args: { object: 'Crystalclear 40mm' } })).json()) as { steps: { robot: string; skill: string }[] };
      const victim = planned.steps.find((s) => s.skill === 'grab')!.robot;
      fleet.injectFault(victim, { kind: 'disconnect', skill: 'grab', reconnectAfterMs: 3000 });
      const { id } = (await (await post(server.url + '/api/tasks', { task: 'bring_object', args: { object: 'Crystalclear 40mm' } })).json()) as { id: string };
      const run = await until(server.url, id, ['done', 'failed', 'blocked']);
      expect(run.state).toBe('done');
      expect(events.some((e) => e.type === 'speech' && e.text === `${victim} is not responding; looking for another way.`)).toBe(true);
      expect(run.steps.filter((s) => s.skill === 'grab').every((s) => s.robot !== victim)).toBe(true);
      const glass = (await (await fetch(server.url + '/api/kb/instances/' + encodeURIComponent('Crystalclear 40mm'))).json()) as { location: string };
      expect(glass.location).toBe('Workplace');
      fleet.clearFaults();
    }, 60_000);

    it('a robot service the scenario does not know joins the fleet with its factsheet', async () => {
      // A robot service of another vendor: it knows the parts and places, not the scenario's robots.
      const file = (f: string) => readFileSync(join(MODELS, f), 'utf8');
      const courierKb = kbOf({
        concepts: file('concepts.yaml') + '\nCourier: { parents: [Robot, MoveSkill, GrabSkill, StoreSkill] }\n',
        locations: file('locations.yaml'),
        instances: file('instances.yaml'),
        robots: "Courier: { concepts: [Courier], location: Storage, locations: ['*'], properties: { manufacturer: Acme, payload_kg: 5, gripper: textile, durations: { grab: 1, store: 1, move_per_m: 0.1 } } }",
      });
      // Its broker login (the embedded broker lets in no one without one), then a planner's approval.
      const password = addMqttClient(credentialsFile, 'Courier', 'robot');
      if (!password.ok) throw new Error(JSON.stringify(password.issues));
      const extra = await startSimFleet({ kb: courierKb, brokerUrl: server.brokerUrl, credentials: { ...server.mqttCredentials!, robots: { Courier: password.value } }, speed: 400 });
      try {
        for (let i = 0; i < 200; i++) {
          const candidates = (await (await fetch(server.url + '/api/robots/candidates')).json()) as { serial: string }[];
          if (candidates.some((c) => c.serial === 'Courier')) break;
          await new Promise((r) => setTimeout(r, 25));
        }
        // Announced but not part of the fleet: not listed, not planned onto, until approved.
        expect(((await (await fetch(server.url + '/api/robots')).json()) as { id: string }[]).some((r) => r.id === 'Courier')).toBe(false);
        expect(events.some((e) => e.type === 'robot_joined')).toBe(false);
        const approved = await post(server.url + '/api/robots/Courier/approve', {});
        expect(approved.status).toBe(200);
        let courier: { id: string; online: boolean; skills: Record<string, string[]> } | undefined;
        for (let i = 0; i < 200 && !courier?.online; i++) {
          courier = ((await (await fetch(server.url + '/api/robots')).json()) as NonNullable<typeof courier>[]).find((r) => r.id === 'Courier');
          await new Promise((r) => setTimeout(r, 25));
        }
        expect(courier?.online).toBe(true);
        expect(Object.keys(courier!.skills).sort()).toEqual(['grab', 'move', 'store']);
        expect(events.some((e) => e.type === 'robot_joined' && (e as { robot?: string }).robot === 'Courier')).toBe(true);
        // The fast newcomer is the cheapest way to bring a housing (too heavy for the drone).
        const { id } = (await (await post(server.url + '/api/tasks', { task: 'bring_object', args: { object: 'EdelSilver C' } })).json()) as { id: string };
        const run = await until(server.url, id, ['done', 'failed', 'blocked']);
        expect(run.state).toBe('done');
        expect(run.steps.some((s) => s.robot === 'Courier')).toBe(true);
      } finally {
        await extra.stop();
      }
    }, 60_000);

    it('refuses what cannot be done before any robot moves', async () => {
      const { id } = (await (await post(server.url + '/api/tasks', { task: 'ship_object', args: { x: 'EdelGold B-' } })).json()) as { id: string };
      const run = await until(server.url, id, ['failed']);
      expect(run.reason).toContain('cannot be used as the finished watch');
      expect(run.steps).toEqual([]);
    });
  });
}

suite('on the embedded broker', async () => ({ mqtt: { port: 0 }, stop: async () => {} }));
suite('on Mosquitto', async () => {
  const m = await startMosquitto();
  return { mqtt: { url: m.url }, stop: () => m.stop() };
});
