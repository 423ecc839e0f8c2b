// Sign-in and roles through the real `skillflow serve`: beyond loopback only with users, a session
// cookie for browsers, bearer tokens for software, one role table covering every route and socket.
import { mkdtempSync, readFileSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import WebSocket from 'ws';
import { runCli, startServe } from './helpers.ts';
import { until } from './support/until.ts';

interface Session {
  cookie?: string;
  token?: string;
}

describe('sign-in off: loopback without users', () => {
  let server: Awaited<ReturnType<typeof startServe>>;
  beforeAll(async () => {
    server = await startServe(['--models', 'models/mrk40']);
  });
  afterAll(async () => {
    await server?.stop();
  });

  it('needs no login: the session says so, every route works as before', async () => {
    expect(await (await fetch(`${server.url}/api/session`)).json()).toEqual({
      user: null,
      role: 'planner',
      auth: false,
    });
    expect((await fetch(`${server.url}/api/export/rasa`)).status).toBe(200);
    expect((await fetch(`${server.url}/api/robots`)).status).toBe(200);
    const login = await fetch(`${server.url}/api/login`, {
      method: 'POST',
      headers: { 'content-type': 'application/json' },
      body: JSON.stringify({ user: 'x', password: 'y' }),
    });
    expect(login.status).toBe(409);
  });
});

describe('beyond loopback', () => {
  it('refuses to start without users and says how to add one', async () => {
    const r = await runCli([
      'serve',
      '--host',
      '0.0.0.0',
      '--port',
      '0',
      '--mqtt-port',
      '0',
      '--data',
      mkdtempSync(join(tmpdir(), 'skillflow-noauth-')),
    ]);
    expect(r.code).toBe(1);
    expect(r.stderr).toContain('needs sign-in');
    expect(r.stderr).toContain('npx skillflow user add NAME --role planner');
    expect(r.stdout).not.toContain('Skillflow serving');
  });

  describe('with users and tokens', () => {
    const data = mkdtempSync(join(tmpdir(), 'skillflow-auth-'));
    const users = join(data, 'users.yaml');
    let server: Awaited<ReturnType<typeof startServe>>;
    let url: string;
    let workerToken: string;
    let viewerToken: string;
    let plannerToken: string;

    beforeAll(async () => {
      for (const [name, role, password] of [
        ['alice', 'planner', 'alice-secret-1'],
        ['bob', 'worker', 'bob-secret-22'],
        ['carol', 'worker', 'carol-secret-3'],
        // Only for the removal test: removing a user another test signs in with would make the order matter.
        ['dora', 'worker', 'dora-secret-44'],
      ] as const) {
        const r = await runCli(['user', 'add', name, '--role', role, '--auth', users], 20_000, `${password}\n`);
        expect(r.code, r.stderr).toBe(0);
      }
      const tokens: string[] = [];
      for (const [name, role] of [
        ['line-3', 'worker'],
        ['wall', 'viewer'],
        ['studio', 'planner'],
      ] as const) {
        const r = await runCli(['token', 'add', name, '--role', role, '--auth', users]);
        expect(r.code, r.stderr).toBe(0);
        tokens.push(r.stdout.trim());
      }
      [workerToken, viewerToken, plannerToken] = tokens as [string, string, string];
      server = await startServe(['--models', 'models/mrk40', '--host', '0.0.0.0', '--auth', users]);
      url = server.url.replace('0.0.0.0', '127.0.0.1');
    }, 60_000);
    afterAll(async () => {
      await server?.stop();
    });

    const call = (path: string, s: Session = {}, body?: unknown, method = body === undefined ? 'GET' : 'POST') =>
      fetch(url + path, {
        method,
        headers: {
          ...(body !== undefined ? { 'content-type': 'application/json' } : {}),
          ...(s.cookie ? { cookie: s.cookie } : {}),
          ...(s.token ? { authorization: `Bearer ${s.token}` } : {}),
        },
        ...(body !== undefined ? { body: JSON.stringify(body) } : {}),
      });
    const login = async (user: string, password: string): Promise<Session> => {
      const res = await call('/api/login', {}, { user, password });
      expect(res.status).toBe(200);
      return { cookie: res.headers.get('set-cookie')!.split(';')[0]! };
    };

    it('keeps the users file private and stores no password in clear', () => {
      const text = readFileSync(users, 'utf8');
      expect(text).not.toContain('alice-secret-1');
      expect(text).toMatch(/alice:\n\s+role: planner\n\s+password: scrypt:/);
      expect(text).not.toContain(workerToken);
      expect(statSync(users).mode & 0o777).toBe(0o600);
    });

    it('answers nobody but health and the session check without a login', async () => {
      expect((await call('/api/health')).status).toBe(200);
      const session = await call('/api/session');
      expect(session.status).toBe(401);
      expect(((await session.json()) as { code: string }).code).toBe('unauthenticated');
      for (const path of [
        '/api/robots',
        '/api/tasks',
        '/api/kb/concepts',
        '/api/library',
        '/api/export/rasa',
        '/api/dialogue/utterances',
      ])
        expect((await call(path)).status, path).toBe(401);
      expect(
        (await call('/api/tasks', {}, { task: 'bring_object', args: { object: 'Precise Clock A3' } })).status,
      ).toBe(401);
      // The start page shows nothing of the factory.
      const page = await (await call('/')).text();
      expect(page).not.toContain('MobiPick');
    });

    it('signs in with an HttpOnly SameSite=Strict cookie, and out again', async () => {
      const wrong = await call('/api/login', {}, { user: 'alice', password: 'nope-nope' });
      expect(wrong.status).toBe(401);
      expect(((await wrong.json()) as { code: string }).code).toBe('bad_credentials');
      expect((await call('/api/login', {}, { user: 'mallory', password: 'whatever1' })).status).toBe(401);
      const res = await call('/api/login', {}, { user: 'alice', password: 'alice-secret-1' });
      expect(res.status).toBe(200);
      expect(await res.json()).toEqual({ user: 'alice', role: 'planner', auth: true });
      const setCookie = res.headers.get('set-cookie')!;
      expect(setCookie).toMatch(/^skillflow_session=[A-Za-z0-9_-]{43};/);
      expect(setCookie).toContain('HttpOnly');
      expect(setCookie).toContain('SameSite=Strict');
      const alice = { cookie: setCookie.split(';')[0]! };
      expect(await (await call('/api/session', alice)).json()).toEqual({ user: 'alice', role: 'planner', auth: true });
      expect((await call('/api/export/rasa', alice)).status).toBe(200);
      const out = await call('/api/logout', alice, {});
      expect(out.status).toBe(200);
      expect(out.headers.get('set-cookie')).toContain('Max-Age=0');
      expect((await call('/api/session', alice)).status).toBe(401);
    });

    it('gives each role its routes: a worker starts tasks and talks, only planners export and adopt', async () => {
      const bob = await login('bob', 'bob-secret-22');
      expect((await call('/api/robots', bob)).status).toBe(200);
      expect((await call('/api/nlu/parse', bob, { text: 'bring me the gold housing', lang: 'en' })).status).toBe(200);
      expect((await call('/api/dialogue/b1/utterance', bob, { text: 'hello there', lang: 'en' })).status).toBe(200);
      const start = await call('/api/tasks', bob, { task: 'bring_object', args: { object: 'Precise Clock A3' } });
      expect(start.status).toBe(202);
      for (const [path, body] of [
        ['/api/export/rasa', undefined],
        ['/api/dialogue/utterances', undefined],
        ['/api/dialogue/utterances/adopt', { text: 'gimme the Precise Clock A3', lang: 'en', task: 'bring_object' }],
        ['/api/robots/Courier/approve', {}],
      ] as const) {
        const res = await call(path, bob, body);
        expect(res.status, path).toBe(403);
        expect(((await res.json()) as { code: string }).code).toBe('forbidden_role');
      }
      const wall = { token: viewerToken };
      expect((await call('/api/robots', wall)).status).toBe(200);
      expect(
        (await call('/api/tasks', wall, { task: 'bring_object', args: { object: 'Precise Clock A3' } })).status,
      ).toBe(403);
      expect((await call('/api/nlu/parse', wall, { text: 'hi', lang: 'en' })).status).toBe(403);
      // Laying a task out changes nothing: whoever may watch a run may have it drawn, nobody signed out.
      expect((await call('/api/layout', wall, { data: {} })).status).toBe(422);
      expect((await call('/api/layout', {}, { data: {} })).status).toBe(401);
      expect((await call('/api/robots', { token: 'sft_not-a-token' })).status).toBe(401);
    });

    it('covers routes nobody declared: reading needs a viewer, anything else a planner', async () => {
      const bob = await login('bob', 'bob-secret-22');
      // Routes other parts will add (library, validation, catalogue, scenario sources) are safe before they exist.
      for (const [path, method] of [
        ['/api/library/bring_object', 'PUT'],
        ['/api/validate', 'POST'],
        ['/api/catalogue', 'DELETE'],
        ['/api/scenario/sources', 'POST'],
      ] as const) {
        expect((await call(path, {}, {}, method)).status, `${method} ${path} anonymous`).toBe(401);
        expect((await call(path, bob, {}, method)).status, `${method} ${path} worker`).toBe(403);
      }
      expect((await call('/api/catalogue')).status).toBe(401);
      expect((await call('/api/catalogue', bob)).status).toBe(200);
      expect((await call('/api/not-yet-here')).status).toBe(401);
      expect((await call('/api/not-yet-here', bob)).status).toBe(404);
      // Spelled differently, routed the same: the rule follows Express's routing.
      expect((await call('/API/EXPORT/rasa', bob)).status).toBe(403);
      expect((await call('/api/export/rasa/', bob)).status).toBe(403);
    });

    it('Try and the KB editor: a worker plans library tasks but not drawn graphs; pre-flight and KB writes need a planner', async () => {
      const bob = { token: workerToken };
      const alice = { token: plannerToken };
      const call_ = { task: 'inspect_object', args: { object: 'EdelGold B-' } };
      expect((await call('/api/plan', bob, call_)).status).toBe(200);
      const draft = ((await (await call('/api/library/inspect_object', alice)).json()) as { data: unknown }).data;
      const drawn = await call('/api/plan', bob, { ...call_, draft });
      expect(drawn.status).toBe(403);
      expect(((await drawn.json()) as { code: string }).code).toBe('forbidden_role');
      expect((await call('/api/plan', alice, { ...call_, draft })).status).toBe(200);
      expect((await call('/api/preflight', bob, call_)).status).toBe(403);
      expect((await call('/api/preflight', alice, call_)).status).toBe(200);
      expect((await call('/api/kb/files/robots', bob)).status).toBe(200);
      expect((await call('/api/kb/files/robots/check', bob, { data: {} })).status).toBe(403);
      expect((await call('/api/kb/files/robots', bob, { data: {} }, 'PUT')).status).toBe(403);
      expect((await call('/api/kb/files/robots', {}, { data: {} }, 'PUT')).status).toBe(401);
      expect((await call('/api/export/rasa.zip', bob)).status).toBe(403);
      expect((await call('/api/export/preview', alice)).status).toBe(200);
    }, 60_000);

    it('lets a worker steer only their own runs; a planner any', async () => {
      const bob = await login('bob', 'bob-secret-22');
      const carol = await login('carol', 'carol-secret-3');
      const alice = await login('alice', 'alice-secret-1');
      const { id } = (await (
        await call('/api/tasks', bob, { task: 'bring_object', args: { object: 'Precise Clock A3' } })
      ).json()) as { id: string };
      const run = (await (await call(`/api/tasks/${id}`, carol)).json()) as { startedBy: unknown };
      expect(run.startedBy).toEqual({ kind: 'api', user: 'bob' });
      const theirs = await call(`/api/tasks/${id}/pause`, carol, {});
      expect(theirs.status).toBe(403);
      expect(((await theirs.json()) as { code: string }).code).toBe('not_your_run');
      // Bob's own (it fails at planning: no robot is online; the route is allowed, the run is over).
      expect([200, 409]).toContain((await call(`/api/tasks/${id}/pause`, bob, {})).status);
      expect([200, 409]).toContain((await call(`/api/tasks/${id}/cancel`, alice, {})).status);
      expect((await call(`/api/tasks/${id}/cancel`, { token: workerToken }, {})).status).toBe(403);
    });

    it('asks the same of WebSockets: a session cookie or a token, and the role', async () => {
      const open = (path: string, headers: Record<string, string>) =>
        new Promise<number>((resolve) => {
          const ws = new WebSocket(url.replace('http', 'ws') + path, { headers });
          ws.once('open', () => {
            ws.close();
            resolve(101);
          });
          ws.once('unexpected-response', (_req, res) => resolve(res.statusCode ?? 0));
          ws.once('error', () => {});
        });
      expect(await open('/api/events', {})).toBe(401);
      expect(await open('/api/dialogue/ws?session=x', {})).toBe(401);
      const bob = await login('bob', 'bob-secret-22');
      expect(await open('/api/events', { cookie: bob.cookie! })).toBe(101);
      expect(await open('/api/dialogue/ws?session=x', { cookie: bob.cookie! })).toBe(101);
      expect(await open('/api/events', { authorization: `Bearer ${viewerToken}` })).toBe(101);
      expect(await open('/api/dialogue/ws?session=x', { authorization: `Bearer ${viewerToken}` })).toBe(403);
    });

    it('a user removed from the file is signed out on the next request, no restart needed', async () => {
      const dora = await login('dora', 'dora-secret-44');
      expect((await call('/api/robots', dora)).status).toBe(200);
      const r = await runCli(['user', 'remove', 'dora', '--auth', users]);
      expect(r.code).toBe(0);
      // The server looks at the file at most once a second.
      let status = 200;
      await until(
        () => `the removed user to be refused (still ${status})`,
        async () => {
          status = (await call('/api/robots', dora)).status;
          return status !== 200;
        },
        { everyMs: 50 },
      );
      expect(status).toBe(401);
    });
  });
});
