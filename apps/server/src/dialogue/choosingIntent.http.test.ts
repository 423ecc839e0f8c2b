// The two-way question through the HTTP dialogue API (issue 12): the embedded engine trained on the
// workshop ranks "Kugel 3 wird gebraucht" about as much a bringing as a painting request (its other
// guess, shipping, cannot take a ball); the dialogue asks between the two in German with display
// names, and "das erste" starts the first task on the simulated fleet.
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { inProcessServerWithFleet } from '../../test/runHelpers.ts';

const MODELS = join(new URL('../../../../models/workshop', import.meta.url).pathname);

interface Reply {
  replies: { key: string; text: string }[];
  phase: string;
  started: { run: string | null; task: string; args: Record<string, string> }[];
}

const server = inProcessServerWithFleet(MODELS, 400);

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
