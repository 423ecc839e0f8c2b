// The voice study of thesis ch. 8 on the simulated workshop (issue 17): a participant builds three
// workpieces of coloured balls and rectangles by voice and ships each, in English and in German.
// Fig. 94's plans are not in the text, so these three are our own, different from the bundled tests':
// 5–6 parts each, every colour, glue and screw, and all four directions (the 6-part plan uses all
// four; four distinct Snake steps in a row would come back to the start, so the 5-part plans use
// three). The workpiece grows like Snake: each part goes left/right/top/bottom of the part added
// last; the first part starts the grid and needs no direction.
//
//   A "hook" (6)                 B "stairs" (5)                 C "zigzag" (5)
//   y=1   Rb  K   Ry             y=0       Bb  Rg              y=1      By  Rk
//   y=0   Br  Rw  Bg             y=-1  Bk  Rr                  y=0  Bw  Rr  Bb
//   x:    0   1   2              y=-2  Ry                      x:   0   1   2
//                                x:   -2  -1   0
//   (B ball, R rectangle; r red, b blue, g green, y yellow, k black, w white)
//
// The sentences were written for this test the way a participant talks — descriptions ("the blue
// rectangle", "the white one", "die gelbe Kugel"), any-of references ("a ball", "eine der Kugeln"),
// "it"/"es" — each saying what it needs. None is a training sentence: the test checks that no
// sentence has the shape of one (nlu-export's `trainingSentencesMatching`, as for the held-out sets).
// A request counts as done as meant on the first try when its first utterance starts the meant task
// with the meant arguments, directly or after the dialogue's yes/no question answered "yes".
import { isDeepStrictEqual } from 'node:util';
import WebSocket from 'ws';

export type Lang = 'en' | 'de';
export type Direction = 'left' | 'right' | 'top' | 'bottom';
export type Method = 'glue' | 'screw';
export type Shape = 'Ball' | 'Rectangle';

export interface PlanPart {
  readonly label: string;
  readonly shape: Shape;
  readonly colour: string;
  readonly method: Method;
  /** Where it goes from the part before; none for the first. */
  readonly direction?: Direction;
}

/** One request of the participant and what it means. */
export interface StudyRequest {
  readonly say: string;
  readonly task: 'paint_part' | 'attach_part' | 'ship_workpiece';
  /** The part: chosen by the system now (any of that shape, not used yet) or one labelled before. */
  readonly part?: { readonly new: string; readonly shape: Shape } | { readonly is: string };
  readonly colour?: string;
  readonly direction?: Direction;
  readonly method?: Method;
}

export interface StudyPlan {
  readonly name: string;
  readonly parts: readonly PlanPart[];
  readonly requests: Readonly<Record<Lang, readonly StudyRequest[]>>;
}

const paint = (say: string, part: NonNullable<StudyRequest['part']>, colour: string): StudyRequest => ({
  say,
  task: 'paint_part',
  part,
  colour,
});
const attach = (
  say: string,
  part: NonNullable<StudyRequest['part']>,
  method: Method,
  direction?: Direction,
): StudyRequest => ({ say, task: 'attach_part', part, method, ...(direction ? { direction } : {}) });
const ship = (say: string): StudyRequest => ({ say, task: 'ship_workpiece' });
const fresh = (label: string, shape: Shape) => ({ new: label, shape });
const is = (label: string) => ({ is: label });

export const STUDY_PLANS: readonly StudyPlan[] = [
  {
    name: 'A "hook"',
    parts: [
      { label: 'a1', shape: 'Ball', colour: 'red', method: 'glue' },
      { label: 'a2', shape: 'Rectangle', colour: 'blue', method: 'screw', direction: 'top' },
      { label: 'a3', shape: 'Ball', colour: 'black', method: 'glue', direction: 'right' },
      { label: 'a4', shape: 'Rectangle', colour: 'yellow', method: 'glue', direction: 'right' },
      { label: 'a5', shape: 'Ball', colour: 'green', method: 'screw', direction: 'bottom' },
      { label: 'a6', shape: 'Rectangle', colour: 'white', method: 'screw', direction: 'left' },
    ],
    requests: {
      en: [
        paint('Paint a ball red, please.', fresh('a1', 'Ball'), 'red'),
        attach('Now glue the red ball onto the workpiece.', is('a1'), 'glue'),
        paint('Could you paint one of the rectangles blue?', fresh('a2', 'Rectangle'), 'blue'),
        attach('Screw the blue rectangle on top of the red ball.', is('a2'), 'screw', 'top'),
        attach('Take a black ball and glue it to the right.', fresh('a3', 'Ball'), 'glue', 'right'),
        paint('I want a yellow rectangle.', fresh('a4', 'Rectangle'), 'yellow'),
        attach('Glue it to the right side.', is('a4'), 'glue', 'right'),
        paint('Please make another ball green.', fresh('a5', 'Ball'), 'green'),
        attach('Screw the green ball underneath.', is('a5'), 'screw', 'bottom'),
        paint('Paint a rectangle white.', fresh('a6', 'Rectangle'), 'white'),
        attach('Attach the white one on the left using screws.', is('a6'), 'screw', 'left'),
        ship('The workpiece is finished, send it to the customer.'),
      ],
      de: [
        paint('Lackiere bitte eine Kugel rot.', fresh('a1', 'Ball'), 'red'),
        attach('Kleb die rote Kugel jetzt auf das Werkstück.', is('a1'), 'glue'),
        paint('Kannst du eines der Rechtecke blau lackieren?', fresh('a2', 'Rectangle'), 'blue'),
        attach('Schraub das blaue Rechteck oben an die rote Kugel.', is('a2'), 'screw', 'top'),
        attach('Nimm eine schwarze Kugel und kleb sie rechts an.', fresh('a3', 'Ball'), 'glue', 'right'),
        paint('Ich brauche ein gelbes Rechteck.', fresh('a4', 'Rectangle'), 'yellow'),
        attach('Kleb es rechts daneben.', is('a4'), 'glue', 'right'),
        paint('Mach noch eine Kugel grün.', fresh('a5', 'Ball'), 'green'),
        attach('Schraub die grüne Kugel unten an.', is('a5'), 'screw', 'bottom'),
        paint('Lackiere ein Rechteck weiß.', fresh('a6', 'Rectangle'), 'white'),
        attach('Befestige das weiße links mit Schrauben.', is('a6'), 'screw', 'left'),
        ship('Das Werkstück ist fertig, schick es bitte zum Kunden.'),
      ],
    },
  },
  {
    name: 'B "stairs"',
    parts: [
      { label: 'b1', shape: 'Rectangle', colour: 'green', method: 'screw' },
      { label: 'b2', shape: 'Ball', colour: 'blue', method: 'glue', direction: 'left' },
      { label: 'b3', shape: 'Rectangle', colour: 'red', method: 'screw', direction: 'bottom' },
      { label: 'b4', shape: 'Ball', colour: 'black', method: 'glue', direction: 'left' },
      { label: 'b5', shape: 'Rectangle', colour: 'yellow', method: 'glue', direction: 'bottom' },
    ],
    requests: {
      en: [
        paint('Spray a rectangle green for me.', fresh('b1', 'Rectangle'), 'green'),
        attach('Screw the green rectangle to the new workpiece.', is('b1'), 'screw'),
        paint('I need a blue ball.', fresh('b2', 'Ball'), 'blue'),
        attach('Glue the blue ball on its left side.', is('b2'), 'glue', 'left'),
        paint('Colour a rectangle red.', fresh('b3', 'Rectangle'), 'red'),
        attach('Put the red rectangle below it and screw it on.', is('b3'), 'screw', 'bottom'),
        attach('Glue a black ball to the left.', fresh('b4', 'Ball'), 'glue', 'left'),
        paint('Paint one more rectangle yellow.', fresh('b5', 'Rectangle'), 'yellow'),
        attach('Glue the yellow rectangle at the bottom.', is('b5'), 'glue', 'bottom'),
        ship("Ship the workpiece, it's done."),
      ],
      de: [
        paint('Streich ein Rechteck grün an.', fresh('b1', 'Rectangle'), 'green'),
        attach('Schraub das grüne Rechteck an das neue Werkstück.', is('b1'), 'screw'),
        paint('Ich hätte gern eine blaue Kugel.', fresh('b2', 'Ball'), 'blue'),
        attach('Kleb die blaue Kugel links an.', is('b2'), 'glue', 'left'),
        paint('Färbe ein Rechteck rot.', fresh('b3', 'Rectangle'), 'red'),
        attach('Das rote Rechteck bitte unten anschrauben.', is('b3'), 'screw', 'bottom'),
        attach('Kleb eine schwarze Kugel nach links.', fresh('b4', 'Ball'), 'glue', 'left'),
        paint('Lackiere noch ein Rechteck gelb.', fresh('b5', 'Rectangle'), 'yellow'),
        attach('Das gelbe Rechteck unten ankleben.', is('b5'), 'glue', 'bottom'),
        ship('Verschick das Werkstück, es ist fertig.'),
      ],
    },
  },
  {
    name: 'C "zigzag"',
    parts: [
      { label: 'c1', shape: 'Ball', colour: 'white', method: 'glue' },
      { label: 'c2', shape: 'Rectangle', colour: 'red', method: 'screw', direction: 'right' },
      { label: 'c3', shape: 'Ball', colour: 'yellow', method: 'screw', direction: 'top' },
      { label: 'c4', shape: 'Rectangle', colour: 'black', method: 'glue', direction: 'right' },
      { label: 'c5', shape: 'Ball', colour: 'blue', method: 'glue', direction: 'bottom' },
    ],
    requests: {
      en: [
        paint('Please paint any ball white.', fresh('c1', 'Ball'), 'white'),
        attach('Glue the white ball to the empty workpiece.', is('c1'), 'glue'),
        paint('Make a rectangle red.', fresh('c2', 'Rectangle'), 'red'),
        attach('Screw it on the right.', is('c2'), 'screw', 'right'),
        paint('Paint a ball yellow.', fresh('c3', 'Ball'), 'yellow'),
        attach('Screw the yellow ball to the top.', is('c3'), 'screw', 'top'),
        attach('Now a black rectangle, glued on the right.', fresh('c4', 'Rectangle'), 'glue', 'right'),
        paint('Paint another ball blue.', fresh('c5', 'Ball'), 'blue'),
        attach('Glue the blue one below the last part.', is('c5'), 'glue', 'bottom'),
        ship('Send the workpiece off to the customer.'),
      ],
      de: [
        paint('Lackiere irgendeine Kugel weiß.', fresh('c1', 'Ball'), 'white'),
        attach('Kleb die weiße Kugel auf das leere Werkstück.', is('c1'), 'glue'),
        paint('Mal ein Rechteck rot an.', fresh('c2', 'Rectangle'), 'red'),
        attach('Schraub es rechts an.', is('c2'), 'screw', 'right'),
        paint('Lackiere eine Kugel gelb.', fresh('c3', 'Ball'), 'yellow'),
        attach('Die gelbe Kugel oben anschrauben.', is('c3'), 'screw', 'top'),
        attach('Jetzt ein schwarzes Rechteck, rechts angeklebt.', fresh('c4', 'Rectangle'), 'glue', 'right'),
        paint('Mach noch eine Kugel blau.', fresh('c5', 'Ball'), 'blue'),
        attach('Kleb die blaue unter das letzte Teil.', is('c5'), 'glue', 'bottom'),
        ship('Schick das Werkstück an den Kunden raus.'),
      ],
    },
  },
];

/**
 * A second participant: the same plans in other words, written after the dialogue was done and
 * never used to improve it (`npm run bench` reports both; the test plays the first).
 */
export const SECOND_PARTICIPANT: readonly StudyPlan[] = [
  {
    ...STUDY_PLANS[0]!,
    requests: {
      en: [
        paint('I would like a red ball.', fresh('a1', 'Ball'), 'red'),
        attach('Glue that one onto the workpiece.', is('a1'), 'glue'),
        paint('Next I need a rectangle in blue.', fresh('a2', 'Rectangle'), 'blue'),
        attach('Screw it on above the ball.', is('a2'), 'screw', 'top'),
        attach('Glue a black ball on the right of it.', fresh('a3', 'Ball'), 'glue', 'right'),
        paint('Can you paint a rectangle yellow for me?', fresh('a4', 'Rectangle'), 'yellow'),
        attach('The yellow rectangle goes on the right, glued.', is('a4'), 'glue', 'right'),
        paint('Paint some ball green.', fresh('a5', 'Ball'), 'green'),
        attach('Put the green ball at the bottom and screw it.', is('a5'), 'screw', 'bottom'),
        paint('Give me a white rectangle.', fresh('a6', 'Rectangle'), 'white'),
        attach('Screw the white rectangle to the left.', is('a6'), 'screw', 'left'),
        ship('My workpiece is complete, please ship it out.'),
      ],
      de: [
        paint('Ich möchte eine rote Kugel.', fresh('a1', 'Ball'), 'red'),
        attach('Kleb die rote Kugel auf das Werkstück.', is('a1'), 'glue'),
        paint('Jetzt brauche ich ein blaues Rechteck.', fresh('a2', 'Rectangle'), 'blue'),
        attach('Schraub es oben drauf.', is('a2'), 'screw', 'top'),
        attach('Kleb eine schwarze Kugel rechts daneben.', fresh('a3', 'Ball'), 'glue', 'right'),
        paint('Lackiere mir bitte ein Rechteck gelb.', fresh('a4', 'Rectangle'), 'yellow'),
        attach('Das gelbe Rechteck kommt rechts dran, geklebt.', is('a4'), 'glue', 'right'),
        paint('Mal irgendeine Kugel grün an.', fresh('a5', 'Ball'), 'green'),
        attach('Die grüne Kugel unten festschrauben.', is('a5'), 'screw', 'bottom'),
        paint('Ich brauche ein weißes Rechteck.', fresh('a6', 'Rectangle'), 'white'),
        attach('Schraub das weiße Rechteck links an.', is('a6'), 'screw', 'left'),
        ship('Bitte verschick mein Werkstück.'),
      ],
    },
  },
  {
    ...STUDY_PLANS[1]!,
    requests: {
      en: [
        paint('Make one of the rectangles green.', fresh('b1', 'Rectangle'), 'green'),
        attach('Screw the green one onto the workpiece.', is('b1'), 'screw'),
        paint('Paint a ball in blue.', fresh('b2', 'Ball'), 'blue'),
        attach('Glue it on the left side.', is('b2'), 'glue', 'left'),
        paint('I need a red rectangle.', fresh('b3', 'Rectangle'), 'red'),
        attach('Screw the red rectangle underneath.', is('b3'), 'screw', 'bottom'),
        attach('Take any black ball and glue it on the left.', fresh('b4', 'Ball'), 'glue', 'left'),
        paint('Paint a rectangle in yellow please.', fresh('b5', 'Rectangle'), 'yellow'),
        attach('Glue it to the bottom.', is('b5'), 'glue', 'bottom'),
        ship('Send the finished workpiece to the customer.'),
      ],
      de: [
        paint('Mach eines der Rechtecke grün.', fresh('b1', 'Rectangle'), 'green'),
        attach('Schraub das grüne auf das Werkstück.', is('b1'), 'screw'),
        paint('Lackiere eine Kugel in blau.', fresh('b2', 'Ball'), 'blue'),
        attach('Kleb sie links an.', is('b2'), 'glue', 'left'),
        paint('Ich brauche ein rotes Rechteck.', fresh('b3', 'Rectangle'), 'red'),
        attach('Schraub das rote Rechteck unten dran.', is('b3'), 'screw', 'bottom'),
        attach('Nimm irgendeine schwarze Kugel und kleb sie links an.', fresh('b4', 'Ball'), 'glue', 'left'),
        paint('Lackiere bitte ein Rechteck in gelb.', fresh('b5', 'Rectangle'), 'yellow'),
        attach('Kleb es unten an.', is('b5'), 'glue', 'bottom'),
        ship('Schick das fertige Werkstück zum Kunden.'),
      ],
    },
  },
  {
    ...STUDY_PLANS[2]!,
    requests: {
      en: [
        paint('I want a white ball.', fresh('c1', 'Ball'), 'white'),
        attach('Glue the white one to the workpiece.', is('c1'), 'glue'),
        paint('Paint a rectangle red, please.', fresh('c2', 'Rectangle'), 'red'),
        attach('Screw the red rectangle to the right.', is('c2'), 'screw', 'right'),
        paint('Could you make a ball yellow?', fresh('c3', 'Ball'), 'yellow'),
        attach('Screw it on top.', is('c3'), 'screw', 'top'),
        attach('Glue a black rectangle on the right side.', fresh('c4', 'Rectangle'), 'glue', 'right'),
        paint('Paint one more ball blue.', fresh('c5', 'Ball'), 'blue'),
        attach('Glue the blue ball at the bottom.', is('c5'), 'glue', 'bottom'),
        ship('The workpiece is ready, ship it.'),
      ],
      de: [
        paint('Ich hätte gern eine weiße Kugel.', fresh('c1', 'Ball'), 'white'),
        attach('Kleb die weiße auf das Werkstück.', is('c1'), 'glue'),
        paint('Lackiere ein Rechteck in rot.', fresh('c2', 'Rectangle'), 'red'),
        attach('Schraub das rote Rechteck rechts an.', is('c2'), 'screw', 'right'),
        paint('Kannst du eine Kugel gelb machen?', fresh('c3', 'Ball'), 'yellow'),
        attach('Schraub sie oben an.', is('c3'), 'screw', 'top'),
        attach('Kleb ein schwarzes Rechteck rechts an.', fresh('c4', 'Rectangle'), 'glue', 'right'),
        paint('Lackiere noch eine Kugel blau.', fresh('c5', 'Ball'), 'blue'),
        attach('Kleb die blaue Kugel unten an.', is('c5'), 'glue', 'bottom'),
        ship('Das Werkstück ist fertig, verschick es.'),
      ],
    },
  },
];

/** Every sentence the participants say, per language (for the held-out check). */
export function studySentences(lang: Lang): string[] {
  return [...STUDY_PLANS, ...SECOND_PARTICIPANT].flatMap((p) => p.requests[lang].map((r) => r.say));
}

/** Grid cells of a plan: the first part is the origin, each next one steps from the last. */
export function planCells(plan: StudyPlan): Map<string, [number, number]> {
  const step: Record<Direction, [number, number]> = { left: [-1, 0], right: [1, 0], top: [0, 1], bottom: [0, -1] };
  const out = new Map<string, [number, number]>();
  let head: [number, number] = [0, 0];
  for (const p of plan.parts) {
    if (p.direction) head = [head[0] + step[p.direction][0], head[1] + step[p.direction][1]];
    out.set(p.label, head);
  }
  return out;
}

// ── Playing it through the HTTP dialogue API ─────────────────────────────────────────────────────
// No test framework in here: `npm run bench` plays it too. A broken expectation throws.

function must(ok: boolean, what: string): void {
  if (!ok) throw new Error(what);
}

function same(got: unknown, want: unknown, what: string): void {
  must(isDeepStrictEqual(got, want), `${what}: expected ${JSON.stringify(want)}, got ${JSON.stringify(got)}`);
}

interface Reply {
  replies: { key: string; text: string; lang: string }[];
  phase: string;
  started: { run: string | null; task: string; args: Record<string, string> }[];
}

export interface RequestResult {
  readonly plan: string;
  readonly say: string;
  readonly firstTry: boolean;
  /** Whether the first try needed the dialogue's yes/no question. */
  readonly confirmed: boolean;
  /** What the system answered the first time (for the report of misses). */
  readonly heard: string;
}

export interface StudyOutcome {
  readonly lang: Lang;
  readonly results: readonly RequestResult[];
  /** The workpiece each plan was built on, as the KB has it at the end. */
  readonly workpieces: readonly { readonly plan: string; readonly id: string }[];
  /** Everything the system said in the session, with its catalogue keys. */
  readonly heard: readonly { readonly key: string; readonly text: string; readonly lang: string }[];
}

const YES: Record<Lang, string> = { en: 'yes', de: 'ja' };
const NEVER_MIND: Record<Lang, string> = { en: 'never mind', de: 'vergiss es' };

/** A sentence in the system's own words, for the participant's second try after a miss. */
function rephrase(req: StudyRequest, lang: Lang, name: string | undefined, workpiece: string): string {
  const part = name ?? '';
  const colour = {
    en: req.colour,
    de: { red: 'rot', blue: 'blau', green: 'grün', yellow: 'gelb', black: 'schwarz', white: 'weiß' }[req.colour ?? ''],
  }[lang];
  const dir = req.direction
    ? { en: req.direction, de: { left: 'links', right: 'rechts', top: 'oben', bottom: 'unten' }[req.direction] }[lang]
    : undefined;
  const method = req.method
    ? { en: req.method, de: { glue: 'Kleber', screw: 'Schrauben' }[req.method] }[lang]
    : undefined;
  if (req.task === 'paint_part') return lang === 'en' ? `paint the ${part} ${colour}` : `lackiere ${part} ${colour}`;
  if (req.task === 'ship_workpiece') return lang === 'en' ? `ship the ${workpiece}` : `verschicke ${workpiece}`;
  if (lang === 'en') return dir ? `${method} the ${part} on the ${dir}` : `${method} the ${part} to the workpiece`;
  return dir ? `befestige ${part} ${dir} mit ${method}` : `befestige ${part} mit ${method}`;
}

/**
 * Plays the three plans in one session, one after the other, as a participant would: each request
 * is said once; after a miss the participant drops what was asked and says it again in the system's
 * own words, so that the workpiece still gets built. Every started task is waited for until the
 * session hears it done (the dialogue's own speech over its WebSocket).
 */
export async function playStudy(
  url: string,
  lang: Lang,
  session: string,
  onResult?: (r: RequestResult) => void,
  plans: readonly StudyPlan[] = STUDY_PLANS,
): Promise<StudyOutcome> {
  const heard: { key: string; text: string; lang: string }[] = [];
  const pushes: { key: string; text: string; lang: string }[] = [];
  const waiters = new Set<() => void>();
  const ws = new WebSocket(
    `${url.replace('http', 'ws')}/api/dialogue/ws?session=${encodeURIComponent(session)}&lang=${lang}`,
  );
  await new Promise<void>((ok, fail) => {
    ws.once('open', () => ok());
    ws.once('error', fail);
  });
  ws.on('message', (data) => {
    const m = JSON.parse(String(data)) as { type?: string; replies?: { key: string; text: string; lang: string }[] };
    if (m.type !== 'speech') return;
    for (const r of m.replies ?? []) {
      pushes.push(r);
      heard.push(r);
    }
    for (const w of waiters) w();
  });
  /** Resolves when the session has heard one of `keys` after position `from` of the pushes. */
  const hearOne = (from: number, keys: readonly string[], what: string) =>
    new Promise<{ key: string; text: string }>((ok, fail) => {
      const timer = setTimeout(
        () =>
          fail(
            new Error(
              `${what}: the session heard no ${keys.join('/')} within 30 s; it heard ${JSON.stringify(pushes.slice(from))}`,
            ),
          ),
        30_000,
      );
      const check = () => {
        const hit = pushes.slice(from).find((p) => keys.includes(p.key));
        if (!hit) return;
        clearTimeout(timer);
        waiters.delete(check);
        ok(hit);
      };
      waiters.add(check);
      check();
    });

  const say = async (text: string): Promise<Reply> => {
    const res = await fetch(`${url}/api/dialogue/${encodeURIComponent(session)}/utterance`, {
      method: 'POST',
      headers: { 'content-type': 'application/json' },
      body: JSON.stringify({ text, lang }),
    });
    same(res.status, 200, text);
    const reply = (await res.json()) as Reply;
    heard.push(...reply.replies);
    return reply;
  };
  const instance = async (id: string) =>
    (await (await fetch(`${url}/api/kb/instances/${encodeURIComponent(id)}`)).json()) as {
      id: string;
      name: string;
      concepts: string[];
      properties: Record<string, unknown>;
      location: string | null;
    };
  const objectsOf = async (concept: string) =>
    (await (await fetch(`${url}/api/kb/instances?concept=${concept}`)).json()) as { id: string }[];
  const nameIn = async (id: string) => {
    const names = (await instance(id)) as unknown as { name: string };
    if (lang === 'en') return names.name;
    return id
      .replace(/^Ball/, 'Kugel')
      .replace(/^Rectangle/, 'Rechteck')
      .replace(/^Workpiece/, 'Werkstück');
  };

  const results: RequestResult[] = [];
  const workpieces: { plan: string; id: string }[] = [];
  const used = new Set<string>();
  // The microphone check of the study (§8.2): "Hello robot".
  const hello = await say(lang === 'en' ? 'Hello robot, can you hear me?' : 'Hallo Roboter, hörst du mich?');
  same(
    hello.replies.map((r) => r.key),
    ['greeting'],
    'the microphone check',
  );

  for (const plan of plans) {
    const benches = [];
    for (const w of await objectsOf('Workpiece'))
      if ((await instance(w.id)).properties['location'] === 'Workbench') benches.push(w.id);
    same(benches.length, 1, `${plan.name}: one workpiece on the workbench`);
    const workpiece = benches[0]!;
    workpieces.push({ plan: plan.name, id: workpiece });
    const labels = new Map<string, string>();

    /** Whether a start is the meant one; a new part is labelled. */
    const meant = async (req: StudyRequest, s: Reply['started'][number] | undefined): Promise<boolean> => {
      if (!s || s.task !== req.task) return false;
      // The first part needs no direction; one said anyway ("onto the workpiece") is harmless.
      for (const k of ['colour', 'direction', 'method'] as const)
        if (req[k] !== undefined && req[k] !== s.args[k]) return false;
      if (req.task === 'ship_workpiece') return s.args['workpiece'] === workpiece;
      const part = s.args['part'];
      if (part === undefined || !req.part) return false;
      if ('is' in req.part) return part === labels.get(req.part.is);
      const view = await instance(part);
      if (used.has(part) || !view.concepts.includes(req.part.shape)) return false;
      return (
        req.task !== 'attach_part' ||
        view.properties['colour'] === plan.parts.find((p) => p.label === (req.part as { new: string }).new)!.colour
      );
    };
    const label = (req: StudyRequest, s: Reply['started'][number]) => {
      if (req.part && 'new' in req.part) labels.set(req.part.new, s.args['part']!);
      if (s.args['part']) used.add(s.args['part']);
    };
    const runs = async (reply: Reply, from: number, what: string) => {
      for (const s of reply.started) {
        must(typeof s.run === 'string', `${what}: a run was started`);
        const end = await hearOne(
          from,
          ['task_done', 'task_failed', 'task_failed_plain', 'task_blocked', 'task_cancelled'],
          what,
        );
        same(end.key, 'task_done', `${what}: ${end.text}`);
      }
    };

    for (const req of plan.requests[lang]) {
      const before = pushes.length;
      let reply = await say(req.say);
      const first = reply.replies.map((r) => r.text).join(' | ');
      let confirmed = false;
      if (reply.phase === 'confirming_intent') {
        confirmed = true;
        reply = await say(YES[lang]);
      }
      const ok = reply.started.length === 1 && (await meant(req, reply.started[0]));
      results.push({ plan: plan.name, say: req.say, firstTry: ok, confirmed, heard: first });
      onResult?.(results.at(-1)!);
      if (ok) {
        label(req, reply.started[0]!);
        await runs(reply, before, req.say);
        continue;
      }
      // A miss: whatever started runs to its end; what is still asked is dropped; then the
      // participant says it again, naming the part as the system does.
      await runs(reply, before, `${req.say} (not what was meant)`);
      if (reply.phase !== 'idle') await say(NEVER_MIND[lang]);
      let partName: string | undefined;
      if (req.part && 'is' in req.part) partName = await nameIn(labels.get(req.part.is)!);
      else if (req.part) {
        const colour = plan.parts.find((p) => p.label === (req.part as { new: string }).new)!.colour;
        for (const o of await objectsOf(req.part.shape)) {
          const v = await instance(o.id);
          if (
            !used.has(o.id) &&
            v.properties['attached_to'] === null &&
            (req.task !== 'attach_part' || v.properties['colour'] === colour)
          ) {
            partName = await nameIn(o.id);
            break;
          }
        }
      }
      const again = rephrase(req, lang, partName, await nameIn(workpiece));
      const at = pushes.length;
      let second = await say(again);
      if (second.phase === 'confirming_intent') second = await say(YES[lang]);
      same(
        second.started.length,
        1,
        `second try "${again}" after "${req.say}": ${second.replies.map((r) => r.text).join(' | ')}`,
      );
      must(await meant(req, second.started[0]), `second try "${again}": ${JSON.stringify(second.started[0])}`);
      label(req, second.started[0]!);
      await runs(second, at, again);
    }

    // The finished workpiece as the server's KB has it: shipped, every part in its colour, shape,
    // method and grid cell, glued or screwed to this workpiece.
    const wp = await instance(workpiece);
    same(wp.location, 'Shipping', `${plan.name}: ${workpiece} shipped`);
    same(wp.properties['part_count'], plan.parts.length, `${plan.name}: parts on ${workpiece}`);
    const cells = planCells(plan);
    for (const [i, p] of plan.parts.entries()) {
      const id = labels.get(p.label)!;
      const view = await instance(id);
      must(view.concepts.includes(p.shape), `${plan.name} ${p.label} (${id}) is a ${p.shape}`);
      const want = {
        colour: p.colour,
        attached_to: workpiece,
        method: p.method,
        direction: i === 0 ? null : p.direction,
        neighbour: i === 0 ? null : labels.get(plan.parts[i - 1]!.label),
        grid_x: cells.get(p.label)![0],
        grid_y: cells.get(p.label)![1],
      };
      same(
        Object.fromEntries(Object.keys(want).map((k) => [k, view.properties[k]])),
        want,
        `${plan.name} ${p.label} (${id})`,
      );
      same(view.location, 'Shipping', `${plan.name} ${p.label} rides with the workpiece`);
    }
  }
  ws.close();
  return { lang, results, workpieces, heard };
}

/** Share of requests done as meant on the first try. */
export function firstTryRate(results: readonly RequestResult[]): number {
  return results.length ? results.filter((r) => r.firstTry).length / results.length : 0;
}
