// Issue 9: a long-running server's memory stays bounded — ended task runs and utterance records
// beyond their limits are forgotten oldest first (the runs stay in the execution database).
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { startServer, type RunningServer } from '../src/server.ts';
import { MAX_ENDED_RUNS } from '../src/execution/executor.ts';
import { MAX_RECORDS } from '../src/http/dialogueRoutes.ts';
import { REPO } from './helpers.ts';
import { until } from './support/until.ts';

describe('memory stays bounded', () => {
  let server: RunningServer;
  const post = (path: string, body: unknown) =>
    fetch(server.url + path, {
      method: 'POST',
      headers: { 'content-type': 'application/json' },
      body: JSON.stringify(body),
    });
  /** Runs `job` for 0…n-1, `width` at a time. */
  const many = async (n: number, width: number, job: (i: number) => Promise<unknown>) => {
    let next = 0;
    await Promise.all(
      Array.from({ length: width }, async () => {
        while (next < n) await job(next++);
      }),
    );
  };

  beforeAll(async () => {
    const r = await startServer({
      modelsDir: join(REPO, 'models/mrk40'),
      host: '127.0.0.1',
      port: 0,
      mqtt: { port: 0 },
      rateLimits: { dialoguePerMinute: 1e6 },
    });
    if (!r.ok) throw new Error(JSON.stringify(r.issues));
    server = r.value;
  }, 30_000);
  afterAll(async () => {
    await server?.close();
  });

  it(`keeps at most ${MAX_ENDED_RUNS} ended runs in memory, the newest`, async () => {
    // No robot is online: every run fails at planning, at once.
    const ids: string[] = [];
    await many(MAX_ENDED_RUNS + 50, 16, async () =>
      ids.push(
        (
          (await (await post('/api/tasks', { task: 'bring_object', args: { object: 'Precise Clock A3' } })).json()) as {
            id: string;
          }
        ).id,
      ),
    );
    let runs: { id: string; state: string }[] = [];
    await until(
      () => `every run to end planning (${runs.filter((r) => r.state === 'planning').length} still planning)`,
      async () => {
        runs = (await (await fetch(`${server.url}/api/tasks`)).json()) as typeof runs;
        return !runs.some((r) => r.state === 'planning');
      },
    );
    // One more submit lets the executor forget what went over the limit meanwhile.
    ids.push(
      (
        (await (await post('/api/tasks', { task: 'bring_object', args: { object: 'Precise Clock A3' } })).json()) as {
          id: string;
        }
      ).id,
    );
    runs = (await (await fetch(`${server.url}/api/tasks`)).json()) as typeof runs;
    expect(runs.length).toBeLessThanOrEqual(MAX_ENDED_RUNS + 1);
    expect(runs.map((r) => r.id)).toContain(ids.at(-1));
    expect((await fetch(`${server.url}/api/tasks/${ids[0]}`)).status).toBe(404);
  }, 120_000);

  it(`keeps at most ${MAX_RECORDS} utterance records, the newest`, async () => {
    await many(MAX_RECORDS + 20, 16, (i) =>
      post(`/api/dialogue/s${i}/utterance`, { text: `what a nice day number ${i}`, lang: 'en' }),
    );
    const records = (await (await fetch(`${server.url}/api/dialogue/utterances`)).json()) as { text: string }[];
    expect(records.length).toBe(MAX_RECORDS);
    expect(records.some((r) => r.text === `what a nice day number ${MAX_RECORDS + 19}`)).toBe(true);
    expect(records.some((r) => r.text === 'what a nice day number 0')).toBe(false);
  }, 120_000);
});
