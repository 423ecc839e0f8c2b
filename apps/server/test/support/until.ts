// Waiting in tests: for a condition or an event, never for a fixed time. Every wait is bounded, and
// when the bound is reached it fails loudly, saying what it waited for and what it saw last, so a
// hang reads as "waited for 7 robots online; 5 are" instead of a bare test timeout.

/** Long enough for a loaded 2-core CI machine; short enough to fail before vitest's own 30 s timeout. */
export const WAIT_LIMIT_MS = 25_000;

export interface UntilOptions {
  /** When to give up (and fail). The bound is for a hang, not for speed: keep it generous. */
  readonly timeoutMs?: number;
  /** Pause between two checks of a polled condition. */
  readonly everyMs?: number;
}

/** What was awaited: a phrase, or a function asked on failure (so it can tell what it saw last). */
export type WaitedFor = string | (() => string);

const say = (what: WaitedFor) => (typeof what === 'string' ? what : what());

/**
 * Resolves with the first value of `probe` that is not `undefined`, `null` or `false`, checking
 * every `everyMs`. A probe that throws ends the wait with its error (e.g. "the child exited").
 */
export async function until<T>(
  what: WaitedFor,
  probe: () => T | undefined | null | false | Promise<T | undefined | null | false>,
  options: UntilOptions = {},
): Promise<T> {
  const timeoutMs = options.timeoutMs ?? WAIT_LIMIT_MS;
  const everyMs = options.everyMs ?? 25;
  const deadline = Date.now() + timeoutMs;
  for (;;) {
    const value = await probe();
    if (value !== undefined && value !== null && value !== false) return value;
    if (Date.now() >= deadline) throw new Error(`timed out after ${timeoutMs} ms waiting for ${say(what)}`);
    await new Promise((r) => setTimeout(r, everyMs));
  }
}

/** `promise`, or a failure naming `what` once `timeoutMs` passed: for waits on events. */
export function within<T>(what: WaitedFor, promise: Promise<T>, timeoutMs = WAIT_LIMIT_MS): Promise<T> {
  let timer: ReturnType<typeof setTimeout> | undefined;
  const timeout = new Promise<never>((_, reject) => {
    timer = setTimeout(() => reject(new Error(`timed out after ${timeoutMs} ms waiting for ${say(what)}`)), timeoutMs);
  });
  return Promise.race([promise, timeout]).finally(() => clearTimeout(timer));
}
