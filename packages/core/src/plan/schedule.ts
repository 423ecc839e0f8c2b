/** One robot action as the schedule sees it: what it waits for. */
export interface Precedence {
  readonly key: string;
  readonly dependsOn: readonly string[];
}

/**
 * The order in which the executor will start a variant's actions, independent of who does them:
 * repeatedly the first action (in plan order) whose dependencies are all placed. Plan order is
 * segment by segment, and a parallel join waits for a later segment's branch, so plan order alone
 * is not an order of execution. Computed once per variant; every assignment reuses it.
 */
export interface ExecutionOrder {
  /** Action indices in execution order. */
  readonly order: readonly number[];
  /** For each action index, the indices of the actions it waits for. */
  readonly waitsFor: readonly (readonly number[])[];
}

export function executionOrder(actions: readonly Precedence[]): ExecutionOrder {
  // Planning computes this for each of a task's hundreds of variants: plain loops, no temporaries.
  const n = actions.length;
  const index = new Map<string, number>();
  for (let i = 0; i < n; i++) index.set(actions[i]!.key, i);
  // A dependency outside the variant (there is none in a simulated path) is taken as done.
  const waitsFor: number[][] = new Array(n);
  const waiting: number[] = new Array(n);
  const dependents: number[][] = new Array(n);
  for (let i = 0; i < n; i++) dependents[i] = [];
  for (let i = 0; i < n; i++) {
    const w: number[] = [];
    for (const k of actions[i]!.dependsOn) {
      const d = index.get(k);
      if (d !== undefined) {
        w.push(d);
        dependents[d]!.push(i);
      }
    }
    waitsFor[i] = w;
    waiting[i] = w.length;
  }
  // The ready actions, smallest index first (a binary heap): the same order as scanning the
  // list for the first ready action each time, in O(n log n).
  const heap: number[] = [];
  for (let i = 0; i < n; i++) if (waiting[i] === 0) pushReady(heap, i);
  const placed: boolean[] = new Array(n).fill(false);
  const order: number[] = [];
  while (order.length < n) {
    // A cycle cannot come out of simulation; should one appear, plan order breaks it.
    const next = heap.length ? popReady(heap) : placed.indexOf(false);
    if (placed[next]) continue;
    placed[next] = true;
    order.push(next);
    for (const d of dependents[next]!) if (--waiting[d]! === 0) pushReady(heap, d);
  }
  return { order, waitsFor };
}

function pushReady(heap: number[], i: number): void {
  heap.push(i);
  for (let c = heap.length - 1; c > 0; ) {
    const p = (c - 1) >> 1;
    if (heap[p]! <= heap[c]!) break;
    const t = heap[p]!;
    heap[p] = heap[c]!;
    heap[c] = t;
    c = p;
  }
}

function popReady(heap: number[]): number {
  const top = heap[0]!;
  const last = heap.pop()!;
  if (heap.length) {
    heap[0] = last;
    for (let p = 0; ; ) {
      const l = 2 * p + 1;
      const r = l + 1;
      let m = p;
      if (l < heap.length && heap[l]! < heap[m]!) m = l;
      if (r < heap.length && heap[r]! < heap[m]!) m = r;
      if (m === p) break;
      const t = heap[p]!;
      heap[p] = heap[m]!;
      heap[m] = t;
      p = m;
    }
  }
  return top;
}

/** Start and end of every action (seconds from now), by action index. */
export interface Timetable {
  readonly start: Float64Array;
  readonly end: Float64Array;
}

/**
 * List scheduling, as the central queue executes (thesis §6.4.1): an action starts when what it
 * waits for has ended and its robot is free; a robot does one action at a time and is first free
 * when its queued work is done.
 * @param robotOf robot index of each action
 * @param seconds duration of each action, travel included
 * @param freeAt per robot index, when it is first free (its queued work)
 */
export function timetable(
  o: ExecutionOrder,
  robotOf: ArrayLike<number>,
  seconds: ArrayLike<number>,
  freeAt: ArrayLike<number>,
): Timetable {
  const n = o.order.length;
  const start = new Float64Array(n);
  const end = new Float64Array(n);
  const free = Float64Array.from(freeAt);
  for (const i of o.order) {
    let ready = 0;
    for (const d of o.waitsFor[i]!) if (end[d]! > ready) ready = end[d]!;
    const r = robotOf[i]!;
    const s = Math.max(ready, free[r]!);
    start[i] = s;
    end[i] = s + seconds[i]!;
    free[r] = end[i]!;
  }
  return { start, end };
}
