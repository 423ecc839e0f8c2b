// Run, watch, replay (issue 16) through `skillflow serve` and `skillflow sim-robots`: every node of
// the path reports when it is entered and left, in order, with increasing sequence numbers; a page
// that reconnects catches up with `?after=SEQ` and misses nothing; an ended run replays from the
// store, also after the server restarted; the run list says who started a run and how long it took.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { startServe } from './helpers.ts';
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

const MODELS = 'models/mrk40';

/** The node_state events of a run, by node key. */
function nodeStates(events: readonly RunEvent[]): Map<string, RunEvent[]> {
  const out = new Map<string, RunEvent[]>();
  for (const e of events)
    if (e.type === 'node_state') out.set(e['node'] as string, [...(out.get(e['node'] as string) ?? []), e]);
  return out;
}

describe('a run node by node, live and replayed', () => {
  let serve: Serve;
  let robots: Awaited<ReturnType<typeof startRobots>>;

  beforeAll(async () => {
    serve = await startServe(['--models', MODELS]);
    robots = await startRobots(serve, MODELS, 7);
  }, 90_000);

  afterAll(async () => {
    await robots?.stop();
    await serve?.stop();
  });

  it('ship_object: every node of the path is entered and then left, in the order of the path, each after what it waits for', async () => {
    const id = await start(serve.url, 'ship_object', { x: 'Watch 0815' }, { kind: 'editor' });
    const run = await untilRun(serve.url, id, ['done', 'failed', 'blocked', 'cancelled']);
    expect(run.reason).toBeNull();
    expect(run.state).toBe('done');
    const events = await runEvents(serve.url, id);
    // Sequence numbers increase with every event, and each event is timed.
    for (let i = 1; i < events.length; i++) expect(events[i]!.seq).toBeGreaterThan(events[i - 1]!.seq);
    expect(events.every((e) => !Number.isNaN(Date.parse(e.at)))).toBe(true);

    const visits = run.plan!.visits;
    // Every kind on the path is there: the entry, the if, the subtask calls and their nodes, the robot actions, the message, the end.
    expect(new Set(visits.map((v) => v.kind))).toEqual(
      new Set(['entry', 'if', 'call', 'computation', 'selector', 'robot', 'turnover', 'interaction', 'end']),
    );
    const states = nodeStates(events);
    expect([...states.keys()].sort()).toEqual(visits.map((v) => v.key).sort());
    const seqOf = (key: string, state: string) => states.get(key)!.find((e) => e['state'] === state)!.seq;
    for (const v of visits) {
      expect(
        states.get(v.key)!.map((e) => e['state']),
        v.key,
      ).toEqual(['entered', 'left']);
      expect(states.get(v.key)![0]).toMatchObject({ taskId: v.task, nodeId: v.node, kind: v.kind });
      // Reached only once what it waits for is done.
      for (const k of v.after) expect(seqOf(v.key, 'entered'), `${v.key} after ${k}`).toBeGreaterThan(seqOf(k, 'left'));
    }
    // Nodes that wait for the same actions are entered in the order of the path.
    const entered = events.filter((e) => e.type === 'node_state' && e['state'] === 'entered').map((e) => e['node']);
    for (let i = 1; i < visits.length; i++) {
      if (visits[i]!.after.join() === visits[i - 1]!.after.join())
        expect(entered.indexOf(visits[i]!.key)).toBeGreaterThan(entered.indexOf(visits[i - 1]!.key));
    }
    // A robot node is entered when its action is sent and left when it finished.
    for (const s of run.steps) {
      const sent = events.find((e) => e.type === 'action_sent' && e['step'] === s.key)!;
      const finished = events.find(
        (e) => e.type === 'action_state' && e['step'] === s.key && e['status'] === 'finished',
      )!;
      expect(seqOf(s.key, 'entered')).toBeGreaterThan(sent.seq);
      expect(seqOf(s.key, 'left')).toBeGreaterThan(finished.seq);
    }
    // The message of the path's interaction node is said at that node.
    const shipped = visits.find((v) => v.node === 'shipped')!;
    const said = events.find((e) => e.type === 'speech' && e['node'] === shipped.key)!;
    expect(said).toMatchObject({
      text: 'The Watch 0815 is at the shipping station.',
      kind: 'say',
      taskId: 'ship_object',
      nodeId: 'shipped',
    });
    expect(said.seq).toBeGreaterThan(seqOf(shipped.key, 'entered'));
    expect(said.seq).toBeLessThan(seqOf(shipped.key, 'left'));
    // The run list: who started it, when, how long it took.
    const listed = (await getJson<Record<string, unknown>[]>(`${serve.url}/api/tasks`)).find((r) => r['id'] === id)!;
    expect(listed).toMatchObject({
      task: 'ship_object',
      args: { x: 'Watch 0815' },
      state: 'done',
      startedBy: { kind: 'editor' },
    });
    expect(Date.parse(listed['endedAt'] as string)).toBeGreaterThanOrEqual(Date.parse(listed['createdAt'] as string));
    expect(listed['durationSeconds']).toBeCloseTo(
      (Date.parse(listed['endedAt'] as string) - Date.parse(listed['createdAt'] as string)) / 1000,
      1,
    );
  }, 120_000);

  it('a page that loses its connection mid-run catches up with ?after=SEQ and misses no event', async () => {
    const socket = await listen(serve.url);
    const id = await start(serve.url, 'bring_object', { object: 'Precise Clock A3' });
    // Disconnect once the first robot action is under way.
    await socket.next((e) => e.task === id && e.type === 'action_sent');
    await socket.close();
    const seen = socket.events.filter((e) => typeof e.seq === 'number');
    const last = seen.at(-1)!.seq;
    await untilRun(serve.url, id, ['done', 'failed', 'blocked']);
    // Back online: everything after the last event it saw, page by page.
    const missed: RunEvent[] = [];
    for (let after = last; ; ) {
      const page = await getJson<{ events: RunEvent[]; last: number; more: boolean }>(
        `${serve.url}/api/events?after=${after}`,
      );
      missed.push(...page.events);
      after = page.last;
      if (!page.more) break;
    }
    expect(missed[0]!.seq).toBeGreaterThan(last);
    const ofRun = [...seen, ...missed].filter((e) => e.task === id);
    // Together they are exactly the run's events as the store has them.
    expect(ofRun).toEqual(await runEvents(serve.url, id));
    expect(ofRun.at(-1)).toMatchObject({ type: 'task_state', state: 'done' });
    // Numbers are given without gaps: nothing was lost between the socket and the catch-up.
    const all = [...seen, ...missed].map((e) => e.seq);
    for (let i = 1; i < all.length; i++) expect(all[i]).toBe(all[i - 1]! + 1);
    // A run's events from some point on.
    const middle = ofRun[Math.floor(ofRun.length / 2)]!.seq;
    expect(await runEvents(serve.url, id, middle)).toEqual(ofRun.filter((e) => e.seq > middle));
  }, 120_000);

  it('refuses a sequence number that is none, and an unknown run', async () => {
    const bad = await fetch(`${serve.url}/api/events?after=-3`);
    expect(bad.status).toBe(400);
    expect(((await bad.json()) as { code: string }).code).toBe('bad_request');
    const unknown = await fetch(`${serve.url}/api/tasks/no-such-run/events?after=0`);
    expect(unknown.status).toBe(404);
    expect(((await unknown.json()) as { code: string }).code).toBe('unknown_task_run');
    const badBy = await post(`${serve.url}/api/tasks`, {
      task: 'bring_object',
      args: { object: 'Precise Clock A3' },
      startedBy: { kind: 'voice' },
    });
    expect(badBy.status).toBe(400);
  });
});

describe('replay after a restart', () => {
  it('an ended run replays the same events from the store after the server restarted; numbering goes on, never reused', async () => {
    const first = await startServe(['--models', MODELS]);
    let robots = await startRobots(first, MODELS, 7);
    let id: string;
    let before: RunEvent[];
    try {
      id = await start(first.url, 'bring_object', { object: 'Precise Clock A3' }, { kind: 'voice', session: 'tab-1' });
      expect((await untilRun(first.url, id, ['done', 'failed', 'blocked'])).state).toBe('done');
      before = await runEvents(first.url, id);
    } finally {
      await robots.stop();
      await first.stop();
    }
    // The later --data wins: the same data folder (and the robots' logins in it).
    const second = { ...(await startServe(['--models', MODELS, '--data', first.dataDir!])), dataDir: first.dataDir };
    try {
      // Same data folder: the run and its events are there as they were.
      expect(await runEvents(second.url, id)).toEqual(before);
      const run = (await getJson<RunView>(`${second.url}/api/tasks/${id}`)) as RunView;
      expect(run).toMatchObject({ state: 'done', startedBy: { kind: 'voice', session: 'tab-1' } });
      expect(run.nodes.every((n) => n.state === 'left')).toBe(true);
      robots = await startRobots(second, MODELS, 7);
      const next = await start(second.url, 'bring_object', { object: 'Precise Clock A3' });
      const created = (await runEvents(second.url, next))[0]!;
      expect(created.type).toBe('task_created');
      expect(created.seq).toBeGreaterThan(before.at(-1)!.seq);
      await untilRun(second.url, next, ['done', 'failed', 'blocked']);
    } finally {
      await robots.stop();
      await second.stop();
    }
  }, 180_000);
});
