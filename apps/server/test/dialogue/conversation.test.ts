// Thesis §7.5 "Possible Applications": the worker builds the customer's wristwatch (EdelGold B-
// housing, Precise Clock A3 clockwork, Crystalclear 45mm glass, brown leather band) with six
// sentences, from utterance to started task, on the MRK4.0 model (models/mrk40). The NLU results
// are written by hand, as an engine would return them: intent, confidence and entity spans.
import { beforeAll, describe, expect, it } from 'vitest';
import type { KnowledgeBase } from '@skillflow/core';
import type { TaskLibrary } from '@skillflow/core';
import { initialDialogueState } from '../../../../packages/core/src/dialogue/manager.ts';
import { Conversation, utterance } from '../../../../packages/core/src/dialogue/testing.ts';
import { loadMrk40 } from './mrk40.ts';
import type { DialogueEffect, UtteranceRecord } from '../../../../packages/core/src/dialogue/types.ts';

let kb: KnowledgeBase;
let library: TaskLibrary;
beforeAll(async () => {
  ({ kb, library } = await loadMrk40());
});

/** Runs the request, then lets the executor report start and end, as the server would. */
function request(c: Conversation, input: Parameters<Conversation['send']>[0], handled: readonly string[] = []) {
  const r = c.send(input);
  const start = r.effects.find((e) => e.kind === 'start_task');
  if (start) {
    c.send({ kind: 'task_event', event: { type: 'started', request: start.request, task: start.task } });
    c.send({
      kind: 'task_event',
      event: { type: 'completed', request: start.request, task: start.task, objects: handled },
    });
  }
  return r;
}

const startOf = (effects: readonly DialogueEffect[]) =>
  effects.filter((e) => e.kind === 'start_task').map(({ task, args }) => ({ task, args }));

describe('§7.5: building a wristwatch by voice', () => {
  it('starts the six tasks, grounding screws and workpiece in the discourse memory', () => {
    const c = new Conversation({ kb, library });

    // 1. "Please bring me the EdelGold B-" → Bring me Object EdelGold B-
    const r1 = request(
      c,
      utterance('Please bring me the EdelGold B-', 'bring_object', 0.94, [['EdelGold B-', 'EdelGold B-']]),
    );
    expect(startOf(r1.effects)).toEqual([{ task: 'bring_object', args: { object: 'EdelGold B-' } }]);
    expect(r1.replies.map((x) => x.text)).toEqual(["I'll bring EdelGold B- to your workplace."]);

    // 2. "I need a Precise Clock A3" → Bring me Precise Clock A3
    const r2 = request(
      c,
      utterance('I need a Precise Clock A3', 'bring_object', 0.91, [['Precise Clock A3', 'Precise Clock A3']]),
    );
    expect(startOf(r2.effects)).toEqual([{ task: 'bring_object', args: { object: 'Precise Clock A3' } }]);

    // 3. "Hand me the appropriate screws" → using the KB and the discourse memory: the housing and
    //    the clockwork are the last ones the robots worked with; the task finds the screws.
    const r3 = request(c, utterance('Hand me the appropriate screws', 'bring_matching_screws', 0.88), ['Screw M1.0x4']);
    expect(startOf(r3.effects)).toEqual([
      { task: 'bring_matching_screws', args: { housing: 'EdelGold B-', clockwork: 'Precise Clock A3' } },
    ]);
    // The summary says what the context words were taken for.
    expect(r3.replies.map((x) => x.text)).toEqual(["I'll bring the screws for EdelGold B- and Precise Clock A3."]);

    // 4. The worker screws the clockwork to the housing by hand.
    // 5. "Glue a Crystalclear 45mm cover glass to my current workpiece" → the workpiece is the housing.
    const r5 = request(
      c,
      utterance('Glue a Crystalclear 45mm cover glass to my current workpiece', 'glue_objects', 0.9, [
        ['Crystalclear 45mm', 'Crystalclear 45mm'],
      ]),
    );
    expect(startOf(r5.effects)).toEqual([
      { task: 'glue_objects', args: { part: 'Crystalclear 45mm', workpiece: 'EdelGold B-' } },
    ]);
    expect(r5.replies.map((x) => x.text)).toEqual(["I'll glue Crystalclear 45mm to EdelGold B-."]);

    // 6. "Supply me with a set of brown leather band" → Bring me Object brown leather band
    const r6 = request(
      c,
      utterance('Supply me with a set of brown leather band', 'bring_object', 0.86, [
        ['brown leather band', 'brown leather band'],
      ]),
    );
    expect(startOf(r6.effects)).toEqual([{ task: 'bring_object', args: { object: 'brown leather band' } }]);

    // 7. The worker attaches the band. 8. "Send the finished watch to the customer" → ship (inspection inside the task).
    const r8 = request(
      c,
      utterance('Send the finished watch to the customer', 'ship_object', 0.92, [['finished watch', 'Watch 0815']]),
    );
    expect(startOf(r8.effects)).toEqual([{ task: 'ship_object', args: { x: 'Watch 0815' } }]);

    // The whole conversation, as the server sees it: six starts, six learning records, in order.
    expect(startOf(c.effects)).toEqual([
      { task: 'bring_object', args: { object: 'EdelGold B-' } },
      { task: 'bring_object', args: { object: 'Precise Clock A3' } },
      { task: 'bring_matching_screws', args: { housing: 'EdelGold B-', clockwork: 'Precise Clock A3' } },
      { task: 'glue_objects', args: { part: 'Crystalclear 45mm', workpiece: 'EdelGold B-' } },
      { task: 'bring_object', args: { object: 'brown leather band' } },
      { task: 'ship_object', args: { x: 'Watch 0815' } },
    ]);
    const records = c.effects
      .filter((e): e is Extract<DialogueEffect, { kind: 'record_utterance' }> => e.kind === 'record_utterance')
      .map((e) => e.record);
    expect(records.map((r: UtteranceRecord) => [r.text, r.outcome])).toEqual([
      ['Please bring me the EdelGold B-', 'started'],
      ['I need a Precise Clock A3', 'started'],
      ['Hand me the appropriate screws', 'started'],
      ['Glue a Crystalclear 45mm cover glass to my current workpiece', 'started'],
      ['Supply me with a set of brown leather band', 'started'],
      ['Send the finished watch to the customer', 'started'],
    ]);
    expect(records[2]!.grounded).toEqual([
      { parameter: 'housing', value: 'EdelGold B-', via: 'context' },
      { parameter: 'clockwork', value: 'Precise Clock A3', via: 'context' },
    ]);
    // Every start was followed by its completion: nothing is left running, the dialogue is idle.
    expect(c.state.active).toEqual([]);
    expect(c.state.phase).toBe('idle');
    expect(c.state.memory.objects[0]).toBe('Watch 0815');
  });

  it('works the same in German', () => {
    const c = new Conversation({ kb, library }, initialDialogueState('de'));
    const de = (
      text: string,
      intent: string,
      entities: readonly (readonly [string, string])[] = [],
      handled: readonly string[] = [],
    ) => request(c, utterance(text, intent, 0.9, entities, 'de'), handled);
    de('Bitte bring mir das EdelGold B-', 'bring_object', [['EdelGold B-', 'EdelGold B-']]);
    de('Ich brauche ein Precise Clock A3', 'bring_object', [['Precise Clock A3', 'Precise Clock A3']]);
    const r3 = de('Gib mir die passenden Schrauben', 'bring_matching_screws', [], ['Screw M1.0x4']);
    expect(r3.replies).toEqual([
      { key: 'task_will', lang: 'de', text: 'Ich werde die Schrauben für EdelGold B- und Precise Clock A3 bringen.' },
    ]);
    de('Klebe ein Crystalclear 45mm Deckglas auf mein aktuelles Werkstück', 'glue_objects', [
      ['Crystalclear 45mm', 'Crystalclear 45mm'],
    ]);
    de('Bring mir ein braunes Lederarmband', 'bring_object', [['braunes Lederarmband', 'brown leather band']]);
    de('Schick die fertige Uhr an den Kunden', 'ship_object', [['fertige Uhr', 'Watch 0815']]);
    expect(startOf(c.effects)).toEqual([
      { task: 'bring_object', args: { object: 'EdelGold B-' } },
      { task: 'bring_object', args: { object: 'Precise Clock A3' } },
      { task: 'bring_matching_screws', args: { housing: 'EdelGold B-', clockwork: 'Precise Clock A3' } },
      { task: 'glue_objects', args: { part: 'Crystalclear 45mm', workpiece: 'EdelGold B-' } },
      { task: 'bring_object', args: { object: 'brown leather band' } },
      { task: 'ship_object', args: { x: 'Watch 0815' } },
    ]);
    // Status speech follows the worker's language.
    expect(c.steps.flatMap((s) => s.replies).filter((r) => r.key === 'task_done')[0]).toEqual({
      key: 'task_done',
      lang: 'de',
      text: 'Erledigt: EdelGold B- ist an Ihrem Arbeitsplatz.',
    });
  });

  it('asks for the housing and the clockwork when the memory has none (enquiry, §5.2.4)', () => {
    const c = new Conversation({ kb, library });
    c.send(utterance('Hand me the appropriate screws', 'bring_matching_screws', 0.88));
    expect(c.said).toEqual(['Which housing? (EdelGold B-, EdelSilver C or Berger Gold A1)']);
    c.send({ kind: 'answer', text: 'the gold housing', lang: 'en' });
    expect(c.said).toEqual(['Which clockwork? (Precise Clock A3 or Precise Clock B5)']);
    const r = c.send({ kind: 'answer', text: 'Precise Clock A3', lang: 'en' });
    expect(startOf(r.effects)).toEqual([
      { task: 'bring_matching_screws', args: { housing: 'EdelGold B-', clockwork: 'Precise Clock A3' } },
    ]);
  });
});
