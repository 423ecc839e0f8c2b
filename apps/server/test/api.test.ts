import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { cpSync, mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { REPO, startServe } from './helpers.ts';
import { untilRun } from './runHelpers.ts';
import WebSocket from 'ws';
import { confidenceBand, type NluParse } from '@skillflow/core';

describe('HTTP API', () => {
  let server: Awaited<ReturnType<typeof startServe>>;
  beforeAll(async () => {
    server = await startServe(['--models', 'models/mrk40']);
  });
  afterAll(async () => {
    await server?.stop();
  });
  const post = (path: string, body: unknown) =>
    fetch(server.url + path, {
      method: 'POST',
      headers: { 'content-type': 'application/json' },
      body: typeof body === 'string' ? body : JSON.stringify(body),
    });

  it('parses an utterance with the embedded NLU engine', async () => {
    const res = await post('/api/nlu/parse', { text: 'please bring me the gold housing', lang: 'en' });
    const parse = (await res.json()) as {
      intent: { name: string; confidence: number };
      entities: { value: string; start: number; end: number }[];
    };
    expect(parse.intent.name).toBe('bring_object');
    expect(parse.intent.confidence).toBeGreaterThan(0.8);
    expect(parse.entities).toEqual([expect.objectContaining({ value: 'EdelGold B-', start: 20, end: 32 })]);
  });

  it('plans a task call and explains refused arguments', async () => {
    const ok = await post('/api/plan', { task: 'bring_object', args: { object: 'Precise Clock A3' } });
    expect(ok.status).toBe(200);
    const plan = (await ok.json()) as { steps: { location: string }[] };
    expect(plan.steps.at(-1)!.location).toBe('Workplace');
    const bad = await post('/api/plan', { task: 'bring_object', args: { object: 'Mars rover' } });
    expect(bad.status).toBe(422);
    expect(((await bad.json()) as { message: string }).message).toBe("I do not know any object called 'Mars rover'");
  });

  it('answers malformed bodies with 400 and a code, never a crash', async () => {
    const res = await post('/api/plan', '{not json');
    expect(res.status).toBe(400);
    expect(((await res.json()) as { code: string }).code).toBe('bad_request');
    const arr = await post('/api/nlu/parse', [1, 2]);
    expect(arr.status).toBe(400);
    const big = await post('/api/nlu/parse', { text: 'x'.repeat(5000) });
    expect(big.status).toBe(400);
    expect((await fetch(`${server.url}/api/health`)).status).toBe(200);
  });

  it('exports both NLU formats over HTTP', async () => {
    const rasa = (await (await fetch(`${server.url}/api/export/rasa`)).json()) as {
      files: Record<string, string>;
      problems: string[];
    };
    expect(Object.keys(rasa.files)).toContain('en/data/nlu.yml');
    expect(rasa.problems).toEqual([]);
    const mix = (await (await fetch(`${server.url}/api/export/mix`)).json()) as {
      files: Record<string, string>;
      problems: string[];
    };
    expect(Object.keys(mix.files).sort()).toEqual(['mrk40.deu-DEU.trsx', 'mrk40.eng-USA.trsx']);
    expect(mix.problems).toEqual([]);
  });

  it('task runs: unknown tasks, runs and wrong answers get codes, not crashes', async () => {
    expect((await post('/api/tasks', { task: 'move_object', args: {} })).status).toBe(404); // not callable
    expect((await post('/api/tasks', { task: 42 })).status).toBe(400);
    expect((await fetch(`${server.url}/api/tasks/nope`)).status).toBe(404);
    // No robot service is online on this server's broker: the run fails at planning and says why.
    const res = await post('/api/tasks', { task: 'bring_object', args: { object: 'Precise Clock A3' } });
    expect(res.status).toBe(202);
    const { id } = (await res.json()) as { id: string };
    const run = await untilRun(server.url, id, ['failed', 'done', 'blocked', 'running', 'cancelled']);
    expect(run.state).toBe('failed');
    expect(run.reason).toMatch(/no robot/);
    const resolve = await post(`/api/tasks/${id}/resolve`, { action: 'retry' });
    expect(resolve.status).toBe(409);
    expect((await post(`/api/tasks/${id}/resolve`, { action: 'dance' })).status).toBe(400);
  });

  it('lists the task library', async () => {
    const tasks = (await (await fetch(`${server.url}/api/library`)).json()) as { id: string; callable: boolean }[];
    expect(
      tasks
        .filter((t) => t.callable)
        .map((t) => t.id)
        .sort(),
    ).toEqual(['bring_matching_screws', 'bring_object', 'glue_objects', 'inspect_object', 'ship_object']);
  });
});

describe('dialogue over HTTP', () => {
  let server: Awaited<ReturnType<typeof startServe>>;
  beforeAll(async () => {
    server = await startServe(['--models', 'models/mrk40']);
  });
  afterAll(async () => {
    await server?.stop();
  });
  const say = async (session: string, text: string, lang = 'en') =>
    (await (
      await fetch(`${server.url}/api/dialogue/${session}/utterance`, {
        method: 'POST',
        headers: { 'content-type': 'application/json' },
        body: JSON.stringify({ text, lang }),
      })
    ).json()) as {
      replies: { text: string }[];
      phase: string;
      started: { run: string | null; task: string; args: Record<string, string> }[];
    };

  it('understands a request, asks back for what is missing, and starts the task', async () => {
    const direct = await say('w1', 'please bring me the gold housing');
    expect(direct.started).toEqual([
      expect.objectContaining({ task: 'bring_object', args: { object: 'EdelGold B-' } }),
    ]);
    expect(direct.started[0]!.run).toEqual(expect.any(String));
    // "it" with nothing talked about yet: the one finished watch at the worker's place (the
    // scenario's Workplace) is meant.
    const here = await say('w4', 'ship it to the customer please');
    expect(here.started).toEqual([expect.objectContaining({ task: 'ship_object', args: { x: 'Watch 0815' } })]);
    // A request without its object, which the engine is unsure of (bring_object at about 0.64,
    // mid-way in the 0.5–0.8 band of §5.2.3): the dialogue confirms the intent, then asks.
    const vague = await say('w2', 'can you bring me something');
    expect(vague.phase).toBe('confirming_intent');
    const yes = await say('w2', 'yes');
    expect(yes.phase).toBe('asking_parameter');
    expect(yes.replies.map((r) => r.text).join(' ')).toMatch(/which object/i);
    const answered = await say('w2', 'the finished watch');
    expect(answered.started).toEqual([
      expect.objectContaining({ task: 'bring_object', args: { object: 'Watch 0815' } }),
    ]);
  });

  it('talks over a WebSocket session too', async () => {
    const ws = new WebSocket(`${server.url.replace('http', 'ws')}/api/dialogue/ws?session=voice-tab`);
    await new Promise((r) => ws.once('open', r));
    const next = () =>
      new Promise<{ replies?: { text: string }[]; started?: { task: string }[]; code?: string }>((r) =>
        ws.once('message', (d) => r(JSON.parse(String(d)))),
      );
    ws.send('not json');
    expect((await next()).code).toBe('bad_request');
    ws.send(JSON.stringify({ text: 'bitte bring mir das goldene Gehäuse', lang: 'de' }));
    const reply = await next();
    expect(reply.started).toEqual([expect.objectContaining({ task: 'bring_object' })]);
    ws.close();
  });

  it('keeps records of what was said for learning from use, with feedback', async () => {
    await say('w3', 'hand me the Crystalclear 40mm');
    const fb = await fetch(`${server.url}/api/dialogue/w3/feedback`, {
      method: 'POST',
      headers: { 'content-type': 'application/json' },
      body: JSON.stringify({ correct: false }),
    });
    expect(fb.status).toBe(200);
    const problems = (await (await fetch(`${server.url}/api/dialogue/utterances?problems=true`)).json()) as {
      text: string;
      feedback: boolean | null;
    }[];
    expect(problems).toContainEqual(
      expect.objectContaining({ text: 'hand me the Crystalclear 40mm', feedback: false }),
    );
    expect(
      (
        await fetch(`${server.url}/api/dialogue/nobody/feedback`, {
          method: 'POST',
          headers: { 'content-type': 'application/json' },
          body: '{"correct":true}',
        })
      ).status,
    ).toBe(404);
  });
});

describe('learning from use: adopting an utterance into a task', () => {
  let server: Awaited<ReturnType<typeof startServe>>;
  let dir: string;
  beforeAll(async () => {
    // A copy of the scenario: adopting writes the task file.
    dir = mkdtempSync(join(tmpdir(), 'skillflow-adopt-'));
    cpSync(join(REPO, 'models/mrk40'), dir, { recursive: true });
    server = await startServe(['--models', dir]);
  });
  afterAll(async () => {
    await server?.stop();
  });
  const adopt = (body: unknown) =>
    fetch(`${server.url}/api/dialogue/utterances/adopt`, {
      method: 'POST',
      headers: { 'content-type': 'application/json' },
      body: JSON.stringify(body),
    });

  it('adds the sentence with its entity as the parameter, to the file, and the engine learns it', async () => {
    const parse = async (text: string) =>
      (await (
        await fetch(`${server.url}/api/nlu/parse`, {
          method: 'POST',
          headers: { 'content-type': 'application/json' },
          body: JSON.stringify({ text, lang: 'en' }),
        })
      ).json()) as NluParse;
    // Before: a phrasing no sentence of the model has is not understood as a bring request.
    const before = await parse('toss the steel band across');
    expect(
      before.intent?.name === 'bring_object' && confidenceBand(before) === 'act',
      JSON.stringify(before.intent),
    ).toBe(false);
    const res = await adopt({ text: 'toss the Precise Clock A3 across', lang: 'en', task: 'bring_object' });
    expect(res.status).toBe(200);
    expect(await res.json()).toEqual({
      task: 'bring_object',
      lang: 'en',
      sentence: 'toss the {object} across',
      added: true,
    });
    expect(readFileSync(join(dir, 'tasks/bring_object.yaml'), 'utf8')).toContain('- toss the {object} across');
    const again = await adopt({ text: 'toss the Precise Clock A3 across', lang: 'en', task: 'bring_object' });
    expect(((await again.json()) as { added: boolean }).added).toBe(false);
    // After: the same phrasing with another object is a bring request the dialogue acts on.
    const after = await parse('toss the steel band across');
    expect(after.intent?.name).toBe('bring_object');
    expect(confidenceBand(after)).toBe('act');
    expect(after.entities.map((e) => e.value)).toEqual(['steel band']);
  });

  it('refuses unknown tasks and entities no parameter takes', async () => {
    expect((await adopt({ text: 'hello', task: 'nope' })).status).toBe(404);
    const res = await adopt({
      text: 'bring Storage',
      task: 'bring_object',
      entities: [{ start: 6, end: 13, entity: 'location' }],
    });
    expect(res.status).toBe(422);
    expect(((await res.json()) as { code: string }).code).toBe('unplaceable_entity');
  });
});
