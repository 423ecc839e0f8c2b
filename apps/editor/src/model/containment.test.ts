import { describe, expect, it } from 'vitest';
import { containment, withDescendants } from './containment.ts';
import { task } from '../../test/scenario.ts';

describe('containers of selector and parallel nodes', () => {
  it('nests move_object’s alternatives the way they are drawn: a node sits in the innermost block holding it', () => {
    const c = containment(task('move_object'));
    expect(c.parentOf.get('together_grabber_go')).toBe('approach_together');
    expect(c.parentOf.get('approach_together')).toBe('load_mobile');
    // The parallel's join is where both branches meet: inside the selector around it, not the parallel.
    expect(c.parentOf.get('together_grab')).toBe('load_mobile');
    expect(c.parentOf.get('load_mobile')).toBe('load_ways');
    expect(c.parentOf.get('load_ways')).toBe('ways');
    expect(c.parentOf.get('one_go')).toBe('ways');
    expect(c.parentOf.has('done')).toBe(false);
    expect(c.parentOf.has('ways')).toBe(false);
    // Inner containers come first, so sizes can be computed bottom-up.
    expect(c.innerFirst.indexOf('approach_together')).toBeLessThan(c.innerFirst.indexOf('load_mobile'));
    expect(c.innerFirst.indexOf('load_mobile')).toBeLessThan(c.innerFirst.indexOf('ways'));
    expect(withDescendants('approach_together', c).sort()).toEqual([
      'approach_together',
      'together_grabber_go',
      'together_transporter_go',
    ]);
  });

  it('gives a faulty graph a tree too: a branch that loops back does not put the selector inside itself', () => {
    const t = task('move_object');
    const looped = {
      ...t,
      nodes: t.nodes.map((n) =>
        n.id === 'one_go' ? { ...n, on: { ...(n as { on: Record<string, string> }).on, success: 'ways' } } : n,
      ),
    } as typeof t;
    const c = containment(looped);
    expect(c.parentOf.get('ways')).toBeUndefined();
    for (const [child, parent] of c.parentOf) expect(withDescendants(child, c)).not.toContain(parent);
  });
});
