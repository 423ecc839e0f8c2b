import {
  childrenOf,
  evaluate,
  formatValue,
  instanceRef,
  isRef,
  locationRef,
  parse,
  parseTemplate,
  renderTemplate,
  type Expr,
  type ExprEnv,
  type Value,
} from '../expr/index.ts';
import { isLocationVariable, type LocationId, type LocationTerm, type LocationVariable, type TaskId } from '../ids.ts';
import type { KbChange, KnowledgeBase } from '../kb/knowledgeBase.ts';
import type { PropertyValue } from '../kb/values.ts';
import {
  aggregate,
  simpleRequirement,
  type RobotRequirement,
  type SimpleRequirement,
  type TaskRequirement,
} from '../requirements.ts';
import type { ArgumentIssue } from './argumentIssue.ts';
import { bindArguments, type InitializedTask } from './initialize.ts';
import type { TaskLibrary } from './library.ts';
import { entryOf, kindOf } from './kinds/index.ts';
import type { NodeBlock, RecordedAction, SimulationPath, StepContext, WorkerStepSpec } from './kinds/types.ts';
import type { NodeId, NodeType, TaskDefinition, TaskNode } from './model.ts';
import { displayName } from '../kb/names.ts';
import { spokenValue } from '../kb/vocabulary.ts';
import { taskFunctions } from './functions.ts';

/**
 * Simulation and requirement enumeration (thesis §6.2.2–6.2.3). The unfolded task is run on a
 * fork of the KB with the start parameters; subtask calls are unfolded as they are reached, each
 * with a fresh scope holding only its arguments, so calls whose arguments are known only at run
 * time resolve naturally. Every execution variant — a choice per skill selector, and both sides of
 * an `if` whose condition depends on a still-open location variable — is one path; each path that
 * reaches an end yields its task requirement (Algorithm 1 per robot segment). Paths are produced
 * lazily, depth first, so the planner can stop early. The live KB is never touched.
 *
 * Segments: a chain of robot nodes is done by one robot (§4.5.2). A turnover node starts a new
 * segment. A parallel node forks: its first branch goes on with the robot that reached it, every
 * other branch starts a segment of its own, and after the join the first branch's robot goes on
 * (put a turnover after the join to hand over). Ordering is kept per action (`dependsOn`): a
 * branch starts after what preceded the fork, the join waits for every branch. Splitting at every
 * turnover is exact for "may, not must" hand over: Definition 9 lets one robot serve several
 * robot requirements, and a skillset satisfies two requirements iff it satisfies their aggregate.
 * Only the success outcome of robot nodes is planned; failure transitions are taken at run time.
 */

/** One robot action of a variant, with its concrete parameters (for the feasibility check). */
export interface PlannedAction {
  /** Unique within the variant: the node id, prefixed by the calls it sits in (`bring/move_object:grab_a`). */
  readonly key: string;
  readonly task: TaskId;
  readonly node: NodeId;
  readonly skill: string;
  /** Concrete location id, or an open `$variable` the planner binds. */
  readonly location: LocationTerm;
  readonly inputs: Readonly<Record<string, PropertyValue>>;
  readonly segment: number;
  /** Set when a replayed outcome other than success was taken (see SimulationOptions.outcomes). */
  readonly outcome?: string;
  /** Keys of the actions that must have finished before this one starts. */
  readonly dependsOn: readonly string[];
  readonly retry?: number;
  readonly timeout?: number;
  /** Concepts of which the robot doing it must be one (the node's `robots`); the planner refuses others. */
  readonly robots?: readonly string[];
}

/** Robot actions done by one robot in sequence; becomes one robot requirement. */
export interface RobotSegment {
  readonly index: number;
  readonly actions: readonly PlannedAction[];
  readonly requirement: RobotRequirement;
  /** The parallel node whose second or later branch this segment is, if any. */
  readonly parallelGroup?: string;
}

export interface VariantChoice {
  readonly node: string;
  readonly kind: 'selector' | 'assumption';
  /** Selector: 0-based branch. Assumption: 0 = the open variable equals the location, 1 = it does not. */
  readonly branch: number;
  /** Readable form: `branch 2 of choose_way`, `$location_B = Workplace`. */
  readonly label: string;
}

/** What a path assumed about open location variables; the planner's binding must respect it. */
export interface LocationConstraints {
  /** Variables the path fixed (an `if` compared them with a known location and took "equal"). */
  readonly bound: ReadonlyMap<LocationVariable, LocationId>;
  /** Locations a variable must not take (the path took "not equal"). */
  readonly excluded: ReadonlyMap<LocationVariable, ReadonlySet<LocationId>>;
}

/**
 * A KB write of a computation node (`write` step). Execution applies it once the robot actions
 * it followed (`after`) have finished, so the live KB records what the model says, in order.
 */
export interface KbWrite {
  readonly node: string;
  readonly after: readonly string[];
  readonly change: KbChange;
}

export interface SpeechEvent {
  readonly node: string;
  readonly text: string;
  readonly kind: 'say' | 'log';
}

export type { WorkerStepSpec } from './kinds/types.ts';

/**
 * A node the path reaches, in the order it reaches them — every kind, so that execution can
 * report each one live (entered, left) and a run can be replayed on the graph.
 */
export interface NodeVisit {
  /** The node's qualified id (`bring/move_object:grab_a`), `#n` when a loop reaches it again; a robot node's is its action's key. */
  readonly key: string;
  /** The task the node belongs to (a subtask's, inside a call). */
  readonly task: TaskId;
  readonly node: NodeId;
  readonly kind: NodeType;
  /** Keys of the actions and worker steps that must have finished before the node is reached (as `KbWrite.after`). */
  readonly after: readonly string[];
  /** What the node said or logged there. */
  readonly speech?: SpeechEvent;
  /** An interaction node the run waits at for the worker; later actions depend on its key. */
  readonly workerStep?: WorkerStepSpec;
}

/** One way to do the task. */
export interface ExecutionVariant {
  readonly index: number;
  readonly choices: readonly VariantChoice[];
  /** Non-empty robot segments, in execution order. */
  readonly segments: readonly RobotSegment[];
  /** Definition 7: one robot requirement per segment. */
  readonly requirement: TaskRequirement;
  readonly actions: readonly PlannedAction[];
  readonly messages: readonly SpeechEvent[];
  /** What computation nodes wrote into the KB, each after the actions it followed. */
  readonly writes: readonly KbWrite[];
  /** Every node of the path, in order, entry and end included. */
  readonly visits: readonly NodeVisit[];
  /** Assumptions the path relies on, e.g. `$location_B ≠ Workplace`. */
  readonly assumptions: readonly string[];
  readonly constraints: LocationConstraints;
  /** The KB as the simulation left it. */
  readonly finalKb: KnowledgeBase;
  readonly steps: number;
}

/** A path that cannot succeed, and why (spoken before any robot moves). */
export interface SimulationProblem {
  readonly code: string;
  readonly message: string;
  readonly task: TaskId;
  readonly node: string;
  readonly choices: readonly VariantChoice[];
  readonly argumentIssues?: readonly ArgumentIssue[];
  /** The robot actions of the path up to the problem (an exception still lets them run first). */
  readonly actions?: readonly PlannedAction[];
  /** The nodes of the path up to the problem, the failing one last. */
  readonly visits?: readonly NodeVisit[];
}

export type SimulationOutcome =
  | { readonly kind: 'variant'; readonly variant: ExecutionVariant }
  | { readonly kind: 'problem'; readonly problem: SimulationProblem };

export interface SimulationOptions {
  /** Steps one path may take before it is declared a probable endless loop. */
  readonly maxStepsPerPath?: number;
  /** Steps all paths together may take. */
  readonly maxTotalSteps?: number;
  /** Maximum depth of nested subtask calls. */
  readonly maxCallDepth?: number;
  /** Injected clock (ms) and budget; without a clock there is no time budget. */
  readonly now?: () => number;
  readonly timeBudgetMs?: number;
  /**
   * Outcomes that actually happened, by action key (execution replays them): the action's
   * transition for that outcome is taken instead of `success`, and its effect is not applied.
   */
  readonly outcomes?: ReadonlyMap<string, string>;
}

const DEFAULTS = { maxStepsPerPath: 10_000, maxTotalSteps: 1_000_000, maxCallDepth: 32 };

interface Frame {
  readonly task: TaskDefinition;
  readonly byId: ReadonlyMap<string, TaskNode>;
  readonly prefix: string;
  /** Written only while `shared` is false (see {@link ownFrame}). */
  readonly vars: Map<string, Value>;
  /** Set when paths split: the frame then belongs to several paths, and the first to write copies it. */
  shared: boolean;
  /** Parameters bound to an open location variable of a caller (set when the call is entered, then only read). */
  readonly aliases: ReadonlyMap<string, LocationVariable>;
  /** Qualified ids of the call's nodes (`prefix:node`), made once per call and shared by the paths that split inside it. */
  readonly qualified: Map<string, string>;
  /** Where the caller continues, and where it goes on a subtask exception. */
  readonly returnTo?: NodeId;
  readonly onError?: NodeId;
}

interface Block {
  readonly kind: 'selector' | 'parallel';
  /** As `Frame.shared`: a block of several paths is copied by the first that changes it (see {@link ownBlock}). */
  shared: boolean;
  readonly frameDepth: number;
  readonly branches: readonly NodeId[];
  /** Where the branches meet again; reaching it closes the block. */
  readonly join: NodeId;
  readonly qualified: string;
  nextBranch: number;
  /** Parallel: the actions the fork followed, the segment of branch 1, and the branches' last actions. */
  readonly frontierBefore: readonly string[];
  /** The segment branch 1 ended in (it may have handed over inside); the join continues there. */
  firstSegment: number;
  readonly collected: string[];
}

/**
 * A path's state. Paths split at every branch point (glue_objects: 398 times for 399 variants),
 * and what the two sides have in common so far they share instead of copying it: lists that only
 * grow are persistent (newest first, see {@link List}), frames and blocks are copied by the
 * first side that changes them, maps by the first side that writes. A split then costs a few
 * small arrays, not a copy of everything the path did (a profile of glue_objects spent a third
 * of its time in the garbage collector, most of it on such copies).
 */
interface State {
  kb: KnowledgeBase;
  /** The array is the path's own; a frame in it may be shared (see `Frame.shared`). */
  frames: Frame[];
  /** The array is the path's own; a block in it may be shared (see `Block.shared`). */
  blocks: Block[];
  at: NodeId;
  /** The array is the path's own; the segments are values (recording an action replaces its segment). */
  segments: DraftSegment[];
  current: number;
  /** Actions the next action must wait for; replaced, never changed (visits and paths share it). */
  frontier: readonly string[];
  choices: List<VariantChoice>;
  messages: List<SpeechEvent>;
  writes: List<KbWrite>;
  assumptions: List<string>;
  /** Copied before the path's first write after a split (`ownBound`). */
  bound: Map<LocationVariable, LocationId>;
  ownBound: boolean;
  /** Copied before the path's first write after a split (`ownExcluded`); its sets are replaced, never changed. */
  excluded: Map<LocationVariable, ReadonlySet<LocationId>>;
  ownExcluded: boolean;
  steps: number;
  /** Times each node was reached on the path (a loop's reruns get their own keys); forked in O(1) at every branch point. */
  visits: VisitCounts;
  /** The nodes reached so far, newest first. */
  path: List<NodeVisit>;
  callCount: number;
  /** The simulation's interner (shared by all its paths). */
  readonly shared: Interner;
}

/** A persistent list, newest first: adding to it shares everything before, so paths that split share their past. */
type List<T> = Cell<T> | undefined;
interface Cell<T> {
  readonly head: T;
  readonly tail: List<T>;
}

function cons<T>(head: T, tail: List<T>): Cell<T> {
  return { head, tail };
}

/** Oldest first. */
function toArray<T>(list: List<T>): T[] {
  let n = 0;
  for (let c = list; c; c = c.tail) n++;
  const out: T[] = new Array(n);
  for (let c = list; c; c = c.tail) out[--n] = c.head;
  return out;
}

/**
 * How often each node was reached on a path, forked in O(1) where paths split: each side writes
 * into a map of its own over the counts of before the split, which both read and neither
 * changes. Most reads miss (a node's first visit), so the chain below is kept short: past
 * {@link VisitCounts.DEPTH} layers it is merged into one map, which both sides then share.
 */
class VisitCounts {
  static readonly DEPTH = 6;
  #below: readonly Map<string, number>[];
  #own: Map<string, number>;

  constructor(below: readonly Map<string, number>[], own: Map<string, number>) {
    this.#below = below;
    this.#own = own;
  }

  get(key: string): number | undefined {
    const n = this.#own.get(key);
    if (n !== undefined) return n;
    for (let i = this.#below.length - 1; i >= 0; i--) {
      const m = this.#below[i]!.get(key);
      if (m !== undefined) return m;
    }
    return undefined;
  }

  set(key: string, n: number): void {
    this.#own.set(key, n);
  }

  /** The other side of a split; this side goes on over the same frozen counts. */
  fork(): VisitCounts {
    if (this.#own.size === 0) return new VisitCounts(this.#below, new Map());
    const below =
      this.#below.length < VisitCounts.DEPTH ? [...this.#below, this.#own] : [merged([...this.#below, this.#own])];
    this.#below = below;
    this.#own = new Map();
    return new VisitCounts(below, new Map());
  }

  /** Every count, in the order the nodes were first reached (what `probable_endless_loop` names on a tie). */
  entries(): [string, number][] {
    return [...merged([...this.#below, this.#own])];
  }
}

/** Layers oldest first into one map: a later layer's count wins, a key keeps its first place. */
function merged(layers: readonly Map<string, number>[]): Map<string, number> {
  const out = new Map<string, number>();
  for (const layer of layers) for (const [k, n] of layer) out.set(k, n);
  return out;
}

/** A segment while its path runs: its actions so far (a list shared with the paths that split after them). */
interface DraftSegment {
  readonly actions: List<PlannedAction>;
  readonly parallelGroup?: string;
}

/** A visit whose speech and worker step its own step fills in. */
type OpenVisit = { -readonly [K in keyof NodeVisit]: NodeVisit[K] };

class Abort {
  constructor(readonly problem: Omit<SimulationProblem, 'choices'>) {}
}

/** Lazily enumerates the execution variants (and failing paths) of an initialized task. */
export function* simulateVariants(
  library: TaskLibrary,
  kb: KnowledgeBase,
  init: InitializedTask,
  options: SimulationOptions = {},
): Generator<SimulationOutcome> {
  const opts = { ...DEFAULTS, ...options };
  const entry = entryOf(init.task);
  if (!entry) return;
  const started = opts.now?.();
  const root: State = {
    // Generate (§6.2.1): a working copy of the KB and a variable memory; the library is never modified.
    kb: kb.fork(),
    frames: [frame(init.task, '', new Map(init.variables), new Map())],
    blocks: [],
    at: entry.next,
    segments: [{ actions: undefined }],
    current: 0,
    frontier: [],
    choices: undefined,
    messages: undefined,
    writes: undefined,
    assumptions: undefined,
    bound: new Map(),
    ownBound: true,
    excluded: new Map(),
    ownExcluded: true,
    steps: 0,
    visits: new VisitCounts([], new Map()),
    path: undefined,
    callCount: 0,
    shared: new Interner(),
  };
  visit(root, root.frames[0]!, entry);
  const stack: State[] = [root];
  const shared = root.shared;
  let total = 0;
  let index = 0;
  while (stack.length) {
    const state = stack.pop()!;
    try {
      for (;;) {
        total++;
        state.steps++;
        if (
          state.steps > opts.maxStepsPerPath ||
          total > opts.maxTotalSteps ||
          (started !== undefined && opts.timeBudgetMs !== undefined && opts.now!() - started > opts.timeBudgetMs)
        ) {
          const hottest = state.visits.entries().sort((a, b) => b[1] - a[1])[0];
          throw new Abort({
            code: 'probable_endless_loop',
            message: `simulation stopped after ${state.steps} steps; node '${hottest?.[0] ?? state.at}' ran ${hottest?.[1] ?? 0} times — probably an endless loop`,
            task: top(state).task.id,
            node: hottest?.[0] ?? state.at,
          });
        }
        const result = step(state, library, opts);
        if (result === 'continue') continue;
        if (result === 'end') {
          yield { kind: 'variant', variant: finish(state, index++, shared) };
          break;
        }
        // A branch point: explore the alternatives depth first, in their declared order.
        for (let i = result.length - 1; i >= 0; i--) stack.push(result[i]!);
        break;
      }
    } catch (e) {
      if (!(e instanceof Abort)) throw e;
      yield {
        kind: 'problem',
        problem: {
          ...e.problem,
          choices: toArray(state.choices),
          actions: state.segments.flatMap((g) => toArray(g.actions)),
          visits: visitsOf(state),
        },
      };
      if (e.problem.code === 'probable_endless_loop' && total > opts.maxTotalSteps) return;
    }
  }
}

/** Collects every variant and problem (tests and small tasks; the planner uses the generator). */
export function simulateAll(
  library: TaskLibrary,
  kb: KnowledgeBase,
  init: InitializedTask,
  options: SimulationOptions = {},
): { variants: ExecutionVariant[]; problems: SimulationProblem[] } {
  const variants: ExecutionVariant[] = [];
  const problems: SimulationProblem[] = [];
  for (const o of simulateVariants(library, kb, init, options)) {
    if (o.kind === 'variant') variants.push(o.variant);
    else problems.push(o.problem);
  }
  return { variants, problems };
}

/** A task's nodes by id (definitions are replaced, never changed, by an edit). */
const nodesById = new WeakMap<TaskDefinition, ReadonlyMap<string, TaskNode>>();

function frame(
  task: TaskDefinition,
  prefix: string,
  vars: Map<string, Value>,
  aliases: Map<string, LocationVariable>,
  returnTo?: NodeId,
  onError?: NodeId,
): Frame {
  let byId = nodesById.get(task);
  if (!byId) {
    byId = new Map(task.nodes.map((n) => [n.id as string, n]));
    nodesById.set(task, byId);
  }
  return {
    task,
    byId,
    prefix,
    vars,
    shared: false,
    aliases,
    qualified: new Map(),
    ...(returnTo ? { returnTo } : {}),
    ...(onError ? { onError } : {}),
  };
}

function top(s: State): Frame {
  return s.frames[s.frames.length - 1]!;
}

/** A second path that goes on from where `s` is; from here on, neither sees what the other does. */
function clone(s: State): State {
  for (const f of s.frames) f.shared = true;
  for (const b of s.blocks) b.shared = true;
  s.ownBound = false;
  s.ownExcluded = false;
  return {
    kb: s.kb.fork(),
    frames: s.frames.slice(),
    blocks: s.blocks.slice(),
    at: s.at,
    segments: s.segments.slice(),
    current: s.current,
    frontier: s.frontier,
    choices: s.choices,
    messages: s.messages,
    writes: s.writes,
    assumptions: s.assumptions,
    bound: s.bound,
    ownBound: false,
    excluded: s.excluded,
    ownExcluded: false,
    steps: s.steps,
    visits: s.visits.fork(),
    path: s.path,
    callCount: s.callCount,
    shared: s.shared,
  };
}

/** The frame at `depth` (0 = root) as the path's own, copied first if other paths share it. */
function ownFrame(s: State, depth: number): Frame {
  const f = s.frames[depth]!;
  if (!f.shared) return f;
  const own: Frame = { ...f, vars: new Map(f.vars), shared: false };
  s.frames[depth] = own;
  return own;
}

/** The innermost block as the path's own, copied first if other paths share it. */
function ownBlock(s: State): Block {
  const i = s.blocks.length - 1;
  const b = s.blocks[i]!;
  if (!b.shared) return b;
  const own: Block = { ...b, collected: [...b.collected], shared: false };
  s.blocks[i] = own;
  return own;
}

function ownBound(s: State): Map<LocationVariable, LocationId> {
  if (!s.ownBound) {
    s.bound = new Map(s.bound);
    s.ownBound = true;
  }
  return s.bound;
}

function ownExcluded(s: State): Map<LocationVariable, ReadonlySet<LocationId>> {
  if (!s.ownExcluded) {
    s.excluded = new Map(s.excluded);
    s.ownExcluded = true;
  }
  return s.excluded;
}

/** Records that the path reaches `node` now (after what the next action would wait for); returns its key. */
function visit(s: State, f: Frame, node: TaskNode): OpenVisit {
  const q = qualify(f, node.id);
  const task = f.task.id;
  const runs = (s.visits.get(q) ?? 0) + 1;
  s.visits.set(q, runs);
  // A node run again (a loop) is a new visit, and a robot node a new action, with its own key.
  const v: OpenVisit = { key: runs > 1 ? `${q}#${runs}` : q, task, node: node.id, kind: node.type, after: s.frontier };
  s.path = cons<NodeVisit>(v, s.path);
  return v;
}

function visitsOf(s: State): NodeVisit[] {
  return toArray(s.path);
}

function qualify(f: Frame, node: string): string {
  if (!f.prefix) return node;
  let q = f.qualified.get(node);
  if (q === undefined) {
    q = `${f.prefix}:${node}`;
    f.qualified.set(node, q);
  }
  return q;
}

/** Moves to `target`, closing the selector/parallel blocks whose continuation it is. */
function goTo(s: State, target: NodeId): void {
  for (;;) {
    const last = s.blocks[s.blocks.length - 1];
    if (!last || last.frameDepth !== s.frames.length || target !== last.join) break;
    if (last.kind === 'parallel') {
      const block = ownBlock(s);
      block.collected.push(...s.frontier);
      if (block.nextBranch === 1) block.firstSegment = s.current;
      if (block.nextBranch < block.branches.length) {
        s.current = newSegment(s, block.qualified);
        s.frontier = block.frontierBefore;
        s.at = block.branches[block.nextBranch++]!;
        return;
      }
      // All branches done: the join waits for every branch (synchronisation, §4.5.5).
      s.current = block.firstSegment;
      s.frontier = [...new Set(block.collected)];
    }
    s.blocks.pop();
  }
  s.at = target;
}

function newSegment(s: State, parallelGroup?: string): number {
  s.segments.push(parallelGroup ? { actions: undefined, parallelGroup } : { actions: undefined });
  return s.segments.length - 1;
}

type StepOptions = typeof DEFAULTS & { outcomes?: ReadonlyMap<string, string> };

/** Runs one node: its kind's step, through the path's step context. */
function step(s: State, library: TaskLibrary, opts: StepOptions): 'continue' | 'end' | State[] {
  const f = top(s);
  const node = f.byId.get(s.at);
  if (!node)
    throw new Abort({
      code: 'dangling_transition',
      message: `no node '${s.at}' in task '${f.task.id}'`,
      task: f.task.id,
      node: s.at,
    });
  const v = visit(s, f, node);
  const result = kindOf(node).step(node, new PathStep(s, f, node, qualify(f, node.id), v, library, opts));
  return typeof result === 'string' ? result : (result as readonly SimulationPath[] as unknown as State[]);
}

/** The step context a node kind runs in: one node on one path (see `StepContext`). */
class PathStep implements StepContext {
  readonly taskId: TaskId;
  readonly kb: KnowledgeBase;
  readonly callDepth: number;
  readonly maxCallDepth: number;
  #env: ExprEnv | undefined;

  constructor(
    private readonly s: State,
    private f: Frame,
    private readonly node: TaskNode,
    readonly qualified: string,
    private readonly v: OpenVisit,
    private readonly library: TaskLibrary,
    private readonly opts: StepOptions,
  ) {
    this.taskId = f.task.id;
    this.kb = s.kb;
    this.callDepth = s.frames.length;
    this.maxCallDepth = opts.maxCallDepth;
  }

  // Built on first use: most nodes evaluate nothing.
  #environment(): ExprEnv {
    this.#env ??= makeEnv(this.s, this.f);
    return this.#env;
  }

  goTo(target: NodeId): 'continue' {
    goTo(this.s, target);
    return 'continue';
  }

  abort(code: string, message: string, extra: Partial<SimulationProblem> = {}): never {
    throw new Abort({ code, message, task: this.f.task.id, node: this.qualified, ...extra });
  }

  value(source: string, what: string): Value {
    const ast = parseCached(source);
    if (!ast.ok) return this.abort('invalid_expression', `${what}: ${ast.message}`);
    const r = evaluate(ast.ast, this.#environment());
    if (!r.ok)
      return this.abort('evaluation_failed', `${what} '${source}': ${r.issues.map((i) => i.message).join('; ')}`);
    return r.value;
  }

  property(source: string, what: string): PropertyValue {
    return toProperty(this.value(source, what));
  }

  render(template: string): string | undefined {
    return render(template, this.#environment());
  }

  emit(text: string, kind: 'say' | 'log'): void {
    const m = { node: this.qualified, text, kind };
    this.s.messages = cons<SpeechEvent>(m, this.s.messages);
    this.v.speech = m;
  }

  renderSpoken(template: string): Readonly<Record<string, string>> | undefined {
    const env = this.#environment();
    const kb = this.s.kb;
    // The model writes its texts in English; the vocabulary may give the node's text in further
    // languages (vocabulary.yaml `tasks.<task>.say.<node>`, read through an index until every
    // vocabulary has `tasks`).
    const en = render(template, env, spokenFormat(kb, 'en'));
    if (en === undefined) return undefined;
    const out: Record<string, string> = { en };
    const tasks = (
      kb.vocabulary as {
        readonly tasks?: ReadonlyMap<string, { readonly say?: ReadonlyMap<string, Readonly<Record<string, string>>> }>;
      }
    ).tasks;
    const more = tasks?.get(this.taskId)?.say?.get(this.node.id);
    for (const [lang, text] of Object.entries(more ?? {})) {
      if (lang === 'en') continue;
      const t = render(text, env, spokenFormat(kb, lang));
      if (t !== undefined) out[lang] = t;
    }
    return out;
  }

  awaitWorker(step: WorkerStepSpec): void {
    this.v.workerStep = step;
    // What follows waits for the worker, like for a robot action.
    this.s.frontier = [this.v.key];
  }

  getVariable(name: string): Value | undefined {
    return this.f.vars.get(name);
  }

  setVariable(name: string, value: Value): void {
    if (this.f.shared) {
      // The frame becomes this path's own; the environment read the shared one.
      this.f = ownFrame(this.s, this.s.frames.lastIndexOf(this.f));
      this.#env = undefined;
    }
    this.f.vars.set(name, value);
  }

  recordWrite(change: KbChange): void {
    this.s.writes = cons<KbWrite>({ node: this.qualified, after: this.s.frontier, change }, this.s.writes);
  }

  resolveLocation(term: string): LocationTerm {
    return resolveLocation(this.s, this.f, term);
  }

  decide(condition: string): boolean | readonly SimulationPath[] {
    const s = this.s;
    const q = this.qualified;
    const ast = parseCached(condition);
    if (!ast.ok) return this.abort('invalid_expression', `condition: ${ast.message}`);
    const env = this.#environment();
    // A comparison of a still-open location with a known one decides nothing yet: split the
    // path into "equal" (the variable is bound here) and "not equal" (that value is excluded),
    // then run this node again on each side.
    const open = undecidedComparison(ast.ast, env, s);
    if (open) {
      // Each side runs this node again, and reaches it then.
      s.path = s.path!.tail;
      return [0, 1].map((branch) => {
        // The path itself goes on as the last alternative: one copy fewer per branch point.
        const c = branch === 1 ? s : clone(s);
        const label = `${open.variable} ${branch === 0 ? '=' : '≠'} ${open.location}`;
        c.choices = cons<VariantChoice>({ node: q, kind: 'assumption', branch, label }, c.choices);
        c.assumptions = cons(label, c.assumptions);
        if (branch === 0) bindOpen(c, open.variable, open.location);
        else {
          ownExcluded(c).set(open.variable, new Set(c.excluded.get(open.variable)).add(open.location));
        }
        c.visits.set(q, (c.visits.get(q) ?? 1) - 1);
        c.steps--;
        return c as unknown as SimulationPath;
      });
    }
    const r = evaluate(ast.ast, env);
    if (!r.ok)
      return this.abort('evaluation_failed', `condition '${condition}': ${r.issues.map((i) => i.message).join('; ')}`);
    if (typeof r.value !== 'boolean')
      return this.abort('type_mismatch', `condition '${condition}' is ${JSON.stringify(r.value)}, not true or false`);
    return r.value;
  }

  handOver(): void {
    if (this.s.segments[this.s.current]!.actions) this.s.current = newSegment(this.s);
  }

  chooseBranch(block: NodeBlock): readonly SimulationPath[] {
    const q = this.qualified;
    const last = block.branches.length - 1;
    return block.branches.map((b, branch) => {
      // The path itself goes on as the last branch: one copy fewer per branch point.
      const c = branch === last ? this.s : clone(this.s);
      c.choices = cons<VariantChoice>(
        { node: q, kind: 'selector', branch, label: `branch ${branch + 1} of ${q}` },
        c.choices,
      );
      c.blocks.push({
        kind: 'selector',
        shared: false,
        frameDepth: c.frames.length,
        branches: block.branches,
        join: block.join,
        qualified: q,
        nextBranch: 1,
        frontierBefore: [],
        firstSegment: c.current,
        collected: [],
      });
      c.at = b;
      return c as unknown as SimulationPath;
    });
  }

  forkBranches(block: NodeBlock): 'continue' {
    const s = this.s;
    if (block.branches.length === 0) return this.goTo(block.join);
    s.blocks.push({
      kind: 'parallel',
      shared: false,
      frameDepth: s.frames.length,
      branches: block.branches,
      join: block.join,
      qualified: this.qualified,
      nextBranch: 1,
      frontierBefore: s.frontier,
      firstSegment: s.current,
      collected: [],
    });
    s.at = block.branches[0]!;
    return 'continue';
  }

  enterTask(
    callee: TaskDefinition,
    args: Readonly<Record<string, Value>>,
    aliases: ReadonlyMap<string, LocationVariable>,
    returnTo: NodeId,
    onError?: NodeId,
  ): 'continue' {
    const entry = entryOf(callee);
    if (!entry) return this.abort('unknown_task', `task '${callee.id}' has no entry node`);
    const params = entry.parameters.filter((p) => !aliases.has(p.name));
    const bound = bindArguments(params, args, this.s.kb);
    if (!bound.ok) {
      return this.abort(
        'invalid_subtask_arguments',
        `call of '${callee.id}': ${bound.issues.map((i) => i.message).join('; ')}`,
        { argumentIssues: bound.issues },
      );
    }
    const s = this.s;
    s.callCount++;
    const prefix = `${this.f.prefix ? `${this.f.prefix}/` : ''}${this.node.id}`;
    s.frames.push(frame(callee, prefix, bound.value, new Map(aliases), returnTo, onError));
    visit(s, top(s), entry);
    s.at = entry.next;
    return 'continue';
  }

  leaveTask(): 'continue' | 'end' {
    const s = this.s;
    if (s.frames.length === 1) return 'end';
    s.frames.pop();
    goTo(s, this.f.returnTo!);
    return 'continue';
  }

  raise(message: string): 'continue' {
    const s = this.s;
    // Unwind to the nearest call that handles subtask errors (§7.3.3: the caller handles them).
    while (s.frames.length > 1) {
      const callee = s.frames.pop()!;
      if (callee.onError) {
        goTo(s, callee.onError);
        return 'continue';
      }
    }
    return this.abort('exception', message);
  }

  task(id: string): TaskDefinition | undefined {
    return this.library.get(id);
  }

  segmentRobot(): string {
    return segmentRobot(this.s);
  }

  actionKey(): string {
    return this.v.key;
  }

  replayedOutcome(key: string): string | undefined {
    return this.opts.outcomes?.get(key);
  }

  recordAction(a: RecordedAction): void {
    const s = this.s;
    const action: PlannedAction = {
      key: a.key,
      task: this.f.task.id,
      node: this.node.id,
      skill: a.skill,
      location: a.location,
      inputs: a.inputs,
      segment: s.current,
      dependsOn: s.frontier,
      ...(a.retry !== undefined ? { retry: a.retry } : {}),
      ...(a.timeout !== undefined ? { timeout: a.timeout } : {}),
      ...(a.robots !== undefined ? { robots: a.robots } : {}),
      ...(a.outcome !== undefined ? { outcome: a.outcome } : {}),
    };
    const g = s.segments[s.current]!;
    const actions = cons(s.shared.recorded(action), g.actions);
    s.segments[s.current] = g.parallelGroup ? { actions, parallelGroup: g.parallelGroup } : { actions };
    s.frontier = [a.key];
  }
}

/** The stand-in instance for "the robot of the current segment" in the simulated KB. */
/** Stand-in ids by segment (made once, not at every robot node of every path). */
const standIns: string[] = [];

function segmentRobot(s: State): string {
  let id = standIns[s.current];
  if (id === undefined) {
    id = `⟨robot of segment ${s.current}⟩`;
    standIns[s.current] = id;
  }
  if (!s.kb.getInstance(id)) {
    s.kb.applyChange({
      type: 'instance_add',
      instance: { id: id as never, concepts: ['Robot' as never], properties: {}, name: id, synonyms: [] },
    });
  }
  return id;
}

/** `$x` through the frame: a bound location, an alias of a caller's open variable, or open itself. */
function resolveLocation(s: State, f: Frame, term: string): LocationTerm {
  if (!term.startsWith('$')) return term as LocationTerm;
  const name = term.slice(1);
  const v = f.vars.get(name);
  if (v !== undefined && isRef(v)) return substitute(s, v.id);
  const alias = f.aliases.get(name);
  if (alias) return substitute(s, alias);
  // Open variables of the root task keep their name (`$location_B`, as in §7.4); those of subtasks
  // are qualified by the call so that two calls do not share one by accident.
  return substitute(s, f.prefix ? `$${f.prefix}:${name}` : term);
}

function substitute(s: State, id: string): LocationTerm {
  return (s.bound.get(id as LocationVariable) ?? id) as LocationTerm;
}

/** Fixes an open variable for the rest of the path, including where the KB already mentions it. */
function bindOpen(s: State, variable: LocationVariable, location: LocationId): void {
  ownBound(s).set(variable, location);
  for (const inst of s.kb.instancesWhere('location', variable)) s.kb.setProperty(inst.id, 'location', location);
}

/** The first `a == b` / `a != b` in `ast` comparing an open location variable with a known location. */
function undecidedComparison(
  ast: Expr,
  env: ExprEnv,
  s: State,
): { variable: LocationVariable; location: LocationId } | undefined {
  let found: { variable: LocationVariable; location: LocationId } | undefined;
  const visit = (e: Expr): void => {
    if (found) return;
    if (e.kind === 'binary' && (e.operator === '==' || e.operator === '!=')) {
      const l = evaluate(e.left, env);
      const r = evaluate(e.right, env);
      if (
        l.ok &&
        r.ok &&
        isRef(l.value) &&
        isRef(r.value) &&
        l.value.ref === 'location' &&
        r.value.ref === 'location'
      ) {
        const [a, b] = [l.value.id, r.value.id];
        const open =
          isLocationVariable(a) && !isLocationVariable(b)
            ? { variable: a, location: b }
            : isLocationVariable(b) && !isLocationVariable(a)
              ? { variable: b, location: a }
              : undefined;
        if (open && !s.excluded.get(open.variable)?.has(open.location as LocationId))
          found = open as { variable: LocationVariable; location: LocationId };
      }
    }
    for (const child of childrenOf(e)) visit(child);
  };
  visit(ast);
  return found;
}

/** Open location variables appear in expressions as location references whose id is `$name`. */
function makeEnv(s: State, f: Frame): ExprEnv {
  return {
    getVariable(name) {
      const v = f.vars.get(name);
      if (v !== undefined) return isRef(v) && v.ref === 'location' ? locationRef(substitute(s, v.id)) : v;
      const alias = f.aliases.get(name);
      return alias ? locationRef(substitute(s, alias)) : undefined;
    },
    getProperty(id, property) {
      const pv = s.kb.getProperty(id, property);
      if (pv === undefined) return undefined;
      return toValue(s.kb, pv, (v) => substitute(s, v));
    },
    // Methods, not arrow properties: the runtime (tsx) gives every named arrow its name at
    // creation, and an environment is made for every step.
    isA(id, concept) {
      return s.kb.isA(id, concept);
    },
    hasConcept(concept) {
      return s.kb.tbox.resolve(concept) !== undefined;
    },
    functions: taskFunctions(s.kb),
  };
}

/** KB value → expression value: ids of locations and instances become references. */
export function toValue(kb: KnowledgeBase, pv: PropertyValue, resolveOpen: (v: string) => string = (v) => v): Value {
  if (typeof pv === 'string') {
    if (pv.startsWith('$')) {
      const resolved = resolveOpen(pv);
      return locationRef(resolved);
    }
    if (kb.getLocation(pv)) return locationRef(pv);
    if (kb.getInstance(pv)) return instanceRef(pv);
    return pv;
  }
  if (pv === null || typeof pv === 'number' || typeof pv === 'boolean') return pv;
  if (Array.isArray(pv)) return pv.map((x) => toValue(kb, x, resolveOpen));
  return JSON.stringify(pv);
}

/** Expression value → KB value: references become their ids. */
export function toProperty(v: Value): PropertyValue {
  if (Array.isArray(v)) return v.map(toProperty);
  if (isRef(v as Value)) return (v as { id: string }).id;
  return v as PropertyValue;
}

function render(source: string, env: ExprEnv, format?: (v: Value) => string): string | undefined {
  const t = templateCached(source);
  if (!t.ok) return undefined;
  const r = renderTemplate(t.template, env, format);
  return r.ok ? r.text : undefined;
}

/** Values as people hear them: instances and locations by their display name in `lang`, enum values by the vocabulary's word. */
function spokenFormat(kb: KnowledgeBase, lang: string): (v: Value) => string {
  const say = (v: Value): string => {
    if (Array.isArray(v)) return v.map(say).join(', ');
    if (isRef(v as Value)) {
      const id = (v as { id: string }).id;
      const thing = kb.getInstance(id) ?? kb.getLocation(id);
      return thing ? displayName(thing, lang) : id;
    }
    if (typeof v === 'string') return spokenValue(kb.vocabulary, v, lang);
    return formatValue(v);
  };
  return say;
}

// A model's expressions and texts are parsed once, not once per path that reaches them (glue_objects
// renders its message on each of its 344 paths). Both caches are bounded: the model is finite, but
// a long-running server sees edit after edit.
const templates = new Map<string, ReturnType<typeof parseTemplate>>();
function templateCached(source: string): ReturnType<typeof parseTemplate> {
  let t = templates.get(source);
  if (!t) {
    t = parseTemplate(source);
    if (templates.size > 10_000) templates.clear();
    templates.set(source, t);
  }
  return t;
}

const parsed = new Map<string, { ok: true; ast: Expr } | { ok: false; message: string }>();
function parseCached(source: string): { ok: true; ast: Expr } | { ok: false; message: string } {
  let r = parsed.get(source);
  if (!r) {
    const p = parse(source);
    r = p.ok ? { ok: true, ast: p.ast } : { ok: false, message: p.issues.map((i) => i.message).join('; ') };
    if (parsed.size > 10_000) parsed.clear();
    parsed.set(source, r);
  }
  return r;
}

/**
 * Equal actions and segments of one simulation's variants are one object each: paths that share
 * a prefix share its actions, and a segment done alike in many variants (ship_object has 350
 * variants of 8 distinct segments) is one segment. Consumers treat variants as values; whatever
 * they work out per segment then serves every variant that has it.
 */
class Interner {
  /**
   * Actions by key, then by content. Paths that split at a selector each run the nodes after it,
   * so an action done alike on many paths (the way back of glue_objects after each of the ways
   * there) is recorded once per path; here it becomes one object again, and so do the segments
   * made of such actions (glue_objects: 1,962 recorded actions, 313 distinct). A key has a
   * handful of contents, compared field by field: no content string is built per recorded action.
   */
  readonly #byKey = new Map<string, PlannedAction[]>();
  /** A recorded action at the places variants put it (segment renumbered, variable bound). */
  readonly #placed = new WeakMap<PlannedAction, PlannedAction[]>();
  /** Segments by index, parallel group and then action after action (a trie of objects). */
  readonly #segments = new Map<string, Trie>();

  /** The action a path just recorded, as the one object of its content. */
  recorded(a: PlannedAction): PlannedAction {
    return this.#find(a, a.location, a.segment) ?? this.#add(a);
  }

  /** A recorded action in its variant: its segment renumbered, its variable bound (when the path bound it). */
  action(a: PlannedAction, location: LocationTerm, segment: number): PlannedAction {
    if (a.location === location && a.segment === segment) return a;
    let placed = this.#placed.get(a);
    if (placed) {
      for (const p of placed) if (p.segment === segment && p.location === location) return p;
    } else {
      placed = [];
      this.#placed.set(a, placed);
    }
    const out = this.#find(a, location, segment) ?? this.#add({ ...a, location, segment });
    placed.push(out);
    return out;
  }

  /** The known action with `a`'s content at `location` in `segment`. */
  #find(a: PlannedAction, location: LocationTerm, segment: number): PlannedAction | undefined {
    const same = this.#byKey.get(a.key);
    if (same) for (const b of same) if (b.segment === segment && b.location === location && sameContent(a, b)) return b;
    return undefined;
  }

  #add(a: PlannedAction): PlannedAction {
    const same = this.#byKey.get(a.key);
    if (same) same.push(a);
    else this.#byKey.set(a.key, [a]);
    return a;
  }

  segment(index: number, actions: PlannedAction[], parallelGroup: string | undefined): RobotSegment {
    const head = `${index}\u0000${parallelGroup ?? ''}`;
    let node: Trie | undefined = this.#segments.get(head);
    if (!node) {
      node = { next: new Map() };
      this.#segments.set(head, node);
    }
    for (const a of actions) {
      let child: Trie | undefined = node.next.get(a);
      if (!child) {
        child = { next: new Map() };
        node.next.set(a, child);
      }
      node = child;
    }
    node.segment ??= {
      index,
      actions,
      requirement: aggregate(actions.map((a): SimpleRequirement => simpleRequirement(a.skill, [a.location]))),
      ...(parallelGroup ? { parallelGroup } : {}),
    };
    return node.segment;
  }
}

/**
 * Whether two actions of one key have the same content besides place and segment. The key is the
 * node's qualified id on the path (a loop's rerun gets `#n`), which fixes task, node, skill,
 * retry, timeout and robots; what the path adds is what it waits for, the evaluated inputs (in
 * their order) and a replayed outcome.
 */
function sameContent(a: PlannedAction, b: PlannedAction): boolean {
  if (a === b) return true;
  if (a.outcome !== b.outcome || !sameStrings(a.dependsOn, b.dependsOn)) return false;
  const x = a.inputs;
  const y = b.inputs;
  if (x === y) return true;
  const names = Object.keys(x);
  const others = Object.keys(y);
  if (names.length !== others.length) return false;
  for (let i = 0; i < names.length; i++) {
    const name = names[i]!;
    if (others[i] !== name) return false;
    const v = x[name];
    const w = y[name];
    if (v === w) continue;
    if (typeof v === 'string' || typeof w === 'string' || JSON.stringify(v) !== JSON.stringify(w)) return false;
  }
  return true;
}

function sameStrings(a: readonly string[], b: readonly string[]): boolean {
  if (a === b) return true;
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

interface Trie {
  readonly next: Map<PlannedAction, Trie>;
  segment?: RobotSegment;
}

function finish(s: State, index: number, shared: Interner): ExecutionVariant {
  // Renumber the non-empty segments 0..n-1; ordering lives on the actions, so empty ones just vanish.
  // Plain loops: this runs once per variant, hundreds of times per plan.
  const segments: RobotSegment[] = [];
  const requirement: RobotSegment['requirement'][] = [];
  const all: PlannedAction[] = [];
  for (const g of s.segments) {
    if (!g.actions) continue;
    const idx = segments.length;
    const actions = toArray(g.actions);
    for (let k = 0; k < actions.length; k++) {
      const a = actions[k]!;
      actions[k] = shared.action(a, substitute(s, a.location), idx);
    }
    const segment = shared.segment(idx, actions, g.parallelGroup);
    segments.push(segment);
    requirement.push(segment.requirement);
    for (const a of segment.actions) all.push(a);
  }
  return {
    index,
    choices: toArray(s.choices),
    segments,
    requirement,
    actions: all,
    messages: toArray(s.messages),
    writes: toArray(s.writes),
    visits: visitsOf(s),
    assumptions: toArray(s.assumptions),
    constraints: { bound: s.bound, excluded: s.excluded },
    finalKb: s.kb,
    steps: s.steps,
  };
}
