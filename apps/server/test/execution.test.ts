// End to end: plan and execute MRK4.0 tasks on the simulated fleet over MQTT, on the embedded
// broker and on a real Mosquitto.
import { join } from 'node:path';
import { readFileSync } from 'node:fs';
import { afterAll, afterEach, beforeAll, beforeEach, describe, expect, it } from 'vitest';
import { startServer, type RunningServer } from '../src/server.ts';
import { startSimFleet } from '../src/fleet/simFleet.ts';
import { startMosquitto } from '../src/mqtt/mosquitto.ts';
import { connectMqtt } from '../src/mqtt/client.ts';
import { addMqttClient } from '../src/mqtt/credentials.ts';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { REPO } from './helpers.ts';
import { getJson, listen, untilReady, untilRun as until, type RunEvent, type RunView } from './runHelpers.ts';
import { until as untilTrue, within } from './support/until.ts';
import { kbOf } from '../../../packages/core/src/task/testing.ts';
import Ajv2020Module from 'ajv/dist/2020.js';
import addFormatsModule from 'ajv-formats';
import yaml from 'js-yaml';

const MODELS = join(REPO, 'models/mrk40');
const ROBOTS = ['Baxter', 'Kuka', 'Mavic2', 'MiR_Toolbox', 'MobiPick', 'Sawyer', 'YuMi'];

const post = (url: string, body: unknown) =>
  fetch(url, { method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify(body) });

function suite(
  name: string,
  brokerFor: () => Promise<{ mqtt: { port: number } | { url: string }; stop(): Promise<void> }>,
) {
  describe(name, () => {
    let server: RunningServer;
    let fleet: Awaited<ReturnType<typeof startSimFleet>>;
    let stopBroker: () => Promise<void>;
    let stream: Awaited<ReturnType<typeof listen>>;
    let events: RunEvent[];
    /** What was said about one run (another test's run may have said the same). */
    const said = (id: string) => events.filter((e) => e.type === 'speech' && e.task === id).map((e) => e.text);
    /** The executor's own sentences about one run as messages (key and ids), in order. */
    const messages = (id: string) =>
      events.filter((e) => e.type === 'speech' && e.task === id && e['message']).map((e) => e['message']);
    /** The run's state changes with their reasons as messages. */
    const whys = (id: string, state: string) =>
      events.filter((e) => e.type === 'task_state' && e.task === id && e.state === state).map((e) => e['why']);
    /** The event stream's word that run `id` reached `state` (after it, every earlier event of the run has arrived). */
    const reached = (id: string, state: string) =>
      stream.next(
        (e) => e.type === 'task_state' && e.task === id && e.state === state,
        `run ${id} to be ${state} on /api/events`,
      );
    let supervisorPassword: ReturnType<typeof addMqttClient>;

    let credentialsFile: string;
    beforeAll(async () => {
      const b = await brokerFor();
      stopBroker = b.stop;
      // A supervisor (the control room's software) may see blocked tasks and answer them over MQTT.
      credentialsFile = join(mkdtempSync(join(tmpdir(), 'skillflow-creds-')), 'mrk40.robots.json');
      supervisorPassword = addMqttClient(credentialsFile, 'control-room', 'supervisor');
      const r = await startServer({
        modelsDir: MODELS,
        host: '127.0.0.1',
        port: 0,
        mqtt: b.mqtt,
        robotCredentials: credentialsFile,
      });
      if (!r.ok) throw new Error(JSON.stringify(r.issues));
      server = r.value;
      stream = await listen(server.url);
      events = stream.events;
      fleet = await startSimFleet({
        scenarioDir: MODELS,
        brokerUrl: server.brokerUrl,
        ...(server.mqttCredentials ? { credentials: server.mqttCredentials } : {}),
        speed: 400,
      });
      await untilReady(server.url, 7);
    }, 60_000);

    // Each test starts with the whole fleet online and healthy, whatever ran before it.
    beforeEach(() => untilReady(server.url, 7));
    afterEach(() => fleet?.clearFaults());

    afterAll(async () => {
      await stream?.close();
      await fleet?.stop();
      await server?.close();
      await stopBroker?.();
    });

    it('ships the finished watch: every action runs, the KB follows, the worker hears it', async () => {
      const res = await post(`${server.url}/api/tasks`, { task: 'ship_object', args: { x: 'Watch 0815' } });
      expect(res.status).toBe(202);
      const { id } = (await res.json()) as { id: string };
      const run = await until(server.url, id, ['done', 'failed', 'blocked']);
      expect(run.reason).toBeNull();
      expect(run.state).toBe('done');
      await reached(id, 'done');
      expect(run.steps.every((s) => s.status === 'finished')).toBe(true);
      expect(run.steps.some((s) => s.skill === 'inspect')).toBe(true);
      const watch = (await (
        await fetch(`${server.url}/api/kb/instances/${encodeURIComponent('Watch 0815')}`)
      ).json()) as { location: string };
      expect(watch.location).toBe('Shipping');
      const types = new Set(events.filter((e) => e.task === id).map((e) => e.type));
      for (const t of ['task_created', 'task_planned', 'action_sent', 'action_state', 'kb_change', 'speech'])
        expect(types).toContain(t);
      // The fleet came online after the stream opened: each robot announced itself.
      const announced = new Set(events.filter((e) => e.type === 'robot_presence').map((e) => e['robot']));
      expect(ROBOTS.filter((r) => !announced.has(r))).toEqual([]);
      expect(said(id)).toContain('Done: ship object.');
      // A model text also in the planner's other language, from the scenario's words, with display names.
      expect(events.find((e) => e.type === 'speech' && e.task === id && e['nodeId'] === 'shipped')).toMatchObject({
        text: 'The Watch 0815 is at the shipping station.',
        texts: { en: 'The Watch 0815 is at the shipping station.', de: 'Uhr 0815 ist an der Versandstation.' },
      });
      // Beside the English text, the sentence as data: the task's id, for the editor to name it in the planner's words.
      const spoken = messages(id);
      expect(spoken[0]).toEqual({ key: 'task_starting', params: { task: 'ship_object' } });
      expect(spoken.at(-1)).toEqual({ key: 'task_done', params: { task: 'ship_object' } });
    }, 60_000);

    it('tells only KB changes that change something: no "location Storage → Storage" for a drive to where the robot is', async () => {
      const { id } = (await // An object no other test of this file moves: it starts in the storage.
      (
        await post(`${server.url}/api/tasks`, { task: 'bring_object', args: { object: 'Precise Clock B5' } })
      ).json()) as { id: string };
      await reached(id, 'done');
      const changes = events
        .filter((e) => e.type === 'kb_change' && e.task === id)
        .map((e) => e['change'] as { instance: string; property?: string; before?: unknown; after?: unknown });
      expect(
        changes.filter((c) => c.property !== undefined && JSON.stringify(c.before) === JSON.stringify(c.after)),
      ).toEqual([]);
      // What did change is told, with the value it had before.
      expect(changes).toContainEqual(
        expect.objectContaining({ instance: 'Precise Clock B5', property: 'location', after: 'Workplace' }),
      );
    }, 60_000);

    it('a failed inspection reaches the worker as speech and waits for a decision', async () => {
      // Both inspecting robots will fail their inspection.
      fleet.injectFault('Kuka', { kind: 'fail', skill: 'inspect' });
      fleet.injectFault('YuMi', { kind: 'fail', skill: 'inspect' });
      const { id } = (await (
        await post(`${server.url}/api/tasks`, { task: 'inspect_object', args: { object: 'Watch 0815' } })
      ).json()) as { id: string };
      const blocked = await until(server.url, id, ['blocked', 'done', 'failed']);
      expect(blocked.state).toBe('blocked');
      expect(blocked.reason).toMatch(/could not inspect Watch 0815/);
      await stream.next(
        (e) => e.type === 'speech' && e.task === id && /Problem: .*inspect Watch 0815/.test(String(e['text'])),
        'the worker to hear the problem',
      );
      const control = await stream.next(
        (e) => e.type === 'transfer_of_control' && e.task === id,
        'a transfer of control on /api/events',
      );
      // The reason as a message with ids and the outcome's code, the same on the event, the state and what is said.
      const inspect = blocked.steps.find((s) => s.status === 'failed') as unknown as {
        robot: string;
        location: string;
        detail?: string;
      };
      const why = {
        key: 'robot_failed',
        params: {
          robot: inspect.robot,
          skill: 'inspect',
          object: 'Watch 0815',
          location: inspect.location,
          outcome: 'error',
          detail: inspect.detail,
        },
      };
      expect(['Kuka', 'YuMi']).toContain(inspect.robot);
      expect(control['why']).toEqual(why);
      expect(control['reason']).toBe(blocked.reason);
      expect(whys(id, 'blocked')).toEqual([why]);
      expect(messages(id)).toContainEqual({ key: 'decision_needed', params: { problem: why } });
      // The same transfer of control is on MQTT, retained, and an answer there is heard.
      const client = await connectMqtt(server.brokerUrl, {
        clientId: 'control-room',
        ...(server.embeddedBroker && supervisorPassword.ok
          ? { username: 'control-room', password: supervisorPassword.value }
          : {}),
      });
      const announced = new Promise<{ reason: string; why: unknown; options: string[] }>((resolve) => {
        client.on('message', (topic, payload) => {
          if (topic === `skillflow/v1/tasks/${id}/blocked` && payload.length) resolve(JSON.parse(String(payload)));
        });
      });
      await client.subscribeAsync(`skillflow/v1/tasks/${id}/blocked`, { qos: 1 });
      const blockedMessage = await within('the retained transfer of control on MQTT', announced);
      expect(blockedMessage.reason).toMatch(/could not inspect Watch 0815/);
      // … with the reason as data too, for software that says it in its own user's language.
      expect(blockedMessage.why).toEqual(why);
      // What is on the wire is what asyncapi.yaml tells supervisors to expect.
      const api = yaml.load(readFileSync(join(REPO, 'apps/server/protocol/asyncapi.yaml'), 'utf8')) as {
        components: { messages: Record<string, { payload: object }> };
      };
      const ajv = new Ajv2020Module.default({ strict: false });
      addFormatsModule.default(ajv);
      const validBlocked = ajv.compile(api.components.messages['taskBlocked']!.payload);
      expect(validBlocked(blockedMessage), JSON.stringify(validBlocked.errors)).toBe(true);
      expect(ajv.validate(api.components.messages['taskResolve']!.payload, { action: 'abort' })).toBe(true);
      expect(blockedMessage.options).toEqual(['retry', 'skip', 'replan', 'abort']);
      await client.publishAsync(`skillflow/v1/tasks/${id}/resolve`, JSON.stringify({ action: 'abort' }), { qos: 1 });
      const failed = await until(server.url, id, ['failed']);
      expect(failed.state).toBe('failed');
      await reached(id, 'failed');
      // Aborted: it failed on that robot's action, with the outcome's code, in the events and in
      // the run itself.
      const aborted = {
        key: 'action_aborted',
        params: { robot: inspect.robot, skill: 'inspect', location: inspect.location, outcome: 'error' },
      };
      expect(whys(id, 'failed')).toEqual([aborted]);
      expect(failed.why).toEqual(aborted);
      await client.endAsync();
      expect((await post(`${server.url}/api/tasks/${id}/resolve`, { action: 'abort' })).status).toBe(409);
    }, 60_000);

    it('a defect found by the inspection follows the model: the watch is brought back, not shipped, and the worker hears why', async () => {
      fleet.injectFault('Kuka', { kind: 'fail', skill: 'inspect', outcome: 'defect' });
      fleet.injectFault('YuMi', { kind: 'fail', skill: 'inspect', outcome: 'defect' });
      const before = (
        (await (await fetch(`${server.url}/api/kb/instances/${encodeURIComponent('Watch 0815')}`)).json()) as {
          location: string;
        }
      ).location;
      const { id } = (await (
        await post(`${server.url}/api/tasks`, { task: 'ship_object', args: { x: 'Watch 0815' } })
      ).json()) as { id: string };
      const run = await until(server.url, id, ['done', 'failed', 'blocked']);
      // ship_object's on_error catches inspect_object's exception (thesis Fig. 88): the task ends
      // normally after telling the worker, and nothing goes to shipping.
      expect(run.state).toBe('done');
      expect(run.steps.some((s) => s.key.startsWith('ship:'))).toBe(false);
      expect(run.steps.find((s) => s.skill === 'inspect')).toMatchObject({ status: 'finished', outcome: 'defect' });
      await reached(id, 'done');
      expect(said(id)).toContain('The inspection found a defect on Watch 0815.');
      expect(said(id)).toContain(
        'The inspection of Watch 0815 failed, so it was not shipped. Please have a look at it.',
      );
      const after = (
        (await (await fetch(`${server.url}/api/kb/instances/${encodeURIComponent('Watch 0815')}`)).json()) as {
          location: string;
        }
      ).location;
      expect(after).toBe(before);
    }, 60_000);

    it('pauses: actions in flight finish, nothing new starts until it resumes', async () => {
      const { id } = (await (
        await post(`${server.url}/api/tasks`, { task: 'bring_object', args: { object: 'Precise Clock A3' } })
      ).json()) as { id: string };
      await stream.next((e) => e.type === 'action_sent' && e.task === id, `the first action of run ${id} to be sent`);
      expect((await post(`${server.url}/api/tasks/${id}/pause`, {})).status).toBe(200);
      // The pause is said at once; the run's events before it tell what was in flight then.
      const paused = await stream.next(
        (e) => e.type === 'speech' && e.task === id && e.text === 'Pausing bring object.',
        'the pause to be said',
      );
      const before = events.filter((e) => e.task === id && e.seq < paused.seq);
      const ended = (e: RunEvent) =>
        e.type === 'action_state' && ['finished', 'failed', 'cancelled'].includes(String(e['status']));
      const inFlight = before
        .filter((e) => e.type === 'action_sent' && !before.some((f) => ended(f) && f['step'] === e['step']))
        .map((e) => String(e['step']));
      expect(inFlight.length).toBeGreaterThan(0);
      // What was in flight finishes: the robots are not stopped.
      for (const step of inFlight) {
        const end = await stream.next(
          (e) => ended(e) && e.task === id && e['step'] === step,
          `step ${step}, in flight at the pause, to end`,
        );
        expect(end['status']).toBe('finished');
      }
      // Nothing new was sent: a step that became ready would have gone out as the last one ended.
      const held = await getJson<RunView>(`${server.url}/api/tasks/${id}`);
      expect(held.state).toBe('running');
      expect(held.steps.filter((s) => s.status === 'sent')).toEqual([]);
      expect(held.steps.some((s) => s.status === 'waiting')).toBe(true);
      expect((await post(`${server.url}/api/tasks/${id}/resume`, {})).status).toBe(200);
      const resumed = await stream.next(
        (e) => e.type === 'speech' && e.task === id && e.text === 'Continuing bring object.',
        'the resume to be said',
      );
      expect((await until(server.url, id, ['done', 'failed', 'blocked'])).state).toBe('done');
      await reached(id, 'done');
      // Over the whole run: no action went out between the pause and the resume, and the rest after it.
      const sent = events.filter((e) => e.type === 'action_sent' && e.task === id);
      expect(sent.filter((e) => e.seq > paused.seq && e.seq < resumed.seq)).toEqual([]);
      expect(sent.filter((e) => e.seq > resumed.seq).length).toBe(
        held.steps.filter((s) => s.status === 'waiting').length,
      );
    }, 60_000);

    it('cancels: robots stop cleanly and the KB reflects only what was finished', async () => {
      // The band's store never ends by itself (the robot hangs in it): the cancel is what ends it.
      const planned = (await (
        await post(`${server.url}/api/plan`, {
          task: 'bring_object',
          args: { object: 'brown leather band' },
          oracle: 'fleet',
        })
      ).json()) as { steps: { robot: string; skill: string }[] };
      fleet.injectFault(planned.steps.find((s) => s.skill === 'store')!.robot, { kind: 'hang', skill: 'store' });
      const { id } = (await (
        await post(`${server.url}/api/tasks`, { task: 'bring_object', args: { object: 'brown leather band' } })
      ).json()) as { id: string };
      const storing = await stream.next(
        (e) => e.type === 'action_sent' && e.task === id && e['skill'] === 'store',
        `run ${id} to send the store`,
      );
      expect((await post(`${server.url}/api/tasks/${id}/cancel`, {})).status).toBe(200);
      // Cancelled once the hanging robot reported its action ended; nothing is left in flight.
      const ended = await until(server.url, id, ['cancelled'], (r) => !r.steps.some((s) => s.status === 'sent'));
      expect(ended.steps.find((s) => s.key === storing['step'])!.status).toBe('cancelled');
      // Steps form a chain: those before the store finished, the store was cancelled, none after it was sent.
      const at = ended.steps.findIndex((s) => s.key === storing['step']);
      expect(ended.steps.map((s) => s.status)).toEqual(
        ended.steps.map((_, i) => (i < at ? 'finished' : i === at ? 'cancelled' : 'waiting')),
      );
      // The band was picked up and never put down: the robot that grabbed it holds it, still at the
      // storage (its drive to the workplace never started).
      const grab = ended.steps.find((s) => s.skill === 'grab')!;
      const band = (await (
        await fetch(`${server.url}/api/kb/instances/${encodeURIComponent('brown leather band')}`)
      ).json()) as { location: string; properties: { location: string } };
      expect(band.properties.location).toBe(grab.robot);
      expect(band.location).toBe('Storage');
      // Nothing of the cancelled store reached the KB, not even for a moment (the robot that stores
      // may be the one that grabbed, which would leave the band's location as it is): no KB change of
      // this run came after the store was sent.
      await reached(id, 'cancelled');
      expect(whys(id, 'cancelled')).toEqual([{ key: 'cancelled_on_request', params: {} }]);
      expect(
        events.find(
          (e) => e.type === 'node_state' && e.task === id && e['node'] === storing['step'] && e.state === 'failed',
        )?.['why'],
      ).toEqual({ key: 'step_cancelled', params: {} });
      const changes = events.filter((e) => e.type === 'kb_change' && e.task === id);
      expect(changes.length).toBeGreaterThan(0);
      expect(changes.filter((e) => e.seq > storing.seq)).toEqual([]);
    }, 60_000);

    it('a robot that drops mid-action is planned around', async () => {
      const planned = (await (
        await post(`${server.url}/api/plan`, {
          task: 'bring_object',
          args: { object: 'Crystalclear 40mm' },
          oracle: 'fleet',
        })
      ).json()) as { steps: { robot: string; skill: string }[] };
      const victim = planned.steps.find((s) => s.skill === 'grab')!.robot;
      fleet.injectFault(victim, { kind: 'disconnect', skill: 'grab', reconnectAfterMs: 3000 });
      const { id } = (await (
        await post(`${server.url}/api/tasks`, { task: 'bring_object', args: { object: 'Crystalclear 40mm' } })
      ).json()) as { id: string };
      const run = await until(server.url, id, ['done', 'failed', 'blocked']);
      expect(run.state).toBe('done');
      await reached(id, 'done');
      expect(said(id)).toContain(`${victim} is not responding; looking for another way.`);
      expect(messages(id)).toContainEqual({ key: 'robot_not_responding', params: { robot: victim } });
      expect(run.steps.filter((s) => s.skill === 'grab').every((s) => s.robot !== victim)).toBe(true);
      const glass = (await (
        await fetch(`${server.url}/api/kb/instances/${encodeURIComponent('Crystalclear 40mm')}`)
      ).json()) as { location: string };
      expect(glass.location).toBe('Workplace');
    }, 60_000);

    it('a robot service the scenario does not know joins the fleet with its factsheet', async () => {
      // A robot service of another vendor: it knows the parts and places, not the scenario's robots.
      const file = (f: string) => readFileSync(join(MODELS, f), 'utf8');
      const courierKb = kbOf({
        concepts: `${file('concepts.yaml')}\nCourier: { parents: [Robot, MoveSkill, GrabSkill, StoreSkill] }\n`,
        locations: file('locations.yaml'),
        instances: file('instances.yaml'),
        robots:
          "Courier: { concepts: [Courier], location: Storage, locations: ['*'], properties: { manufacturer: Acme, payload_kg: 5, gripper: textile, durations: { grab: 1, store: 1, move_per_m: 0.1 } } }",
      });
      // Its broker login (the embedded broker lets in no one without one), then a planner's approval.
      const password = addMqttClient(credentialsFile, 'Courier', 'robot');
      if (!password.ok) throw new Error(JSON.stringify(password.issues));
      const extra = await startSimFleet({
        kb: courierKb,
        brokerUrl: server.brokerUrl,
        credentials: { ...server.mqttCredentials!, robots: { Courier: password.value } },
        speed: 400,
      });
      try {
        await untilTrue('Courier to be a candidate', async () =>
          ((await (await fetch(`${server.url}/api/robots/candidates`)).json()) as { serial: string }[]).some(
            (c) => c.serial === 'Courier',
          ),
        );
        // Announced but not part of the fleet: not listed, not planned onto, until approved.
        expect(
          ((await (await fetch(`${server.url}/api/robots`)).json()) as { id: string }[]).some(
            (r) => r.id === 'Courier',
          ),
        ).toBe(false);
        expect(events.some((e) => e.type === 'robot_joined')).toBe(false);
        const approved = await post(`${server.url}/api/robots/Courier/approve`, {});
        expect(approved.status).toBe(200);
        type Listed = { id: string; online: boolean; skills: Record<string, string[]> };
        const courier = await untilTrue('the approved Courier to be listed online', async () =>
          ((await (await fetch(`${server.url}/api/robots`)).json()) as Listed[]).find(
            (r) => r.id === 'Courier' && r.online,
          ),
        );
        expect(Object.keys(courier.skills).sort()).toEqual(['grab', 'move', 'store']);
        await stream.next(
          (e) => e.type === 'robot_joined' && e['robot'] === 'Courier',
          'Courier to join on /api/events',
        );
        // The fast newcomer is the cheapest way to bring a housing (too heavy for the drone).
        const { id } = (await (
          await post(`${server.url}/api/tasks`, { task: 'bring_object', args: { object: 'EdelSilver C' } })
        ).json()) as { id: string };
        const run = await until(server.url, id, ['done', 'failed', 'blocked']);
        expect(run.state).toBe('done');
        expect(run.steps.some((s) => s.robot === 'Courier')).toBe(true);
      } finally {
        await extra.stop();
        // Offline again, so the tests after this one plan with the scenario's fleet only.
        await untilTrue(
          'Courier to be listed offline after its service stopped',
          async () =>
            !((await (await fetch(`${server.url}/api/robots`)).json()) as { id: string; online: boolean }[]).some(
              (r) => r.id === 'Courier' && r.online,
            ),
        );
      }
    }, 60_000);

    it('refuses what cannot be done before any robot moves', async () => {
      const { id } = (await (
        await post(`${server.url}/api/tasks`, { task: 'ship_object', args: { x: 'EdelGold B-' } })
      ).json()) as { id: string };
      const run = await until(server.url, id, ['failed']);
      expect(run.reason).toContain('cannot be used as the finished watch');
      expect(run.steps).toEqual([]);
      // The planner's issue code travels with its message, so the run view titles it as the Try panel does.
      await reached(id, 'failed');
      const refused = { key: 'plan_refused', params: { code: 'invalid_arguments', message: run.reason } };
      expect(whys(id, 'failed')).toEqual([refused]);
      expect(messages(id)).toEqual([{ key: 'cannot_do', params: { problem: refused } }]);
    });
  });
}

suite('on the embedded broker', async () => ({ mqtt: { port: 0 }, stop: async () => {} }));
suite('on Mosquitto', async () => {
  const m = await startMosquitto();
  return { mqtt: { url: m.url }, stop: () => m.stop() };
});
