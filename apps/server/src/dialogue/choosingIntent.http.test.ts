// The two-way question through the HTTP dialogue API (issue 12): the embedded engine trained on the
// workshop ranks "mach mal Kugel 3" about as much a bringing as a shipping request; the dialogue asks
// between the two in German with display names, and "das erste" starts the first task on the
// simulated fleet.
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { startServer, type RunningServer } from '../server.ts';
import { startSimFleet } from '../fleet/simFleet.ts';
import { untilReady } from '../../test/runHelpers.ts';

const MODELS = join(new URL('../../../../models/workshop', import.meta.url).pathname);

interface Reply {
  replies: { key: string; text: string }[];
  phase: string;
  started: { run: string | null; task: string; args: Record<string, string> }[];
}

let server: RunningServer;
let fleet: Awaited<ReturnType<typeof startSimFleet>>;

beforeAll(async () => {
  const r = await startServer({ modelsDir: MODELS, host: '127.0.0.1', port: 0, mqtt: { port: 0 } });
  if (!r.ok) throw new Error(JSON.stringify(r.issues));
  server = r.value;
  fleet = await startSimFleet({
    scenarioDir: MODELS,
    brokerUrl: server.brokerUrl,
    credentials: server.mqttCredentials!,
    speed: 400,
  });
  await untilReady(server.url, fleet.robots.size);
}, 30_000);

afterAll(async () => {
  await fleet?.stop();
  await server?.close();
});

const say = async (session: string, text: string): Promise<Reply> =>
  (await (
    await fetch(`${server.url}/api/dialogue/${session}/utterance`, {
      method: 'POST',
      headers: { 'content-type': 'application/json' },
      body: JSON.stringify({ text, lang: 'de' }),
    })
  ).json()) as Reply;

describe('a near tie over HTTP', () => {
  it('asks "Soll ich … oder …?" and the answer starts the task it names', async () => {
    // "Ball 3 is needed": fetching it and painting it are about as likely (shipping, the engine's
    // other guess, cannot take a ball).
    const asked = await say('tie', 'Kugel 3 wird gebraucht');
    expect(asked.phase).toBe('choosing_intent');
    expect(asked.started).toEqual([]);
    expect(asked.replies.map((r) => r.key)).toEqual(['choose_intent']);
    console.log('SAID', asked.replies[0]!.text);
    expect(asked.replies[0]!.text).toBe('Soll ich Kugel 3 zur Werkbank bringen oder Kugel 3 lackieren?');

    const chosen = await say('tie', 'das erste');
    expect(chosen.phase).toBe('idle');
    expect(chosen.started).toMatchObject([{ task: 'bring_part', args: { part: 'Ball 3' } }]);
    expect(chosen.started[0]!.run).toEqual(expect.any(String));
  });
});
