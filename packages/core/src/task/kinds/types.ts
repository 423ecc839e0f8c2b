import type { z } from 'zod';
import type { ExprType, Value } from '../../expr/index.ts';
import type { LocationTerm, LocationVariable, TaskId } from '../../ids.ts';
import type { KbChange, KnowledgeBase } from '../../kb/knowledgeBase.ts';
import type { PropertyValue } from '../../kb/values.ts';
import type { ArgumentIssue } from '../argumentIssue.ts';
import type { SkillInput } from '../skillCatalogue.ts';
import type { LocalizedText } from '../../localized.ts';
import type { Expression, NodeId, Parameter, TaskDefinition, TaskNode, Transition } from '../model.ts';

/**
 * The contract every node kind fulfils (STYLE.md §6 rule 8): one module per kind declares its
 * file schema, file ↔ domain conversion, transitions (the editor's handles), validation,
 * simulation step, iTax class, palette entry, inspector fields and defaults. Shared algorithms
 * (validation, simulation, iTax, the editor) go through this contract and never look at
 * `node.type` themselves.
 */

/** Groups of the editor's palette. */
export type NodeCategory = 'start-end' | 'robot' | 'flow' | 'people' | 'data' | 'structure';

/** Every palette category, in palette order. */
export const NODE_CATEGORIES: readonly NodeCategory[] = ['start-end', 'robot', 'flow', 'structure', 'people', 'data'];

/** The fixed set of node icons; the editor maps each to an inline SVG. */
export type NodeIcon =
  | 'play'
  | 'flag'
  | 'robot'
  | 'handover'
  | 'speech'
  | 'calculator'
  | 'fork'
  | 'alternatives'
  | 'parallel'
  | 'subtask'
  | 'alert'
  | 'note';

/** Every node icon name (so the editor can check it has a drawing for each). */
export const NODE_ICONS: readonly NodeIcon[] = [
  'play',
  'flag',
  'robot',
  'handover',
  'speech',
  'calculator',
  'fork',
  'alternatives',
  'parallel',
  'subtask',
  'alert',
  'note',
];

/** How a node kind shows up in the editor's palette and on the canvas. */
export interface NodePalette {
  readonly label: LocalizedText;
  /** One or two sentences for the palette tooltip. */
  readonly help: LocalizedText;
  readonly category: NodeCategory;
  readonly icon: NodeIcon;
  /** CSS colour of the node's header. */
  readonly colour: string;
}

/** What kind of edge a handle draws. */
export type HandleKind = Transition['kind'];

/** Path of a field inside a node's data (file or domain). */
export type FieldPath = readonly (string | number)[];

/**
 * One outgoing handle of a node, connected or not: the editor draws one per handle, and an edge
 * drawn from it becomes a call of the kind's `connect`.
 */
export interface NodeHandle {
  /** Stable within the node: `next`, `then`, `success`, `defect`, `branch:0`, `branch:new`, … */
  readonly id: string;
  /** The name validation messages use (`next`, `defect`, `branch 2`); see `Transition.label`. */
  readonly name: string;
  readonly label: LocalizedText;
  readonly kind: HandleKind;
  /** Where the transition is written in the node's file data (`['next']`, `['on', 'defect']`, `['branches', 1]`). */
  readonly path: FieldPath;
  /** The node it goes to; absent while it is not connected. */
  readonly target?: NodeId;
  /** Whether the task is incomplete while it is not connected. */
  readonly required: boolean;
  /** Connecting it adds a new transition (a selector's "add branch"); it never has a target. */
  readonly adds?: boolean;
  /** A slot of a list (a branch): disconnecting removes the slot, `insert` adds one before it. */
  readonly slot?: boolean;
}

/** Options of `NodeKind.connect`. */
export interface ConnectOptions {
  /** For a list slot (`branch:1`): insert a new slot there instead of replacing its target. */
  readonly insert?: boolean;
}

/** A choice of an `enum` field. */
export interface FieldOption {
  readonly value: string;
  readonly label: LocalizedText;
}

/** The editable value types of inspector fields (the editor has one widget per `type`). */
export type FieldSpec =
  | { readonly type: 'expression'; readonly expects?: ExprType }
  | { readonly type: 'location-term' }
  | { readonly type: 'template' }
  | { readonly type: 'enum'; readonly options: readonly FieldOption[] }
  | {
      readonly type: 'number';
      readonly integer?: boolean;
      readonly min?: number;
      readonly max?: number;
      readonly unit?: string;
    }
  | { readonly type: 'boolean' }
  | { readonly type: 'text'; readonly multiline?: boolean }
  | { readonly type: 'skill' }
  | { readonly type: 'task-ref' }
  | { readonly type: 'concepts' }
  | { readonly type: 'parameters' }
  | { readonly type: 'sentences' }
  | { readonly type: 'computation-steps' }
  | { readonly type: 'skill-inputs'; readonly skill: string; readonly inputs: readonly SkillInput[] }
  | { readonly type: 'call-arguments' }
  | { readonly type: 'branches' };

/** The value types an inspector field can have. */
export type FieldType = FieldSpec['type'];

/** One editable field of a node, so that the editor can generate the inspector form. */
export type FieldDescriptor = FieldSpec & {
  /** Where the value sits in the domain node (`['condition']`, `['notFound']`); read and write with `readNodeField`/`writeNodeField`. */
  readonly path: FieldPath;
  /** Where it sits in the node's file data: issue paths (`nodes.<id>.<filePath>`) point here. */
  readonly filePath: FieldPath;
  readonly label: LocalizedText;
  readonly help: LocalizedText;
  readonly required: boolean;
};

/** What `create` may be told about the node to make. */
export interface CreateNodeOptions {
  /** Robot nodes: the skill the palette entry stands for. */
  readonly skill?: string;
  /** Call nodes: the task to call. */
  readonly task?: string;
  readonly position?: { readonly x: number; readonly y: number };
}

/** Fields every node has, converted once by the shared file code. */
export interface NodeBaseFields {
  readonly id: NodeId;
  readonly label?: string;
  readonly description?: string;
  readonly position?: { readonly x: number; readonly y: number };
}

/** A variable a node assigns, for validation's flow-insensitive typing. */
export interface VariableDeclaration {
  readonly name: string;
  /** Its type when the node fixes it (`find` → instance, `increment` → number). */
  readonly type?: ExprType;
  /** Otherwise the expression its type is inferred from (`set`). */
  readonly inferFrom?: Expression;
  /** Concepts an instance it holds is all of (`find` → its concepts); validation checks properties and skills against them. */
  readonly concepts?: readonly string[];
}

/**
 * What taking one of a node's transitions tells about the data: an `if` node's `then` means its
 * condition holds, its `else` that it does not. Validation narrows a variable's concepts with it
 * (`x is PressableEntity` before a press node).
 */
export interface NodeGuard {
  readonly handle: string;
  readonly condition: Expression;
  readonly holds: boolean;
}

/** The robot action a node stands for, as validation sees it before anything runs. */
export interface NodeAction {
  readonly skill: string;
  /** A location id or `$variable`. */
  readonly location: string;
  /** Concepts of which the robot doing it must be one; absent: any robot. */
  readonly robots?: readonly string[];
}

/** Selector and parallel nodes: separate branch regions that meet again at `join`. */
export interface NodeBlock {
  readonly branches: readonly NodeId[];
  readonly join: NodeId;
}

/** What a kind's validation can use and report through. */
export interface NodeValidationContext {
  readonly kb: KnowledgeBase;
  /** Parameters of the task's entry node. */
  readonly parameters: readonly Parameter[];
  /** A task by id (the one being validated included, so self-calls resolve). */
  task(id: string): TaskDefinition | undefined;
  taskIds(): readonly string[];
  /** Whether a task's file exists but could not be read: its errors are reported there, once. */
  taskUnreadable(id: string): boolean;
  /** Reports a problem of this node; `field` is the path inside the node's file data. */
  report(code: string, message: string, field?: FieldPath, severity?: 'error' | 'warning'): void;
  /** Parses and type-checks an expression (variables, concepts, functions, expected type). */
  expression(source: Expression, field: FieldPath, expected?: ExprType): void;
  /** Checks a `{expression}` template. */
  template(source: string, field: FieldPath): void;
  /** Checks a location id or `$variable`. */
  locationTerm(term: string, field: FieldPath): void;
  /**
   * The concepts the value of an expression is known to be all of at this node (a parameter's
   * concepts, a `find`'s, narrowed by `is` conditions on the way here; a fixed instance's own):
   * undefined when nothing is known statically.
   */
  conceptsOf(source: Expression): { readonly concepts: readonly string[]; readonly instance?: string } | undefined;
  /** ` (did you mean 'x'?)` when a candidate is close to `name`, else ''. */
  suggest(name: string, candidates: Iterable<string>): string;
}

/** One way the simulation continues after a branch point; opaque to kinds. */
export interface SimulationPath {
  readonly __brand: 'SimulationPath';
}

/** What a simulation step leads to: keep going, the task ended, or a branch point. */
export type StepResult = 'continue' | 'end' | readonly SimulationPath[];

/** A robot action as a kind records it; the simulation adds task, node, segment and ordering. */
export interface RecordedAction {
  readonly key: string;
  readonly skill: string;
  readonly location: LocationTerm;
  readonly inputs: Readonly<Record<string, PropertyValue>>;
  readonly retry?: number;
  readonly timeout?: number;
  readonly outcome?: string;
  /** Concepts of which the robot must be one (the node's `robots`). */
  readonly robots?: readonly string[];
}

/**
 * An interaction node the run waits at until the worker has done what it asks (or answered):
 * a worker step. Later robot actions depend on it.
 */
export interface WorkerStepSpec {
  /** What the worker is asked, per language, with display names ("Please fetch the front wheel."). */
  readonly text: Readonly<Record<string, string>>;
  readonly expects: 'done' | 'answer';
  /** The answers the worker may give (`expects: answer`). */
  readonly options?: readonly string[];
  /** Seconds the run waits before a person is asked what to do; absent: the planner's default. */
  readonly timeoutS?: number;
  /** The worker's own estimate of the step in seconds; absent: the planner's default. */
  readonly durationS?: number;
  /** Where the worker does it (they walk there from where they stand); absent: where they stand. */
  readonly location?: LocationTerm;
}

/**
 * The simulation's services for one step of one path (thesis §6.2.2): the path's state (KB fork,
 * variables, segments, blocks, frames) stays inside the simulation.
 */
export interface StepContext {
  /** The node id prefixed by the calls it sits in (`bring/move_object:grab_a`). */
  readonly qualified: string;
  readonly taskId: TaskId;
  /** The path's working copy of the KB. */
  readonly kb: KnowledgeBase;
  /** Continues at `target`, closing the selector/parallel blocks it is the continuation of. */
  goTo(target: NodeId): 'continue';
  /** Ends the path with a problem. */
  abort(code: string, message: string, extra?: { readonly argumentIssues?: readonly ArgumentIssue[] }): never;
  /** Evaluates an expression (aborts the path on a parse or evaluation failure, naming `what`). */
  value(source: Expression, what: string): Value;
  /** `value` converted to a KB value (references become ids). */
  property(source: Expression, what: string): PropertyValue;
  /** Renders a `{expression}` template; undefined when it cannot be rendered. */
  render(template: string): string | undefined;
  /** Records speech or a log line. */
  emit(text: string, kind: 'say' | 'log'): void;
  /**
   * Renders a template for people: instances and locations by their display names, per language
   * the text exists in (the model's own text is English); undefined when it cannot be rendered.
   */
  renderSpoken(template: string): Readonly<Record<string, string>> | undefined;
  /** Makes this node a worker step: the run waits for the worker, and what follows waits for it. */
  awaitWorker(step: WorkerStepSpec): void;
  getVariable(name: string): Value | undefined;
  setVariable(name: string, value: Value): void;
  /** Records a KB write, applied in execution after the actions that precede it. */
  recordWrite(change: KbChange): void;
  /** A location term through the current call frame: a location id or an open `$variable`. */
  resolveLocation(term: string): LocationTerm;
  /** Evaluates a condition; splits the path when it compares a still-open location variable. */
  decide(condition: Expression): boolean | readonly SimulationPath[];
  /** Starts a new robot segment (a turnover), unless the current one is still empty. */
  handOver(): void;
  /** One path per branch (a skill selector: exactly one branch runs). */
  chooseBranch(block: NodeBlock): readonly SimulationPath[];
  /** Runs every branch in turn, synchronised at the join (parallel execution). */
  forkBranches(block: NodeBlock): 'continue';
  /** Unfolds a subtask call: a new frame with the bound arguments. */
  enterTask(
    callee: TaskDefinition,
    args: Readonly<Record<string, Value>>,
    aliases: ReadonlyMap<string, LocationVariable>,
    returnTo: NodeId,
    onError?: NodeId,
  ): 'continue';
  /** Number of call frames (1 in the root task). */
  readonly callDepth: number;
  readonly maxCallDepth: number;
  /** Ends the current (sub)task: back to the caller, or the end of the path in the root task. */
  leaveTask(): StepResult;
  /** Raises an exception: unwinds to the nearest call with an error transition, else aborts. */
  raise(message: string): 'continue';
  /** Looks a task up in the library. */
  task(id: string): TaskDefinition | undefined;
  /** The stand-in instance for the robot of the current segment. */
  segmentRobot(): string;
  /** This run's action key (a node run again in a loop gets `#n`). */
  actionKey(): string;
  /** The outcome execution replays for an action, if any. */
  replayedOutcome(key: string): string | undefined;
  /** Adds a robot action to the current segment; later actions depend on it. */
  recordAction(action: RecordedAction): void;
}

/** Everything one node kind declares (see the file comment). */
export interface NodeKind<N extends TaskNode = TaskNode, S extends z.ZodObject = z.ZodObject> {
  readonly type: N['type'];
  /** Shape of the node in a task file (the shared fields included). */
  readonly schema: S;
  /** File data → domain node; `base` holds the shared fields, already converted. */
  fromFile(data: z.output<S>, base: NodeBaseFields): N;
  /** Domain node → the kind's own file fields in canonical order and form (defaults left out). */
  toFile(node: N): Record<string, unknown>;
  /** Every outgoing handle, connected or not, in drawing order. */
  handles(node: N): readonly NodeHandle[];
  /**
   * The node with `handle` pointing at `target`, or disconnected when `target` is undefined (a
   * list slot is then removed); undefined when the node cannot have such a handle.
   */
  connect(node: N, handle: string, target: NodeId | undefined, options?: ConnectOptions): N | undefined;
  /** Per-kind checks (shared ones, like reachability, run generically over transitions). */
  validate(node: N, ctx: NodeValidationContext): void;
  /** Variables the node assigns. */
  declares?(node: N): readonly VariableDeclaration[];
  /** Branch regions that must stay apart (selector, parallel). */
  block?(node: N): NodeBlock;
  /** What its transitions tell about the data (`if`: the condition holds on `then`). */
  guards?(node: N): readonly NodeGuard[];
  /** The robot action it stands for (robot nodes), for the checks against the fleet. */
  action?(node: N): NodeAction | undefined;
  /**
   * How the robot of the current segment goes on through the node: along every transition
   * (absent), not at all (`hands-over`: a turnover), or only into the first branch (`forks`: a
   * parallel's other branches start segments of their own).
   */
  readonly segment?: 'hands-over' | 'forks';
  /** How reaching this node ends the task: `end` normally, `exception` in error. */
  readonly terminates?: 'end' | 'exception';
  /** Runs the node on one simulation path. */
  step(node: N, ctx: StepContext): StepResult;
  /** What the node makes the task at least (§4.5.10); absent: in-schedule dependency (ID). */
  readonly itax?: 'XD' | 'CD';
  /** Tasks the node calls (their iTax class and recursion count). */
  calls?(node: N): readonly TaskId[];
  /** The subtask call it makes, with its arguments as written (`$var` or expressions). */
  subtask?(node: N): { readonly task: TaskId; readonly args: Readonly<Record<string, Expression>> } | undefined;
  /**
   * What the node says to a person, as written in the model (an interaction's `say`, an
   * exception's `message`): the text the vocabulary may give in further languages.
   */
  spoken?(node: N): string | undefined;
  readonly palette: NodePalette;
  /** The node's editable fields (a robot node's inputs depend on its skill). */
  fields(node: N): readonly FieldDescriptor[];
  /** A new node with sensible defaults, as dragged from the palette. */
  create(id: NodeId, options?: CreateNodeOptions): N;
}
