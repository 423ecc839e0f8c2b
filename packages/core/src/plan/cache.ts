import type { KbReadLog, KnowledgeBase } from '../kb/knowledgeBase.ts';
import type { ArgumentIssue } from '../task/argumentIssue.ts';
import { initializeTask, type TaskCall } from '../task/initialize.ts';
import type { TaskLibrary } from '../task/library.ts';
import type { TaskDefinition } from '../task/model.ts';
import {
  simulateVariants,
  type ExecutionVariant,
  type SimulationOptions,
  type SimulationProblem,
} from '../task/simulate.ts';

/** A task call initialized and simulated: its variants (up to a limit) and the paths that fail. */
export type SimulatedCall =
  | { readonly ok: false; readonly issues: readonly ArgumentIssue[] }
  | {
      readonly ok: true;
      readonly variants: readonly ExecutionVariant[];
      readonly problems: readonly SimulationProblem[];
      /** More variants exist than were kept. */
      readonly truncated: boolean;
    };

interface Entry {
  readonly library: TaskLibrary;
  readonly tasks: readonly TaskDefinition[];
  readonly reads: KbReadLog;
  readonly result: SimulatedCall;
}

/**
 * Initialization and simulation of task calls (thesis §6.2), kept between plans: planning the
 * same call again reuses the variants and everything the search worked out about them. An entry
 * is used only while it is exact — keyed by the call (task and arguments) and the variant limit,
 * it holds while the library is the same object with the same task definitions (an edit replaces
 * a definition) and the KB still answers every read the simulation made alike (each instance it
 * looked at, the instance set if it went through all, the robots). Anything else simulates anew.
 */
export class SimulationCache {
  readonly #entries = new Map<string, Entry>();
  readonly #capacity: number;
  hits = 0;
  misses = 0;

  constructor(capacity = 64) {
    this.#capacity = capacity;
  }

  simulate(
    library: TaskLibrary,
    kb: KnowledgeBase,
    call: TaskCall,
    maxVariants: number,
    options?: SimulationOptions,
  ): SimulatedCall {
    // Replayed outcomes and clocks make a simulation one of a kind: never cached.
    if (options && (options.outcomes || options.now || options.timeBudgetMs !== undefined))
      return run(library, kb, call, maxVariants, options);
    const key = `${call.task}\u0000${canonical(call.args)}\u0000${maxVariants}\u0000${options ? canonical(options) : ''}`;
    const e = this.#entries.get(key);
    const tasks = library.tasks();
    if (e && e.library === library && sameTasks(e.tasks, tasks) && e.reads.unchanged(kb)) {
      this.hits++;
      // Most recently used last.
      this.#entries.delete(key);
      this.#entries.set(key, e);
      return e.result;
    }
    this.misses++;
    const { kb: recording, log } = kb.recordReads();
    const result = run(library, recording, call, maxVariants, options);
    this.#entries.delete(key);
    this.#entries.set(key, { library, tasks, reads: log, result });
    if (this.#entries.size > this.#capacity) this.#entries.delete(this.#entries.keys().next().value!);
    return result;
  }

  clear(): void {
    this.#entries.clear();
  }
}

function run(
  library: TaskLibrary,
  kb: KnowledgeBase,
  call: TaskCall,
  maxVariants: number,
  options?: SimulationOptions,
): SimulatedCall {
  const init = initializeTask(library, kb, call);
  if (!init.ok) return { ok: false, issues: init.issues };
  const variants: ExecutionVariant[] = [];
  const problems: SimulationProblem[] = [];
  let truncated = false;
  for (const o of simulateVariants(library, kb, init.value, options)) {
    if (o.kind === 'problem') {
      problems.push(o.problem);
      continue;
    }
    if (variants.length >= maxVariants) {
      truncated = true;
      break;
    }
    variants.push(o.variant);
  }
  return { ok: true, variants, problems, truncated };
}

function sameTasks(a: readonly TaskDefinition[], b: readonly TaskDefinition[]): boolean {
  return a.length === b.length && a.every((t, i) => t === b[i]);
}

/** JSON with sorted keys: `{a:1,b:2}` and `{b:2,a:1}` are one call. */
function canonical(v: unknown): string {
  return JSON.stringify(v, (_k, x: unknown) =>
    x && typeof x === 'object' && !Array.isArray(x)
      ? Object.fromEntries(Object.entries(x as Record<string, unknown>).sort(([p], [q]) => (p < q ? -1 : 1)))
      : x,
  );
}
