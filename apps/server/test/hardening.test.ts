// Issue 9 through the real `skillflow serve`: security headers, bodies checked before anything is
// stored, adopt abuse refused, rate limits.
import { cpSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { REPO, startServe } from './helpers.ts';

const json = (url: string, body: unknown, method = 'POST') =>
  fetch(url, {
    method,
    headers: { 'content-type': 'application/json' },
    body: typeof body === 'string' ? body : JSON.stringify(body),
  });

describe('HTTP hardening', () => {
  let server: Awaited<ReturnType<typeof startServe>>;
  beforeAll(async () => {
    server = await startServe(['--models', 'models/mrk40']);
  });
  afterAll(async () => {
    await server?.stop();
  });

  it('sends security headers: a CSP the editor satisfies, nosniff, no framing', async () => {
    for (const path of ['/', '/api/health', '/api/nope']) {
      const res = await fetch(server.url + path);
      const csp = res.headers.get('content-security-policy') ?? '';
      const directive = (name: string) =>
        csp
          .split(';')
          .map((d) => d.trim())
          .find((d) => d.startsWith(`${name} `));
      expect(directive('default-src')).toBe("default-src 'self'");
      expect(directive('script-src')).toBe("script-src 'self'");
      expect(directive('style-src')).toBe("style-src 'self'");
      expect(directive('img-src')).toBe("img-src 'self' data: blob:");
      const host = new URL(server.url).host;
      expect(directive('connect-src')).toBe(`connect-src 'self' ws://${host} wss://${host}`);
      expect(directive('frame-ancestors')).toBe("frame-ancestors 'none'");
      expect(directive('object-src')).toBe("object-src 'none'");
      expect(res.headers.get('x-content-type-options')).toBe('nosniff');
      expect(res.headers.get('x-frame-options')).toBe('DENY');
      expect(res.headers.get('x-powered-by')).toBeNull();
    }
    // The editor's page itself keeps to its CSP: no inline script or style; scripts and style
    // sheets come from this server.
    const html = await (await fetch(`${server.url}/`)).text();
    expect(html).not.toMatch(/<style|style=/);
    const scripts = [...html.matchAll(/<script\b([^>]*)>/g)].map((m) => m[1]!);
    expect(scripts.length).toBeGreaterThan(0);
    for (const attrs of scripts) expect(attrs).toMatch(/\ssrc="\/assets\//);
    // The style sheet comes with the app's bundle, which the page's small entry script loads
    // (the entry asks for a task's layout first): named there, and served from here as CSS.
    const entry = /<script\b[^>]*\ssrc="(\/assets\/[^"]+\.js)"/.exec(html)?.[1];
    expect(entry).toBeDefined();
    const sheet = /assets\/[\w.-]+\.css/.exec(await (await fetch(server.url + entry!)).text())?.[0];
    expect(sheet).toBeDefined();
    const css = await fetch(`${server.url}/${sheet!}`);
    expect(css.headers.get('content-type')).toMatch(/^text\/css/);
  });

  it('refuses args nested 100 000 deep with a 400, and no run is left behind', async () => {
    const before = ((await (await fetch(`${server.url}/api/tasks`)).json()) as unknown[]).length;
    const deep = `{"task":"bring_object","args":{"object":${'['.repeat(100_000)}${']'.repeat(100_000)}}}`;
    const res = await json(`${server.url}/api/tasks`, deep);
    expect(res.status).toBe(400);
    expect(((await res.json()) as { code: string }).code).toBe('body_too_complex');
    // Shallow but not what a task call is: refused with the field named.
    const nested = await json(`${server.url}/api/tasks`, {
      task: 'bring_object',
      args: { object: { id: 'EdelGold B-' } },
    });
    expect(nested.status).toBe(400);
    expect(((await nested.json()) as { message: string }).message).toMatch(/argument/);
    for (const body of [
      { task: 'bring_object', args: [] },
      { task: 'bring_object', args: { 'bad name': 'x' } },
      { task: '' },
      { task: 'bring_object\u0000' },
      { task: 'bring_object', args: { object: 'x'.repeat(501) } },
    ]) {
      expect((await json(`${server.url}/api/tasks`, body)).status, JSON.stringify(body).slice(0, 80)).toBe(400);
    }
    const after = (await (await fetch(`${server.url}/api/tasks`)).json()) as { state: string }[];
    expect(after.length).toBe(before);
    expect(after.some((r) => r.state === 'planning')).toBe(false);
    expect(server.child.exitCode).toBeNull();
  });

  it('takes no form posts and no bodies it does not expect', async () => {
    const form = await fetch(`${server.url}/api/tasks`, {
      method: 'POST',
      headers: { 'content-type': 'application/x-www-form-urlencoded' },
      body: 'task=bring_object',
    });
    expect(form.status).toBe(400);
    const res = await json(`${server.url}/api/tasks/nope/resolve`, { action: 'dance' });
    expect(res.status).toBe(404);
    expect((await json(`${server.url}/api/nlu/parse`, { text: 'bring the gold housing', lang: 'xx' })).status).toBe(
      400,
    );
  });
});

describe('adopting an utterance: abuse is a 400, the task file stays intact', () => {
  let server: Awaited<ReturnType<typeof startServe>>;
  let dir: string;
  const file = () => readFileSync(join(dir, 'tasks/bring_object.yaml'), 'utf8');
  const adopt = (body: unknown) => json(`${server.url}/api/dialogue/utterances/adopt`, body);

  beforeAll(async () => {
    dir = mkdtempSync(join(tmpdir(), 'skillflow-adopt-abuse-'));
    cpSync(join(REPO, 'models/mrk40'), dir, { recursive: true });
    server = await startServe(['--models', dir]);
  });
  afterAll(async () => {
    await server?.stop();
  });

  it('refuses languages the scenario does not have, bad entities and unsafe characters', async () => {
    const original = file();
    const text = 'would you kindly fetch the Precise Clock A3';
    const bad: unknown[] = [
      ...['__proto__', 'constructor', 'valueOf', 'toString', '../../etc', 'en\nx', 'fr', ''].map((lang) => ({
        text,
        lang,
        task: 'bring_object',
      })),
      { text, lang: 'en', task: 'bring_object', entities: [null] },
      { text, lang: 'en', task: 'bring_object', entities: [{ start: -1, end: 3, entity: 'object' }] },
      { text, lang: 'en', task: 'bring_object', entities: [{ start: 0, end: 3, entity: '__proto__ x' }] },
      { text, lang: 'en', task: 'bring_object', entities: 'object' },
      { text: 'fetch\u0000 the clock', lang: 'en', task: 'bring_object' },
      { text: 'fetch the \u202eclock', lang: 'en', task: 'bring_object' },
      { text: 'fetch the \u0007clock', lang: 'en', task: 'bring_object' },
      { text: 'fetch the {object} now', lang: 'en', task: 'bring_object' },
      { text: 'fetch [the](object)', lang: 'en', task: 'bring_object' },
      { text: '   ', lang: 'en', task: 'bring_object' },
      { text: 'x'.repeat(501), lang: 'en', task: 'bring_object' },
      { text, lang: 'en', task: { $ne: 1 } },
      { text, lang: 'en', task: '__proto__' },
      [text],
    ];
    for (const body of bad) {
      const res = await adopt(body);
      expect([400, 404], JSON.stringify(body).slice(0, 100)).toContain(res.status);
      const answer = (await res.json()) as { code: string; message: string };
      expect(answer.code).not.toBe('unexpected_error');
    }
    expect(file()).toBe(original);
    expect(server.child.exitCode).toBeNull();
  });

  it('two adopts at once both land in the file, and its comments stay', async () => {
    writeFileSync(
      join(dir, 'tasks/bring_object.yaml'),
      file().replace('nodes:\n', 'nodes:\n  # a note by the planner, kept by every save\n'),
    );
    const texts = [
      'could you hand over the Precise Clock A3 please',
      'may I have the Precise Clock A3 now',
      'i need the Precise Clock A3 over here',
    ];
    const answers = await Promise.all(texts.map((text) => adopt({ text, lang: 'en', task: 'bring_object' })));
    expect(answers.map((r) => r.status)).toEqual([200, 200, 200]);
    const now = file();
    for (const t of texts) expect(now).toContain(`- ${t.replace('Precise Clock A3', '{object}')}`);
    expect(now).toContain('# a note by the planner, kept by every save');
  });
});

describe('limits per task and per client', () => {
  it('caps the sentences of a task', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skillflow-adopt-cap-'));
    cpSync(join(REPO, 'models/mrk40'), dir, { recursive: true });
    // A task that already has 199 English sentences: one more fits, the next does not.
    const path = join(dir, 'tasks/bring_object.yaml');
    const text = readFileSync(path, 'utf8');
    const extra = Array.from({ length: 199 }, (_, i) => `      - please bring me item number ${i} {object}`).join('\n');
    const grown = text.replace(/(\n\s+en:\n)((?:\s+- .*\n)+)/, (_m, head: string) => `${head}${extra}\n`);
    expect(grown).not.toBe(text);
    writeFileSync(path, grown);
    const server = await startServe(['--models', dir]);
    try {
      const adopt = (t: string) =>
        json(`${server.url}/api/dialogue/utterances/adopt`, { text: t, lang: 'en', task: 'bring_object' });
      expect((await adopt('the two hundredth way to ask for the Precise Clock A3')).status).toBe(200);
      const over = await adopt('one way too many to ask for the Precise Clock A3');
      expect(over.status).toBe(409);
      expect(((await over.json()) as { code: string }).code).toBe('too_many_sentences');
    } finally {
      await server.stop();
    }
  });

  it('limits adopt requests per client and minute; other routes stay open', async () => {
    const server = await startServe(['--models', 'models/mrk40']);
    try {
      const statuses: number[] = [];
      // Invalid bodies cost nothing to refuse, but still count: the limit is on requests.
      for (let i = 0; i < 31; i++)
        statuses.push((await json(`${server.url}/api/dialogue/utterances/adopt`, { text: '', task: 'x' })).status);
      expect(statuses.slice(0, 30).every((s) => s === 400)).toBe(true);
      const limited = await json(`${server.url}/api/dialogue/utterances/adopt`, { text: '', task: 'x' });
      expect(limited.status).toBe(429);
      expect(((await limited.json()) as { code: string }).code).toBe('rate_limited');
      expect(limited.headers.get('ratelimit-policy') ?? limited.headers.get('ratelimit')).toBeTruthy();
      expect((await fetch(`${server.url}/api/health`)).status).toBe(200);
      expect((await json(`${server.url}/api/nlu/parse`, { text: 'bring the gold housing', lang: 'en' })).status).toBe(
        200,
      );
    } finally {
      await server.stop();
    }
  });
});
