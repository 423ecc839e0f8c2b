// A near tie between two tasks is asked back (issue 12): "Soll ich … oder …?" in the worker's
// language with display names, and the answer ("the second", a task word, "ja" for the first, or
// an analysed answer) proceeds to that task. Hand-made parses on the workshop scenario, as an engine
// would rank them.
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import type { KnowledgeBase, NluParse, TaskLibrary } from '@skillflow/core';
import { initialDialogueState } from '../../../../packages/core/src/dialogue/manager.ts';
import { answer, Conversation, nluParse, type EntitySpec } from '../../../../packages/core/src/dialogue/testing.ts';
import type { DialogueContext } from '../../../../packages/core/src/dialogue/types.ts';
import { loadScenarioDir } from '../scenario.ts';

let kb: KnowledgeBase;
let library: TaskLibrary;
beforeAll(() => {
  const r = loadScenarioDir(join(new URL('../../../../models/workshop', import.meta.url).pathname));
  if (!r.ok) throw new Error(r.issues.map((i) => i.message).join('\n'));
  ({ kb, library } = r.value);
});

const ctx = (): DialogueContext => ({ kb: kb.fork(), library, workerLocation: 'Workbench' });

/** A parse ranking several intents, best first. */
function ranked(
  text: string,
  ranking: readonly [string, number][],
  entities: readonly EntitySpec[],
  lang = 'en',
): { kind: 'utterance'; text: string; lang: string; parse: NluParse } {
  const base = nluParse(text, ranking[0]![0], ranking[0]![1], entities, lang);
  const parse: NluParse = {
    ...base,
    entities: base.entities.map((e) => ({ ...e, confidence: 1 })),
    ranking: ranking.map(([name, confidence]) => ({ name, confidence })),
  };
  return { kind: 'utterance', text, lang, parse };
}

const tie = (lang: 'en' | 'de') =>
  lang === 'de'
    ? ranked(
        'jetzt Kugel 3 bitte',
        [
          ['bring_part', 0.45],
          ['paint_part', 0.38],
          ['attach_part', 0.05],
        ],
        [['Kugel 3', 'Ball 3']],
        'de',
      )
    : ranked(
        'now ball 3 please',
        [
          ['bring_part', 0.45],
          ['paint_part', 0.38],
          ['attach_part', 0.05],
        ],
        [['ball 3', 'Ball 3']],
      );

const started = (c: Conversation) =>
  c.effects.flatMap((e) => (e.kind === 'start_task' ? [{ task: e.task, args: e.args }] : []));

describe('asking back between two close tasks', () => {
  it('asks in German with display names and takes "das zweite" to the second task', () => {
    const c = new Conversation(ctx(), initialDialogueState('de'));
    const said = c.talk(tie('de'));
    expect(c.state.phase).toBe('choosing_intent');
    expect(said).toEqual(['Soll ich Kugel 3 zur Werkbank bringen oder Kugel 3 lackieren?']);
    c.talk(answer('das zweite', 'de'));
    // Painting needs its colour: the chosen task goes on with its own enquiry.
    expect(c.state.phase).toBe('asking_parameter');
    expect(c.state.pending).toMatchObject({ task: 'paint_part', args: { part: 'Ball 3' }, asking: 'colour' });
    c.talk(answer('grün', 'de'));
    expect(started(c)).toEqual([{ task: 'paint_part', args: { part: 'Ball 3', colour: 'green' } }]);
  });

  it('takes "the first one" and a plain "yes" to the first task', () => {
    for (const reply of ['the first one', 'yes']) {
      const c = new Conversation(ctx());
      expect(c.talk(tie('en'))).toEqual(['Shall I bring Ball 3 to the workbench or paint Ball 3?']);
      c.talk(answer(reply));
      expect(started(c), reply).toEqual([{ task: 'bring_part', args: { part: 'Ball 3' } }]);
      expect(c.state.phase).toBe('idle');
    }
  });

  it("takes a word of one task's phrase ('lackieren') to that task", () => {
    const c = new Conversation(ctx(), initialDialogueState('de'));
    c.talk(tie('de'));
    c.talk(answer('lackieren bitte', 'de'));
    expect(c.state.pending).toMatchObject({ task: 'paint_part', asking: 'colour' });
  });

  it('takes an analysed answer whose intent is one of the two', () => {
    const c = new Conversation(ctx());
    c.talk(tie('en'));
    const text = 'bring it to me';
    c.send({ kind: 'answer', text, lang: 'en', parse: nluParse(text, 'bring_part', 0.93) });
    expect(started(c)).toEqual([{ task: 'bring_part', args: { part: 'Ball 3' } }]);
  });

  it('drops the request on "nein" and asks again on an answer that picks neither', () => {
    const c = new Conversation(ctx(), initialDialogueState('de'));
    c.talk(tie('de'));
    expect(c.talk(answer('hm, keine Ahnung', 'de'))).toEqual([
      'Bitte sagen Sie, was ich tun soll: Kugel 3 zur Werkbank bringen oder Kugel 3 lackieren?',
    ]);
    expect(c.state.phase).toBe('choosing_intent');
    c.talk(answer('nein', 'de'));
    expect(c.state.phase).toBe('idle');
    expect(started(c)).toEqual([]);
    expect(c.state.history.at(-1)).toMatchObject({ outcome: 'denied', task: 'bring_part' });
  });

  it('does not ask when one task is clearly ahead', () => {
    const c = new Conversation(ctx());
    c.talk(
      ranked(
        'now ball 3 please',
        [
          ['bring_part', 0.86],
          ['paint_part', 0.1],
        ],
        [['ball 3', 'Ball 3']],
      ),
    );
    expect(started(c)).toEqual([{ task: 'bring_part', args: { part: 'Ball 3' } }]);
  });

  it('passes over a task that cannot take a value word of the utterance (a direction for shipping) without asking between two', () => {
    const c = new Conversation(ctx(), initialDialogueState('de'));
    const said = c.talk(
      ranked(
        'Kugel 9 oben dran',
        [
          ['ship_workpiece', 0.88],
          ['attach_part', 0.08],
          ['paint_part', 0.02],
        ],
        [
          ['Kugel 9', 'Ball 9'],
          ['oben', 'top', 'direction'],
        ],
        'de',
      ),
    );
    expect(c.state.phase).toBe('confirming_intent');
    expect(c.state.pending).toMatchObject({ task: 'attach_part', args: { part: 'Ball 9', direction: 'top' } });
    expect(said).toHaveLength(1);
    expect(said[0]).toBe('Soll ich Kugel 9 oben befestigen?');
  });
});

describe('what the utterance names rules out a task that cannot take it', () => {
  it('"Kugel 3 holen" is no request to ship a workpiece, however sure the engine is of that', () => {
    const c = new Conversation(ctx(), initialDialogueState('de'));
    const said = c.talk(
      ranked(
        'Kugel 3 holen',
        [
          ['ship_workpiece', 0.92],
          ['bring_part', 0.05],
          ['paint_part', 0.02],
        ],
        [['Kugel 3', 'Ball 3']],
        'de',
      ),
    );
    // Shipping takes a workpiece, not a ball: the request is read as the best task that takes it.
    expect(said).toEqual(['Soll ich Kugel 3 zur Werkbank bringen?']);
    expect(c.state.pending?.task).toBe('bring_part');
  });

  it('a task the worker names by its own words stays meant, and the object that does not fit is said', () => {
    const c = new Conversation(ctx(), initialDialogueState('de'));
    const said = c.talk(
      ranked(
        'Kugel 3 an den Kunden verschicken',
        [
          ['ship_workpiece', 0.92],
          ['bring_part', 0.05],
        ],
        [['Kugel 3', 'Ball 3']],
        'de',
      ),
    );
    expect(said[0]).toBe('„Kugel 3“ kann nicht als Werkstück verwendet werden.');
    expect(c.state.pending?.task).toBe('ship_workpiece');
  });
});
