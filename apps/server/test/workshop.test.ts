// The virtual workshop of the voice study (thesis §8.1): three construction plans built by voice,
// end to end — HTTP dialogue → NLU → planner → simulated fleet over MQTT → live KB.
//
// Thesis Fig. 94 (the three workpieces of the study) is not in the text, so these three plans are
// our own equivalent (DESIGN.md): four to six parts each, balls and rectangles, several colours
// (and one part left black), glue and screw, and all four directions. The workpiece grows like
// the game Snake: each part goes left/right/top/bottom of the part added last; the first part is
// the origin (0,0) of the grid.
//
//   plan 1 "hook" (en, 4 parts)      plan 2 "stairs" (de, 5 parts)     plan 3 "snake" (en+de, 6 parts)
//   y=2        Y                     y=0   W  G                        y=0   R  Y  W
//   y=1        K                     y=-1  K  R                        y=-1  B  G  K
//   y=0   R    B                     y=-2  B                           x:   -1  0  1
//   x:    0    1                     x:   -2 -1  0
//
// Letters: R red, B blue, G green, Y yellow, K black, W white.
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { initializeTask, simulateAll, type KnowledgeBase } from '@skillflow/core';
import { loadScenarioDir } from '../src/scenario.ts';
import { startServer, type RunningServer } from '../src/server.ts';
import { startSimFleet } from '../src/fleet/simFleet.ts';
import { REPO } from './helpers.ts';

const MODELS = join(REPO, 'models/workshop');
const ROBOTS = 5;

type Direction = 'left' | 'right' | 'top' | 'bottom';
type Method = 'glue' | 'screw';
type Lang = 'en' | 'de';

interface PlanPart {
  readonly part: string;
  readonly colour: string;
  readonly direction: Direction;
  readonly method: Method;
  /** What the worker says, in order; each utterance starts exactly one task. */
  readonly say: readonly { readonly text: string; readonly lang: Lang; readonly task: string }[];
}

interface ConstructionPlan {
  readonly name: string;
  readonly parts: readonly PlanPart[];
  readonly ship: { readonly text: string; readonly lang: Lang };
}

const PLANS: readonly ConstructionPlan[] = [
  {
    name: 'plan 1 "hook": 4 parts, English, right and top',
    parts: [
      {
        part: 'Ball 1',
        colour: 'red',
        direction: 'right',
        method: 'glue',
        say: [
          { text: 'paint the Ball 1 red', lang: 'en', task: 'paint_part' },
          { text: 'glue the Ball 1 to the right of the workpiece', lang: 'en', task: 'attach_part' },
        ],
      },
      {
        part: 'Rectangle 1',
        colour: 'blue',
        direction: 'right',
        method: 'screw',
        say: [
          { text: 'paint the Rectangle 1 in blue', lang: 'en', task: 'paint_part' },
          { text: 'screw the Rectangle 1 on the right', lang: 'en', task: 'attach_part' },
        ],
      },
      {
        part: 'Rectangle 2',
        colour: 'black',
        direction: 'top',
        method: 'glue',
        say: [
          { text: 'bring the Rectangle 2 to the workbench', lang: 'en', task: 'bring_part' },
          { text: 'attach the Rectangle 2 on the top with glue', lang: 'en', task: 'attach_part' },
        ],
      },
      {
        part: 'Ball 2',
        colour: 'yellow',
        direction: 'top',
        method: 'screw',
        say: [
          { text: 'make the Ball 2 yellow', lang: 'en', task: 'paint_part' },
          { text: 'screw the Ball 2 top of the last part', lang: 'en', task: 'attach_part' },
        ],
      },
    ],
    ship: { text: 'send the workpiece to the customer', lang: 'en' },
  },
  {
    name: 'plan 2 "stairs": 5 parts, German, left and bottom',
    parts: [
      {
        part: 'Rectangle 1',
        colour: 'green',
        direction: 'left',
        method: 'screw',
        say: [
          { text: 'lackiere Rechteck 1 green', lang: 'de', task: 'paint_part' },
          { text: 'befestige Rechteck 1 left mit screw', lang: 'de', task: 'attach_part' },
        ],
      },
      {
        part: 'Ball 1',
        colour: 'white',
        direction: 'left',
        method: 'glue',
        say: [
          { text: 'lackiere Kugel 1 white', lang: 'de', task: 'paint_part' },
          { text: 'verbinde Kugel 1 left mit glue', lang: 'de', task: 'attach_part' },
        ],
      },
      {
        part: 'Rectangle 2',
        colour: 'red',
        direction: 'bottom',
        method: 'screw',
        say: [
          { text: 'streiche Rechteck 2 red', lang: 'de', task: 'paint_part' },
          { text: 'befestige Rechteck 2 bottom mit screw', lang: 'de', task: 'attach_part' },
        ],
      },
      {
        part: 'Ball 2',
        colour: 'black',
        direction: 'left',
        method: 'glue',
        say: [
          { text: 'bring mir Kugel 2', lang: 'de', task: 'bring_part' },
          { text: 'verbinde Kugel 2 left mit glue', lang: 'de', task: 'attach_part' },
        ],
      },
      {
        part: 'Rectangle 3',
        colour: 'blue',
        direction: 'bottom',
        method: 'glue',
        say: [
          { text: 'lackiere Rechteck 3 blue', lang: 'de', task: 'paint_part' },
          { text: 'befestige Rechteck 3 bottom mit glue', lang: 'de', task: 'attach_part' },
        ],
      },
    ],
    ship: { text: 'verschicke das Werkstück', lang: 'de' },
  },
  {
    name: 'plan 3 "snake": 6 parts, English and German, all four directions',
    parts: [
      {
        part: 'Ball 1',
        colour: 'yellow',
        direction: 'top',
        method: 'glue',
        say: [
          { text: 'paint the Ball 1 yellow', lang: 'en', task: 'paint_part' },
          { text: 'glue the Ball 1 on the top', lang: 'en', task: 'attach_part' },
        ],
      },
      {
        part: 'Rectangle 1',
        colour: 'red',
        direction: 'left',
        method: 'screw',
        say: [
          { text: 'lackiere Rechteck 1 red', lang: 'de', task: 'paint_part' },
          { text: 'befestige Rechteck 1 left mit screw', lang: 'de', task: 'attach_part' },
        ],
      },
      {
        part: 'Ball 2',
        colour: 'blue',
        direction: 'bottom',
        method: 'glue',
        say: [
          { text: 'paint the Ball 2 blue', lang: 'en', task: 'paint_part' },
          { text: 'glue the Ball 2 to the bottom of the workpiece', lang: 'en', task: 'attach_part' },
        ],
      },
      {
        part: 'Rectangle 2',
        colour: 'green',
        direction: 'right',
        method: 'screw',
        say: [
          { text: 'lackiere Rechteck 2 green', lang: 'de', task: 'paint_part' },
          { text: 'befestige Rechteck 2 right mit screw', lang: 'de', task: 'attach_part' },
        ],
      },
      {
        part: 'Ball 3',
        colour: 'black',
        direction: 'right',
        method: 'glue',
        say: [{ text: 'glue the Ball 3 to the right of the workpiece', lang: 'en', task: 'attach_part' }],
      },
      {
        part: 'Rectangle 3',
        colour: 'white',
        direction: 'top',
        method: 'screw',
        say: [
          { text: 'paint the Rectangle 3 white', lang: 'en', task: 'paint_part' },
          { text: 'screw the Rectangle 3 on the top', lang: 'en', task: 'attach_part' },
        ],
      },
    ],
    ship: { text: 'ship the workpiece', lang: 'en' },
  },
];

/** Grid cells of a plan: the first part is the origin, each next one steps from the last. */
function cells(plan: ConstructionPlan): Map<string, [number, number]> {
  const step: Record<Direction, [number, number]> = { left: [-1, 0], right: [1, 0], top: [0, 1], bottom: [0, -1] };
  const out = new Map<string, [number, number]>();
  let head: [number, number] = [0, 0];
  plan.parts.forEach((p, i) => {
    if (i > 0) head = [head[0] + step[p.direction][0], head[1] + step[p.direction][1]];
    out.set(p.part, head);
  });
  return out;
}

interface RunView {
  id: string;
  task: string;
  state: string;
  reason: string | null;
  steps: { robot: string; skill: string; status: string }[];
}

interface Reply {
  replies: { text: string }[];
  phase: string;
  started: { run: string | null; task: string; args: Record<string, string> }[];
}

const post = (url: string, body: unknown) => fetch(url, { method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify(body) });
/** An instance's resolved properties, plus `at`: the location it is at, following carriers. */
async function instance(url: string, id: string): Promise<Record<string, unknown>> {
  const view = (await (await fetch(`${url}/api/kb/instances/${encodeURIComponent(id)}`)).json()) as { properties: Record<string, unknown>; location: string | null };
  return { ...view.properties, at: view.location };
}

async function until(url: string, id: string, states: string[], timeoutMs = 20_000): Promise<RunView> {
  const started = Date.now();
  for (;;) {
    const run = (await (await fetch(`${url}/api/tasks/${id}`)).json()) as RunView;
    if (states.includes(run.state)) return run;
    if (Date.now() - started > timeoutMs) throw new Error(`task ${id} is ${run.state}, not ${states.join('/')} after ${timeoutMs} ms`);
    await new Promise((r) => setTimeout(r, 25));
  }
}

for (const [index, plan] of PLANS.entries()) {
  describe(`workshop construction ${plan.name}`, () => {
    let server: RunningServer;
    let fleet: Awaited<ReturnType<typeof startSimFleet>>;
    const session = `workshop-${index + 1}`;

    /** Says one sentence and waits until the task it started is done. */
    async function say(text: string, lang: Lang, task: string): Promise<{ reply: Reply; run: RunView }> {
      const reply = (await (await post(`${server.url}/api/dialogue/${session}/utterance`, { text, lang })).json()) as Reply;
      expect(reply.started, `"${text}" → ${reply.phase}: ${reply.replies.map((r) => r.text).join(' | ')}`).toHaveLength(1);
      expect(reply.started[0]!.task).toBe(task);
      const run = await until(server.url, reply.started[0]!.run!, ['done', 'failed', 'blocked']);
      expect(run.state, `"${text}": ${run.reason}`).toBe('done');
      return { reply, run };
    }

    beforeAll(async () => {
      // A fresh server per plan: the warehouse is full again and the workbench has an empty workpiece.
      const r = await startServer({ modelsDir: MODELS, host: '127.0.0.1', port: 0, mqtt: { port: 0 } });
      if (!r.ok) throw new Error(JSON.stringify(r.issues));
      server = r.value;
      fleet = await startSimFleet({ scenarioDir: MODELS, brokerUrl: server.brokerUrl, credentials: server.mqttCredentials!, speed: 400 });
      for (let i = 0; i < 400; i++) {
        const robots = (await (await fetch(server.url + '/api/robots')).json()) as { online: boolean }[];
        if (robots.filter((x) => x.online).length === ROBOTS) break;
        await new Promise((r) => setTimeout(r, 25));
      }
    }, 30_000);

    afterAll(async () => {
      await fleet?.stop();
      await server?.close();
    });

    it('builds the workpiece by voice, ships it, and the KB holds the finished construction', async () => {
      for (const p of plan.parts) {
        for (const u of p.say) {
          const { reply, run } = await say(u.text, u.lang, u.task);
          expect(reply.started[0]!.args).toEqual(expect.objectContaining({ part: p.part }));
          if (u.task === 'paint_part') {
            expect(reply.started[0]!.args['colour']).toBe(p.colour);
            expect(run.steps.some((s) => s.skill === 'paint' && s.robot === 'Painter')).toBe(true);
          }
          if (u.task === 'attach_part') {
            expect(reply.started[0]!.args).toEqual(expect.objectContaining({ direction: p.direction, method: p.method }));
            expect(run.steps.some((s) => s.skill === p.method && s.robot === (p.method === 'glue' ? 'GlueArm' : 'ScrewArm'))).toBe(true);
          }
        }
        expect((await instance(server.url, p.part))['colour']).toBe(p.colour);
      }
      const shipped = await say(plan.ship.text, plan.ship.lang, 'ship_workpiece');
      expect(shipped.reply.started[0]!.args).toEqual({ workpiece: 'Workpiece' });

      // The final workpiece, read back from the server's live KB: at the customer, every part in
      // its colour and glued or screwed to it (attached_to is the glue/screw action's own effect).
      const wp = await instance(server.url, 'Workpiece');
      expect(wp).toEqual(expect.objectContaining({ location: 'Shipping', at: 'Shipping' }));
      for (const p of plan.parts) expect(await instance(server.url, p.part), p.part).toEqual(expect.objectContaining({ colour: p.colour, attached_to: 'Workpiece' }));
      // Parts nobody asked for stay black in the warehouse.
      expect(await instance(server.url, 'Ball 6')).toEqual(expect.objectContaining({ colour: 'black', location: 'Warehouse', attached_to: null }));
      const grid = cells(plan);
      expect(new Set([...grid.values()].map((c) => c.join(','))).size).toBe(plan.parts.length);
    }, 60_000);

    // attach_part's computation node records direction, method, neighbour and grid cell; the
    // executor applies such writes to the live KB once the actions before them have finished.
    it('records the Snake grid on every part (computation writes reach the live KB)', async () => {
      const grid = cells(plan);
      const wp = await instance(server.url, 'Workpiece');
      expect(wp).toEqual(expect.objectContaining({ part_count: plan.parts.length, last_part: plan.parts.at(-1)!.part }));
      for (const [i, p] of plan.parts.entries()) {
        expect(await instance(server.url, p.part), p.part).toEqual(
          expect.objectContaining({
            attached_to: 'Workpiece',
            neighbour: i === 0 ? null : plan.parts[i - 1]!.part,
            direction: p.direction,
            method: p.method,
            grid_x: grid.get(p.part)![0],
            grid_y: grid.get(p.part)![1],
            // Attached parts ride on the workpiece, so they went to Shipping with it.
            location: 'Workpiece',
            at: 'Shipping',
          }),
        );
      }
    }, 60_000);
  });
}

// The Snake logic of attach_part itself, on the planner's simulation (where computation writes do
// apply): each plan's calls chained, each starting from the KB the previous one left behind.
describe('workshop construction plans in the task model (simulation)', () => {
  const loaded = loadScenarioDir(MODELS);
  if (!loaded.ok) throw new Error(JSON.stringify(loaded.issues));
  const { library } = loaded.value;

  function run(kb: KnowledgeBase, task: string, args: Record<string, string>) {
    const init = initializeTask(library, kb, { task, args } as never);
    if (!init.ok) throw new Error(JSON.stringify(init.issues));
    return simulateAll(library, kb, init.value);
  }
  function step(kb: KnowledgeBase, task: string, args: Record<string, string>): KnowledgeBase {
    const r = run(kb, task, args);
    expect(r.problems.map((p) => p.message), `${task} ${JSON.stringify(args)}`).toEqual([]);
    return r.variants[0]!.finalKb;
  }

  for (const plan of PLANS) {
    it(`${plan.name}: every part gets its grid cell, neighbour, direction and method`, () => {
      let kb = loaded.value.kb;
      for (const p of plan.parts) {
        if (p.colour !== 'black') kb = step(kb, 'paint_part', { part: p.part, colour: p.colour });
        kb = step(kb, 'attach_part', { part: p.part, direction: p.direction, method: p.method });
      }
      kb = step(kb, 'ship_workpiece', { workpiece: 'Workpiece' });
      const grid = cells(plan);
      expect(kb.getProperty('Workpiece', 'part_count')).toBe(plan.parts.length);
      expect(kb.getProperty('Workpiece', 'last_part')).toBe(plan.parts.at(-1)!.part);
      expect(kb.locationOf('Workpiece')).toBe('Shipping');
      for (const [i, p] of plan.parts.entries()) {
        const got = Object.fromEntries(['colour', 'attached_to', 'neighbour', 'direction', 'method', 'grid_x', 'grid_y', 'location'].map((k) => [k, kb.getProperty(p.part, k)]));
        expect(got, p.part).toEqual({
          colour: p.colour,
          attached_to: 'Workpiece',
          neighbour: i === 0 ? null : plan.parts[i - 1]!.part,
          direction: p.direction,
          method: p.method,
          grid_x: grid.get(p.part)![0],
          grid_y: grid.get(p.part)![1],
          location: 'Workpiece',
        });
        expect(kb.locationOf(p.part)).toBe('Shipping');
      }
    });
  }

  it('refuses a cell the snake already occupies, an attached part, and shipping an empty workpiece', () => {
    let kb = loaded.value.kb;
    expect(run(kb, 'ship_workpiece', { workpiece: 'Workpiece' }).problems.map((p) => p.message)).toEqual(['The Workpiece has no parts yet, there is nothing to ship.']);
    for (const [part, direction] of [['Ball 1', 'right'], ['Ball 2', 'right'], ['Ball 3', 'top'], ['Ball 4', 'left']] as const) kb = step(kb, 'attach_part', { part, direction, method: 'glue' });
    // The head is at (1,1); going bottom would land on Ball 2 at (1,0).
    const clash = run(kb, 'attach_part', { part: 'Ball 5', direction: 'bottom', method: 'screw' });
    expect(clash.variants).toEqual([]);
    expect(clash.problems.map((p) => p.message).join(' ')).toMatch(/already a part bottom of Ball 4 \(cell 0, 0\)/);
    const again = run(kb, 'attach_part', { part: 'Ball 2', direction: 'top', method: 'screw' });
    expect(again.problems.map((p) => p.message).join(' ')).toMatch(/Ball 2 is already attached to Workpiece/);
  });
});
