import { describe, expect, it } from 'vitest';
import { ManualClock, realClock } from './clock.ts';

describe('ManualClock', () => {
  it('fires due timers in time order, same-instant ones in scheduling order, and moves now()', () => {
    const clock = new ManualClock(1000);
    const fired: string[] = [];
    clock.schedule(50, () => fired.push('b'));
    clock.schedule(10, () => {
      fired.push('a');
      clock.schedule(0, () => fired.push('a+0'));
    });
    clock.schedule(50, () => fired.push('c'));
    const cancelled = clock.schedule(20, () => fired.push('never'));
    cancelled.cancel();
    clock.advance(49);
    expect(fired).toEqual(['a', 'a+0']);
    expect(clock.now()).toBe(1049);
    clock.advance(1);
    expect(fired).toEqual(['a', 'a+0', 'b', 'c']);
    expect(clock.pending()).toBe(0);
  });
});

describe('realClock', () => {
  it('schedules and cancels with Node timers', async () => {
    let n = 0;
    realClock.schedule(1, () => n++);
    realClock.schedule(1, () => n++).cancel();
    // Node runs timers in due order: once a later one fires, both earlier ones had their turn.
    await new Promise<void>((r) => realClock.schedule(5, r));
    expect(n).toBe(1);
  });
});
