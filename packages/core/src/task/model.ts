import type { Capability, TaskId } from '../ids.ts';

/**
 * The task model of thesis §4.5: a directed graph with one entry and one or more ends; cycles are
 * allowed (loops via `if`). Node ids are the names planners write in the YAML. Expressions are
 * strings in the safe expression language (`../expr`); a *location term* is either a location id
 * (`Storage`) or a variable written `$name` — the notation of the requirement algebra, so an
 * unassigned `$location_B` stays symbolic until matching binds it (§7.4).
 */
export type NodeId = string & { readonly __brand: 'NodeId' };
export const nodeId = (s: string): NodeId => s as NodeId;

/** Expression source text, e.g. `object.location == target`. */
export type Expression = string;
/** Location id or `$variable`. */
export type LocationTermSource = string;
/** Speech/log text with `{expression}` placeholders. */
export type TemplateSource = string;

export type ParameterType = 'object' | 'location' | 'enum' | 'number' | 'string';

/** A start parameter of a task (thesis §5.2.4, §6.2.1). */
export interface Parameter {
  /** Variable name inside the task and placeholder name in sentences (`{object}`). */
  readonly name: string;
  /** How the dialogue names it when it asks back ("Which object?"). */
  readonly label: string;
  readonly type: ParameterType;
  /** Concepts the argument must all be (`x is ObjectEntity ∧ x is FinishedWristwatch`). */
  readonly concepts: readonly string[];
  /** Allowed values of an `enum` parameter (colours, directions). */
  readonly values?: readonly string[];
  readonly optional?: boolean;
}

interface NodeBase {
  readonly id: NodeId;
  readonly label?: string;
  readonly description?: string;
  /** Editor layout; no meaning for execution. */
  readonly position?: { readonly x: number; readonly y: number };
}

export interface EntryNode extends NodeBase {
  readonly type: 'entry';
  /** Whether a worker can ask for this task by voice (it then has sentences). */
  readonly callable: boolean;
  readonly parameters: readonly Parameter[];
  /** Annotated NLU sentences per language, placeholders `{parameter}`. */
  readonly sentences: Readonly<Record<string, readonly string[]>>;
  readonly next: NodeId;
}

export interface EndNode extends NodeBase {
  readonly type: 'end';
}

export interface RobotNode extends NodeBase {
  readonly type: 'robot';
  readonly skill: Capability;
  readonly location: LocationTermSource;
  /** Skill-specific inputs (paint: object, colour; grab: object; …) as expressions. */
  readonly inputs: Readonly<Record<string, Expression>>;
  /** Transition per outcome; `success` is required. */
  readonly on: Readonly<Record<string, NodeId>>;
  readonly retry?: number;
  /** Seconds before the executor gives the action up. */
  readonly timeout?: number;
  /**
   * Concepts of which the robot doing it must be one (`[StationaryGrabber]`); absent: any robot
   * with the skill there. The planner refuses every other robot for this action.
   */
  readonly robots?: readonly string[];
}

export interface TurnoverNode extends NodeBase {
  readonly type: 'turnover';
  readonly next: NodeId;
}

/**
 * Speaks to the worker (§4.5.3). Without `expects` it is a status message; with it, a step of the
 * worker's own that the run waits for: `done` when they have done it, `answer` one of `options`.
 */
export interface InteractionNode extends NodeBase {
  readonly type: 'interaction';
  readonly say: TemplateSource;
  readonly expects?: 'done' | 'answer';
  readonly options?: readonly string[];
  /** Seconds the run waits for the worker before a person decides (transfer of control). */
  readonly timeout?: number;
  /** Seconds the step takes the worker (the planner's estimate of their time). */
  readonly duration?: number;
  /** Where the worker does the step: a location id or `$variable`. */
  readonly location?: string;
  readonly next: NodeId;
}

/** One step of a computation node (thesis §4.5.4). */
export type ComputationStep =
  | { readonly op: 'set'; readonly variable: string; readonly value: Expression }
  | { readonly op: 'increment'; readonly variable: string; readonly by: Expression }
  | {
      readonly op: 'find';
      readonly variable: string;
      readonly concepts: readonly string[];
      /** Property → expression its resolved value must equal. */
      readonly where: Readonly<Record<string, Expression>>;
      /** Location expression; the nearest match wins, else the first in model order. */
      readonly nearestTo?: Expression;
    }
  | { readonly op: 'write'; readonly instance: Expression; readonly property: string; readonly value: Expression };

export interface ComputationNode extends NodeBase {
  readonly type: 'computation';
  readonly steps: readonly ComputationStep[];
  readonly next: NodeId;
  /** Where to go when a `find` finds nothing; without it that is an error. */
  readonly notFound?: NodeId;
}

export interface IfNode extends NodeBase {
  readonly type: 'if';
  readonly condition: Expression;
  readonly then: NodeId;
  readonly else: NodeId;
}

/** Alternative ways to the same result; exactly one runs (§4.5.5). */
export interface SelectorNode extends NodeBase {
  readonly type: 'selector';
  readonly branches: readonly NodeId[];
  /** Where every branch continues; a branch ends by transitioning here. */
  readonly next: NodeId;
}

/** Sub-paths that all run, synchronised at `next`; sequential if no assignment allows parallelism. */
export interface ParallelNode extends NodeBase {
  readonly type: 'parallel';
  readonly branches: readonly NodeId[];
  readonly next: NodeId;
}

export interface CallNode extends NodeBase {
  readonly type: 'call';
  readonly task: TaskId;
  /** Argument per parameter: an expression, or `$var` to pass an open location variable on. */
  readonly args: Readonly<Record<string, Expression>>;
  readonly next: NodeId;
  /** Where to continue when the subtask raises an exception; without it the exception propagates. */
  readonly onError?: NodeId;
}

export interface ExceptionNode extends NodeBase {
  readonly type: 'exception';
  readonly message: TemplateSource;
}

export interface LogNode extends NodeBase {
  readonly type: 'log';
  readonly message: TemplateSource;
  readonly level: 'info' | 'warn' | 'error';
  readonly next: NodeId;
}

export type TaskNode =
  | EntryNode
  | EndNode
  | RobotNode
  | TurnoverNode
  | InteractionNode
  | ComputationNode
  | IfNode
  | SelectorNode
  | ParallelNode
  | CallNode
  | ExceptionNode
  | LogNode;

export type NodeType = TaskNode['type'];

/** Every node type, in registry order (the kinds themselves live in `./kinds/`). */
export { NODE_TYPES } from './kinds/index.ts';

export interface TaskDefinition {
  readonly id: TaskId;
  readonly description?: string;
  /** Nodes in file order; ids unique. */
  readonly nodes: readonly TaskNode[];
}

/** One outgoing edge of a node, labelled with what it means (`success`, `then`, `branch 2`, …). */
export interface Transition {
  readonly label: string;
  readonly target: NodeId;
  /** Branch edges of selectors/parallels, and their continuation. */
  readonly kind: 'flow' | 'branch' | 'continuation' | 'error';
  /** The node's handle it leaves from (`next`, `defect`, `branch:1`; see `NodeHandle.id`). */
  readonly handle: string;
  /** Where it is written in the node's file data (`['on', 'defect']`). */
  readonly path: readonly (string | number)[];
}

/**
 * Outgoing transitions of a node, and a task's entry node: declared by the node kinds
 * (`./kinds/`), re-exported here where the rest of core has always found them.
 */
export { entryOf, transitionsOf } from './kinds/index.ts';
