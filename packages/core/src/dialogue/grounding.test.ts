// Relative positions (§5.2.5): the workspace is divided into squares, each object fills one; "to
// the left of it" is the square next to the last placed object's. A small workbench of 3 × 2 squares.
import { describe, expect, it } from 'vitest';
import { kbOf, libraryOf } from '../task/testing.ts';
import { gridFromCells } from './grounding.ts';
import { initialDialogueState } from './manager.ts';
import { answer, Conversation, utterance } from './testing.ts';
import type { DialogueContext, DialogueEffect } from './types.ts';

const kb = kbOf({
  concepts: `
Block:
  parents: [Object, GraspableEntity, StorableEntity]
  synonyms: [block, Klotz]
`,
  locations: `
Storage: { position: [10, 0] }
c00: { name: square A1, position: [0, 0] }
c10: { name: square B1, position: [1, 0] }
c20: { name: square C1, position: [2, 0] }
c01: { name: square A2, position: [0, 1] }
c11: { name: square B2, position: [1, 1] }
c21: { name: square C2, position: [2, 1] }
`,
  instances: `
red block: { concepts: [Block], properties: { location: Storage } }
blue block: { concepts: [Block], properties: { location: Storage } }
`,
});
const library = libraryOf(kb, {
  place_object: `
id: place_object
nodes:
  start:
    type: entry
    callable: true
    parameters:
      object: { type: object, concepts: [GraspableEntity] }
      target: { type: location, label: target square }
    sentences:
      en: ["put the {object} on {target}"]
      de: ["leg {object} auf {target}"]
    next: say
  say:
    type: interaction
    say: "{object} goes to {target}"
    next: done
  done: { type: end }
`,
});
const grid = gridFromCells({
  c00: { x: 0, y: 0 },
  c10: { x: 1, y: 0 },
  c20: { x: 2, y: 0 },
  c01: { x: 0, y: 1 },
  c11: { x: 1, y: 1 },
  c21: { x: 2, y: 1 },
});
const ctx: DialogueContext = { kb, library, grid };

const starts = (effects: readonly DialogueEffect[]) =>
  effects.filter((e) => e.kind === 'start_task').map(({ task, args }) => ({ task, args }));

/** Puts the red block on B1 and lets the executor report it done: B1 is the last placed square. */
function redOnB1(c: Conversation): void {
  const r = c.send(
    utterance('put the red block on square B1', 'place_object', 0.9, [
      ['red block', 'red block'],
      ['square B1', 'c10', 'location'],
    ]),
  );
  expect(starts(r.effects)).toEqual([{ task: 'place_object', args: { object: 'red block', target: 'c10' } }]);
  c.send({ kind: 'task_event', event: { type: 'completed', request: 1, task: 'place_object' } });
  expect(c.state.memory.lastPlaced).toEqual({ object: 'red block', location: 'c10' });
}

describe('relative positions on the workspace grid (§5.2.5)', () => {
  it('"to the left of it" in the utterance is the square left of the last placed object', () => {
    const c = new Conversation(ctx);
    redOnB1(c);
    const r = c.send(
      utterance('put the blue block to the left of it', 'place_object', 0.9, [['blue block', 'blue block']]),
    );
    expect(starts(r.effects)).toEqual([{ task: 'place_object', args: { object: 'blue block', target: 'c00' } }]);
    expect(r.replies.map((x) => x.text)).toEqual([
      'I am using square A1 as the target square.',
      'Okay, I am on it: put the blue block on square A1.',
    ]);
  });

  it('answers an enquiry with a relative position, in German, and refuses a square off the grid', () => {
    const c = new Conversation(ctx, initialDialogueState('de'));
    redOnB1(c);
    c.send(utterance('leg den blauen Klotz hin', 'place_object', 0.9, [['blauen Klotz', 'blue block']], 'de'));
    expect(c.said).toEqual(['Welchen Ort meinen Sie (target square)?']);
    // B1 is in the bottom row: nothing below it.
    expect(c.talk(answer('unten drunter', 'de'))).toEqual([
      'Es gibt keinen Platz unter red block.',
      'Welchen Ort meinen Sie (target square)?',
    ]);
    const r = c.send(answer('oben drüber', 'de'));
    expect(starts(r.effects)).toEqual([{ task: 'place_object', args: { object: 'blue block', target: 'c11' } }]);
  });

  it('the next relative position starts from the object placed since', () => {
    const c = new Conversation(ctx);
    redOnB1(c);
    c.send(utterance('put the blue block to the right', 'place_object', 0.9, [['blue block', 'blue block']]));
    c.send({
      kind: 'task_event',
      event: { type: 'completed', request: 3, task: 'place_object', placed: { object: 'blue block', location: 'c20' } },
    });
    expect(c.state.memory.lastPlaced).toEqual({ object: 'blue block', location: 'c20' });
    const r = c.send(utterance('put the red block above it', 'place_object', 0.9, [['red block', 'red block']]));
    expect(starts(r.effects)).toEqual([{ task: 'place_object', args: { object: 'red block', target: 'c21' } }]);
  });

  it('a location question is not answered by a colour or an object', () => {
    const c = new Conversation(ctx);
    c.send(utterance('put the blue block somewhere', 'place_object', 0.9, [['blue block', 'blue block']]));
    expect(c.said).toEqual(['Which target square?']);
    expect(c.talk(answer('red'))).toEqual([
      'Sorry, I did not catch which target square you mean.',
      'Which target square?',
    ]);
    expect(c.talk(answer('the red block'))).toEqual(['red block is an object, not a place.', 'Which target square?']);
    const r = c.send(answer('square C2 please'));
    expect(starts(r.effects)).toEqual([{ task: 'place_object', args: { object: 'blue block', target: 'c21' } }]);
  });

  it('says so when nothing has been placed, or there is no grid', () => {
    const c = new Conversation(ctx);
    c.send(utterance('put the blue block to the left', 'place_object', 0.9, [['blue block', 'blue block']]));
    expect(c.said).toEqual([
      'Nothing has been put down yet, so I do not know what "left" refers to.',
      'Which target square?',
    ]);
    const g = new Conversation({ kb, library });
    g.send(utterance('put the blue block to the left', 'place_object', 0.9, [['blue block', 'blue block']]));
    expect(g.said).toEqual(['I cannot tell where "left" is here. Please name the place.', 'Which target square?']);
  });

  it('"there" is the last location', () => {
    const c = new Conversation(ctx);
    redOnB1(c);
    const r = c.send(utterance('put the blue block there', 'place_object', 0.9, [['blue block', 'blue block']]));
    expect(starts(r.effects)).toEqual([{ task: 'place_object', args: { object: 'blue block', target: 'c10' } }]);
  });
});
