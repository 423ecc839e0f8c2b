// The dialogue manager's behaviour (thesis §5.2) on the MRK4.0 model: confidence bands (§5.2.3),
// further enquiry with validated answers (§5.2.4), grounding of "it"/"es" (§5.2.5), status speech
// during execution (§5.2.6), feedback records for learning (ch. 8), and purity of `step`.
import { beforeAll, describe, expect, it } from 'vitest';
import type { KnowledgeBase } from '@skillflow/core';
import type { TaskLibrary } from '@skillflow/core';
import {
  checkDialogueConfig,
  confidenceBand,
  expectsAnswer,
  initialDialogueState,
  step,
} from '../../../../packages/core/src/dialogue/manager.ts';
import { answer, Conversation, nluParse, utterance } from '../../../../packages/core/src/dialogue/testing.ts';
import { loadMrk40, loadMrk40WithoutTaskWords } from './mrk40.ts';
import type {
  DialogueContext,
  DialogueEffect,
  DialogueState,
  UtteranceRecord,
} from '../../../../packages/core/src/dialogue/types.ts';

let kb: KnowledgeBase;
let library: TaskLibrary;
let ctx: DialogueContext;
let plainCtx: DialogueContext;
beforeAll(async () => {
  ({ kb, library } = await loadMrk40());
  ctx = { kb, library };
  plainCtx = await loadMrk40WithoutTaskWords();
});

const starts = (effects: readonly DialogueEffect[]) =>
  effects.filter((e) => e.kind === 'start_task').map(({ task, args }) => ({ task, args }));
const records = (effects: readonly DialogueEffect[]): UtteranceRecord[] =>
  effects
    .filter((e): e is Extract<DialogueEffect, { kind: 'record_utterance' }> => e.kind === 'record_utterance')
    .map((e) => e.record);
const bringGold = (confidence: number, lang = 'en') =>
  lang === 'de'
    ? utterance('Bring mir das EdelGold B-', 'bring_object', confidence, [['EdelGold B-', 'EdelGold B-']], 'de')
    : utterance('Please bring me the EdelGold B-', 'bring_object', confidence, [['EdelGold B-', 'EdelGold B-']]);

function deepFreeze<T>(value: T): T {
  if (value && typeof value === 'object' && !Object.isFrozen(value)) {
    Object.freeze(value);
    for (const v of Object.values(value)) deepFreeze(v);
  }
  return value;
}

describe('confidence bands (§5.2.3)', () => {
  it('acts at once from 80 % on, without a question, and says what it will do', () => {
    for (const confidence of [0.8, 0.97]) {
      const r = step(initialDialogueState(), bringGold(confidence), ctx);
      expect(r.replies).toEqual([{ key: 'task_will', lang: 'en', text: "I'll bring EdelGold B- to your workplace." }]);
      expect(starts(r.effects)).toEqual([{ task: 'bring_object', args: { object: 'EdelGold B-' } }]);
      expect(r.effects[0]).toEqual({
        kind: 'start_task',
        request: 1,
        task: 'bring_object',
        args: { object: 'EdelGold B-' },
      });
      expect(records(r.effects).map((x) => x.outcome)).toEqual(['started']);
      expect(r.state.phase).toBe('idle');
    }
  });

  it('between 50 % and 80 % says what it understood and starts after a yes', () => {
    const c = new Conversation(ctx);
    const r = c.send(bringGold(0.65));
    expect(r.replies).toEqual([
      { key: 'confirm_will', lang: 'en', text: 'Shall I bring EdelGold B- to your workplace?' },
    ]);
    expect(r.effects).toEqual([]);
    expect(c.state.phase).toBe('confirming_intent');
    expect(expectsAnswer(c.state)).toBe(true);
    const yes = c.send(answer("Yes, that's right"));
    expect(starts(yes.effects)).toEqual([{ task: 'bring_object', args: { object: 'EdelGold B-' } }]);
    expect(records(yes.effects)[0]).toMatchObject({
      request: 1,
      outcome: 'started',
      answers: [{ turn: 2, text: "Yes, that's right", question: 'confirmation', accepted: true }],
    });
    expect(c.state.phase).toBe('idle');
  });

  it('exactly 50 % is still asked about', () => {
    expect(step(initialDialogueState(), bringGold(0.5), ctx).state.phase).toBe('confirming_intent');
  });

  it('between 50 % and 80 % drops the intent after a no', () => {
    const c = new Conversation(ctx);
    c.send(bringGold(0.7));
    const no = c.send(answer('No, not correct'));
    expect(no.replies.map((x) => x.key)).toEqual(['denied']);
    expect(starts(no.effects)).toEqual([]);
    expect(records(no.effects).map((x) => x.outcome)).toEqual(['denied']);
    expect(c.state.phase).toBe('idle');
    expect(c.state.pending).toBeNull();
  });

  it('accepts German yes and no', () => {
    const yes = new Conversation(ctx, initialDialogueState('de'));
    expect(yes.send(bringGold(0.6, 'de')).replies[0]!.text).toBe('Soll ich EdelGold B- zu Ihrem Arbeitsplatz bringen?');
    expect(starts(yes.send(answer('ja, genau', 'de')).effects)).toHaveLength(1);
    const no = new Conversation(ctx, initialDialogueState('de'));
    no.send(bringGold(0.6, 'de'));
    const r = no.send(answer('nein', 'de'));
    expect(r.replies).toEqual([
      { key: 'denied', lang: 'de', text: 'Gut, dann nicht. Bitte sagen Sie noch einmal, was Sie möchten.' },
    ]);
    expect(starts(r.effects)).toEqual([]);
  });

  it('asks again for yes or no, and gives up after three unclear answers', () => {
    const c = new Conversation(ctx);
    c.send(bringGold(0.6));
    expect(c.send(answer('hmm')).replies[0]!.text).toBe('Please answer yes or no: "please bring me the EdelGold B-"?');
    c.send(answer('what?'));
    const last = c.send(answer('banana'));
    expect(last.replies.map((x) => x.key)).toEqual(['gave_up_confirm']);
    expect(records(last.effects)[0]).toMatchObject({
      outcome: 'gave_up',
      answers: [{ accepted: false }, { accepted: false }, { accepted: false }],
    });
    expect(c.state.phase).toBe('idle');
  });

  it('below 50 % asks to rephrase and remembers nothing', () => {
    for (const input of [bringGold(0.3), utterance('mumble', null, 0)]) {
      const r = step(initialDialogueState(), input, ctx);
      expect(r.replies).toEqual([
        { key: 'rephrase', lang: 'en', text: 'Sorry, I did not understand that. Could you say it in other words?' },
      ]);
      expect(starts(r.effects)).toEqual([]);
      expect(records(r.effects).map((x) => x.outcome)).toEqual(['rephrase']);
      expect(r.state.phase).toBe('idle');
    }
    expect(step(initialDialogueState('de'), bringGold(0.2, 'de'), ctx).replies[0]!.text).toBe(
      'Entschuldigung, das habe ich nicht verstanden. Können Sie es anders formulieren?',
    );
  });

  it('confirms a clear winner below 50 % instead of refusing it (thesis §7.5: glue_objects 0.45, runner-up 0.005)', () => {
    const text = 'Glue a Crystalclear 45mm cover glass to my current workpiece.';
    const clear = {
      ...nluParse(text, 'glue_objects', 0.45, [['Crystalclear 45mm', 'Crystalclear 45mm']]),
      ranking: [
        { name: 'glue_objects', confidence: 0.45 },
        { name: 'bring_object', confidence: 0.005 },
      ],
    };
    const c = new Conversation(ctx);
    c.send({ kind: 'task_event', event: { type: 'completed', task: 'bring_object', objects: ['EdelGold B-'] } });
    const r = c.send({ kind: 'utterance', text, lang: 'en', parse: clear });
    expect(confidenceBand(clear)).toBe('confirm');
    expect(r.state.phase).toBe('confirming_intent');
    expect(r.replies.at(-1)!.text).toBe('Shall I glue Crystalclear 45mm to EdelGold B-?');
    expect(starts(c.send(answer('yes')).effects)).toEqual([
      { task: 'glue_objects', args: { part: 'Crystalclear 45mm', workpiece: 'EdelGold B-' } },
    ]);
    // The same 0.45 with a close runner-up, or below the floor, is still refused.
    const close = {
      ...clear,
      ranking: [
        { name: 'glue_objects', confidence: 0.45 },
        { name: 'bring_object', confidence: 0.3 },
      ],
    };
    expect(confidenceBand(close)).toBe('rephrase');
    const low = {
      ...clear,
      intent: { name: 'glue_objects', confidence: 0.2 },
      ranking: [
        { name: 'glue_objects', confidence: 0.2 },
        { name: 'bring_object', confidence: 0.001 },
      ],
    };
    expect(confidenceBand(low)).toBe('rephrase');
    expect(confidenceBand(clear, { clearWinnerRatio: 0, clearWinnerMargin: 0 })).toBe('rephrase');
    // Margin-aware (issue 17): 0.496 for the only plausible intent, far ahead of the rest, is confirmed too.
    const ahead = {
      ...clear,
      intent: { name: 'glue_objects', confidence: 0.496 },
      ranking: [
        { name: 'glue_objects', confidence: 0.496 },
        { name: 'bring_object', confidence: 0.12 },
      ],
    };
    expect(confidenceBand(ahead)).toBe('confirm');
    expect(confidenceBand(ahead, { clearWinnerMargin: 0 })).toBe('rephrase');
    // A runner-up that cannot take what was said does not count: a parse naming a cover glass and a
    // colour-free task list only leaves the intents whose tasks take an object.
    expect(
      confidenceBand(
        { ...ahead, ranking: [...ahead.ranking.slice(0, 1), { name: 'bring_object', confidence: 0.3 }] },
        {},
        (n) => n !== 'bring_object',
      ),
    ).toBe('confirm');
  });

  it('takes its thresholds from the configuration', () => {
    const strict: DialogueContext = { ...ctx, config: { actThreshold: 0.95, confirmThreshold: 0.9 } };
    expect(step(initialDialogueState(), bringGold(0.93), strict).state.phase).toBe('confirming_intent');
    expect(step(initialDialogueState(), bringGold(0.85), strict).replies[0]!.key).toBe('rephrase');
    expect(checkDialogueConfig({ actThreshold: 0.7, confirmThreshold: 0.8 }).ok).toBe(false);
    expect(checkDialogueConfig({ maxAttempts: 0 }).ok).toBe(false);
    expect(checkDialogueConfig({}).ok).toBe(true);
  });

  it('refuses intents that are no callable task', () => {
    const r = step(initialDialogueState(), utterance('move the housing', 'move_object', 0.95), ctx);
    expect(r.replies.map((x) => x.key)).toEqual(['unknown_task']);
    expect(records(r.effects)[0]!.outcome).toBe('unknown_task');
  });
});

describe('further enquiry (§5.2.4) and validated answers (§5.2.3)', () => {
  it('asks for a missing parameter by its label and starts with the answer', () => {
    const c = new Conversation(ctx);
    const r = c.send(utterance('I need something', 'bring_object', 0.9));
    expect(r.replies).toEqual([{ key: 'ask_object', lang: 'en', text: 'Which object?' }]);
    expect(c.state).toMatchObject({ phase: 'asking_parameter', pending: { task: 'bring_object', asking: 'object' } });
    const a = c.send(answer('the precise clockwork please'));
    expect(starts(a.effects)).toEqual([{ task: 'bring_object', args: { object: 'Precise Clock A3' } }]);
    expect(records(a.effects)[0]).toMatchObject({
      text: 'I need something',
      outcome: 'started',
      answers: [{ text: 'the precise clockwork please', question: 'object', accepted: true }],
    });
  });

  it('asks in German when the worker speaks German', () => {
    const c = new Conversation(ctx, initialDialogueState('de'));
    expect(c.send(utterance('Prüfe bitte', 'inspect_object', 0.9, [], 'de')).replies[0]!.text).toBe(
      'Was soll ich als Objekt nehmen?',
    );
    // German inflection: "das goldene Gehäuse" is the synonym "goldenes Gehäuse".
    expect(starts(c.send(answer('das goldene Gehäuse', 'de')).effects)).toEqual([
      { task: 'inspect_object', args: { object: 'EdelGold B-' } },
    ]);
  });

  it('uses the enquiry label of the parameter and lists the few possible answers', () => {
    const c = new Conversation(ctx);
    expect(c.send(utterance('send this off', 'ship_object', 0.9)).replies.map((x) => x.text)).toEqual([
      'Which finished watch? (Watch 0815)',
    ]);
    const labelled = new Conversation(
      { ...ctx, config: { labels: { de: { 'finished watch': 'fertige Uhr' } } } },
      initialDialogueState('de'),
    );
    expect(labelled.send(utterance('verschicke bitte', 'ship_object', 0.9, [], 'de')).replies[0]!.text).toBe(
      'Was soll ich als fertige Uhr nehmen? (Uhr 0815)',
    );
  });

  it('refuses a location as the answer to an object question, and asks again', () => {
    const c = new Conversation(ctx);
    c.send(utterance('please ship', 'ship_object', 0.9));
    const r = c.send(answer('the shipping station'));
    expect(r.replies.map((x) => x.text)).toEqual([
      'Shipping is a place, not a finished watch.',
      'Which finished watch? (Watch 0815)',
    ]);
    expect(r.effects).toEqual([]);
    expect(c.state.pending).toMatchObject({ asking: 'x', attempts: 1 });
  });

  it("refuses an object that violates the concepts with initialize's message (a housing is no finished watch)", () => {
    const c = new Conversation(ctx);
    c.send(utterance('please ship', 'ship_object', 0.9));
    const r = c.send(answer('the EdelGold B-'));
    expect(r.replies.map((x) => x.text)).toEqual([
      "'EdelGold B-' cannot be used as the finished watch.",
      'Which finished watch? (Watch 0815)',
    ]);
    const ok = c.send(answer('the finished watch'));
    expect(starts(ok.effects)).toEqual([{ task: 'ship_object', args: { x: 'Watch 0815' } }]);
    expect(records(ok.effects)[0]!.answers.map((a) => [a.accepted, a.refusal])).toEqual([
      [false, 'constraint_violated'],
      [true, undefined],
    ]);
  });

  it('says in German why an object does not fit', () => {
    const c = new Conversation(ctx, initialDialogueState('de'));
    c.send(utterance('verschicke bitte', 'ship_object', 0.9, [], 'de'));
    expect(c.send(answer('EdelGold B-', 'de')).replies[0]!.text).toBe(
      '„EdelGold B-“ kann nicht als fertige Uhr verwendet werden.',
    );
  });

  it('checks the entities of the utterance too: a housing to be shipped is refused and asked for', () => {
    const c = new Conversation(ctx);
    const r = c.send(utterance('ship the EdelGold B-', 'ship_object', 0.9, [['EdelGold B-', 'EdelGold B-']]));
    expect(r.replies.map((x) => x.text)).toEqual([
      "'EdelGold B-' cannot be used as the finished watch.",
      'Which finished watch? (Watch 0815)',
    ]);
    expect(starts(r.effects)).toEqual([]);
    expect(c.state.pending!.args).toEqual({});
  });

  it("assigns two object entities by the parameters' concepts, not by their order", () => {
    const r = step(
      initialDialogueState(),
      utterance('screws for the Precise Clock A3 in the EdelSilver C', 'bring_matching_screws', 0.9, [
        ['Precise Clock A3', 'Precise Clock A3'],
        ['EdelSilver C', 'EdelSilver C'],
      ]),
      ctx,
    );
    expect(starts(r.effects)).toEqual([
      { task: 'bring_matching_screws', args: { housing: 'EdelSilver C', clockwork: 'Precise Clock A3' } },
    ]);
  });

  it('does not take the same object for two parameters', () => {
    const c = new Conversation(ctx);
    c.send(
      utterance('glue the Crystalclear 45mm onto something', 'glue_objects', 0.9, [
        ['Crystalclear 45mm', 'Crystalclear 45mm'],
      ]),
    );
    expect(c.said).toEqual(['Which workpiece? (EdelGold B-, EdelSilver C or Crystalclear 40mm)']);
    expect(c.talk(answer('the Crystalclear 45mm'))).toEqual([
      'I am already using Crystalclear 45mm for this task.',
      'Which workpiece? (EdelGold B-, EdelSilver C or Crystalclear 40mm)',
    ]);
    expect(starts(c.send(answer('EdelSilver C')).effects)).toEqual([
      { task: 'glue_objects', args: { part: 'Crystalclear 45mm', workpiece: 'EdelSilver C' } },
    ]);
  });

  it("confirms a request with several arguments in the task's own words", () => {
    const c = new Conversation(ctx);
    const r = c.send(
      utterance('glue glass on gold', 'glue_objects', 0.7, [
        ['glass', 'Crystalclear 45mm'],
        ['gold', 'EdelGold B-'],
      ]),
    );
    expect(r.replies[0]!.text).toBe('Shall I glue Crystalclear 45mm to EdelGold B-?');
    // A task without words in the vocabulary is confirmed in its own sentence.
    const plain = new Conversation(plainCtx);
    expect(
      plain.send(
        utterance('glue glass on gold', 'glue_objects', 0.7, [
          ['glass', 'Crystalclear 45mm'],
          ['gold', 'EdelGold B-'],
        ]),
      ).replies[0]!.text,
    ).toBe('I understood: "glue the Crystalclear 45mm to the EdelGold B-". Is that right?');
  });

  it('says it did not catch an answer it cannot read, and gives up politely after three', () => {
    const c = new Conversation(ctx);
    c.send(utterance('please ship', 'ship_object', 0.9));
    expect(c.send(answer('banana')).replies.map((x) => x.text)).toEqual([
      'Sorry, I did not catch which finished watch you mean.',
      'Which finished watch? (Watch 0815)',
    ]);
    c.send(answer('the Kuka cell'));
    const last = c.send(answer('the brown leather band'));
    expect(last.replies.map((x) => x.key)).toEqual(['issue_constraint', 'gave_up']);
    expect(last.replies[1]!.text).toBe(
      'Sorry, I could not work out the finished watch, so I have dropped the request.',
    );
    expect(records(last.effects)[0]).toMatchObject({ outcome: 'gave_up', task: 'ship_object' });
    expect(records(last.effects)[0]!.answers.map((a) => a.refusal)).toEqual([
      'not_understood',
      'wrong_type',
      'constraint_violated',
    ]);
    expect(c.state.phase).toBe('idle');
  });

  it('can be cancelled while it asks', () => {
    const c = new Conversation(ctx);
    c.send(utterance('please ship', 'ship_object', 0.9));
    const r = c.send(answer('never mind'));
    expect(r.replies.map((x) => x.key)).toEqual(['never_mind']);
    expect(records(r.effects)[0]!.outcome).toBe('cancelled');
    const d = new Conversation(ctx, initialDialogueState('de'));
    d.send(utterance('verschicke bitte', 'ship_object', 0.9, [], 'de'));
    expect(d.send({ kind: 'cancel' }).replies[0]!.text).toBe('In Ordnung, ich habe das abgebrochen.');
  });

  it('lets a new request replace an open question', () => {
    const c = new Conversation(ctx);
    c.send(utterance('please ship', 'ship_object', 0.9));
    const r = c.send(bringGold(0.9));
    expect(starts(r.effects)).toEqual([{ task: 'bring_object', args: { object: 'EdelGold B-' } }]);
    expect(records(r.effects).map((x) => [x.task, x.outcome])).toEqual([
      ['ship_object', 'superseded'],
      ['bring_object', 'started'],
    ]);
  });

  it('speaks the reason before any robot moves when the task cannot be done (simulation)', () => {
    const moved = kb.fork();
    moved.setProperty('EdelGold B-', 'location', 'KukaCell');
    const r = step(initialDialogueState(), bringGold(0.95), { kb: moved, library });
    expect(starts(r.effects)).toEqual([]);
    expect(r.replies).toHaveLength(1);
    expect(r.replies[0]!.key).toBe('not_possible');
    expect(r.replies[0]!.text).toMatch(/^That is not possible: The EdelGold B- is not in stock, it is at Kuka/);
    expect(records(r.effects)[0]!.outcome).toBe('not_possible');
    // Without simulation the dialogue leaves it to the executor.
    expect(
      starts(
        step(initialDialogueState(), bringGold(0.95), { kb: moved, library, config: { simulate: false } }).effects,
      ),
    ).toHaveLength(1);
  });
});

describe('grounding of the last object (§5.2.5)', () => {
  it('"it" is the object the last interaction was with', () => {
    const c = new Conversation(ctx);
    c.send(bringGold(0.9));
    const r = c.send(utterance('Now inspect it', 'inspect_object', 0.9));
    expect(starts(r.effects)).toEqual([{ task: 'inspect_object', args: { object: 'EdelGold B-' } }]);
    // The summary names what "it" was taken for.
    expect(r.replies.map((x) => x.text)).toEqual(["I'll inspect EdelGold B-."]);
    expect(records(r.effects)[0]!.grounded).toEqual([{ parameter: 'object', value: 'EdelGold B-', via: 'pronoun' }]);
  });

  it('"es" in German', () => {
    const c = new Conversation(ctx, initialDialogueState('de'));
    c.send(bringGold(0.9, 'de'));
    const r = c.send(utterance('Prüfe es auf Kratzer', 'inspect_object', 0.9, [], 'de'));
    expect(starts(r.effects)).toEqual([{ task: 'inspect_object', args: { object: 'EdelGold B-' } }]);
    expect(r.replies).toEqual([{ key: 'task_will', lang: 'de', text: 'Ich werde EdelGold B- prüfen.' }]);
  });

  it('the formal German "Sie" is no pronoun', () => {
    const c = new Conversation(ctx, initialDialogueState('de'));
    c.send(bringGold(0.9, 'de'));
    expect(c.send(utterance('Prüfen Sie bitte', 'inspect_object', 0.9, [], 'de')).replies.map((x) => x.key)).toEqual([
      'ask_object',
    ]);
  });

  it('only an object that fits: "ship it" after a housing asks which watch', () => {
    const c = new Conversation(ctx);
    c.send(bringGold(0.9));
    const r = c.send(utterance('ship it', 'ship_object', 0.9));
    expect(starts(r.effects)).toEqual([]);
    expect(r.replies.map((x) => x.text)).toEqual(['Which finished watch? (Watch 0815)']);
  });

  it('"that one" answers an enquiry too; the robots\' last object counts', () => {
    const c = new Conversation(ctx);
    c.send(bringGold(0.9));
    c.send({
      kind: 'task_event',
      event: { type: 'completed', request: 1, task: 'bring_object', objects: ['Precise Clock B5'] },
    });
    expect(c.state.memory.objects.slice(0, 2)).toEqual(['Precise Clock B5', 'EdelGold B-']);
    c.send(utterance('check something', 'inspect_object', 0.9));
    const r = c.send(answer('that one'));
    expect(starts(r.effects)).toEqual([{ task: 'inspect_object', args: { object: 'Precise Clock B5' } }]);
    expect(r.replies.map((x) => x.text)).toEqual(["I'll inspect Precise Clock B5."]);
  });

  it('a named concept narrows the reference: "this housing"', () => {
    const c = new Conversation(ctx);
    c.send(bringGold(0.9));
    c.send(utterance('I need a Precise Clock A3', 'bring_object', 0.9, [['Precise Clock A3', 'Precise Clock A3']]));
    const r = c.send(utterance('please inspect this housing', 'inspect_object', 0.9));
    expect(starts(r.effects)).toEqual([{ task: 'inspect_object', args: { object: 'EdelGold B-' } }]);
  });
});

describe('status speech during execution (§5.2.6)', () => {
  it("announces start, duration, robots coming near, progress, the task's own speech and the end", () => {
    const c = new Conversation(ctx);
    c.send(bringGold(0.9));
    const said = (event: Parameters<Conversation['send']>[0]) => c.send(event).replies.map((r) => r.text);
    expect(
      said({ kind: 'task_event', event: { type: 'started', request: 1, task: 'bring_object', estimatedSeconds: 300 } }),
    ).toEqual(['It will take about 5 minutes.']);
    expect(
      said({ kind: 'task_event', event: { type: 'say', request: 1, text: 'I am bringing you the EdelGold B-.' } }),
    ).toEqual(['I am bringing you the EdelGold B-.']);
    expect(
      said({
        kind: 'task_event',
        event: { type: 'approaching', request: 1, robot: 'MobiPick_1', location: 'Workplace' },
      }),
    ).toEqual(['Attention: MobiPick_1 is about to move to Workplace, near you.']);
    expect(
      said({ kind: 'task_event', event: { type: 'progress', request: 1, task: 'bring_object', remainingSeconds: 50 } }),
    ).toEqual(['Status of bring EdelGold B- to your workplace: about 1 minute left.']);
    expect(c.state.active).toHaveLength(1);
    expect(said({ kind: 'task_event', event: { type: 'completed', request: 1, task: 'bring_object' } })).toEqual([
      'Done: EdelGold B- is at your workplace.',
    ]);
    expect(c.state.active).toEqual([]);
  });

  it('short tasks get no duration; failures are spoken with their reason, in German too', () => {
    const c = new Conversation(ctx, initialDialogueState('de'));
    c.send(bringGold(0.9, 'de'));
    expect(
      c.send({ kind: 'task_event', event: { type: 'started', request: 1, task: 'bring_object', estimatedSeconds: 20 } })
        .replies,
    ).toEqual([]);
    expect(c.send({ kind: 'task_event', event: { type: 'approaching', robot: 'Mavic2_1' } }).replies[0]!.text).toBe(
      'Achtung: Mavic2_1 bewegt sich gleich in Ihre Nähe.',
    );
    // The executor's own English reason is never spoken to a German worker.
    const failed = c.send({
      kind: 'task_event',
      event: { type: 'failed', request: 1, task: 'bring_object', reason: 'MobiPick_1: grab at Storage: error' },
    });
    expect(failed.replies[0]!.text).toBe('Leider hat „EdelGold B- zu Ihrem Arbeitsplatz bringen“ nicht geklappt.');
    expect(c.state.active).toEqual([]);
  });
});

describe('learning from use (ch. 8)', () => {
  it('records the feedback button on the last started request', () => {
    const c = new Conversation(ctx);
    c.send(bringGold(0.9));
    const r = c.send({ kind: 'feedback', correct: false });
    expect(r.replies.map((x) => x.key)).toEqual(['feedback_sorry']);
    expect(r.effects).toHaveLength(1);
    expect(r.effects[0]).toMatchObject({
      kind: 'record_utterance',
      record: {
        request: 1,
        text: 'Please bring me the EdelGold B-',
        outcome: 'started',
        task: 'bring_object',
        feedback: false,
      },
    });
    expect(records(r.effects)[0]!.parse).toEqual(
      nluParse('Please bring me the EdelGold B-', 'bring_object', 0.9, [['EdelGold B-', 'EdelGold B-']]),
    );
    expect(c.state.history.at(-1)!.feedback).toBe(false);
    expect(c.send({ kind: 'feedback', correct: true, request: 1 }).replies[0]!.text).toBe(
      'Thank you for the feedback.',
    );
  });

  it('has nothing to record before anything started', () => {
    const r = step(initialDialogueState(), { kind: 'feedback', correct: true }, ctx);
    expect(r.effects).toEqual([]);
    expect(r.replies.map((x) => x.key)).toEqual(['feedback_nothing']);
  });
});

describe('a pure state machine', () => {
  it('never changes the state it is given, and a state survives JSON', () => {
    const c = new Conversation(ctx);
    c.send(bringGold(0.9));
    c.send(utterance('please ship', 'ship_object', 0.9));
    const frozen: DialogueState = deepFreeze(JSON.parse(JSON.stringify(c.state)) as DialogueState);
    expect(frozen).toEqual(c.state);
    const a = step(frozen, answer('the watch'), ctx);
    const b = step(frozen, answer('the watch'), ctx);
    expect(a).toEqual(b);
    expect(starts(a.effects)).toEqual([{ task: 'ship_object', args: { x: 'Watch 0815' } }]);
  });

  it('keeps the memory and the history bounded', () => {
    let state = initialDialogueState();
    const small: DialogueContext = { ...ctx, config: { memorySize: 2, historySize: 3 } };
    for (const id of ['EdelGold B-', 'EdelSilver C', 'Precise Clock A3', 'Precise Clock B5']) {
      state = step(state, utterance(`bring me the ${id}`, 'bring_object', 0.9, [[id, id]]), small).state;
    }
    expect(state.memory.objects).toEqual(['Precise Clock B5', 'Precise Clock A3']);
    expect(state.history.map((r) => r.request)).toEqual([2, 3, 4]);
  });
});
