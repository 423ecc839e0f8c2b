import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { cpSync, existsSync, mkdtempSync, readdirSync, readFileSync, renameSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import WebSocket from 'ws';
import { REPO, runCli, startServe } from './helpers.ts';

/**
 * The editor's task library API, through the real server on a copy of models/mrk40 in a temp
 * folder: real files, real watcher, real WebSocket. Each test works on tasks of its own (or puts
 * back what it changed), so they pass in any order.
 */

interface LibraryEvent {
  type: string;
  task: string;
  version: string | null;
  by?: string;
  deleted?: boolean;
  issues?: { code: string; message: string; line?: number; node?: string }[];
}
type TaskData = { id: string; description?: string; nodes: Record<string, Record<string, unknown>> };
type Snapshot = { id: string; file: string; version: string; data: TaskData };

/** Lines only in `before` and lines only in `after` (longest-common-subsequence line diff). */
function lineDiff(before: string, after: string): { removed: string[]; added: string[] } {
  const a = before.split('\n');
  const b = after.split('\n');
  const lcs = Array.from({ length: a.length + 1 }, () => new Array<number>(b.length + 1).fill(0));
  for (let i = a.length - 1; i >= 0; i--)
    for (let j = b.length - 1; j >= 0; j--)
      lcs[i]![j] = a[i] === b[j] ? lcs[i + 1]![j + 1]! + 1 : Math.max(lcs[i + 1]![j]!, lcs[i]![j + 1]!);
  const removed: string[] = [];
  const added: string[] = [];
  let i = 0;
  let j = 0;
  while (i < a.length || j < b.length) {
    if (i < a.length && j < b.length && a[i] === b[j]) {
      i++;
      j++;
    } else if (j < b.length && (i === a.length || lcs[i]![j + 1]! >= lcs[i + 1]![j]!)) added.push(b[j++]!);
    else removed.push(a[i++]!);
  }
  return { removed, added };
}

describe('task library API: versioned, comment-keeping saves of task files', () => {
  let server: Awaited<ReturnType<typeof startServe>>;
  let models: string;
  let ws: WebSocket;
  const seen: LibraryEvent[] = [];
  const waiting: { match: (e: LibraryEvent) => boolean; done: (e: LibraryEvent) => void }[] = [];
  const tasks = () => join(models, 'tasks');
  const fileOf = (id: string) => join(tasks(), `${id}.yaml`);

  beforeAll(async () => {
    models = join(mkdtempSync(join(tmpdir(), 'skillflow-library-')), 'mrk40');
    cpSync(join(REPO, 'models/mrk40'), models, { recursive: true });
    // What a planner wrote by hand: a comment above a node and one after a value.
    const file = join(models, 'tasks/inspect_object.yaml');
    const text = readFileSync(file, 'utf8')
      .replace('\n  inspect:\n', '\n  # Hand-written: the inspector looks for scratches only.\n  inspect:\n')
      .replace('    timeout: 120\n', '    timeout: 120   # two minutes, says the quality team\n');
    writeFileSync(file, text);
    server = await startServe(['--models', models]);
    ws = new WebSocket(`${server.url.replace('http', 'ws')}/api/events`);
    ws.on('message', (d) => {
      const e = JSON.parse(String(d)) as LibraryEvent;
      if (!e.type.startsWith('library_')) return;
      seen.push(e);
      for (const w of [...waiting]) if (w.match(e)) waiting.splice(waiting.indexOf(w), 1) && w.done(e);
    });
    await new Promise((r) => ws.once('open', r));
  });
  afterAll(async () => {
    ws?.close();
    await server?.stop();
  });

  /** The next library event (from now on) that matches. */
  const nextEvent = (match: (e: LibraryEvent) => boolean) =>
    new Promise<LibraryEvent>((done) => waiting.push({ match, done }));
  const json = (method: string, path: string, body?: unknown, headers: Record<string, string> = {}) =>
    fetch(server.url + path, {
      method,
      headers: { 'content-type': 'application/json', ...headers },
      ...(body === undefined ? {} : { body: typeof body === 'string' ? body : JSON.stringify(body) }),
    });
  const open = async (id: string): Promise<Snapshot> => {
    const res = await fetch(`${server.url}/api/library/${id}`);
    expect(res.status).toBe(200);
    const snapshot = (await res.json()) as Snapshot;
    expect(res.headers.get('etag')).toBe(`"${snapshot.version}"`);
    return snapshot;
  };
  const save = (id: string, version: string | undefined, data: unknown) =>
    json('PUT', `/api/library/${id}`, { data }, version === undefined ? {} : { 'if-match': `"${version}"` });
  const create = (id: string, copyOf?: string) => json('POST', '/api/library', { id, ...(copyOf ? { copyOf } : {}) });

  it('open, edit, save: the file changes only where the graph did, hand-written comments stay', async () => {
    const before = readFileSync(fileOf('inspect_object'), 'utf8');
    const opened = await open('inspect_object');
    expect(opened.data.nodes['inspect']).toMatchObject({ type: 'robot', skill: 'inspect', timeout: 120 });
    const data = structuredClone(opened.data);
    data.nodes['inspect']!['position'] = { x: 320, y: 180 };
    data.nodes['verdict']!['condition'] = 'defect == true';
    const res = await save('inspect_object', opened.version, data);
    expect(res.status).toBe(200);
    const saved = (await res.json()) as { version: string; issues: unknown[] };
    expect(res.headers.get('etag')).toBe(`"${saved.version}"`);
    expect(saved.version).not.toBe(opened.version);
    const after = readFileSync(fileOf('inspect_object'), 'utf8');
    expect(lineDiff(before, after)).toEqual({
      removed: ['    condition: defect'],
      added: ['    position:', '      x: 320', '      y: 180', '    condition: defect == true'],
    });
    expect(after).toContain('  # Hand-written: the inspector looks for scratches only.\n  inspect:\n');
    expect(after).toContain('    timeout: 120   # two minutes, says the quality team\n    position:\n');
    const reopened = await open('inspect_object');
    expect(reopened.version).toBe(saved.version);
    expect(reopened.data.nodes['inspect']!['position']).toEqual({ x: 320, y: 180 });
  });

  it("a second editor's stale save gets 409 with the current version and a clear message; nothing is overwritten", async () => {
    const first = await open('glue_objects');
    const second = await open('glue_objects');
    const mine = structuredClone(first.data);
    mine.nodes['start']!['position'] = { x: 1, y: 2 };
    const ok = await save('glue_objects', first.version, mine);
    expect(ok.status).toBe(200);
    const { version } = (await ok.json()) as { version: string };
    const theirs = structuredClone(second.data);
    theirs.nodes['start']!['position'] = { x: 99, y: 99 };
    const stale = await save('glue_objects', second.version, theirs);
    expect(stale.status).toBe(409);
    const body = (await stale.json()) as { code: string; message: string; version: string };
    expect(body).toEqual({
      code: 'version_mismatch',
      version,
      message: expect.stringContaining('was changed since it was opened'),
    });
    expect(body.message).toContain('reload');
    const missing = await save('glue_objects', undefined, theirs);
    expect(missing.status).toBe(409);
    expect(((await missing.json()) as { code: string; message: string }).message).toContain('If-Match');
    expect(readFileSync(fileOf('glue_objects'), 'utf8')).toContain('      x: 1\n      y: 2\n');
    expect((await open('glue_objects')).version).toBe(version);
  });

  it('two saves of one version at the same moment: exactly one wins, the other gets 409', async () => {
    const opened = await open('bring_object');
    const a = structuredClone(opened.data);
    const b = structuredClone(opened.data);
    a.nodes['start']!['position'] = { x: 10, y: 10 };
    b.nodes['start']!['position'] = { x: 20, y: 20 };
    const statuses = (
      await Promise.all([save('bring_object', opened.version, a), save('bring_object', opened.version, b)])
    )
      .map((r) => r.status)
      .sort();
    expect(statuses).toEqual([200, 409]);
  });

  it('creates a blank task (an entry connected to an end) and a copy of another; the scenario still validates', async () => {
    const blank = await create('blank_task');
    expect(blank.status).toBe(201);
    const made = (await blank.json()) as Snapshot;
    expect(made.data).toEqual({
      id: 'blank_task',
      nodes: {
        start: { type: 'entry', next: 'end', position: { x: 0, y: 0 } },
        end: { type: 'end', position: { x: 0, y: 160 } },
      },
    });
    expect(readFileSync(fileOf('blank_task'), 'utf8')).toMatch(
      /^# yaml-language-server: \$schema=..\/..\/schema\/task.schema.json\nid: blank_task\n/,
    );
    expect((await open('blank_task')).version).toBe(made.version);

    const copy = await create('inspect_copy', 'inspect_object');
    expect(copy.status).toBe(201);
    const copied = (await copy.json()) as Snapshot;
    expect(copied.data.id).toBe('inspect_copy');
    expect(Object.keys(copied.data.nodes)).toEqual(Object.keys((await open('inspect_object')).data.nodes));
    const original = readFileSync(fileOf('inspect_object'), 'utf8');
    expect(lineDiff(original, readFileSync(fileOf('inspect_copy'), 'utf8'))).toEqual({
      removed: ['id: inspect_object'],
      added: ['id: inspect_copy'],
    });

    expect((await create('blank_task')).status).toBe(409);
    const taken = await create('inspect_copy', 'glue_objects');
    expect(((await taken.json()) as { code: string }).code).toBe('task_exists');
    const bad = await create('2 bad');
    expect(bad.status).toBe(400);
    expect(await bad.json()).toEqual({
      code: 'invalid_id',
      message: expect.stringContaining('a task id is a letter or _'),
    });
    expect((await create('another', 'no_such_task')).status).toBe(404);
    const validated = await runCli(['validate', '--models', models]);
    expect(validated.stderr).toBe('');
    expect(validated.code).toBe(0);
  });

  it('delete is refused while other tasks call the task, naming them; then it goes', async () => {
    expect((await create('callee_d')).status).toBe(201);
    expect((await create('caller_d')).status).toBe(201);
    const caller = await open('caller_d');
    const data = {
      id: 'caller_d',
      nodes: {
        start: { type: 'entry', next: 'use' },
        use: { type: 'call', task: 'callee_d', next: 'end' },
        end: { type: 'end' },
      },
    };
    expect((await save('caller_d', caller.version, data)).status).toBe(200);
    const callee = await open('callee_d');
    const refused = await json('DELETE', '/api/library/callee_d', undefined, { 'if-match': `"${callee.version}"` });
    expect(refused.status).toBe(409);
    expect(await refused.json()).toEqual({
      code: 'task_in_use',
      callers: ['caller_d'],
      message: expect.stringContaining("'caller_d'"),
    });
    expect(existsSync(fileOf('callee_d'))).toBe(true);
    const gone = nextEvent((e) => e.task === 'caller_d' && e.deleted === true);
    expect(
      (
        await json('DELETE', '/api/library/caller_d', undefined, {
          'if-match': `"${(await open('caller_d')).version}"`,
        })
      ).status,
    ).toBe(204);
    expect(await gone).toMatchObject({ type: 'library_changed', by: 'editor' });
    expect(
      (await json('DELETE', '/api/library/callee_d', undefined, { 'if-match': `"${callee.version}"` })).status,
    ).toBe(204);
    expect(existsSync(fileOf('callee_d'))).toBe(false);
    expect((await fetch(`${server.url}/api/library/callee_d`)).status).toBe(404);
  });

  it('rename moves the file and the id and rewrites the task: of every call, each caller changed only there', async () => {
    // The bundled callers, and any copy of one another test made.
    const callers = readdirSync(tasks())
      .filter((f) => f.endsWith('.yaml') && readFileSync(join(tasks(), f), 'utf8').includes('task: move_object'))
      .map((f) => f.replace('.yaml', ''))
      .sort();
    expect(callers).toEqual(
      expect.arrayContaining([
        'bring_matching_screws',
        'bring_object',
        'glue_objects',
        'inspect_object',
        'ship_object',
      ]),
    );
    const before = Object.fromEntries(['move_object', ...callers].map((id) => [id, readFileSync(fileOf(id), 'utf8')]));
    const rename = async (from: string, to: string) => {
      const res = await json(
        'POST',
        `/api/library/${from}/rename`,
        { to },
        { 'if-match': `"${(await open(from)).version}"` },
      );
      expect(res.status).toBe(200);
      return (await res.json()) as { id: string; version: string; callers: string[] };
    };
    const renamed = await rename('move_object', 'carry_object');
    expect(renamed).toMatchObject({ id: 'carry_object', callers });
    expect(existsSync(fileOf('move_object'))).toBe(false);
    expect(lineDiff(before['move_object']!, readFileSync(fileOf('carry_object'), 'utf8'))).toEqual({
      removed: ['id: move_object'],
      added: ['id: carry_object'],
    });
    for (const id of callers) {
      const { removed, added } = lineDiff(before[id]!, readFileSync(fileOf(id), 'utf8'));
      expect(removed.length).toBeGreaterThan(0);
      expect(removed.every((l) => l.trim() === 'task: move_object')).toBe(true);
      expect(added).toEqual(removed.map((l) => l.replace('move_object', 'carry_object')));
    }
    expect((await open('carry_object')).version).toBe(renamed.version);
    expect((await fetch(`${server.url}/api/library/move_object`)).status).toBe(404);
    // The live library is whole: planning a caller goes through the renamed task.
    const plan = await json('POST', '/api/plan', { task: 'bring_object', args: { object: 'Precise Clock A3' } });
    expect(plan.status).toBe(200);
    expect(
      (
        await json(
          'POST',
          '/api/library/carry_object/rename',
          { to: 'glue_objects' },
          { 'if-match': `"${renamed.version}"` },
        )
      ).status,
    ).toBe(409);
    // Put everything back for the other tests; the texts are as they were.
    await rename('carry_object', 'move_object');
    for (const [id, text] of Object.entries(before)) expect(readFileSync(fileOf(id), 'utf8')).toBe(text);
  });

  it('renaming a recursive task points its own calls at the new id', async () => {
    expect((await create('countdown')).status).toBe(201);
    const data = {
      id: 'countdown',
      nodes: {
        start: { type: 'entry', parameters: { n: { type: 'number' } }, next: 'check' },
        // biome-ignore lint/suspicious/noThenProperty: `then` is the if-node's branch in the task file format (thesis: if/then/else); this object is never awaited
        check: { type: 'if', condition: 'n > 0', then: 'again', else: 'end' },
        again: { type: 'call', task: 'countdown', args: { n: 'n - 1' }, next: 'end' },
        end: { type: 'end' },
      },
    };
    const saved = await save('countdown', (await open('countdown')).version, data);
    expect(saved.status).toBe(200);
    const before = readFileSync(fileOf('countdown'), 'utf8');
    const res = await json(
      'POST',
      '/api/library/countdown/rename',
      { to: 'count_down' },
      { 'if-match': `"${((await saved.json()) as { version: string }).version}"` },
    );
    expect(res.status).toBe(200);
    expect(lineDiff(before, readFileSync(fileOf('count_down'), 'utf8'))).toEqual({
      removed: ['id: countdown', '    task: countdown'],
      added: ['id: count_down', '    task: count_down'],
    });
  });

  it('a file edited on disk (written in place or replaced by rename) reaches the event stream and the API', async () => {
    const opened = await open('ship_object');
    const text = readFileSync(fileOf('ship_object'), 'utf8');
    const edited = text.replace(
      /^description: [\s\S]*?\nnodes:/m,
      'description: Ship it, edited in a text editor.\nnodes:',
    );
    const changed = nextEvent((e) => e.task === 'ship_object' && e.type === 'library_changed');
    writeFileSync(fileOf('ship_object'), edited);
    const event = await changed;
    expect(event).toMatchObject({ by: 'disk' });
    const reopened = await open('ship_object');
    expect(reopened.version).toBe(event.version);
    expect(reopened.version).not.toBe(opened.version);
    expect(reopened.data.description).toBe('Ship it, edited in a text editor.');

    // Editors that save by writing a new file and renaming it over the old one.
    const replaced = nextEvent((e) => e.task === 'ship_object' && e.type === 'library_changed');
    writeFileSync(join(tasks(), '.ship_object.yaml.swp'), text);
    renameSync(join(tasks(), '.ship_object.yaml.swp'), fileOf('ship_object'));
    const back = await replaced;
    expect(back).toMatchObject({ by: 'disk', version: opened.version });
    expect((await open('ship_object')).data.description).toBe(opened.data.description);

    // A file added on disk joins the library; removed, it leaves.
    const added = nextEvent((e) => e.task === 'from_disk' && e.type === 'library_changed');
    writeFileSync(
      fileOf('from_disk'),
      'id: from_disk\nnodes:\n  start: { type: entry, next: end }\n  end: { type: end }\n',
    );
    expect(await added).toMatchObject({ by: 'disk' });
    expect((await open('from_disk')).data.nodes).toEqual({
      start: { type: 'entry', next: 'end' },
      end: { type: 'end' },
    });
    const removed = nextEvent((e) => e.task === 'from_disk' && e.deleted === true);
    renameSync(fileOf('from_disk'), join(tasks(), 'from_disk.bak'));
    expect(await removed).toMatchObject({ type: 'library_changed', by: 'disk' });
    expect((await fetch(`${server.url}/api/library/from_disk`)).status).toBe(404);
  });

  it('a broken file on disk is reported with its problems; the last good version stays and is served', async () => {
    const good = await open('bring_matching_screws');
    const text = readFileSync(fileOf('bring_matching_screws'), 'utf8');
    const syntax = nextEvent((e) => e.task === 'bring_matching_screws' && e.type === 'library_invalid');
    writeFileSync(fileOf('bring_matching_screws'), text.replace('    next: long_enough\n', '    next: [long_enough\n'));
    const reported = await syntax;
    expect(reported.version).toBe(good.version);
    expect(reported.issues![0]).toMatchObject({ code: 'yaml_syntax', line: expect.any(Number) });
    expect((await open('bring_matching_screws')).version).toBe(good.version);

    const dangling = nextEvent((e) => e.task === 'bring_matching_screws' && e.type === 'library_invalid');
    writeFileSync(fileOf('bring_matching_screws'), text.replace('    then: bring\n', '    then: brnig\n'));
    expect((await dangling).issues).toEqual(
      expect.arrayContaining([
        expect.objectContaining({
          code: 'dangling_transition',
          node: 'long_enough',
          message: expect.stringContaining("did you mean 'bring'"),
        }),
      ]),
    );
    expect((await open('bring_matching_screws')).data.nodes['long_enough']!['then']).toBe('bring');

    // Put right on disk: the problem is gone, and editors hear so.
    const fixed = nextEvent((e) => e.task === 'bring_matching_screws' && e.type === 'library_changed');
    writeFileSync(fileOf('bring_matching_screws'), text);
    expect(await fixed).toMatchObject({ by: 'disk', version: good.version });
  });

  it('POST /api/validate: problems of an unsaved graph with node ids, including whole-library ones', async () => {
    const draft = {
      id: 'draft_task',
      nodes: {
        start: { type: 'entry', next: 'fly' },
        fly: { type: 'robot', skill: 'teleport', location: 'Storage', next: 'nowhere' },
        end: { type: 'end' },
      },
    };
    const res = await json('POST', '/api/validate', { data: draft });
    expect(res.status).toBe(200);
    const { issues } = (await res.json()) as {
      issues: { code: string; node?: string; severity: string; path?: unknown[]; task?: string }[];
    };
    expect(issues).toEqual(
      expect.arrayContaining([
        expect.objectContaining({
          code: 'dangling_transition',
          node: 'fly',
          severity: 'error',
          path: ['nodes', 'fly', 'next'],
          task: 'draft_task',
        }),
        expect.objectContaining({
          code: 'unknown_skill',
          node: 'fly',
          severity: 'error',
          path: ['nodes', 'fly', 'skill'],
        }),
      ]),
    );
    expect(existsSync(fileOf('draft_task'))).toBe(false);

    // As if saved: a draft of move_object without its parameter breaks its callers' calls.
    const move = await open('move_object');
    const entry = Object.values(move.data.nodes).find((n) => n['type'] === 'entry')!;
    const broken = structuredClone(move.data);
    broken.nodes[Object.keys(move.data.nodes).find((k) => move.data.nodes[k] === entry)!]!['parameters'] = {};
    const callers = (await (await json('POST', '/api/validate', { data: broken })).json()) as {
      issues: { task?: string; severity: string }[];
    };
    expect(callers.issues.some((i) => i.task !== 'move_object' && i.severity === 'error')).toBe(true);

    // Shape problems name the node and field too.
    const shape = (await (
      await json('POST', '/api/validate', { data: { id: 'draft_task', nodes: { start: { type: 'entry' } } } })
    ).json()) as { issues: { code: string; node?: string }[] };
    expect(shape.issues).toEqual([expect.objectContaining({ code: 'invalid_shape', node: 'start' })]);
  });

  it('a save with errors is refused with 422 and its issues; warnings do not block', async () => {
    const opened = await open('glue_objects');
    const data = structuredClone(opened.data);
    const start = Object.keys(data.nodes).find((k) => data.nodes[k]!['type'] === 'entry')!;
    data.nodes[start]!['next'] = 'no_such_node';
    const res = await save('glue_objects', opened.version, data);
    expect(res.status).toBe(422);
    const body = (await res.json()) as { code: string; message: string; issues: { code: string; node?: string }[] };
    expect(body.code).toBe('invalid_task');
    expect(body.issues).toEqual(
      expect.arrayContaining([expect.objectContaining({ code: 'dangling_transition', node: start })]),
    );
    expect((await open('glue_objects')).version).toBe(opened.version);
    expect((await save('glue_objects', opened.version, { ...opened.data, id: 'other' })).status).toBe(400);
  });

  it('malformed bodies and ids get 400 with a code; routes pass the Host/Origin policy', async () => {
    const cases: [string, string, unknown][] = [
      ['PUT', '/api/library/glue_objects', '{not json'],
      ['PUT', '/api/library/glue_objects', { graph: {} }],
      ['PUT', '/api/library/glue_objects', { data: [1, 2] }],
      ['POST', '/api/library', { id: 5 }],
      ['POST', '/api/library', { id: 'x', copyOf: 'y', extra: true }],
      ['POST', '/api/library/glue_objects/rename', {}],
      ['POST', '/api/validate', { data: 'graph' }],
      ['POST', '/api/validate', [1]],
    ];
    for (const [method, path, body] of cases) {
      const res = await json(method, path, body);
      expect(res.status, `${method} ${path} ${JSON.stringify(body)}`).toBe(400);
      expect(((await res.json()) as { code: string }).code).toBe('bad_request');
    }
    expect((await json('POST', '/api/library', { id: 'x'.repeat(5000) })).status).toBe(400);
    expect((await fetch(`${server.url}/api/library/..%2F..%2Fconcepts`)).status).toBe(404);
    expect(
      (
        await json(
          'POST',
          '/api/library/glue_objects/rename',
          { to: '../evil' },
          { 'if-match': `"${(await open('glue_objects')).version}"` },
        )
      ).status,
    ).toBe(400);
    const foreign = await json('PUT', '/api/library/glue_objects', { data: {} }, { origin: 'http://evil.example' });
    expect(foreign.status).toBe(403);
    expect((await fetch(`${server.url}/api/health`)).status).toBe(200);
  });

  it('serves the skill catalogue and the scenario texts the browser loads the same library from', async () => {
    const catalogue = (await (await fetch(`${server.url}/api/catalogue`)).json()) as {
      skills: {
        skill: string;
        label: unknown;
        inputs: { name: string; type: string; required: boolean }[];
        outcomes: { id: string }[];
        objectConcept: string | null;
        offeredBy: { robot: string }[];
      }[];
      kinds: { type: string; schema: unknown; palette: unknown; fields: unknown[] }[];
      schemas: Record<string, unknown>;
    };
    const paint = catalogue.skills.find((s) => s.skill === 'paint')!;
    expect(paint.label).toEqual({ en: expect.any(String), de: expect.any(String) });
    expect(paint.objectConcept).toBe('PaintableEntity');
    expect(paint.inputs).toEqual(
      expect.arrayContaining([expect.objectContaining({ name: 'object', type: 'object', required: true })]),
    );
    expect(catalogue.skills.find((s) => s.skill === 'move')!.outcomes.map((o) => o.id)).toEqual([
      'success',
      'navigation_error',
      'error',
    ]);
    expect(catalogue.skills.find((s) => s.skill === 'inspect')!.offeredBy.map((r) => r.robot)).toContain('Kuka');
    expect(catalogue.kinds.map((k) => k.type)).toContain('robot');
    expect(catalogue.kinds.find((k) => k.type === 'if')).toMatchObject({
      palette: { label: { en: expect.any(String), de: expect.any(String) } },
      fields: expect.arrayContaining([expect.objectContaining({ type: 'expression', filePath: ['condition'] })]),
    });
    expect(catalogue.kinds.every((k) => k.schema !== null)).toBe(true);
    expect(Object.keys(catalogue.schemas).sort()).toEqual([
      'concepts',
      'instances',
      'locations',
      'planner',
      'robots',
      'task',
      'vocabulary',
    ]);

    const sources = (await (await fetch(`${server.url}/api/scenario/sources`)).json()) as Record<
      string,
      { path: string; text: string } | null
    > & { tasks: { path: string; text: string }[] };
    expect(sources['concepts']!.text).toBe(readFileSync(join(models, 'concepts.yaml'), 'utf8'));
    expect(sources['planner']!.path).toMatch(/planner\.yaml$/);
    const inspect = sources.tasks.find((t) => t.path.endsWith('tasks/inspect_object.yaml'))!;
    expect(inspect.text).toBe(readFileSync(fileOf('inspect_object'), 'utf8'));
  });
});
