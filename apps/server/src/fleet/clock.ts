// Time source of the simulated robots. Injected so that tests can step through an action
// deterministically (pause for "longer than the action takes", then resume) without sleeping,
// and so that header timestamps and action durations come from the same clock.

/** A scheduled callback; cancel() is idempotent and safe after it fired. */
export interface Timer {
  cancel(): void;
}

export interface Clock {
  /** Milliseconds since the epoch (header timestamps are `new Date(now())`). */
  now(): number;
  /** Runs `fn` once after `ms` milliseconds. */
  schedule(ms: number, fn: () => void): Timer;
}

/** A Node timer. A class, not `{ cancel: () => … }`: two are armed for every command the fleet sends. */
class NodeTimer implements Timer {
  readonly #handle: NodeJS.Timeout;
  constructor(handle: NodeJS.Timeout) {
    this.#handle = handle;
  }
  cancel(): void {
    clearTimeout(this.#handle);
  }
}

/** Wall-clock time and Node timers. */
export const realClock: Clock = {
  now: () => Date.now(),
  schedule(ms, fn) {
    return new NodeTimer(setTimeout(fn, Math.max(0, ms)));
  },
};

/**
 * A clock that only moves when told to. Timers due at the same instant fire in the order they were
 * scheduled; a timer scheduled by a firing timer fires in the same advance() if it is due.
 *
 * @example
 * const clock = new ManualClock();
 * clock.schedule(1000, () => console.log('done'));
 * clock.advance(999); // nothing
 * clock.advance(1);   // "done"
 */
export class ManualClock implements Clock {
  #now: number;
  #seq = 0;
  readonly #timers = new Map<number, { at: number; fn: () => void }>();

  constructor(start = Date.parse('2025-01-01T00:00:00.000Z')) {
    this.#now = start;
  }

  now(): number {
    return this.#now;
  }

  schedule(ms: number, fn: () => void): Timer {
    const id = ++this.#seq;
    this.#timers.set(id, { at: this.#now + Math.max(0, ms), fn });
    return { cancel: () => void this.#timers.delete(id) };
  }

  /** Moves time forward by `ms`, firing every timer that falls due on the way, in time order. */
  advance(ms: number): void {
    const end = this.#now + ms;
    for (;;) {
      let next: [number, { at: number; fn: () => void }] | undefined;
      for (const entry of this.#timers) if (entry[1].at <= end && (!next || entry[1].at < next[1].at)) next = entry;
      if (!next) break;
      this.#timers.delete(next[0]);
      this.#now = next[1].at;
      next[1].fn();
    }
    this.#now = end;
  }

  /** Number of timers not yet fired or cancelled. */
  pending(): number {
    return this.#timers.size;
  }
}
