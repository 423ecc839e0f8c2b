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
  const index = new Map(actions.map((a, i) => [a.key, i] as const));
  // A dependency outside the variant (there is none in a simulated path) is taken as done.
  const waitsFor = actions.map((a) => a.dependsOn.map((k) => index.get(k)).filter((i): i is number => i !== undefined));
  const placed = new Array<boolean>(actions.length).fill(false);
  const order: number[] = [];
  while (order.length < actions.length) {
    let next = -1;
    for (let i = 0; i < actions.length; i++) {
      if (!placed[i] && waitsFor[i]!.every((d) => placed[d])) {
        next = i;
        break;
      }
    }
    // A cycle cannot come out of simulation; should one appear, plan order breaks it.
    if (next < 0) next = placed.indexOf(false);
    placed[next] = true;
    order.push(next);
  }
  return { order, waitsFor };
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
export function timetable(o: ExecutionOrder, robotOf: ArrayLike<number>, seconds: ArrayLike<number>, freeAt: ArrayLike<number>): Timetable {
  const n = o.order.length;
  const start = new Float64Array(n);
  const end = new Float64Array(n);
  const free = Float64Array.from(freeAt);
  for (const i of o.order) {
    let ready = 0;
    for (const d of o.waitsFor[i]!) if (end[d]! > ready) ready = end[d]!;
    const r = robotOf[i]!;
    const s = ready > free[r]! ? ready : free[r]!;
    start[i] = s;
    end[i] = s + seconds[i]!;
    free[r] = end[i]!;
  }
  return { start, end };
}
