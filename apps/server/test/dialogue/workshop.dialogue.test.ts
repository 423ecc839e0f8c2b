// The dialogue on the workshop scenario (thesis ch. 8, issues 11 and 17), step by step with hand-made
// parses: descriptions and any-of references, type checks before questions, the first part needing
// no direction (from the model), the session's language throughout, small talk, the worker's own
// steps and the task model's texts in German.
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import type { KnowledgeBase, TaskLibrary } from '@skillflow/core';
import { initialDialogueState } from '../../../../packages/core/src/dialogue/manager.ts';
import { modelSpeech, readBack } from '../../../../packages/core/src/dialogue/modelText.ts';
import { smallTalkOf } from '../../../../packages/core/src/dialogue/smallTalk.ts';
import { answer, Conversation, nluParse, utterance } from '../../../../packages/core/src/dialogue/testing.ts';
import type { DialogueContext, DialogueEffect } from '../../../../packages/core/src/dialogue/types.ts';
import { loadScenarioDir } from '../../src/scenario.ts';
import { REPO } from '../helpers.ts';

let kb: KnowledgeBase;
let library: TaskLibrary;
beforeAll(() => {
  const r = loadScenarioDir(join(REPO, 'models/workshop'));
  if (!r.ok) throw new Error(r.issues.map((i) => i.message).join('\n'));
  ({ kb, library } = r.value);
});

/** The workshop after some work: painted and attached parts, as the executor leaves them in the KB. */
function workshop(changes: readonly [string, string, string | number][] = []): DialogueContext {
  const k = kb.fork();
  for (const [id, p, v] of changes) k.setProperty(id, p, v);
  return { kb: k, library, workerLocation: 'Workbench' };
}

/** Ball 1 red and glued on as the first part. */
const firstPart: [string, string, string | number][] = [
  ['Ball 1', 'colour', 'red'],
  ['Ball 1', 'attached_to', 'Workpiece 1'],
  ['Ball 1', 'location', 'Workpiece 1'],
  ['Ball 1', 'method', 'glue'],
  ['Ball 1', 'grid_x', 0],
  ['Ball 1', 'grid_y', 0],
  ['Workpiece 1', 'last_part', 'Ball 1'],
  ['Workpiece 1', 'part_count', 1],
];

const starts = (effects: readonly DialogueEffect[]) =>
  effects.filter((e) => e.kind === 'start_task').map(({ task, args }) => ({ task, args }));

describe('references by description (issue 17)', () => {
  it('"the blue rectangle" is the one blue rectangle; the colour word describes it, the other is the new colour', () => {
    const c = new Conversation(workshop([['Rectangle 2', 'colour', 'blue']]));
    const text = 'paint the blue rectangle green';
    const r = c.send({
      kind: 'utterance',
      text,
      lang: 'en',
      parse: nluParse(text, 'paint_part', 0.95, [
        ['blue', 'blue', 'colour'],
        ['green', 'green', 'colour'],
      ]),
    });
    expect(starts(r.effects)).toEqual([{ task: 'paint_part', args: { part: 'Rectangle 2', colour: 'green' } }]);
    expect(c.said).toEqual(["I'll paint Rectangle 2 green."]);
  });

  it('"the red one" and German "die rote" need no noun', () => {
    const ctx = workshop([['Ball 3', 'colour', 'red']]);
    const en = new Conversation(ctx);
    const text = 'bring the red one over';
    expect(
      starts(
        en.send({
          kind: 'utterance',
          text,
          lang: 'en',
          parse: nluParse(text, 'bring_part', 0.9, [['red', 'red', 'colour']]),
        }).effects,
      ),
    ).toEqual([{ task: 'bring_part', args: { part: 'Ball 3' } }]);
    const de = new Conversation(ctx, initialDialogueState('de'));
    const satz = 'lackiere die rote blau';
    expect(
      starts(
        de.send({
          kind: 'utterance',
          text: satz,
          lang: 'de',
          parse: nluParse(
            satz,
            'paint_part',
            0.9,
            [
              ['rote', 'red', 'colour'],
              ['blau', 'blue', 'colour'],
            ],
            'de',
          ),
        }).effects,
      ),
    ).toEqual([{ task: 'paint_part', args: { part: 'Ball 3', colour: 'blue' } }]);
  });

  it('a description nothing fits is said back; two that differ are asked about', () => {
    const none = new Conversation(workshop());
    const text = 'paint the green ball red';
    none.send({
      kind: 'utterance',
      text,
      lang: 'en',
      parse: nluParse(text, 'paint_part', 0.95, [
        ['green', 'green', 'colour'],
        ['red', 'red', 'colour'],
      ]),
    });
    expect(none.said).toEqual(['I cannot find the green ball.', 'Which part?']);
    // Two red balls, one in the warehouse and one in the paint shop: which one?
    const two = new Conversation(
      workshop([
        ['Ball 1', 'colour', 'red'],
        ['Ball 2', 'colour', 'red'],
        ['Ball 2', 'location', 'PaintShop'],
      ]),
    );
    const again = 'bring the red ball';
    two.send({
      kind: 'utterance',
      text: again,
      lang: 'en',
      parse: nluParse(again, 'bring_part', 0.95, [['red', 'red', 'colour']]),
    });
    expect(two.said[0]).toBe('Did you mean Ball 1 or Ball 2? Please name one.');
  });

  it('a name said with a property it no longer has is refused: a painted ball is no "black ball 1"', () => {
    const c = new Conversation(workshop([['Ball 1', 'colour', 'red']]));
    const text = 'paint the black ball 1 white';
    c.send({
      kind: 'utterance',
      text,
      lang: 'en',
      parse: nluParse(text, 'paint_part', 0.95, [
        ['black', 'black', 'colour'],
        ['ball 1', 'Ball 1'],
        ['white', 'white', 'colour'],
      ]),
    });
    expect(c.said).toEqual(['Ball 1 is red, not black.', 'Which part?']);
  });

  it('"a ball" is chosen by the system: a free one (not attached, not worked with yet), and it says which', () => {
    const c = new Conversation(workshop(firstPart));
    const text = 'glue a ball to it';
    const r = c.send({
      kind: 'utterance',
      text,
      lang: 'en',
      parse: nluParse(text, 'attach_part', 0.95, [['glue', 'glue', 'method']]),
    });
    // Ball 1 is attached; the choice is Ball 2. Later parts need a direction: only the ones that work are offered.
    expect(r.state.pending?.args).toMatchObject({ part: 'Ball 2', method: 'glue' });
    expect(c.said).toEqual(['I will take Ball 2 as the part.', 'Which direction: left, right, top or bottom?']);
    const done = c.send(answer('left'));
    expect(starts(done.effects)).toEqual([
      { task: 'attach_part', args: { part: 'Ball 2', method: 'glue', direction: 'left' } },
    ]);
  });

  it('"one rectangle" is any rectangle, like "a rectangle": not the one handled last', () => {
    // Rectangle 1 was just painted and attached: "one rectangle" means a new one.
    const c = new Conversation(
      workshop([
        ...firstPart,
        ['Rectangle 1', 'colour', 'blue'],
        ['Rectangle 1', 'attached_to', 'Workpiece 1'],
        ['Rectangle 1', 'location', 'Workpiece 1'],
        ['Rectangle 1', 'grid_x', 0],
        ['Rectangle 1', 'grid_y', 1],
      ]),
    );
    c.send({ kind: 'task_event', event: { type: 'completed', task: 'attach_part', objects: ['Rectangle 1'] } });
    const text = 'paint one rectangle green';
    const r = c.send({
      kind: 'utterance',
      text,
      lang: 'en',
      parse: nluParse(text, 'paint_part', 0.95, [['green', 'green', 'colour']]),
    });
    expect(starts(r.effects)).toEqual([{ task: 'paint_part', args: { part: 'Rectangle 2', colour: 'green' } }]);
  });

  it('a description after a relation word says where, not what: "it" stays the part handled last', () => {
    const c = new Conversation(workshop(firstPart));
    c.send({ kind: 'task_event', event: { type: 'completed', task: 'paint_part', objects: ['Rectangle 1'] } });
    const text = 'screw it on above the ball';
    const r = c.send({
      kind: 'utterance',
      text,
      lang: 'en',
      parse: nluParse(text, 'attach_part', 0.95, [
        ['screw', 'screw', 'method'],
        ['above', 'top', 'direction'],
      ]),
    });
    expect(starts(r.effects)).toEqual([
      { task: 'attach_part', args: { part: 'Rectangle 1', method: 'screw', direction: 'top' } },
    ]);
  });

  it('"one of the balls", "eine der Kugeln": any of them', () => {
    const c = new Conversation(workshop(), initialDialogueState('de'));
    const text = 'lackiere eine der Kugeln gelb';
    expect(
      starts(
        c.send({
          kind: 'utterance',
          text,
          lang: 'de',
          parse: nluParse(text, 'paint_part', 0.9, [['gelb', 'yellow', 'colour']], 'de'),
        }).effects,
      ),
    ).toEqual([{ task: 'paint_part', args: { part: 'Ball 1', colour: 'yellow' } }]);
    expect(c.said).toEqual(['Ich werde Kugel 1 gelb lackieren.']);
  });
});

describe('what the model says the task needs (issue 17)', () => {
  it('the first part needs no direction; a later one is asked only for the directions still free', () => {
    const first = new Conversation(workshop());
    const text = 'glue Ball 1 to the workpiece';
    expect(
      starts(
        first.send({
          kind: 'utterance',
          text,
          lang: 'en',
          parse: nluParse(text, 'attach_part', 0.95, [
            ['glue', 'glue', 'method'],
            ['Ball 1', 'Ball 1'],
            ['the workpiece', 'Workpiece 1'],
          ]),
        }).effects,
      ),
    ).toEqual([{ task: 'attach_part', args: { part: 'Ball 1', method: 'glue' } }]);
    // A direction said for the first part changes nothing the task does: it is not passed on, nor said back.
    const onto = new Conversation(workshop());
    const said = 'glue Ball 1 onto the top';
    expect(
      starts(
        onto.send({
          kind: 'utterance',
          text: said,
          lang: 'en',
          parse: nluParse(said, 'attach_part', 0.95, [
            ['glue', 'glue', 'method'],
            ['Ball 1', 'Ball 1'],
            ['top', 'top', 'direction'],
          ]),
        }).effects,
      ),
    ).toEqual([{ task: 'attach_part', args: { part: 'Ball 1', method: 'glue' } }]);
    expect(onto.said).toEqual(["I'll glue Ball 1 to the workpiece."]);
    // Nor in the yes/no question of a sentence understood less surely.
    const unsure = new Conversation(workshop());
    unsure.send({
      kind: 'utterance',
      text: said,
      lang: 'en',
      parse: nluParse(said, 'attach_part', 0.6, [
        ['glue', 'glue', 'method'],
        ['Ball 1', 'Ball 1'],
        ['top', 'top', 'direction'],
      ]),
    });
    expect(unsure.said).toEqual(['Shall I glue Ball 1 to the workpiece?']);
    // Ball 1 at (0,0), Ball 2 right of it at (1,0): going left from Ball 2 would land on Ball 1.
    const later = new Conversation(
      workshop([
        ...firstPart,
        ['Ball 2', 'attached_to', 'Workpiece 1'],
        ['Ball 2', 'location', 'Workpiece 1'],
        ['Ball 2', 'grid_x', 1],
        ['Ball 2', 'grid_y', 0],
        ['Workpiece 1', 'last_part', 'Ball 2'],
        ['Workpiece 1', 'part_count', 2],
        ['Workpiece 1', 'head_x', 1],
      ]),
      initialDialogueState('de'),
    );
    const satz = 'schraub Kugel 3 an';
    later.send({
      kind: 'utterance',
      text: satz,
      lang: 'de',
      parse: nluParse(
        satz,
        'attach_part',
        0.95,
        [
          ['schraub', 'screw', 'method'],
          ['Kugel 3', 'Ball 3'],
        ],
        'de',
      ),
    });
    expect(later.said).toEqual(['Richtung: rechts, oben oder unten?']);
    // "links" is no option any more: refused with the reason, asked again.
    expect(later.talk(answer('links', 'de'))).toEqual(['links geht hier nicht.', 'Richtung: rechts, oben oder unten?']);
    expect(starts(later.send(answer('oben', 'de')).effects)).toEqual([
      { task: 'attach_part', args: { part: 'Ball 3', method: 'screw', direction: 'top' } },
    ]);
  });

  it('checks types before it asks anything: the workpiece is no part', () => {
    const c = new Conversation(workshop());
    const text = 'attach the workpiece';
    c.send({
      kind: 'utterance',
      text,
      lang: 'en',
      parse: nluParse(text, 'attach_part', 0.95, [['the workpiece', 'Workpiece 1']]),
    });
    expect(c.said[0]).toMatch(/Workpiece 1.*cannot be used as the part/);
    expect(c.said[1]).toBe('Which part?');
  });

  it('asks and answers in German with German words: labels, enum words, names', () => {
    const c = new Conversation(workshop(), initialDialogueState('de'));
    const text = 'lackiere Rechteck 1';
    c.send({
      kind: 'utterance',
      text,
      lang: 'de',
      parse: nluParse(text, 'paint_part', 0.95, [['Rechteck 1', 'Rectangle 1']], 'de'),
    });
    expect(c.said).toEqual(['Farbe: rot, blau, grün, gelb, schwarz oder weiß?']);
    const r = c.send(answer('rot', 'de'));
    expect(starts(r.effects)).toEqual([{ task: 'paint_part', args: { part: 'Rectangle 1', colour: 'red' } }]);
    expect(c.said).toEqual(['Ich werde Rechteck 1 rot lackieren.']);
    const how = new Conversation(workshop(firstPart), initialDialogueState('de'));
    const satz = 'befestige Kugel 2 links';
    how.send({
      kind: 'utterance',
      text: satz,
      lang: 'de',
      parse: nluParse(
        satz,
        'attach_part',
        0.95,
        [
          ['Kugel 2', 'Ball 2'],
          ['links', 'left', 'direction'],
        ],
        'de',
      ),
    });
    expect(how.said).toEqual(['Befestigung: Kleber oder Schrauben?']);
    expect(starts(how.send(answer('mit Schraube', 'de')).effects)).toEqual([
      { task: 'attach_part', args: { part: 'Ball 2', direction: 'left', method: 'screw' } },
    ]);
  });

  it('confirms 0.496 for the only plausible intent instead of asking to rephrase', () => {
    const c = new Conversation(workshop());
    const text = 'paint Ball 4 blue';
    const parse = {
      ...nluParse(text, 'paint_part', 0.496, [
        ['Ball 4', 'Ball 4'],
        ['blue', 'blue', 'colour'],
      ]),
      ranking: [
        { name: 'paint_part', confidence: 0.496 },
        { name: 'bring_part', confidence: 0.15 },
      ],
    };
    c.send({ kind: 'utterance', text, lang: 'en', parse });
    expect(c.said).toEqual(['Shall I paint Ball 4 blue?']);
    expect(starts(c.send(answer('yes')).effects)).toEqual([
      { task: 'paint_part', args: { part: 'Ball 4', colour: 'blue' } },
    ]);
  });
});

describe('small talk and follow-ups', () => {
  it('recognises greetings, thanks, corrections and "never mind" in both languages, fillers aside', () => {
    expect(smallTalkOf('Hello robot', 'en')).toBe('greeting');
    expect(smallTalkOf('Hello robot, can you hear me?', 'en')).toBe('greeting');
    expect(smallTalkOf('Hallo Roboter', 'de')).toBe('greeting');
    expect(smallTalkOf('thanks a lot', 'en')).toBe('thanks');
    expect(smallTalkOf("no, that's wrong", 'en')).toBe('correction');
    expect(smallTalkOf('das ist falsch', 'de')).toBe('correction');
    expect(smallTalkOf("doesn't matter", 'en')).toBe('never_mind');
    expect(smallTalkOf('ist egal', 'de')).toBe('never_mind');
    expect(smallTalkOf('is it there yet?', 'en')).toBe('progress');
    expect(smallTalkOf('ist es schon da?', 'de')).toBe('progress');
    expect(smallTalkOf('cancel that', 'en')).toBe('stop');
    expect(smallTalkOf('fertig', 'de')).toBe('done');
    expect(smallTalkOf('paint the ball red', 'en')).toBeNull();
    expect(smallTalkOf('hello, paint the ball red', 'en')).toBeNull();
  });

  it('"Hello robot" is the microphone check; "that\'s wrong" records the feedback and offers to stop the task', () => {
    const c = new Conversation(workshop());
    expect(c.talk(utterance('Hello robot', 'bring_part', 0.001))).toEqual(['Hello! I can hear you. What shall I do?']);
    c.send(
      utterance('paint Ball 2 red', 'paint_part', 0.95, [
        ['Ball 2', 'Ball 2'],
        ['red', 'red', 'colour'],
      ]),
    );
    const wrong = c.send(utterance("that's wrong", 'bring_part', 0.001));
    expect(wrong.replies.map((r) => r.text)).toEqual(['Sorry. Shall I cancel the task "paint Ball 2 red"?']);
    expect(wrong.effects).toEqual([
      expect.objectContaining({
        kind: 'record_utterance',
        record: expect.objectContaining({ text: 'paint Ball 2 red', feedback: false }),
      }),
    ]);
    const yes = c.send(answer('yes'));
    expect(yes.effects).toEqual([{ kind: 'cancel_task', request: 2 }]);
    expect(c.talk({ kind: 'task_event', event: { type: 'cancelled', request: 2, task: 'paint_part' } })).toEqual([
      'Cancelled: paint Ball 2 red.',
    ]);
  });

  it('"never mind" drops the open question; "doesn\'t matter" when nothing is open is just okay', () => {
    const c = new Conversation(workshop());
    c.send(utterance('paint it', 'paint_part', 0.95));
    expect(c.state.phase).toBe('asking_parameter');
    expect(c.talk(answer("doesn't matter"))).toEqual(['Okay, forget it.']);
    expect(c.state.phase).toBe('idle');
    expect(c.talk(utterance('never mind', 'bring_part', 0.001))).toEqual(['Okay.']);
  });
});

describe('during a run (issue 11)', () => {
  const paintBall2 = (c: Conversation, lang = 'en') =>
    c.send(
      lang === 'de'
        ? utterance(
            'lackiere Kugel 2 rot',
            'paint_part',
            0.95,
            [
              ['Kugel 2', 'Ball 2'],
              ['rot', 'red', 'colour'],
            ],
            'de',
          )
        : utterance('paint Ball 2 red', 'paint_part', 0.95, [
            ['Ball 2', 'Ball 2'],
            ['red', 'red', 'colour'],
          ]),
    );

  it('"is it there yet?" says the steps done, the robot and its action now, and the time left', () => {
    const c = new Conversation(workshop());
    paintBall2(c);
    expect(c.talk(utterance('is it there yet?', 'bring_part', 0.001))).toEqual([
      'Status of "paint Ball 2 red": it has not started yet.',
    ]);
    c.send({
      kind: 'task_event',
      event: {
        type: 'step',
        request: 1,
        task: 'paint_part',
        done: 2,
        total: 8,
        robot: 'Transporter',
        skill: 'move',
        location: 'PaintShop',
        remainingSeconds: 100,
      },
    });
    expect(c.talk(utterance('is it there yet?', 'bring_part', 0.001))).toEqual([
      'Status of "paint Ball 2 red": 2 of 8 steps done; Transporter is driving to Paint shop. About 2 minutes left.',
    ]);
    c.send({ kind: 'task_event', event: { type: 'completed', request: 1, task: 'paint_part', objects: ['Ball 2'] } });
    expect(c.talk(utterance('is it ready?', 'bring_part', 0.001))).toEqual(['Yes, that is done: Ball 2 is red now.']);
    // "it" is now the part the robots handled last.
    const next = c.send(utterance('bring it to me', 'bring_part', 0.95));
    expect(starts(next.effects)).toEqual([{ task: 'bring_part', args: { part: 'Ball 2' } }]);
  });

  it('speaks the worker\'s own step in the session\'s language, waits for "fertig", and says when it timed out', () => {
    const c = new Conversation(workshop(), initialDialogueState('de'));
    paintBall2(c, 'de');
    // A worker step as the executor announces it (the runs contract): the model's text, rendered with ids.
    const waiting = c.send({
      kind: 'task_event',
      event: {
        type: 'worker_step',
        request: 1,
        task: 'paint_part',
        run: 'r1',
        step: 's1',
        node: 'paint_part:tell',
        state: 'waiting',
        text: 'The Ball 2 is red now and on the workbench.',
        expects: 'done',
      },
    });
    expect(waiting.replies.map((r) => r.text)).toEqual([
      'Kugel 2 ist jetzt rot und liegt auf der Werkbank. Sagen Sie „fertig“, wenn Sie so weit sind.',
    ]);
    expect(c.talk(utterance('ist es schon da?', 'bring_part', 0.001, [], 'de'))).toEqual([
      'Stand von „Kugel 2 rot lackieren“: es wartet auf Sie. Kugel 2 ist jetzt rot und liegt auf der Werkbank.',
    ]);
    const done = c.send(utterance('fertig', 'bring_part', 0.001, [], 'de'));
    expect(done.effects).toEqual([{ kind: 'worker_step_done', run: 'r1', step: 's1' }]);
    expect(done.replies.map((r) => r.text)).toEqual(['Danke, ich mache weiter.']);
    expect(c.talk(utterance('fertig', 'bring_part', 0.001, [], 'de'))).toEqual(['Im Moment wartet nichts auf Sie.']);
    // A second step that nobody confirms in time.
    c.send({
      kind: 'task_event',
      event: {
        type: 'worker_step',
        request: 1,
        task: 'paint_part',
        run: 'r1',
        step: 's2',
        state: 'waiting',
        text: { en: 'Check the paint.', de: 'Prüfen Sie den Lack.' },
        expects: 'done',
      },
    });
    expect(
      c.talk({
        kind: 'task_event',
        event: {
          type: 'worker_step',
          request: 1,
          task: 'paint_part',
          run: 'r1',
          step: 's2',
          state: 'timed_out',
          text: '',
          expects: 'done',
        },
      }),
    ).toEqual([
      'Der Schritt wurde nicht rechtzeitig bestätigt, daher wartet „Kugel 2 rot lackieren“ auf eine Entscheidung.',
    ]);
    expect(c.state.workerSteps).toEqual([]);
  });

  it('a step that asks for an answer takes one of its options', () => {
    const c = new Conversation(workshop());
    paintBall2(c);
    expect(
      c.talk({
        kind: 'task_event',
        event: {
          type: 'worker_step',
          request: 1,
          task: 'paint_part',
          run: 'r1',
          step: 's1',
          state: 'waiting',
          text: { en: 'Is the paint even?' },
          expects: 'answer',
          options: ['yes', 'no'],
        },
      }),
    ).toEqual(['Is the paint even? (yes or no)']);
    expect(c.talk(utterance('done', 'bring_part', 0.001))).toEqual(['Please answer with yes or no.']);
    expect(c.send(utterance('no', 'bring_part', 0.001)).effects).toEqual([
      { kind: 'worker_step_done', run: 'r1', step: 's1', answer: 'no' },
    ]);
  });
});

describe("the task model's own texts in the worker's language", () => {
  it("reads the values back out of the executor's rendering and says the vocabulary's German text with German names and words", () => {
    expect(
      readBack('The {part} is {colour} now and on the workbench.', 'The Ball 2 is red now and on the workbench.'),
    ).toEqual(
      new Map([
        ['part', 'Ball 2'],
        ['colour', 'red'],
      ]),
    );
    expect(readBack('The {part} is {colour} now.', 'Starting paint part.')).toBeNull();
    const ref = { task: 'attach_part', text: 'There is already a part bottom of Ball 4 (cell 0, 0).' };
    expect(modelSpeech(library, kb, ref, 'de')).toBe('Auf der Seite unten von Kugel 4 ist schon ein Teil (Feld 0, 0).');
    expect(modelSpeech(library, kb, ref, 'en')).toBe('There is already a part bottom of Ball 4 (cell 0, 0).');
    // The executor's own sentences are no model text: nothing to say.
    expect(modelSpeech(library, kb, { task: 'paint_part', text: 'Starting paint part.' }, 'de')).toBeNull();
  });
});
