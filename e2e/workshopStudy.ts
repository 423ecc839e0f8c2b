/**
 * The three construction plans of the voice study (thesis ch. 8; the plans themselves are the
 * server test's, `apps/server/test/dialogue/study.ts`), said by a third participant in the voice tab:
 * sentences written for the e2e test, in other words than the server test's two participants. The
 * German session builds "stairs" first, so that its first sentences name the parts by the names on
 * them — "lackiere Rechteck 1 grün", and "befestige Kugel 2 links" once the workpiece has a part
 * (the method is left open on purpose: the dialogue asks for it).
 */
import type { Page } from 'playwright-core';
import { STUDY_PLANS, type Lang, type StudyPlan, type StudyRequest } from '../apps/server/test/dialogue/study.ts';
import type { VoicePage } from './pages/VoicePage.ts';

export { planCells, type StudyPlan, type StudyRequest } from '../apps/server/test/dialogue/study.ts';

const [HOOK, STAIRS, ZIGZAG] = STUDY_PLANS as [StudyPlan, StudyPlan, StudyPlan];

type Said = Omit<StudyRequest, 'part'> & { readonly part?: StudyRequest['part'] };
const paint = (say: string, label: string, shape: 'Ball' | 'Rectangle', colour: string): Said => ({
  say,
  task: 'paint_part',
  part: { new: label, shape },
  colour,
});
const attach = (
  say: string,
  label: string,
  method: 'glue' | 'screw',
  direction?: 'left' | 'right' | 'top' | 'bottom',
): Said => ({ say, task: 'attach_part', part: { is: label }, method, ...(direction ? { direction } : {}) });
const take = (
  say: string,
  label: string,
  shape: 'Ball' | 'Rectangle',
  method: 'glue' | 'screw',
  direction: 'left' | 'right' | 'top' | 'bottom',
): Said => ({ say, task: 'attach_part', part: { new: label, shape }, method, direction });
const ship = (say: string): Said => ({ say, task: 'ship_workpiece' });

const said = (plan: StudyPlan, en: readonly Said[], de: readonly Said[]): StudyPlan => ({
  ...plan,
  requests: { en: en as StudyRequest[], de: de as StudyRequest[] },
});

const hook = said(
  HOOK,
  [
    paint('Paint me a ball in red.', 'a1', 'Ball', 'red'),
    attach('Glue that red ball onto my workpiece.', 'a1', 'glue'),
    paint('Now paint a rectangle blue, please.', 'a2', 'Rectangle', 'blue'),
    attach('Screw the blue rectangle on above the ball.', 'a2', 'screw', 'top'),
    take('Grab a black ball and glue it on the right.', 'a3', 'Ball', 'glue', 'right'),
    paint("I'd like a yellow rectangle next.", 'a4', 'Rectangle', 'yellow'),
    attach('Glue the yellow one on the right as well.', 'a4', 'glue', 'right'),
    paint('Next, paint a ball green.', 'a5', 'Ball', 'green'),
    attach('Screw the green ball on below.', 'a5', 'screw', 'bottom'),
    paint('Paint a rectangle white for me.', 'a6', 'Rectangle', 'white'),
    attach('Screw the white rectangle on the left side.', 'a6', 'screw', 'left'),
    ship("We're done here, ship the workpiece."),
  ],
  [
    paint('Lackiere eine Kugel rot.', 'a1', 'Ball', 'red'),
    attach('Kleb die rote Kugel auf das Werkstück.', 'a1', 'glue'),
    paint('Lackier mir ein Rechteck blau.', 'a2', 'Rectangle', 'blue'),
    attach('Schraub das blaue Rechteck oben an.', 'a2', 'screw', 'top'),
    take('Nimm eine schwarze Kugel und kleb sie rechts dran.', 'a3', 'Ball', 'glue', 'right'),
    paint('Ich möchte ein gelbes Rechteck.', 'a4', 'Rectangle', 'yellow'),
    attach('Kleb es rechts an.', 'a4', 'glue', 'right'),
    paint('Mach eine Kugel grün.', 'a5', 'Ball', 'green'),
    attach('Die grüne Kugel unten anschrauben.', 'a5', 'screw', 'bottom'),
    paint('Mal ein Rechteck weiß an.', 'a6', 'Rectangle', 'white'),
    attach('Das weiße links anschrauben.', 'a6', 'screw', 'left'),
    ship('Fertig, verschick das Werkstück.'),
  ],
);

const stairs = said(
  STAIRS,
  [
    paint('Paint one rectangle green.', 'b1', 'Rectangle', 'green'),
    attach('Screw the green rectangle onto the workpiece.', 'b1', 'screw'),
    paint('Colour a ball blue now.', 'b2', 'Ball', 'blue'),
    attach('Glue the blue ball to the left of it.', 'b2', 'glue', 'left'),
    paint('Paint a rectangle red please.', 'b3', 'Rectangle', 'red'),
    attach('Screw the red rectangle underneath it.', 'b3', 'screw', 'bottom'),
    take('Glue one of the black balls on the left.', 'b4', 'Ball', 'glue', 'left'),
    paint('I need a yellow rectangle.', 'b5', 'Rectangle', 'yellow'),
    attach('Glue the yellow rectangle below.', 'b5', 'glue', 'bottom'),
    ship('Please ship this workpiece to the customer.'),
  ],
  [
    paint('Lackiere Rechteck 1 grün.', 'b1', 'Rectangle', 'green'),
    attach('Schraub es auf das Werkstück.', 'b1', 'screw'),
    paint('Lackiere Kugel 2 blau.', 'b2', 'Ball', 'blue'),
    attach('Befestige Kugel 2 links.', 'b2', 'glue', 'left'),
    paint('Mach ein Rechteck rot, bitte.', 'b3', 'Rectangle', 'red'),
    attach('Schraub das rote Rechteck darunter.', 'b3', 'screw', 'bottom'),
    take('Kleb eine schwarze Kugel links dran.', 'b4', 'Ball', 'glue', 'left'),
    paint('Lackiere mir ein Rechteck gelb.', 'b5', 'Rectangle', 'yellow'),
    attach('Kleb das gelbe Rechteck unten dran.', 'b5', 'glue', 'bottom'),
    ship('Schick das Werkstück bitte an den Kunden.'),
  ],
);

const zigzag = said(
  ZIGZAG,
  [
    paint('Paint a ball white.', 'c1', 'Ball', 'white'),
    attach('Glue the white ball onto the workpiece.', 'c1', 'glue'),
    paint('Can you paint a rectangle red?', 'c2', 'Rectangle', 'red'),
    attach('Screw the red one to the right.', 'c2', 'screw', 'right'),
    paint("I'd like a yellow ball now.", 'c3', 'Ball', 'yellow'),
    attach('Screw it on at the top.', 'c3', 'screw', 'top'),
    take('Glue a black rectangle on the right.', 'c4', 'Rectangle', 'glue', 'right'),
    paint('Paint a ball blue.', 'c5', 'Ball', 'blue'),
    attach('Glue the blue ball underneath.', 'c5', 'glue', 'bottom'),
    ship("That's finished, send the workpiece to shipping."),
  ],
  [
    paint('Lackiere eine Kugel weiß.', 'c1', 'Ball', 'white'),
    attach('Kleb die weiße Kugel auf das Werkstück.', 'c1', 'glue'),
    paint('Mach bitte ein Rechteck rot.', 'c2', 'Rectangle', 'red'),
    attach('Schraub das rote rechts an.', 'c2', 'screw', 'right'),
    paint('Ich brauche eine gelbe Kugel.', 'c3', 'Ball', 'yellow'),
    attach('Schraub die gelbe Kugel oben dran.', 'c3', 'screw', 'top'),
    take('Kleb ein schwarzes Rechteck rechts daneben.', 'c4', 'Rectangle', 'glue', 'right'),
    paint('Und jetzt eine Kugel blau lackieren.', 'c5', 'Ball', 'blue'),
    attach('Die blaue Kugel drunter kleben.', 'c5', 'glue', 'bottom'),
    ship('Verschick das fertige Werkstück.'),
  ],
);

/** The plans in the order each language's session builds them. */
export const THIRD_PARTICIPANT: Readonly<Record<Lang, readonly StudyPlan[]>> = {
  en: [hook, stairs, zigzag],
  de: [stairs, zigzag, hook],
};

/** What the worker picks when the dialogue asks how to attach ("Kleber oder Schrauben?"). */
const METHOD_WORD = { en: { glue: 'glue', screw: 'screws' }, de: { glue: 'Kleber', screw: 'Schrauben' } } as const;

/**
 * Says one request by push-to-talk (or types it), answers the dialogue's yes/no question with yes and its
 * question for the method with the meant one's button, and waits until the task it started has
 * ended as done. Resolves to that run's id; any other question, or a task that does not end as
 * done, fails.
 */
export async function sayRequest(
  page: Page,
  voice: VoicePage,
  req: StudyRequest,
  lang: Lang,
  how: 'speak' | 'type' = 'speak',
): Promise<string> {
  const before = (await voice.task(0).count()) ? await voice.task(0).getAttribute('data-run') : null;
  // The newest card is the first; the list is capped, so a new run is told by its id, not by a count.
  const fresh = before ? voice.task(0).and(page.locator(`:not([data-run="${before}"])`)) : voice.task(0);
  if (how === 'speak') await voice.speak(req.say);
  else await voice.type(req.say);
  for (;;) {
    await fresh.or(voice.answers()).first().waitFor();
    if (await fresh.count()) break;
    const kind = await voice.answers().getAttribute('data-kind');
    const asked = await voice.systemLines().count();
    if (kind === 'yes_no') await page.getByTestId('voice.yes').click();
    else if (kind === 'choice' && req.method)
      await voice
        .choices()
        .filter({ hasText: new RegExp(`^${METHOD_WORD[lang][req.method]}$`, 'i') })
        .click();
    else
      throw new Error(`"${req.say}": unexpected question (${kind}): ${await voice.systemLines().last().textContent()}`);
    await voice.systemLines().nth(asked).waitFor();
  }
  const run = (await fresh.getAttribute('data-run'))!;
  const card = page.locator(`[data-testid="voice.task"][data-run="${run}"]`);
  await card
    .and(page.locator('[data-state="done"], [data-state="failed"], [data-state="cancelled"]'))
    .waitFor({ timeout: 90_000 });
  const state = await card.getAttribute('data-state');
  if (state !== 'done') throw new Error(`"${req.say}": the task ended ${state}: ${await card.textContent()}`);
  return run;
}
