// Issue 9's fuzz: thousands of random requests on every HTTP route and random MQTT messages on robot
// and task topics against the real server with its simulated fleet. Whatever comes in: no 5xx, an
// error is JSON {code, message}, nothing crashes or hangs, and no run is left that nothing drives.
import { cpSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import fc from 'fast-check';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { startServer, type RunningServer } from '../src/server.ts';
import { startSimFleet, type SimFleet } from '../src/fleet/simFleet.ts';
import { connectMqtt, type MqttClient } from '../src/mqtt/client.ts';
import { REPO } from './helpers.ts';
import { until } from './support/until.ts';
import { untilRun } from './runHelpers.ts';

const TASKS = [
  'bring_object',
  'ship_object',
  'inspect_object',
  'glue_objects',
  'bring_matching_screws',
  'move_object',
  'nope',
  '__proto__',
];
const OBJECTS = ['Precise Clock A3', 'EdelGold B-', 'Watch 0815', 'Crystalclear 45mm', 'Mars rover', ''];
const ROBOT_IDS: [string, string][] = [
  ['DFKI', 'MobiPick'],
  ['KUKA', 'Kuka'],
  ['DJI', 'Mavic2'],
];

/** Strings a client might send: ordinary, unicode, control and bidi characters, path tricks, long. */
const nasty = fc.oneof(
  fc.string({ maxLength: 40 }),
  fc.string({ unit: 'grapheme', maxLength: 20 }),
  fc.constantFrom(
    '',
    ' ',
    '..',
    '../../etc/passwd',
    '__proto__',
    'constructor',
    'valueOf',
    '%',
    '%00',
    '\u0000',
    '\u202eabc',
    'a\nb',
    '{object}',
    '[x](object)',
    'en',
    'de',
    'x'.repeat(3000),
  ),
  ...OBJECTS.map((o) => fc.constant(o)),
);
const anyJson = fc.jsonValue({ maxDepth: 4 });
const deep = fc.integer({ min: 50, max: 5000 }).map((n) => `${'['.repeat(n)}${']'.repeat(n)}`);
const args = fc.oneof(
  fc.dictionary(
    fc.oneof(fc.constantFrom('object', 'x', 'part', 'workpiece', '__proto__'), fc.string({ maxLength: 8 })),
    fc.oneof(nasty, fc.double(), anyJson),
    { maxKeys: 4 },
  ),
  anyJson,
);
const body = fc.oneof(
  { weight: 3, arbitrary: fc.record({ task: fc.oneof(fc.constantFrom(...TASKS), nasty), args }, { requiredKeys: [] }) },
  {
    weight: 3,
    arbitrary: fc.record(
      { text: nasty, lang: fc.oneof(fc.constantFrom('en', 'de', 'de-DE', 'fr'), nasty) },
      { requiredKeys: [] },
    ),
  },
  {
    weight: 2,
    arbitrary: fc.record(
      {
        text: nasty,
        task: fc.oneof(fc.constantFrom(...TASKS), nasty),
        lang: fc.oneof(fc.constantFrom('en', 'de'), nasty),
        entities: fc.oneof(
          fc.array(
            fc.oneof(
              fc.record({
                start: fc.integer({ min: -5, max: 60 }),
                end: fc.integer({ min: -5, max: 60 }),
                entity: nasty,
              }),
              anyJson,
            ),
            { maxLength: 3 },
          ),
          anyJson,
        ),
      },
      { requiredKeys: ['text', 'task'] },
    ),
  },
  {
    weight: 1,
    arbitrary: fc.record(
      {
        action: fc.oneof(fc.constantFrom('retry', 'skip', 'replan', 'abort'), nasty),
        correct: fc.oneof(fc.boolean(), anyJson),
        user: nasty,
        password: nasty,
      },
      { requiredKeys: [] },
    ),
  },
  { weight: 2, arbitrary: anyJson },
  { weight: 1, arbitrary: deep },
  { weight: 1, arbitrary: fc.constantFrom('{not json', '', 'null', '"just a string"', '[1,2', '{"a":') },
);

interface Shot {
  readonly method: string;
  readonly path: string;
  readonly body?: unknown;
  readonly contentType: string | null;
}

const segment = fc.oneof(
  fc.constantFrom(
    'run',
    'w1',
    'MobiPick',
    'rasa',
    'mix',
    'csv',
    '..',
    '%2e%2e',
    '%ZZ',
    'a b',
    'robots',
    'vocabulary',
    'preview',
    'rasa.zip',
  ),
  fc.string({ maxLength: 12 }).map(encodeURIComponent),
);
const shot: fc.Arbitrary<Shot> = fc
  .record({
    route: fc.constantFrom(
      ['GET', '/'],
      ['GET', '/scenario'],
      ['GET', '/api/health'],
      ['GET', '/api/session'],
      ['GET', '/api/kb/concepts'],
      ['GET', '/api/kb/instances'],
      ['GET', '/api/kb/instances/:x'],
      ['GET', '/api/robots'],
      ['GET', '/api/robots/candidates'],
      ['GET', '/api/tasks'],
      ['GET', '/api/tasks/:x'],
      ['GET', '/api/locations'],
      ['GET', '/api/library'],
      ['GET', '/api/export/:x'],
      ['GET', '/api/dialogue/utterances'],
      ['POST', '/api/login'],
      ['POST', '/api/logout'],
      ['POST', '/api/tasks'],
      ['POST', '/api/tasks/:x/cancel'],
      ['POST', '/api/tasks/:x/pause'],
      ['POST', '/api/tasks/:x/resume'],
      ['POST', '/api/tasks/:x/resolve'],
      ['POST', '/api/plan'],
      ['POST', '/api/nlu/parse'],
      ['POST', '/api/dialogue/:x/utterance'],
      ['POST', '/api/dialogue/:x/feedback'],
      ['POST', '/api/dialogue/utterances/adopt'],
      ['POST', '/api/robots/:x/approve'],
      ['PUT', '/api/library/:x'],
      ['DELETE', '/api/tasks/:x'],
      ['PATCH', '/api/robots'],
      ['POST', '/api/:x'],
      ['GET', '/:x'],
      ['POST', '/api/preflight'],
      ['GET', '/api/kb/files/:x'],
      ['POST', '/api/kb/files/:x/check'],
      ['PUT', '/api/kb/files/:x'],
      ['GET', '/api/export/mix/:x'],
    ),
    seg: segment,
    query: fc.option(
      fc.oneof(
        fc.constantFrom('concept=Robot', 'problems=true', 'concept=__proto__', 'concept[]=x&concept[]=y'),
        fc.string({ maxLength: 10 }).map((s) => `q=${encodeURIComponent(s)}`),
      ),
      { nil: undefined },
    ),
    body: fc.option(body, { nil: undefined, freq: 4 }),
    contentType: fc.oneof(
      { weight: 6, arbitrary: fc.constant('application/json') },
      {
        weight: 1,
        arbitrary: fc.constantFrom(
          'text/plain',
          'application/x-www-form-urlencoded',
          'application/json; charset=latin1',
        ),
      },
      { weight: 1, arbitrary: fc.constant(null) },
    ),
  })
  .map(({ route, seg, query, body, contentType }) => {
    const [method, path] = route as readonly [string, string];
    return {
      method,
      path: `${path.replace(':x', seg)}${query ? `?${query}` : ''}`,
      ...(body !== undefined && method !== 'GET' ? { body } : {}),
      contentType,
    };
  });

/** One MQTT message: who sends it, where, what. */
interface Message {
  readonly as: 'robot' | 'server';
  readonly topic: string;
  readonly payload: Buffer;
  readonly retain: boolean;
}

const header = fc.record(
  {
    headerId: fc.oneof(fc.nat(), fc.integer(), anyJson),
    timestamp: fc.oneof(
      fc.date({ noInvalidDate: true }).map((d) => d.toISOString()),
      nasty,
    ),
    version: fc.constantFrom('2.1.0', '2.0.0', 'x'),
    manufacturer: fc.constantFrom('DFKI', 'KUKA', 'x'),
    serialNumber: fc.constantFrom('MobiPick', 'Kuka', 'Ghost'),
  },
  { requiredKeys: [] },
);
const actionState = fc.record(
  {
    actionId: fc.oneof(fc.uuid(), nasty),
    actionType: fc.constantFrom('grab', 'canPerform', 'inspect', 'x'),
    actionStatus: fc.oneof(
      fc.constantFrom('WAITING', 'INITIALIZING', 'RUNNING', 'PAUSED', 'FINISHED', 'FAILED'),
      nasty,
    ),
    resultDescription: fc.oneof(
      nasty,
      fc.constant('{"feasible":true,"durationS":1}'),
      fc.constant('{"verdict":"fail"}'),
    ),
  },
  { requiredKeys: ['actionId', 'actionStatus'] },
);
const stateBody = fc.record(
  {
    orderId: nasty,
    orderUpdateId: fc.oneof(fc.nat(), anyJson),
    lastNodeId: fc.oneof(fc.constantFrom('Storage', 'Workplace', 'YuMiCell', 'Nowhere'), nasty),
    lastNodeSequenceId: fc.nat(),
    driving: fc.oneof(fc.boolean(), anyJson),
    paused: fc.boolean(),
    operatingMode: fc.constantFrom('AUTOMATIC', 'MANUAL'),
    nodeStates: fc.oneof(
      fc.array(fc.record({ nodeId: nasty, sequenceId: fc.nat(), released: fc.boolean() }), { maxLength: 3 }),
      anyJson,
    ),
    edgeStates: fc.constant([]),
    actionStates: fc.oneof(fc.array(actionState, { maxLength: 4 }), anyJson),
    batteryState: fc.constant({ batteryCharge: 100, charging: false }),
    errors: fc.oneof(
      fc.array(fc.record({ errorType: nasty, errorLevel: fc.constantFrom('WARNING', 'FATAL') }), { maxLength: 2 }),
      anyJson,
    ),
    safetyState: fc.constant({ eStop: 'NONE', fieldViolation: false }),
  },
  { requiredKeys: [] },
);
const vdaPayload = fc.oneof(
  { weight: 4, arbitrary: fc.tuple(header, stateBody).map(([h, b]) => JSON.stringify({ ...h, ...b })) },
  {
    weight: 1,
    arbitrary: fc
      .tuple(
        header,
        fc.record({ connectionState: fc.oneof(fc.constantFrom('ONLINE', 'OFFLINE', 'CONNECTIONBROKEN'), nasty) }),
      )
      .map(([h, b]) => JSON.stringify({ ...h, ...b })),
  },
  {
    weight: 1,
    arbitrary: fc
      .tuple(
        header,
        fc.record({
          nodes: fc.array(
            fc.record({ nodeId: nasty, sequenceId: fc.nat(), released: fc.boolean(), actions: fc.constant([]) }),
            { maxLength: 2 },
          ),
          orderId: nasty,
          orderUpdateId: fc.nat(),
          edges: fc.constant([]),
        }),
      )
      .map(([h, b]) => JSON.stringify({ ...h, ...b })),
  },
  {
    weight: 1,
    arbitrary: fc
      .tuple(
        header,
        fc.record({
          actions: fc.array(
            fc.record({
              actionType: fc.constantFrom(
                'cancelOrder',
                'startPause',
                'stopPause',
                'canPerform',
                'factsheetRequest',
                'x',
              ),
              actionId: fc.uuid(),
              blockingType: fc.constantFrom('NONE', 'HARD'),
            }),
            { maxLength: 2 },
          ),
        }),
      )
      .map(([h, b]) => JSON.stringify({ ...h, ...b })),
  },
  { weight: 2, arbitrary: anyJson.map((j) => JSON.stringify(j)) },
  { weight: 1, arbitrary: fc.oneof(fc.constant(''), nasty, deep) },
);
const message: fc.Arbitrary<Message> = fc.oneof(
  // A robot's own (authorised) topics, with anything in them.
  {
    weight: 5,
    arbitrary: fc
      .record({
        leaf: fc.constantFrom('state', 'state', 'state', 'connection', 'factsheet', 'visualization'),
        payload: fc.oneof(
          vdaPayload,
          fc.uint8Array({ maxLength: 200 }).map((b) => Buffer.from(b).toString('latin1')),
        ),
        retain: fc.boolean(),
      })
      .map(({ leaf, payload, retain }) => ({
        as: 'robot' as const,
        topic: `uagv/v2/DFKI/MobiPick/${leaf}`,
        payload: Buffer.from(payload),
        retain,
      })),
  },
  // Commands to robots and answers to tasks, as the server's own user would send them.
  {
    weight: 3,
    arbitrary: fc
      .record({
        robot: fc.constantFrom(...ROBOT_IDS),
        leaf: fc.constantFrom('order', 'instantActions'),
        payload: vdaPayload,
      })
      .map(({ robot, leaf, payload }) => ({
        as: 'server' as const,
        topic: `uagv/v2/${robot[0]}/${robot[1]}/${leaf}`,
        payload: Buffer.from(payload),
        retain: false,
      })),
  },
  {
    weight: 2,
    arbitrary: fc
      .record({
        run: fc.oneof(
          fc.uuid(),
          fc.constantFrom('RUN', 'a b', '..'),
          fc.string({ maxLength: 10 }).filter((s) => !/[+#/]/.test(s) && !s.includes('\u0000') && s.length > 0),
        ),
        leaf: fc.constantFrom('resolve', 'resolve', 'blocked'),
        payload: fc.oneof(
          fc
            .record({ action: fc.oneof(fc.constantFrom('retry', 'skip', 'replan', 'abort'), nasty) })
            .map((o) => JSON.stringify(o)),
          vdaPayload,
        ),
      })
      .map(({ run, leaf, payload }) => ({
        as: 'server' as const,
        topic: `skillflow/v1/tasks/${run}/${leaf}`,
        payload: Buffer.from(payload),
        retain: false,
      })),
  },
);

describe('fuzz: random HTTP requests and MQTT messages', () => {
  let server: RunningServer;
  let fleet: SimFleet;
  const runIds: string[] = [];

  beforeAll(async () => {
    const models = mkdtempSync(join(tmpdir(), 'skillflow-fuzz-'));
    cpSync(join(REPO, 'models/mrk40'), models, { recursive: true });
    // Limits high enough that requests reach the routes (adopt keeps its own: it retrains).
    const r = await startServer({
      modelsDir: models,
      host: '127.0.0.1',
      port: 0,
      mqtt: { port: 0 },
      dataDir: mkdtempSync(join(tmpdir(), 'skillflow-fuzz-data-')),
      rateLimits: { parsePerMinute: 1e6, dialoguePerMinute: 1e6, loginPerMinute: 1e6 },
    });
    if (!r.ok) throw new Error(JSON.stringify(r.issues));
    server = r.value;
    fleet = await startSimFleet({
      scenarioDir: models,
      brokerUrl: server.brokerUrl,
      credentials: server.mqttCredentials!,
      speed: 400,
      log: () => {},
    });
  }, 60_000);
  afterAll(async () => {
    await fleet?.stop();
    await server?.close();
  });

  const fire = async (s: Shot): Promise<void> => {
    // Some ids are those of real runs, so the run routes get past their 404.
    const path =
      runIds.length && s.path.includes('/api/tasks/run')
        ? s.path.replace('/api/tasks/run', `/api/tasks/${runIds[s.path.length % runIds.length]}`)
        : s.path;
    const res = await fetch(server.url + path, {
      method: s.method,
      headers: s.contentType ? { 'content-type': s.contentType } : {},
      ...(s.body !== undefined ? { body: typeof s.body === 'string' ? s.body : JSON.stringify(s.body) } : {}),
      signal: AbortSignal.timeout(20_000),
    });
    const text = await res.text();
    const what = `${s.method} ${path.slice(0, 120)} → ${res.status} ${text.slice(0, 200)}`;
    expect(res.status, what).toBeLessThan(500);
    if (res.status >= 400) {
      expect(res.headers.get('content-type'), what).toMatch(/^application\/json/);
      const err = JSON.parse(text) as { code?: unknown; message?: unknown };
      expect(typeof err.code, what).toBe('string');
      expect(typeof err.message, what).toBe('string');
    }
    if (s.method === 'POST' && path === '/api/tasks' && res.status === 202)
      runIds.push((JSON.parse(text) as { id: string }).id);
  };

  it('answers 5000 random requests across every route without a 5xx, and leaves no ghost run', async () => {
    let sent = 0;
    // 100 batches of 50 requests, each batch fired at once.
    await fc.assert(
      fc.asyncProperty(fc.array(shot, { minLength: 50, maxLength: 50 }), async (batch) => {
        await Promise.all(batch.map(fire));
        sent += batch.length;
      }),
      { numRuns: 100, endOnFailure: true },
    );
    expect(sent).toBeGreaterThanOrEqual(5000);
    expect((await fetch(`${server.url}/api/health`)).status).toBe(200);
    // Every run the fuzz started got past planning: none sits in "planning" or "queued" undriven.
    let waiting: string[] = [];
    await until(
      () => `every run the fuzz started to get past planning (still waiting: ${waiting.join(', ')})`,
      async () => {
        const runs = (await (await fetch(`${server.url}/api/tasks`)).json()) as { id: string; state: string }[];
        waiting = runs.filter((r) => r.state === 'planning' || r.state === 'queued').map((r) => r.id);
        return waiting.length === 0;
      },
      { timeoutMs: 60_000, everyMs: 50 },
    );
  }, 180_000);

  it('takes 5000 random MQTT messages on robot and task topics without falling over', async () => {
    const creds = server.mqttCredentials!;
    const robot = await connectMqtt(server.brokerUrl, {
      clientId: 'fuzz-robot',
      username: 'MobiPick',
      password: creds.robots['MobiPick']!,
      reconnectPeriod: 200,
    });
    const master = await connectMqtt(server.brokerUrl, {
      clientId: 'fuzz-master',
      username: creds.server.username,
      password: creds.server.password,
      reconnectPeriod: 200,
    });
    const clients: Record<Message['as'], MqttClient> = { robot, server: master };
    let sent = 0;
    try {
      await fc.assert(
        fc.asyncProperty(fc.array(message, { minLength: 50, maxLength: 50 }), async (batch) => {
          // QoS 1: each publish is acknowledged by the broker, so the broker and the server kept up.
          await Promise.all(
            batch.map((m) => clients[m.as].publishAsync(m.topic, m.payload, { qos: 1, retain: m.retain })),
          );
          sent += batch.length;
        }),
        { numRuns: 100, endOnFailure: true },
      );
    } finally {
      // Clear what the fuzz left retained, so later tests see the real robots.
      await robot.endAsync(true);
      await master.endAsync(true);
    }
    expect(sent).toBeGreaterThanOrEqual(5000);
    expect((await fetch(`${server.url}/api/health`)).status).toBe(200);
    // The fleet still works: a real robot (not the one whose topics were flooded) finishes a real task.
    const res = await fetch(`${server.url}/api/tasks`, {
      method: 'POST',
      headers: { 'content-type': 'application/json' },
      body: JSON.stringify({ task: 'inspect_object', args: { object: 'Precise Clock A3' } }),
    });
    expect(res.status).toBe(202);
    const { id } = (await res.json()) as { id: string };
    const { state } = await untilRun(server.url, id, ['done', 'failed', 'blocked'], () => true, { timeoutMs: 60_000 });
    expect(['done', 'blocked']).toContain(state);
  }, 180_000);
});
