// Issue 11: the dialogue hears the executor. Through the real HTTP and WebSocket API, on the MRK4.0
// scenario with its simulated fleet: a voice tab's session hears the status speech of §5.2.6 for the
// runs it started — in its own language, with display names, never the executor's English strings —
// and answers the follow-ups "is it there yet?", "stop" (confirmed first) and "thanks".
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import WebSocket from 'ws';
import { REPO } from '../helpers.ts';
import { inProcessServerWithFleet } from '../runHelpers.ts';
import { until } from '../support/until.ts';

const MODELS = join(REPO, 'models/mrk40');

interface Said {
  readonly key: string;
  readonly text: string;
  readonly lang: string;
}

interface Turn {
  readonly replies: Said[];
  readonly phase: string;
  readonly started: { run: string | null; task: string; args: Record<string, string> }[];
}

// Slow enough that a robot is still on its way when the worker asks how far it is.
const server = inProcessServerWithFleet(MODELS, 4);

/** A voice tab: its WebSocket hears what the session says between turns. */
async function voiceTab(session: string, lang: string) {
  const heard: Said[] = [];
  const waiting = new Set<() => void>();
  const ws = new WebSocket(`${server.url.replace('http', 'ws')}/api/dialogue/ws?session=${session}&lang=${lang}`);
  await new Promise<void>((ok, fail) => {
    ws.once('open', () => ok());
    ws.once('error', fail);
  });
  ws.on('message', (data) => {
    const m = JSON.parse(String(data)) as { type?: string; replies?: Said[] };
    if (m.type === 'speech') heard.push(...(m.replies ?? []));
    for (const w of waiting) w();
  });
  const say = async (text: string): Promise<Turn> => {
    const res = await fetch(`${server.url}/api/dialogue/${session}/utterance`, {
      method: 'POST',
      headers: { 'content-type': 'application/json' },
      body: JSON.stringify({ text, lang }),
    });
    expect(res.status).toBe(200);
    return (await res.json()) as Turn;
  };
  /** Waits until the session has heard `key`. */
  const hear = (key: string) =>
    new Promise<Said>((ok, fail) => {
      const timer = setTimeout(() => fail(new Error(`no ${key} heard; heard ${JSON.stringify(heard)}`)), 20_000);
      const check = () => {
        const hit = heard.find((h) => h.key === key);
        if (!hit) return;
        clearTimeout(timer);
        waiting.delete(check);
        ok(hit);
      };
      waiting.add(check);
      check();
    });
  return { heard, say, hear, close: () => ws.close() };
}

async function runOf(
  id: string,
): Promise<{ state: string; steps: { robot: string; skill: string; status: string }[] }> {
  return (await (await fetch(`${server.url}/api/tasks/${id}`)).json()) as {
    state: string;
    steps: { robot: string; skill: string; status: string }[];
  };
}

describe('a voice session hears the executor (issue 11)', () => {
  it("a German session hears German status speech with display names, never the executor's English", async () => {
    const tab = await voiceTab('halle-1', 'de');
    const turn = await tab.say('Bring mir bitte das goldene Gehäuse');
    expect(turn.started).toEqual([expect.objectContaining({ task: 'bring_object', args: { object: 'EdelGold B-' } })]);
    expect(turn.replies.map((r) => r.text)).toEqual(['Ich werde EdelGold B- zu Ihrem Arbeitsplatz bringen.']);
    // §5.2.6: told before the robot comes near (the scenario's worker stands at its Workplace), and when it is done.
    const coming = await tab.hear('task_coming');
    expect(coming.text).toMatch(
      /^(MobiPick|MiR with toolbox|Baxter with Mobility Base|DJI Mavic 2) kommt zu Ihrem Arbeitsplatz\.$/,
    );
    expect((await tab.hear('task_done')).text).toBe('Erledigt: EdelGold B- ist an Ihrem Arbeitsplatz.');
    expect(tab.heard.every((h) => h.lang === 'de')).toBe(true);
    expect(tab.heard.filter((h) => /Starting|Done:|coming to your|Pausing|I cannot/.test(h.text))).toEqual([]);
    // The transcript has the exchange, for a tab that reconnects.
    const transcript = (await (await fetch(`${server.url}/api/dialogue/halle-1/transcript?after=0`)).json()) as {
      entries: { from: string; text: string }[];
      last: number;
    };
    expect(transcript.entries[0]).toMatchObject({ from: 'worker', text: 'Bring mir bitte das goldene Gehäuse' });
    expect(transcript.entries.map((e) => e.text)).toEqual(
      expect.arrayContaining([coming.text, 'Erledigt: EdelGold B- ist an Ihrem Arbeitsplatz.']),
    );
    const later = (await (
      await fetch(`${server.url}/api/dialogue/halle-1/transcript?after=${transcript.last}`)
    ).json()) as { entries: unknown[] };
    expect(later.entries).toEqual([]);
    // An English tab hears its own runs only, in English.
    const other = await voiceTab('hall-2', 'en');
    expect(other.heard).toEqual([]);
    tab.close();
    other.close();
  }, 60_000);

  it('answers "is it there yet?" from the run, stops a task only after a yes, and takes thanks', async () => {
    const tab = await voiceTab('halle-3', 'de');
    const turn = await tab.say('Bring mir bitte das Precise Clock A3');
    expect(turn.started).toEqual([
      expect.objectContaining({ task: 'bring_object', args: { object: 'Precise Clock A3' } }),
    ]);
    const run = turn.started[0]!.run!;
    // Ask once a robot is on its way.
    await until(`run ${run} to have a robot on its way`, async () => {
      const view = await runOf(run);
      expect(['planning', 'queued', 'running']).toContain(view.state);
      return view.steps.some((s) => s.status === 'sent');
    });
    const progress = await tab.say('Ist es schon da?');
    expect(progress.replies.map((r) => r.key)).toEqual(['progress']);
    expect(progress.replies[0]!.text).toMatch(
      /^Stand von „Precise Clock A3 zu Ihrem Arbeitsplatz bringen“: \d von \d+ Schritten erledigt; (MobiPick|MiR with toolbox|Baxter with Mobility Base|DJI Mavic 2) (fährt Richtung|greift|lädt) .+\. Noch etwa \d+ Minuten?\.$/,
    );
    // "stop" is confirmed first; "no" keeps the task going.
    const stop = await tab.say('Stopp');
    expect(stop.replies.map((r) => r.text)).toEqual([
      'Soll ich den Auftrag „Precise Clock A3 zu Ihrem Arbeitsplatz bringen“ abbrechen?',
    ]);
    expect((await tab.say('nein')).replies.map((r) => r.key)).toEqual(['stop_kept']);
    expect((await runOf(run)).state).toBe('running');
    await tab.say('abbrechen bitte');
    const yes = await tab.say('ja');
    expect(yes.replies.map((r) => r.text)).toEqual([
      'In Ordnung, ich breche „Precise Clock A3 zu Ihrem Arbeitsplatz bringen“ ab.',
    ]);
    expect((await tab.hear('task_cancelled')).text).toBe(
      'Abgebrochen: Precise Clock A3 zu Ihrem Arbeitsplatz bringen.',
    );
    expect((await runOf(run)).state).toBe('cancelled');
    expect((await tab.say('Danke!')).replies.map((r) => r.text)).toEqual(['Gern geschehen.']);
    // Nothing runs any more.
    expect((await tab.say('Wie lange dauert es noch?')).replies.map((r) => r.key)).toEqual(['progress_none']);
    tab.close();
  }, 60_000);
});
