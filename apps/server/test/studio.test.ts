// The editor's Try, Knowledge base and Export routes (issue 16) through the real server, on a copy
// of models/mrk40 in a temp folder: real files, watcher, WebSocket, execution store and (for the KB
// swap) the simulated fleet over MQTT. Each test sets up what it needs or puts back what it
// changed, so they pass in any order.
import { cpSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import JSZip from 'jszip';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import WebSocket from 'ws';
import { validateRasaConfig, validateRasaDomain, validateRasaNlu, validateTrsx } from '@skillflow/nlu-export';
import { startServer, type RunningServer } from '../src/server.ts';
import { startSimFleet } from '../src/fleet/simFleet.ts';
import { REPO } from './helpers.ts';
import { untilReady } from './runHelpers.ts';

interface ServerEvent {
  type: string;
  kind?: string;
  version?: string;
  by?: string;
  task?: string;
  state?: string;
  issues?: { code: string; message: string; line?: number }[];
}
interface Step {
  key: string;
  node: string;
  nodeId: string;
  taskId: string;
  robot: string;
  skill: string;
  location: string;
  startS: number;
  endS: number;
}
interface Travel {
  robot: string;
  from: string;
  to: string;
  distanceM: number;
  startS: number;
  endS: number;
  beforeStep: string;
}
interface PlanView {
  steps: Step[];
  travel: Travel[];
  refusals: { key: string; nodeId: string; taskId: string; robot: string; location: string; reason: string }[];
  runnersUp: { rank: number; cost: number; extraCost: number; why: string; bindings: Record<string, string> }[];
  basis: { oracle: string; robots: string[] };
  names: Record<string, string>;
  bindings: Record<string, string>;
  draft: boolean;
}
interface PlanError {
  code: string;
  message: string;
  issue: Record<string, unknown> & { code: string };
  issues?: { code: string; message: string }[];
}
interface KbSnapshot {
  kind: string;
  file: string;
  version: string;
  data: Record<string, Record<string, unknown>>;
}

describe('Try, KB files and export (issue 16), through the real server', () => {
  let server: RunningServer;
  let models: string;
  let dataDir: string;
  let ws: WebSocket;
  const seen: ServerEvent[] = [];
  const waiting: { match: (e: ServerEvent) => boolean; done: (e: ServerEvent) => void }[] = [];
  /** The first event after `from` (an index into `seen`) that matches. */
  const nextEvent = (match: (e: ServerEvent) => boolean, from = 0): Promise<ServerEvent> => {
    const had = seen.slice(from).find(match);
    return had ? Promise.resolve(had) : new Promise((done) => waiting.push({ match, done }));
  };

  const start = async () => {
    const r = await startServer({ modelsDir: models, host: '127.0.0.1', port: 0, mqtt: { port: 0 }, dataDir });
    if (!r.ok) throw new Error(JSON.stringify(r.issues));
    server = r.value;
    ws = new WebSocket(`${server.url.replace('http', 'ws')}/api/events`);
    ws.on('message', (d) => {
      const e = JSON.parse(String(d)) as ServerEvent;
      seen.push(e);
      for (const w of waiting.filter((x) => x.match(e))) {
        waiting.splice(waiting.indexOf(w), 1);
        w.done(e);
      }
    });
    await new Promise((r) => ws.once('open', r));
  };

  beforeAll(async () => {
    const root = mkdtempSync(join(tmpdir(), 'skillflow-studio-'));
    models = join(root, 'mrk40');
    dataDir = join(root, 'data');
    cpSync(join(REPO, 'models/mrk40'), models, { recursive: true });
    // What a planner wrote by hand in a KB file: a comment above a robot and one after a value.
    const robots = join(models, 'robots.yaml');
    writeFileSync(
      robots,
      readFileSync(robots, 'utf8')
        .replace('\nKuka:\n', '\n# Hand-written: Kuka is serviced on Fridays.\nKuka:\n')
        .replace('durations: { inspect: 25 }', 'durations: { inspect: 25 }   # measured in May'),
    );
    await start();
  }, 60_000);

  afterAll(async () => {
    ws?.close();
    await server?.close();
  });

  const call = async <T>(
    method: string,
    path: string,
    body?: unknown,
    headers: Record<string, string> = {},
  ): Promise<{ status: number; body: T; headers: Headers }> => {
    const res = await fetch(server.url + path, {
      method,
      headers: { 'content-type': 'application/json', ...headers },
      ...(body !== undefined ? { body: JSON.stringify(body) } : {}),
    });
    return { status: res.status, body: (await res.json()) as T, headers: res.headers };
  };
  const plan = (body: unknown) => call<PlanView & PlanError>('POST', '/api/plan', body);
  const kbFile = async (kind: string) => (await call<KbSnapshot>('GET', `/api/kb/files/${kind}`)).body;
  const putKb = (kind: string, version: string, data: unknown) =>
    call<
      {
        version: string;
        issues: unknown[];
        impact: { tasks: { task: string; issues: { code: string; severity: string; message: string }[] }[] };
        execution: { kept: number; dropped: unknown[] };
      } & PlanError
    >('PUT', `/api/kb/files/${kind}`, { data }, { 'if-match': `"${version}"` });

  describe('Try: POST /api/plan', () => {
    it('plans inspect_object(EdelGold B-): Kuka on the inspect node, the Mavic refused in words, travel as its own entries', async () => {
      const r = await plan({ task: 'inspect_object', args: { object: 'EdelGold B-' } });
      expect(r.status).toBe(200);
      const p = r.body;
      const inspect = p.steps.find((s) => s.skill === 'inspect')!;
      expect(inspect).toMatchObject({
        node: 'inspect',
        nodeId: 'inspect',
        taskId: 'inspect_object',
        robot: 'Kuka',
        location: 'KukaCell',
      });
      // Steps of a called task name the call they sit in and the task they belong to.
      expect(p.steps.find((s) => s.node === 'to_station:one_grab')).toMatchObject({
        nodeId: 'one_grab',
        taskId: 'move_object',
        robot: 'MobiPick',
      });
      // The drone has grab at the storage by its skills, but the housing is too heavy for it.
      const mavic = p.refusals.filter((f) => f.robot === 'Mavic2');
      expect(mavic.map((f) => f.key)).toContain('to_station:one_grab');
      expect(mavic.find((f) => f.key === 'to_station:one_grab')).toMatchObject({
        nodeId: 'one_grab',
        taskId: 'move_object',
        location: 'Storage',
        reason: 'EdelGold B- weighs 0.35 kg, more than the 0.15 kg DJI Mavic 2 can carry',
        refusal: { code: 'too_heavy', object: 'EdelGold B-', weightKg: 0.35, payloadKg: 0.15 },
      });
      expect(p.refusals.find((f) => f.robot === 'Baxter')).toMatchObject({
        reason: 'EdelGold B- may only be touched with a textile gripper; Baxter with Mobility Base has a metal one',
        refusal: { code: 'wrong_gripper', object: 'EdelGold B-', needed: 'textile', has: 'metal' },
      });
      // Travel: MobiPick drives 12.4 m from the storage to the Kuka cell, at the start of its move step.
      const drive = p.travel.find((t) => t.to === 'KukaCell')!;
      expect(drive).toMatchObject({ robot: 'MobiPick', from: 'Storage', distanceM: 12.369 });
      const step = p.steps.find((s) => s.key === drive.beforeStep)!;
      expect(step.robot).toBe('MobiPick');
      expect(drive.startS).toBe(step.startS);
      expect(drive.endS).toBeCloseTo(drive.startS + 12.369, 2);
      expect(drive.endS).toBeLessThan(step.endS);
      expect(p.travel.every((t) => t.distanceM > 0 && t.endS > t.startS)).toBe(true);
      // What it rests on, and runners-up that say why they lost, in display names.
      expect(p.basis).toEqual({
        oracle: 'model',
        robots: ['Baxter', 'Kuka', 'Mavic2', 'MiR_Toolbox', 'MobiPick', 'Sawyer', 'YuMi'],
        queuedS: {},
      });
      expect(p.runnersUp.length).toBeGreaterThan(0);
      for (const u of p.runnersUp) {
        expect(u.extraCost).toBeGreaterThanOrEqual(0);
        expect(u.why).toMatch(/^costs \d+\.\d more/);
        expect(u.why).not.toMatch(/MiR_Toolbox|Mavic2/);
      }
      expect(p.runnersUp.some((u) => u.why.includes('MiR with toolbox'))).toBe(true);
      expect(p.names).toMatchObject({ Mavic2: 'DJI Mavic 2', KukaCell: 'Kuka cell', 'EdelGold B-': 'EdelGold B-' });
      expect(p.bindings).toEqual({ $location_B: 'KukaCell' });
      expect(p.draft).toBe(false);
    }, 30_000);

    it('plans the graph as drawn without saving it', async () => {
      const file = join(models, 'tasks/inspect_object.yaml');
      const before = readFileSync(file, 'utf8');
      const saved = (
        await call<{ data: { nodes: Record<string, Record<string, unknown>> } }>('GET', '/api/library/inspect_object')
      ).body.data;
      // Drawn: the inspection happens in the YuMi cell, not at an open place (the object is taken there).
      const draft = structuredClone(saved) as typeof saved & { id: string };
      draft.nodes['inspect']!['location'] = 'YuMiCell';
      (draft.nodes['to_station']!['args'] as Record<string, string>)['target'] = 'location("YuMiCell")';
      const tried = await plan({ task: 'inspect_object', args: { object: 'EdelGold B-' }, draft });
      expect(tried.status).toBe(200);
      expect(tried.body.draft).toBe(true);
      expect(tried.body.steps.find((s) => s.skill === 'inspect')).toMatchObject({
        robot: 'YuMi',
        location: 'YuMiCell',
      });
      // Nothing was saved: the library's task still plans with Kuka, the file is as it was.
      expect(
        (await plan({ task: 'inspect_object', args: { object: 'EdelGold B-' } })).body.steps.find(
          (s) => s.skill === 'inspect',
        )!.robot,
      ).toBe('Kuka');
      expect(readFileSync(file, 'utf8')).toBe(before);
      // A drawing that is no task graph, or one with errors, is a 422 naming the problem.
      const broken = await plan({
        task: 'inspect_object',
        args: {},
        draft: { ...draft, nodes: { ...draft.nodes, inspect: { ...draft.nodes['inspect'], skill: 'levitate' } } },
      });
      expect(broken.status).toBe(422);
      expect(broken.body.code).toBe('invalid_task');
      expect(broken.body.issues!.some((i) => /levitate/.test(i.message))).toBe(true);
      expect((await plan({ task: 'inspect_object', args: {}, draft: { ...draft, id: 'other' } })).status).toBe(400);
    }, 30_000);

    it('422: every binding is an object, and no_capable_robots names the segment no robot can do', async () => {
      // A drawn task: drive to a place the task leaves open — a drive only a Kuka may do, and
      // a Kuka cannot drive. Every robot that can drive is refused, at every place it could take.
      const draft = {
        id: 'kuka_drive',
        nodes: {
          start: {
            type: 'entry',
            callable: true,
            parameters: { object: { type: 'object', concepts: ['GraspableEntity'] } },
            next: 'go',
          },
          go: { type: 'robot', skill: 'move', location: '$spot', robots: ['Kuka'], next: 'done' },
          done: { type: 'end' },
        },
      };
      const refused = await plan({ task: 'kuka_drive', args: { object: 'EdelGold B-' }, draft });
      expect(refused.status).toBe(422);
      expect(refused.body.code).toBe('all_infeasible');
      const infeasible = refused.body.issue['infeasible'] as { bindings: Record<string, string>; reasons: string[] }[];
      expect(infeasible.length).toBeGreaterThan(1);
      // Bindings are plain objects (once a Map serialised as `{}`); a robot refused at every place
      // the open variable could take is one entry, its reasons naming each place it was refused at.
      expect(
        infeasible.every((c) => c.bindings !== null && typeof c.bindings === 'object' && !Array.isArray(c.bindings)),
      ).toBe(true);
      const places = new Set(
        infeasible.flatMap((c) => c.reasons.map((r) => /: move at (\w+):/.exec(r)?.[1]).filter((x) => x !== undefined)),
      );
      expect(places.size).toBeGreaterThan(1);
      expect(refused.body.message).toMatch(
        /the task allows only Kuka here, and (MobiPick|MiR with toolbox|Baxter with Mobility Base|DJI Mavic 2) is none/,
      );
      // Inspection in the storage: no robot inspects there.
      const nobody = {
        id: 'inspect_here',
        nodes: {
          start: { ...draft.nodes.start, next: 'grab' },
          grab: { type: 'robot', skill: 'inspect', location: 'Storage', inputs: { object: 'object' }, next: 'done' },
          done: { type: 'end' },
        },
      };
      const unmatched = await plan({ task: 'inspect_here', args: { object: 'EdelGold B-' }, draft: nobody });
      expect(unmatched.status).toBe(422);
      expect(unmatched.body.code).toBe('no_capable_robots');
      expect(unmatched.body.issue['unmatched']).toMatchObject({
        segment: 0,
        requirement: '{(inspect, {Storage})}',
        actions: ['grab'],
      });
      expect((unmatched.body.issue['unmatched'] as { message: string }).message).toMatch(
        /no robot can do \{\(inspect, \{Storage\}\)\} alone/,
      );
    }, 30_000);
  });

  describe('Try: POST /api/preflight', () => {
    it('lists every path with pass/fail, its KB changes, requirement, actions and nodes', async () => {
      const r = await call<{
        paths: {
          index: number;
          ok: boolean;
          choices: string[];
          requirement: string;
          kbChanges: { instance: string; name: string; property: string; from: unknown; to: unknown }[];
          actions: { key: string; nodeId: string; skill: string; location: string }[];
          nodes: string[];
          problem?: { code: string; node: string; message: string };
        }[];
        truncated: boolean;
      }>('POST', '/api/preflight', { task: 'bring_object', args: { object: 'Precise Clock A3' } });
      expect(r.status).toBe(200);
      const { paths, truncated } = r.body;
      expect(truncated).toBe(false);
      expect(paths.length).toBeGreaterThan(1);
      expect(paths.map((p) => p.index)).toEqual(paths.map((_, i) => i));
      for (const p of paths.filter((x) => x.ok)) {
        // Every way brings the clockwork to the worker: the KB change says so, by name.
        expect(p.kbChanges).toContainEqual({
          instance: 'Precise Clock A3',
          name: 'Precise Clock A3',
          property: 'location',
          from: 'Storage',
          to: 'Workplace',
        });
        expect(p.requirement).toMatch(/^\{\{\(/);
        expect(p.actions.length).toBeGreaterThan(0);
        // Robot actions are nodes of the path, in order.
        const order = p.actions.map((a) => p.nodes.indexOf(a.key));
        expect(order.every((i) => i >= 0)).toBe(true);
        expect([...order].sort((a, b) => a - b)).toEqual(order);
      }
      // A path that cannot succeed is listed as failed, with the node and the reason.
      const failing = await call<typeof r.body>('POST', '/api/preflight', {
        task: 'inspect_object',
        args: { object: 'brown leather band' },
      });
      expect(
        failing.body.paths.some(
          (p) => !p.ok && p.problem?.node === 'not_inspectable' && /cannot be inspected/.test(p.problem.message),
        ),
      ).toBe(true);
      // Arguments are checked as for a plan.
      expect(
        (await call('POST', '/api/preflight', { task: 'bring_object', args: { object: 'Mars rover' } })).status,
      ).toBe(422);
    }, 30_000);
  });

  describe('Knowledge base: /api/kb/files/:kind', () => {
    it('a robot added through PUT robots is offered in the next plan; the hand-written comments stay; a stale PUT gets 409', async () => {
      const from = seen.length;
      const snap = await kbFile('robots');
      expect(snap.file).toMatch(/robots\.yaml$/);
      expect((await fetch(`${server.url}/api/kb/files/robots`)).headers.get('etag')).toBe(`"${snap.version}"`);
      const data = {
        ...snap.data,
        Kuka2: {
          concepts: ['Kuka'],
          name: 'Kuka Zwei',
          location: 'KukaCell',
          locations: ['KukaCell'],
          properties: { manufacturer: 'KUKA', durations: { inspect: 5 } },
        },
      };
      const saved = await putKb('robots', snap.version, data);
      expect(saved.status).toBe(200);
      expect(saved.body.issues).toEqual([]);
      expect(saved.body.version).not.toBe(snap.version);
      expect(await nextEvent((e) => e.type === 'kb_file_changed' && e.kind === 'robots', from)).toMatchObject({
        version: saved.body.version,
        by: 'editor',
      });
      const text = readFileSync(join(models, 'robots.yaml'), 'utf8');
      expect(text).toContain('# Hand-written: Kuka is serviced on Fridays.\nKuka:');
      expect(text).toContain('durations: { inspect: 25 }   # measured in May');
      expect(text).toMatch(/\nKuka2:\n/);
      // The next plan has it, and its faster inspection wins.
      const p = (await plan({ task: 'inspect_object', args: { object: 'EdelGold B-' } })).body;
      expect(p.basis.robots).toContain('Kuka2');
      expect(p.steps.find((s) => s.skill === 'inspect')!.robot).toBe('Kuka2');
      expect(p.names['Kuka2']).toBe('Kuka Zwei');
      // Someone saving over the version they opened before this save is refused, with the current one.
      const stale = await putKb('robots', snap.version, snap.data);
      expect(stale.status).toBe(409);
      expect(stale.body).toMatchObject({ code: 'version_mismatch', version: saved.body.version });
      expect((await call('PUT', '/api/kb/files/robots', { data: snap.data })).status).toBe(409);
      // Put back: the fleet as it was.
      expect((await putKb('robots', saved.body.version, snap.data)).status).toBe(200);
      expect((await plan({ task: 'inspect_object', args: { object: 'EdelGold B-' } })).body.basis.robots).not.toContain(
        'Kuka2',
      );
    }, 30_000);

    it('check says which task would lose its capable robot, without saving; errors refuse the save with file and line', async () => {
      const snap = await kbFile('robots');
      const { Kuka: _k, YuMi: _y, ...withoutInspectors } = snap.data;
      const check = await call<{
        ok: boolean;
        issues: unknown[];
        impact: {
          tasks: { task: string; issues: { code: string; severity: string; node?: string; message: string }[] }[];
        };
      }>('POST', '/api/kb/files/robots/check', { data: withoutInspectors });
      expect(check.status).toBe(200);
      expect(check.body.ok).toBe(true);
      const inspect = check.body.impact.tasks.find((t) => t.task === 'inspect_object')!;
      expect(inspect.issues).toContainEqual(
        expect.objectContaining({ code: 'no_capable_robot', severity: 'warning', node: 'inspect' }),
      );
      expect(inspect.issues[0]!.message).toMatch(/no robot can inspect/);
      // Not saved: the file and the fleet are unchanged.
      expect((await kbFile('robots')).version).toBe(snap.version);
      expect(
        (await plan({ task: 'inspect_object', args: { object: 'EdelGold B-' } })).body.steps.find(
          (s) => s.skill === 'inspect',
        )!.robot,
      ).toBe('Kuka');
      // An instance of a concept nobody defined: the check and the save name the file and line.
      const instances = await kbFile('instances');
      const bad = { ...instances.data, Mystery: { concepts: ['Nonexistent'] } };
      const badCheck = await call<{ ok: boolean; issues: { code: string; line?: number; file?: string }[] }>(
        'POST',
        '/api/kb/files/instances/check',
        { data: bad },
      );
      expect(badCheck.body.ok).toBe(false);
      expect(badCheck.body.issues[0]).toMatchObject({
        code: 'unknown_concept',
        file: expect.stringMatching(/instances\.yaml$/),
      });
      expect(badCheck.body.issues[0]!.line).toBeGreaterThan(1);
      const refused = await putKb('instances', instances.version, bad);
      expect(refused.status).toBe(422);
      expect(refused.body.code).toBe('invalid_kb');
      expect((await kbFile('instances')).version).toBe(instances.version);
      // Unknown kinds are a 404.
      expect((await call('GET', '/api/kb/files/passwords')).status).toBe(404);
    }, 30_000);

    it('refuses task words the dialogue could not speak, naming task, node and language; the file stays as it was', async () => {
      const vocab = await kbFile('vocabulary');
      const tasks = vocab.data['tasks'] as Record<string, { say?: Record<string, Record<string, string>> }>;
      const withSay = (text: string) => ({
        ...vocab.data,
        tasks: {
          ...tasks,
          bring_object: { ...tasks['bring_object'], say: { ...tasks['bring_object']!.say, arrived: { de: text } } },
        },
      });
      for (const [text, code] of [
        ['{objekt} ist an Ihrem Arbeitsplatz.', 'unknown_placeholder'],
        ['{object ist an Ihrem Arbeitsplatz.', 'invalid_template'],
      ] as const) {
        const check = await call<{ ok: boolean; issues: { code: string; message: string; line?: number }[] }>(
          'POST',
          '/api/kb/files/vocabulary/check',
          { data: withSay(text) },
        );
        expect(check.body.ok, text).toBe(false);
        expect(check.body.issues).toEqual([
          expect.objectContaining({
            code,
            message: expect.stringMatching(/^task 'bring_object', node 'arrived', de: /),
          }),
        ]);
        const refused = await putKb('vocabulary', vocab.version, withSay(text));
        expect(refused.status, text).toBe(422);
      }
      expect((await kbFile('vocabulary')).version).toBe(vocab.version);
      // What fits is saved.
      const saved = await putKb('vocabulary', vocab.version, withSay('{object} ist bei Ihnen angekommen.'));
      expect(saved.status).toBe(200);
      const back = (await kbFile('vocabulary')).data['tasks'] as typeof tasks;
      expect(back['bring_object']!.say!['arrived']).toEqual({ de: '{object} ist bei Ihnen angekommen.' });
      // Put back for the other tests.
      expect((await putKb('vocabulary', saved.body.version, vocab.data)).status).toBe(200);
    }, 30_000);

    it('carries a node’s and a task’s words along when the editor renames them, and back, keeping the file as written', async () => {
      const path = join(models, 'vocabulary.yaml');
      const original = readFileSync(path, 'utf8');
      const say = async (task: string) =>
        ((await kbFile('vocabulary')).data['tasks'] as Record<string, { say?: Record<string, unknown> }>)[task]?.say;
      const germanAnnounce = (await say('bring_object'))!['announce'];
      expect(germanAnnounce).toEqual({ de: expect.stringContaining('{object}') });
      // The editor renames the node `announce` and saves, naming the rename.
      const renameNode = async (from: string, to: string) => {
        const snap = (
          await call<{ version: string; data: Record<string, unknown> }>('GET', '/api/library/bring_object')
        ).body;
        const data = JSON.parse(JSON.stringify(snap.data).replaceAll(`"${from}"`, `"${to}"`));
        return call<{ version: string; words?: { moved: { from: string; to: string }[]; refused?: string } }>(
          'PUT',
          '/api/library/bring_object',
          { data, renames: [{ from, to }] },
          { 'if-match': `"${snap.version}"` },
        );
      };
      const renamed = await renameNode('announce', 'tell_coming');
      expect(renamed.status).toBe(200);
      expect(renamed.body.words).toEqual({
        moved: [{ from: 'tasks.bring_object.say.announce', to: 'tasks.bring_object.say.tell_coming' }],
      });
      const after = (await say('bring_object'))!;
      expect(after['tell_coming']).toEqual(germanAnnounce);
      expect(after['announce']).toBeUndefined();
      // Back again: the file is what it was, comments and order included.
      expect((await renameNode('tell_coming', 'announce')).status).toBe(200);
      expect(readFileSync(path, 'utf8')).toBe(original);

      // A renamed task takes its words (spoken phrases and node texts) to its new id.
      const renameTask = async (from: string, to: string) => {
        const snap = (await call<{ version: string }>('GET', `/api/library/${from}`)).body;
        return call<{ id: string; words?: { moved: unknown[] } }>(
          'POST',
          `/api/library/${from}/rename`,
          { to },
          { 'if-match': `"${snap.version}"` },
        );
      };
      const moved = await renameTask('bring_object', 'fetch_object');
      expect(moved.status).toBe(200);
      expect(moved.body.words).toEqual({ moved: [{ from: 'tasks.bring_object', to: 'tasks.fetch_object' }] });
      expect((await say('fetch_object'))!['announce']).toEqual(germanAnnounce);
      expect(await say('bring_object')).toBeUndefined();
      expect((await renameTask('fetch_object', 'bring_object')).status).toBe(200);
      expect(readFileSync(path, 'utf8')).toBe(original);
    }, 60_000);

    it('picks up hand edits of a KB file, and reports a broken one while keeping the last good version', async () => {
      const path = join(models, 'locations.yaml');
      const original = readFileSync(path, 'utf8');
      const from = seen.length;
      writeFileSync(
        path,
        `${original}\nPaintShop:\n  name: { en: Paint shop, de: Lackiererei }\n  position: [20, 2]\n`,
      );
      const changed = await nextEvent((e) => e.type === 'kb_file_changed' && e.kind === 'locations', from);
      expect(changed.by).toBe('disk');
      expect((await call<{ id: string }[]>('GET', '/api/locations')).body.map((l) => l.id)).toContain('PaintShop');
      const good = (await kbFile('locations')).version;
      const at = seen.length;
      writeFileSync(path, `${original}\nPaintShop:\n  position: [20]\n`);
      const invalid = await nextEvent((e) => e.type === 'kb_file_invalid' && e.kind === 'locations', at);
      expect(invalid.version).toBe(good);
      expect(invalid.issues![0]!.line).toBeGreaterThan(1);
      expect((await call<{ id: string }[]>('GET', '/api/locations')).body.map((l) => l.id)).toContain('PaintShop');
      const back = seen.length;
      writeFileSync(path, original);
      await nextEvent((e) => e.type === 'kb_file_changed' && e.kind === 'locations', back);
      expect((await call<{ id: string }[]>('GET', '/api/locations')).body.map((l) => l.id)).not.toContain('PaintShop');
    }, 30_000);

    it('names and synonyms per language go through the same route and reach the training text', async () => {
      const snap = await kbFile('instances');
      const band = snap.data['brown leather band']!;
      const data = {
        ...snap.data,
        'brown leather band': {
          ...band,
          synonyms: {
            ...(band['synonyms'] as Record<string, string[]>),
            de: [...((band['synonyms'] as Record<string, string[]>)['de'] ?? []), 'Lederband in Braun'],
          },
        },
      };
      const saved = await putKb('instances', snap.version, data);
      expect(saved.status).toBe(200);
      const preview = (
        await call<{ intents: { task: string; lang: string; samples: string[] }[] }>('GET', '/api/export/preview')
      ).body;
      const rasa = await JSZip.loadAsync(
        Buffer.from(await (await fetch(`${server.url}/api/export/rasa.zip`)).arrayBuffer()),
      );
      const de = await rasa.file('de/data/nlu.yml')!.async('string');
      expect(de).toContain('Lederband in Braun');
      expect(preview.intents.some((i) => i.lang === 'de')).toBe(true);
      expect((await putKb('instances', saved.body.version, snap.data)).status).toBe(200);
    }, 60_000);
  });

  describe('Export', () => {
    it('previews examples per intent and language, no overlaps and no problems for mrk40', async () => {
      const r = await call<{
        intents: { task: string; lang: string; examples: number; samples: string[] }[];
        overlaps: unknown[];
        problems: unknown[];
        files: { rasa: string[]; mix: string[] };
      }>('GET', '/api/export/preview');
      expect(r.status).toBe(200);
      const callable = (await call<{ id: string; callable: boolean }[]>('GET', '/api/library')).body
        .filter((t) => t.callable)
        .map((t) => t.id);
      for (const lang of ['en', 'de'])
        expect(
          r.body.intents
            .filter((i) => i.lang === lang)
            .map((i) => i.task)
            .sort(),
        ).toEqual([...callable].sort());
      for (const i of r.body.intents) {
        expect(i.examples).toBeGreaterThanOrEqual(i.samples.length);
        expect(i.samples.length).toBeGreaterThan(0);
      }
      expect(r.body.overlaps).toEqual([]);
      expect(r.body.problems).toEqual([]);
      expect(r.body.files.mix).toEqual(['mrk40.deu-DEU.trsx', 'mrk40.eng-USA.trsx']);
    }, 60_000);

    it('downloads the Rasa project and the Mix TRSX files, and both validate; German text has German names', async () => {
      const res = await fetch(`${server.url}/api/export/rasa.zip`);
      expect(res.status).toBe(200);
      expect(res.headers.get('content-type')).toBe('application/zip');
      expect(res.headers.get('content-disposition')).toMatch(/^attachment; filename="mrk40-rasa\.zip"/);
      const zip = await JSZip.loadAsync(Buffer.from(await res.arrayBuffer()));
      const names = Object.keys(zip.files)
        .filter((n) => !zip.files[n]!.dir)
        .sort();
      expect(names).toEqual([
        'de/config.yml',
        'de/data/nlu.yml',
        'de/domain.yml',
        'en/config.yml',
        'en/data/nlu.yml',
        'en/domain.yml',
      ]);
      for (const name of names) {
        const text = await zip.file(name)!.async('string');
        const check = name.endsWith('nlu.yml')
          ? validateRasaNlu
          : name.endsWith('domain.yml')
            ? validateRasaDomain
            : validateRasaConfig;
        expect(check(text), name).toEqual([]);
      }
      const de = await zip.file('de/data/nlu.yml')!.async('string');
      expect(de).toContain('braunes Lederarmband');
      // The English id of the band is no German training text, word list entry or declension; it
      // is only the value the task receives (`"value": "brown leather band"`, `synonym: …`).
      expect(de).not.toMatch(/\[brown leathe/);
      expect(de).not.toMatch(/^\s+- brown leathe/m);
      expect(de).toMatch(/\{"entity": "object", "value": "brown leather band"\}/);
      const mix = await fetch(`${server.url}/api/export/mix.zip`);
      expect(mix.headers.get('content-disposition')).toMatch(/^attachment; filename="mrk40-mix\.zip"/);
      const trsx = await JSZip.loadAsync(Buffer.from(await mix.arrayBuffer()));
      for (const name of ['mrk40.deu-DEU.trsx', 'mrk40.eng-USA.trsx']) {
        const text = await trsx.file(name)!.async('string');
        expect(validateTrsx(text), name).toEqual([]);
        const one = await fetch(`${server.url}/api/export/mix/${name}`);
        expect(one.headers.get('content-disposition')).toMatch(
          new RegExp(`^attachment; filename="${name.replace(/\./g, '\\.')}"`),
        );
        expect(await one.text()).toBe(text);
      }
      const deTrsx = await trsx.file('mrk40.deu-DEU.trsx')!.async('string');
      expect(deTrsx).toContain('literal="braunes Lederarmband"');
      expect(deTrsx).not.toContain('literal="brown leather band"');
      expect((await fetch(`${server.url}/api/export/mix/secrets.trsx`)).status).toBe(404);
    }, 60_000);

    it('gives no merge advice for tasks that only share a frame, and warns on a real collision', async () => {
      const copy = async (id: string, de: string[], en: string[]) => {
        expect((await call('POST', '/api/library', { id, copyOf: 'inspect_object' })).status).toBe(201);
        const snap = (
          await call<{ version: string; data: { nodes: Record<string, Record<string, unknown>> } }>(
            'GET',
            `/api/library/${id}`,
          )
        ).body;
        snap.data.nodes['start']!['sentences'] = { de, en };
        const saved = await call('PUT', `/api/library/${id}`, { data: snap.data }, { 'if-match': `"${snap.version}"` });
        expect(saved.status).toBe(200);
        return (saved.body as { version: string }).version;
      };
      const overlaps = async () =>
        (
          await call<{
            overlaps: { a: string; b: string; kind: string; lang: string; example?: string; message: string }[];
          }>('GET', '/api/export/preview')
        ).body.overlaps;
      const versions: Record<string, string> = {};
      // The issue's case, as a new user tried it.
      versions['ship_check'] = await copy(
        'ship_check',
        ['kannst du {object} verschicken'],
        ['can you dispatch the {object}'],
      );
      versions['centre_check'] = await copy(
        'centre_check',
        ['kannst du {object} zentrieren'],
        ['can you centre the {object}'],
      );
      expect(await overlaps()).toEqual([]);
      // A real collision: the same words again.
      versions['centre_again'] = await copy(
        'centre_again',
        ['kannst du {object} zentrieren'],
        ['centre it, the {object}'],
      );
      const found = await overlaps();
      expect(found.map((o) => [o.a, o.b, o.kind, o.lang])).toEqual([
        ['centre_again', 'centre_check', 'collision', 'de'],
      ]);
      expect(found[0]!.example).toMatch(/^kannst du .+ zentrieren$/);
      expect(found[0]!.message).not.toMatch(/verschicken/);
      for (const [id, version] of Object.entries(versions))
        expect(
          (
            await fetch(`${server.url}/api/library/${id}`, {
              method: 'DELETE',
              headers: { 'if-match': `"${version}"` },
            })
          ).status,
        ).toBe(204);
    }, 120_000);
  });

  describe('KB swap and execution', () => {
    it("keeps what runs changed when a KB file is saved, lets the planner's own edit win, and comes back the same after a restart", async () => {
      const fleet = await startSimFleet({
        scenarioDir: models,
        brokerUrl: server.brokerUrl,
        ...(server.mqttCredentials ? { credentials: server.mqttCredentials } : {}),
        speed: 400,
      });
      try {
        await untilReady(server.url, 7);
        // Tried with the fleet: the robot services online answer, as they will for the run.
        const tried = await plan({ task: 'inspect_object', args: { object: 'EdelGold B-' }, oracle: 'fleet' });
        expect(tried.status).toBe(200);
        expect(tried.body.basis.oracle).toBe('fleet');
        expect([...tried.body.basis.robots].sort()).toEqual([
          'Baxter',
          'Kuka',
          'Mavic2',
          'MiR_Toolbox',
          'MobiPick',
          'Sawyer',
          'YuMi',
        ]);
        expect(
          tried.body.refusals.find((f) => f.robot === 'Mavic2' && f.key === 'to_station:one_grab')?.reason,
        ).toMatch(/DJI Mavic 2/);
        const from = seen.length;
        const submitted = await call<{ id: string }>('POST', '/api/tasks', {
          task: 'bring_object',
          args: { object: 'Precise Clock B5' },
        });
        expect(submitted.status).toBe(202);
        const id = submitted.body.id;
        const ended = await nextEvent(
          (e) => e.type === 'task_state' && e.task === id && ['done', 'failed', 'blocked'].includes(e.state ?? ''),
          from,
        );
        expect(ended.state).toBe('done');
      } finally {
        await fleet.stop();
      }
      const where = async (id: string) =>
        (await call<{ location: string }>('GET', `/api/kb/instances/${encodeURIComponent(id)}`)).body.location;
      expect(await where('Precise Clock B5')).toBe('Workplace');
      // The planner edits the instances file: another clockwork moves to the workplace by hand
      // (that edit wins for it), B5 keeps where the run put it.
      const snap = await kbFile('instances');
      const a3 = snap.data['Precise Clock A3']!;
      const data = {
        ...snap.data,
        'Precise Clock A3': { ...a3, properties: { ...(a3['properties'] as object), location: 'Workplace' } },
      };
      const saved = await putKb('instances', snap.version, data);
      expect(saved.status).toBe(200);
      expect(saved.body.execution.kept).toBeGreaterThan(0);
      expect(await where('Precise Clock B5')).toBe('Workplace');
      expect(await where('Precise Clock A3')).toBe('Workplace');
      // The file says Storage for B5 (the model), the live KB Workplace (the run).
      expect(readFileSync(join(models, 'instances.yaml'), 'utf8')).toMatch(
        /Precise Clock B5:[\s\S]*?location: Storage/,
      );
      // A restart comes back to the same KB.
      ws.close();
      await server.close();
      await start();
      expect(await where('Precise Clock B5')).toBe('Workplace');
      expect(await where('Precise Clock A3')).toBe('Workplace');
      // Put back: A3 in the storage again.
      const now = await kbFile('instances');
      expect((await putKb('instances', now.version, snap.data)).status).toBe(200);
      expect(await where('Precise Clock A3')).toBe('Storage');
    }, 120_000);
  });
});
