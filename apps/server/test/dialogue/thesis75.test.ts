// Thesis §7.5 end to end: the worker's six sentences, spoken exactly as the thesis writes them, go
// through the HTTP dialogue API, the embedded NLU engine trained on models/mrk40, the dialogue (with
// its grounding of "the appropriate screws" and "my current workpiece") and the planner to the
// simulated fleet over MQTT; each task runs to its end before the next sentence is said.
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { REPO } from '../helpers.ts';
import { inProcessServerWithFleet, untilRun } from '../runHelpers.ts';

const MODELS = join(REPO, 'models/mrk40');

interface Reply {
  replies: { key: string; text: string }[];
  phase: string;
  started: { run: string | null; task: string; args: Record<string, string> }[];
  parse: { intent: { name: string; confidence: number } | null };
}

interface RunView {
  state: string;
  reason: string | null;
}

const server = inProcessServerWithFleet(MODELS, 400);

const say = async (text: string): Promise<Reply> =>
  (await (
    await fetch(`${server.url}/api/dialogue/thesis/utterance`, {
      method: 'POST',
      headers: { 'content-type': 'application/json' },
      body: JSON.stringify({ text, lang: 'en' }),
    })
  ).json()) as Reply;

async function finished(run: string): Promise<RunView> {
  return untilRun(server.url, run, ['done', 'failed', 'blocked']);
}

/** Says the sentence (answering "yes" when the dialogue confirms) and waits for the task it starts. */
async function request(text: string): Promise<{ task: string; args: Record<string, string>; replies: string[] }> {
  let reply = await say(text);
  const replies = reply.replies.map((r) => r.text);
  if (reply.phase === 'confirming_intent') {
    reply = await say('yes');
    replies.push(...reply.replies.map((r) => r.text));
  }
  expect(reply.started, `"${text}" → ${reply.phase}: ${replies.join(' | ')}`).toHaveLength(1);
  const started = reply.started[0]!;
  const run = await finished(started.run!);
  expect(run.state, `"${text}": ${run.reason}`).toBe('done');
  return { task: started.task, args: started.args, replies };
}

describe('§7.5 over HTTP on the simulated fleet', () => {
  it("builds the customer's watch from the six sentences of the thesis", async () => {
    expect(await request('Please bring me the EdelGold B-')).toMatchObject({
      task: 'bring_object',
      args: { object: 'EdelGold B-' },
    });
    expect(await request('I need a Precise Clock A3')).toMatchObject({
      task: 'bring_object',
      args: { object: 'Precise Clock A3' },
    });
    // "Using the KB and discourse memory, correct screws are delivered."
    const screws = await request('Hand me the appropriate screws');
    expect(screws).toMatchObject({
      task: 'bring_matching_screws',
      args: { housing: 'EdelGold B-', clockwork: 'Precise Clock A3' },
    });
    expect(screws.replies).toContain("I'll bring the screws for EdelGold B- and Precise Clock A3.");
    // (The worker screws the clockwork to the housing by hand.) The glue request: the §7.5 sentence
    // whose intent used to be refused at 0.45; "my current workpiece" is the housing.
    const glue = await request('Glue a Crystalclear 45mm cover glass to my current workpiece.');
    expect(glue).toMatchObject({ task: 'glue_objects', args: { part: 'Crystalclear 45mm', workpiece: 'EdelGold B-' } });
    expect(glue.replies.join(' ')).not.toContain('did not understand');
    expect(await request('Supply me with a set of brown leather band.')).toMatchObject({
      task: 'bring_object',
      args: { object: 'brown leather band' },
    });
    expect(await request('Send the finished watch to the customer.')).toMatchObject({
      task: 'ship_object',
      args: { x: 'Watch 0815' },
    });
  }, 120_000);
});
