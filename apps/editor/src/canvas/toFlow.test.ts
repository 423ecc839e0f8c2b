import { describe, expect, it } from 'vitest';
import { handlesOf } from '@skillflow/core';
import { toFlow } from './toFlow.ts';
import { layoutTask } from './layout.ts';
import { task } from '../../test/scenario.ts';
import { loadKnowledgeBase, type TaskDefinition } from '@skillflow/core';
import { translationOf } from '../kb/taskTexts.ts';

const more = (n: number) => `+${n}`;

async function laidOut(id: string): Promise<TaskDefinition> {
  const t = task(id);
  const p = await layoutTask(t);
  return { ...t, nodes: t.nodes.map((n) => ({ ...n, position: p.get(n.id)! })) };
}

describe('the canvas projection of a task', () => {
  it('draws one handle per transition of the registry and an edge for each connected one', async () => {
    const t = await laidOut('inspect_object');
    const flow = toFlow(t, { lang: 'en', more });
    for (const n of t.nodes) {
      const drawn = flow.nodes.find((x) => x.id === n.id)!;
      expect(drawn.data.handles.map((h) => h.id)).toEqual(handlesOf(n).map((h) => h.id));
    }
    const inspect = flow.nodes.find((n) => n.id === 'inspect')!;
    expect(inspect.data.handles.map((h) => [h.id, h.label, h.connected])).toEqual([
      ['success', 'success', true],
      ['defect', 'defect', true],
      ['error', 'error', false],
    ]);
    expect(flow.edges.find((e) => e.id === 'inspect:defect')).toMatchObject({
      source: 'inspect',
      sourceHandle: 'defect',
      target: 'note_defect',
      data: { kind: 'error' },
    });
    // The entry has no incoming handle; every other node has one.
    expect(flow.nodes.find((n) => n.id === 'start')!.data.inputY).toBeNull();
    expect(flow.nodes.filter((n) => n.data.inputY === null)).toHaveLength(1);
  });

  it('shows key parameters and labels in the chosen language', async () => {
    const t = await laidOut('inspect_object');
    const de = toFlow(t, { lang: 'de', more });
    const inspect = de.nodes.find((n) => n.id === 'inspect')!;
    expect(inspect.data.header).toBe('Prüfen');
    expect(inspect.data.lines[0]).toMatchObject({ value: '$location_B', icon: 'location' });
    expect(inspect.data.handles.find((h) => h.id === 'defect')!.label).toBe('Mangel');
    const cond = de.nodes.find((n) => n.id === 'inspectable')!;
    expect(cond.data.lines).toEqual([{ label: 'Bedingung', value: 'object is InspectableEntity', mono: true }]);
  });

  it("shows a spoken node's text in the UI language where the vocabulary has it, tagged, and the model's own otherwise", async () => {
    const text = 'tasks:\n  bring_object:\n    say:\n      announce: { de: "Ich bringe Ihnen {object}." }\n';
    const kb = loadKnowledgeBase({ vocabulary: { path: 'vocabulary.yaml', text } });
    if (!kb.ok) throw new Error(kb.issues.map((i) => i.message).join('\n'));
    const t = await laidOut('bring_object');
    const card = (lang: 'en' | 'de', id: string) =>
      toFlow(t, {
        lang,
        more,
        translation: (n) => {
          const tr = translationOf(kb.value.vocabulary, t.id, n.id, lang);
          return tr && { ...tr, title: `from the vocabulary (${lang})` };
        },
      }).nodes.find((n) => n.id === id)!.data.lines;
    expect(card('de', 'announce')).toContainEqual({
      value: '„Ich bringe Ihnen {object}.“',
      tag: 'DE',
      tagTitle: 'from the vocabulary (de)',
    });
    // English is the model's own text: no tag, the source as written.
    expect(card('en', 'announce')).toContainEqual({ value: '“I am bringing you the {object}.”' });
    expect(card('en', 'announce').some((l) => l.tag)).toBe(false);
    // Without a German text the card says the model's own, untagged.
    expect(card('de', 'arrived')).toContainEqual({ value: '“The {object} is at your workplace.”' });
    expect(card('de', 'arrived').some((l) => l.tag)).toBe(false);
  });

  it('draws selector and parallel nodes as containers around their branches, parents before children', async () => {
    const t = await laidOut('move_object');
    const flow = toFlow(t, { lang: 'en', more });
    const index = new Map(flow.nodes.map((n, i) => [n.id, i]));
    for (const n of flow.nodes) {
      if (!n.parentId) continue;
      expect(index.get(n.parentId)!).toBeLessThan(index.get(n.id)!);
      const parent = flow.rects.get(n.parentId)!;
      const child = flow.rects.get(n.id)!;
      expect(child.x).toBeGreaterThanOrEqual(parent.x);
      expect(child.y).toBeGreaterThanOrEqual(parent.y);
      expect(child.x + child.width).toBeLessThanOrEqual(parent.x + parent.width);
      expect(child.y + child.height).toBeLessThanOrEqual(parent.y + parent.height);
      // React Flow gets positions relative to the container.
      expect(n.position).toEqual({ x: child.x - parent.x, y: child.y - parent.y });
    }
    expect(flow.nodes.find((n) => n.id === 'approach_together')!.type).toBe('container');
  });

  it('lays a task out without overlaps among the nodes of one container', async () => {
    for (const id of ['inspect_object', 'move_object', 'ship_object', 'glue_objects']) {
      const t = await laidOut(id);
      const flow = toFlow(t, { lang: 'en', more });
      const groups = new Map<string, string[]>();
      for (const n of flow.nodes) groups.set(n.parentId ?? '', [...(groups.get(n.parentId ?? '') ?? []), n.id]);
      for (const members of groups.values()) {
        for (let i = 0; i < members.length; i++) {
          for (let j = i + 1; j < members.length; j++) {
            const a = flow.rects.get(members[i]!)!;
            const b = flow.rects.get(members[j]!)!;
            const overlap = a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
            expect(overlap, `${id}: ${members[i]} overlaps ${members[j]}`).toBe(false);
          }
        }
      }
    }
  });
});
