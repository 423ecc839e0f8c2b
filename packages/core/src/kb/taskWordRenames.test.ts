import { describe, expect, it } from 'vitest';
import { followTaskRenames, type TaskRename } from './taskWordRenames.ts';

/** What moved, for a rename that moves something. */
function follow(file: unknown, rename: TaskRename) {
  const r = followTaskRenames(file, rename);
  if (!r) throw new Error('nothing moved');
  return r;
}

const file = () => ({
  values: { left: { de: ['links'] } },
  tasks: {
    bring_object: {
      will: { de: '{object} bringen' },
      say: { announce: { de: 'Ich bringe Ihnen {object}.' }, arrived: { de: '{object} ist da.' } },
    },
    inspect_object: { will: { de: '{object} prüfen' } },
  },
});

describe('a task’s words follow its renames', () => {
  it('moves a renamed node’s texts to its new id, in its place, and leaves the rest alone', () => {
    const r = follow(file(), { task: 'bring_object', nodes: [{ from: 'announce', to: 'tell_coming' }] });
    const say = (r.data['tasks'] as Record<string, { say: Record<string, unknown> }>)['bring_object']!.say;
    expect(Object.keys(say)).toEqual(['tell_coming', 'arrived']);
    expect(say['tell_coming']).toEqual({ de: 'Ich bringe Ihnen {object}.' });
    expect(r.moved).toEqual([{ from: 'tasks.bring_object.say.announce', to: 'tasks.bring_object.say.tell_coming' }]);
    expect(r.data['values']).toEqual(file().values);
    expect((r.data['tasks'] as Record<string, unknown>)['inspect_object']).toEqual(file().tasks.inspect_object);
  });

  it('moves a renamed task’s words, phrases and node texts, to the new task id', () => {
    const r = follow(file(), { task: 'bring_object', to: 'fetch_object' });
    const tasks = r.data['tasks'] as Record<string, unknown>;
    expect(Object.keys(tasks)).toEqual(['fetch_object', 'inspect_object']);
    expect(tasks['fetch_object']).toEqual(file().tasks.bring_object);
    expect(r.moved).toEqual([{ from: 'tasks.bring_object', to: 'tasks.fetch_object' }]);
  });

  it('applies node renames at once: two nodes that swap ids swap their texts', () => {
    const r = follow(file(), {
      task: 'bring_object',
      nodes: [
        { from: 'announce', to: 'arrived' },
        { from: 'arrived', to: 'announce' },
      ],
    });
    const say = (r.data['tasks'] as Record<string, { say: Record<string, unknown> }>)['bring_object']!.say;
    expect(say).toEqual({ arrived: { de: 'Ich bringe Ihnen {object}.' }, announce: { de: '{object} ist da.' } });
  });

  it('gives a node renamed to the id of a deleted node that node’s place, with its own texts', () => {
    const r = follow(file(), { task: 'bring_object', nodes: [{ from: 'arrived', to: 'announce' }] });
    const say = (r.data['tasks'] as Record<string, { say: Record<string, unknown> }>)['bring_object']!.say;
    expect(say).toEqual({ announce: { de: '{object} ist da.' } });
  });

  it('changes nothing when no words move: a node without texts, a task without words, no vocabulary', () => {
    expect(followTaskRenames(file(), { task: 'bring_object', nodes: [{ from: 'go', to: 'drive' }] })).toBeUndefined();
    expect(followTaskRenames(file(), { task: 'ship_object', to: 'send_object' })).toBeUndefined();
    expect(followTaskRenames({}, { task: 'bring_object', to: 'x' })).toBeUndefined();
    expect(followTaskRenames(file(), { task: 'bring_object', to: 'bring_object', nodes: [] })).toBeUndefined();
  });

  it('moves both at once when a save renames the task and a node', () => {
    const r = follow(file(), {
      task: 'bring_object',
      to: 'fetch_object',
      nodes: [{ from: 'arrived', to: 'there' }],
    });
    const tasks = r.data['tasks'] as Record<string, { say: Record<string, unknown> }>;
    expect(Object.keys(tasks['fetch_object']!.say)).toEqual(['announce', 'there']);
    expect(tasks['bring_object']).toBeUndefined();
  });
});
