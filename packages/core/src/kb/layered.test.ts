import { describe, expect, it } from 'vitest';
import { LayeredMap, MAX_DEPTH } from './layered.ts';

describe('LayeredMap', () => {
  it('stays shallow over many nested forks, and every fork keeps its own values', () => {
    const root = LayeredMap.from<string, number>([]);
    for (let i = 0; i < 100; i++) root.set(`k${i}`, i);
    const chain = [root];
    for (let i = 0; i < 200; i++) {
      const next = chain[chain.length - 1]!.fork();
      next.set(`k${i % 100}`, 1000 + i);
      chain.push(next);
    }
    // Without compaction the last copy would read through 201 layers.
    for (const m of chain) expect(m.depth()).toBeLessThanOrEqual(MAX_DEPTH);
    const last = chain[chain.length - 1]!;
    expect(last.get('k99')).toBe(1199);
    expect(last.get('k0')).toBe(1100);
    // Earlier forks were not changed by later ones.
    expect(chain[1]!.get('k0')).toBe(1000);
    expect(chain[1]!.get('k1')).toBe(1);
    expect(root.get('k0')).toBe(0);
    expect([...last.entries()].length).toBe(100);
  });

  it('a deletion in a fork hides the key there only', () => {
    const a = LayeredMap.from<string, string>([]);
    a.set('x', 'one');
    const b = a.fork();
    expect(b.delete('x')).toBe(true);
    expect(b.has('x')).toBe(false);
    expect(b.size).toBe(0);
    expect(a.get('x')).toBe('one');
  });

  it('forks made one after another without writes in between do not pile up layers, and stay apart', () => {
    const a = LayeredMap.from<string, number>([['x', 0]]);
    const depth = a.depth();
    const forks = Array.from({ length: 50 }, () => a.fork());
    // Nothing was written to `a` in between: it keeps its one top layer, and so does every fork.
    expect(a.depth()).toBe(depth);
    for (const f of forks) expect(f.depth()).toBe(depth);
    forks.forEach((f, i) => {
      f.set('x', i + 1);
    });
    a.set('y', 7);
    forks.forEach((f, i) => {
      expect(f.get('x')).toBe(i + 1);
      expect(f.has('y')).toBe(false);
    });
    expect(a.get('x')).toBe(0);
    expect(a.size).toBe(2);
  });
});
