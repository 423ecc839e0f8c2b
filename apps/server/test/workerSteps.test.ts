// The worker's own steps run for real (issue 11): an interaction node that expects the worker is
// announced as a worker step, the run waits for the worker's "done" (or answer), a timeout hands
// the decision to a person, a restart keeps waiting — and the planner weighs the worker's time
// against a robot's. Through `skillflow serve` and `skillflow sim-robots` on a small parts desk
// (apps/server/test/fixtures/worker-step): one courier robot, one worker at the workplace.
import { cpSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { REPO, startServe } from './helpers.ts';
import {
  getJson,
  listen,
  post,
  runEvents,
  start,
  startRobots,
  untilRun,
  type RunEvent,
  type RunView,
  type Serve,
} from './runHelpers.ts';
import { until } from './support/until.ts';

const FIXTURE = 'apps/server/test/fixtures/worker-step';

const done = (url: string, run: string, step: string, body?: unknown) =>
  post(`${url}/api/tasks/${run}/steps/${encodeURIComponent(step)}/done`, body);

/** The fixture with the worker's time weighing `weight` per second. */
function withWeight(weight: number): string {
  const dir = mkdtempSync(join(tmpdir(), 'worker-step-'));
  cpSync(join(REPO, FIXTURE), dir, { recursive: true });
  const file = join(dir, 'planner.yaml');
  writeFileSync(
    file,
    readFileSync(file, 'utf8').replace('  location: Workplace\n', `  location: Workplace\n  weight: ${weight}\n`),
  );
  return dir;
}

describe('worker steps on the parts desk (the worker’s time weighs 10 per second)', () => {
  let serve: Serve;
  let robots: Awaited<ReturnType<typeof startRobots>>;

  beforeAll(async () => {
    serve = await startServe(['--models', FIXTURE]);
    robots = await startRobots(serve, FIXTURE, 1);
  }, 90_000);

  afterAll(async () => {
    await robots?.stop();
    await serve?.stop();
  });

  it('a robot able to fetch the part does it, not the worker, and the plan says why', async () => {
    const id = await start(serve.url, 'fetch_part', { part: 'part_17' });
    const run = await untilRun(serve.url, id, ['done', 'failed', 'blocked']);
    expect(run.state).toBe('done');
    const plan = run.plan as unknown as {
      variant: { choices: string[] };
      worker: { steps: unknown[]; note: string };
      cost: { total: number };
    };
    expect(plan.variant.choices).toEqual(['branch 1 of who']);
    expect(run.steps.map((s) => `${s.robot} ${s.skill}`)).toEqual([
      'courier move',
      'courier grab',
      'courier move',
      'courier place',
    ]);
    expect(plan.worker.steps).toEqual([]);
    expect(plan.worker.note).toBe(
      `A robot does it: asking the worker instead, 'Please fetch the front wheel from the storage.' (56 s of their time × weight 10 = 560), makes the plan cost 560, ${Math.round((560 - plan.cost.total) * 10) / 10} more.`,
    );
    const events = await runEvents(serve.url, id);
    expect(events.some((e) => e.type === 'worker_step')).toBe(false);
    expect(
      ((await getJson<{ location: string }>(`${serve.url}/api/kb/instances/part_17`)) as { location: string }).location,
    ).toBe('Workplace');
  }, 60_000);

  it('waits for the worker’s done before the courier moves, then goes on', async () => {
    const socket = await listen(serve.url);
    try {
      const id = await start(serve.url, 'unpack_part', { part: 'part_18' }, { kind: 'voice', session: 'desk-tab' });
      const waiting = await socket.next((e) => e.task === id && e.type === 'worker_step');
      expect(waiting).toMatchObject({
        step: 'unpack',
        node: 'unpack',
        taskId: 'unpack_part',
        nodeId: 'unpack',
        state: 'waiting',
        text: { en: 'Please unpack the rear wheel in the storage.' },
        timeoutSeconds: 600,
        expects: 'done',
      });
      // Told to the worker before anything else moves: no robot action has gone out.
      const run = await getJson<RunView>(`${serve.url}/api/tasks/${id}`);
      expect(run.state).toBe('running');
      expect(run.steps.every((s) => s.status === 'waiting')).toBe(true);
      expect(run.nodes.find((n) => n.key === 'unpack')).toMatchObject({
        state: 'entered',
        worker: { state: 'waiting' },
      });
      expect(socket.events.some((e) => e.task === id && e.type === 'action_sent')).toBe(false);

      const ok = await done(serve.url, id, 'unpack');
      expect(ok.status).toBe(200);
      expect(((await ok.json()) as RunView).nodes.find((n) => n.key === 'unpack')!.state).toBe('left');
      expect((await untilRun(serve.url, id, ['done', 'failed', 'blocked'])).state).toBe('done');
      const events = await runEvents(serve.url, id);
      const confirmed = events.find((e) => e.type === 'worker_step' && e['state'] === 'done')!;
      const firstSent = events.find((e) => e.type === 'action_sent')!;
      expect(firstSent.seq).toBeGreaterThan(confirmed.seq);
      expect(events.filter((e) => e.type === 'node_state' && e['node'] === 'unpack').map((e) => e['state'])).toEqual([
        'entered',
        'left',
      ]);
      // Said once: the worker step carries its text, no speech repeats it.
      expect(
        events.some(
          (e) => e.type === 'speech' && (e['node'] === 'unpack' || String(e['text']).includes('Please unpack')),
        ),
      ).toBe(false);
      // Once done, it is not waiting any more.
      const again = await done(serve.url, id, 'unpack');
      expect(again.status).toBe(409);
      expect(((await again.json()) as { code: string }).code).toBe('not_waiting');
      expect((await done(serve.url, id, 'no_such_step')).status).toBe(404);
    } finally {
      await socket.close();
    }
  }, 60_000);

  it('a step nobody answers in time blocks the run for a decision; retry asks again, and the answer is one of its options', async () => {
    const socket = await listen(serve.url);
    try {
      const id = await start(serve.url, 'check_part', { part: 'part_17' });
      const asked = await socket.next((e) => e.task === id && e.type === 'worker_step' && e['state'] === 'waiting');
      expect(asked).toMatchObject({
        step: 'ask',
        text: { en: 'Is the front wheel scratched?' },
        expects: 'answer',
        options: ['yes', 'no'],
        timeoutSeconds: 2,
      });
      // Nobody answers: after its 2 s the step has timed out and a person is asked what to do.
      const blocked = await socket.next((e) => e.task === id && e.type === 'transfer_of_control');
      expect(blocked).toMatchObject({ step: 'ask', options: ['retry', 'skip', 'abort'] });
      expect(String(blocked['reason'])).toBe(
        'nobody confirmed the worker\'s step "Is the front wheel scratched?" within 2 s',
      );
      expect(
        socket.events.find((e) => e.task === id && e.type === 'worker_step' && e['state'] === 'timed_out')!.seq,
      ).toBeLessThan(blocked.seq);
      const run = await getJson<RunView>(`${serve.url}/api/tasks/${id}`);
      expect(run.state).toBe('blocked');
      expect(run.nodes.find((n) => n.key === 'ask')).toMatchObject({ state: 'failed', detail: 'timed out' });
      expect((await done(serve.url, id, 'ask', { answer: 'no' })).status).toBe(409);

      expect((await post(`${serve.url}/api/tasks/${id}/resolve`, { action: 'retry' })).status).toBe(200);
      await socket.next(
        (e) => e.task === id && e.type === 'worker_step' && e['state'] === 'waiting' && e.seq > blocked.seq,
      );
      const wrong = await done(serve.url, id, 'ask', { answer: 'maybe' });
      expect(wrong.status).toBe(400);
      expect(await wrong.json()).toMatchObject({ code: 'not_an_option', options: ['yes', 'no'] });
      expect((await done(serve.url, id, 'ask', { answer: 'No' })).status).toBe(200);
      expect((await untilRun(serve.url, id, ['done', 'failed', 'blocked'])).state).toBe('done');
      const events = await runEvents(serve.url, id);
      expect(events.filter((e) => e.type === 'worker_step').map((e) => e['state'])).toEqual([
        'waiting',
        'timed_out',
        'waiting',
        'done',
      ]);
      expect(events.filter((e) => e.type === 'worker_step').at(-1)!['answer']).toBe('no');
      expect(
        events
          .filter((e) => e.type === 'node_state' && e['node'] === 'ask')
          .map((e) => `${e['state']}${e['detail'] ? ` ${e['detail']}` : ''}`),
      ).toEqual(['entered', 'failed timed out', 'entered', 'left no']);
      // The log node after it and the robot after that ran in order.
      const seqOf = (key: string, state: string) =>
        events.find((e) => e.type === 'node_state' && e['node'] === key && e['state'] === state)!.seq;
      expect(seqOf('note', 'entered')).toBeGreaterThan(seqOf('ask', 'left'));
      expect(seqOf('go', 'entered')).toBeGreaterThan(seqOf('note', 'left'));
    } finally {
      await socket.close();
    }
  }, 60_000);
});

describe('worker steps when the worker’s time weighs less than the robot’s (weight 1)', () => {
  it('the planner asks the worker and says why; the run waits for them, then writes what they did and goes on', async () => {
    const models = withWeight(1);
    const serve = await startServe(['--models', models]);
    const robots = await startRobots(serve, models, 1);
    const socket = await listen(serve.url);
    try {
      const id = await start(serve.url, 'fetch_part', { part: 'part_17' });
      const waiting = await socket.next((e) => e.task === id && e.type === 'worker_step');
      expect(waiting).toMatchObject({
        step: 'ask',
        state: 'waiting',
        text: { en: 'Please fetch the front wheel from the storage.' },
        expects: 'done',
        timeoutSeconds: 300,
      });
      const run = await getJson<RunView>(`${serve.url}/api/tasks/${id}`);
      const plan = run.plan as unknown as {
        variant: { choices: string[] };
        worker: { steps: { key: string; seconds: number; cost: number }[]; note: string };
        runnersUp: { why: string; cost: number }[];
        steps: unknown[];
      };
      expect(plan.variant.choices).toEqual(['branch 2 of who']);
      expect(plan.steps).toEqual([]);
      expect(plan.worker.steps).toMatchObject([{ key: 'ask', seconds: 56, cost: 56 }]);
      expect(plan.worker.note).toMatch(
        /^The worker is asked: 'Please fetch the front wheel from the storage\.' \(56 s of their time × weight 1 = 56\); the best way without them \(courier\) costs [\d.]+, [\d.]+ more\.$/,
      );
      expect(plan.runnersUp[0]!.why).toMatch(/\(courier instead of asking the worker\)$/);
      // What the worker does is recorded once they said so, not before.
      expect((await getJson<{ location: string }>(`${serve.url}/api/kb/instances/part_17`)).location).toBe('Storage');
      expect((await done(serve.url, id, 'ask')).status).toBe(200);
      expect((await untilRun(serve.url, id, ['done', 'failed', 'blocked'])).state).toBe('done');
      expect((await getJson<{ location: string }>(`${serve.url}/api/kb/instances/part_17`)).location).toBe('Workplace');
      const events = await runEvents(serve.url, id);
      const confirmed = events.find((e) => e.type === 'worker_step' && e['state'] === 'done')!;
      const written = events.find((e) => e.type === 'kb_change')!;
      expect(written.seq).toBeGreaterThan(confirmed.seq);
      // The status message after it, for the dialogue to say in the session's language.
      const said = events.find((e) => e.type === 'speech' && e['node'] === 'tell')!;
      expect(said).toMatchObject({ kind: 'say', taskId: 'fetch_part', nodeId: 'tell' });
      expect(said.seq).toBeGreaterThan(written.seq);
    } finally {
      await socket.close();
      await robots.stop();
      await serve.stop();
    }
  }, 90_000);

  it('a server killed while a worker step waits waits again after the restart, for the rest of its time', async () => {
    const models = withWeight(1);
    const first = await startServe(['--models', models]);
    let robots = await startRobots(first, models, 1);
    let id: string;
    let before: RunEvent;
    try {
      id = await start(first.url, 'fetch_part', { part: 'part_17' });
      await untilRun(first.url, id, ['running'], (r) => r.nodes.some((n) => n.worker?.state === 'waiting'));
      before = (await runEvents(first.url, id)).find((e) => e.type === 'worker_step')!;
      first.child.kill('SIGKILL');
      await new Promise((r) => first.child.once('close', r));
    } finally {
      await robots.stop();
    }
    const second = { ...(await startServe(['--models', models, '--data', first.dataDir!])), dataDir: first.dataDir };
    robots = await startRobots(second, models, 1);
    try {
      // Taken up again: the worker is told again, with the same step.
      const run = await untilRun(second.url, id, ['running'], (r) =>
        r.nodes.some((n) => n.worker?.state === 'waiting'),
      );
      expect(run.nodes.find((n) => n.key === 'ask')!.state).toBe('entered');
      const again = await until(
        'the restarted server to tell the worker again',
        async () =>
          (await runEvents(second.url, id, before.seq)).find(
            (e) => e.type === 'worker_step' && e['state'] === 'waiting',
          ),
        { everyMs: 40 },
      );
      // Its time runs from when it first began to wait.
      expect(again).toMatchObject({
        step: 'ask',
        text: before['text'] as object,
        timeoutSeconds: 300,
        since: before['since'] as string,
      });
      expect((await done(second.url, id, 'ask')).status).toBe(200);
      expect((await untilRun(second.url, id, ['done', 'failed', 'blocked'])).state).toBe('done');
    } finally {
      await robots.stop();
      await second.stop();
    }
  }, 120_000);
});
