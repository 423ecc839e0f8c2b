// Our manufacturer-specific VDA 5050 action types (PROTOCOL-NOTES §1.9): skills that have no
// predefined action, declared the way a robot declares them in factsheet.protocolFeatures.agvActions,
// plus the two instant-action queries canPerform / estimateDuration. protocol/asyncapi.yaml documents
// the same catalogue for humans; skills.test.ts keeps the two in sync.
//
// "move" is not an action: moving A→B is an edge A→B, or a one-node order at B for a robot that
// plans its own path. It appears here only as a subject of canPerform/estimateDuration queries.
//
// Units are SI as everywhere in VDA 5050: metres, seconds, newtons, newton-metres.
import { randomUUID } from 'node:crypto';
import type { Refusal } from '@skillflow/core';
import type {
  Action,
  ActionParameterDeclaration,
  ActionParameterValue,
  AgvActionDeclaration,
  State,
  ValueDataType,
} from './vda5050Types.ts';

const p = (
  key: string,
  valueDataType: ValueDataType,
  description: string,
  isOptional = false,
): ActionParameterDeclaration =>
  isOptional ? { key, valueDataType, description, isOptional } : { key, valueDataType, description };

// Shared parameter vocabulary, so `object` means the same thing in every skill.
const object = (isOptional = false) => p('object', 'STRING', 'Id of the object (part) the skill acts on.', isOptional);
const location = (what: string, isOptional = false) =>
  p('location', 'STRING', `${what} (a named spot reachable from the current node).`, isOptional);
const position = () => p('position', 'OBJECT', '{x, y, z} in metres in the object frame, where on the object.', true);
const partner = () => p('to', 'STRING', 'Id of the second object the first is joined to.', true);

const skill = (
  actionType: string,
  actionDescription: string,
  actionParameters: ActionParameterDeclaration[],
  resultDescription?: string,
): AgvActionDeclaration => ({
  actionType,
  actionDescription,
  actionScopes: ['NODE'],
  actionParameters,
  // Manipulation needs the robot to stand still and usually to be alone: HARD by default, SOFT allowed.
  blockingTypes: ['HARD', 'SOFT'],
  ...(resultDescription ? { resultDescription } : {}),
});

/** Skills with no VDA 5050 predefined action type. Each runs as an action on the node where it happens. */
export const SKILL_ACTIONS: readonly AgvActionDeclaration[] = [
  skill('grab', 'Take hold of an object.', [object(), location('Where the object is; default: at the node', true)]),
  skill('store', 'Put a held object into storage.', [object(), location('Storage slot')]),
  skill('place', 'Set a held object down at a location.', [
    object(),
    location('Target spot'),
    p('pose', 'OBJECT', '{x, y, z, theta} in metres/radians in the location frame.', true),
  ]),
  skill('paint', 'Paint an object.', [
    object(),
    p('colour', 'STRING', 'Colour name or code, e.g. "RAL 3020" or "#C0392B".'),
    p('area', 'STRING', 'Named surface of the object; default: all.', true),
    p('coats', 'INTEGER', 'Number of coats; default 1.', true),
  ]),
  skill('glue', 'Glue an object, optionally onto a second one.', [
    object(),
    partner(),
    p('glueType', 'STRING', 'Adhesive to use.', true),
    p('program', 'STRING', 'Robot-side glue program / bead path.', true),
  ]),
  skill(
    'inspect',
    'Inspect an object.',
    [object(), p('criteria', 'STRING', 'Named inspection program or specification.', true)],
    'JSON {"verdict":"pass"|"fail","detail"?:string}',
  ),
  skill('magnetize', 'Switch a magnetic gripper on or off.', [
    p('enable', 'BOOL', 'true = energize (hold), false = release.'),
    object(true),
    p('strength', 'NUMBER', 'Fraction 0..1 of full strength; default 1.', true),
  ]),
  skill('press', 'Press an object, e.g. press-fit it into a second one.', [
    object(),
    partner(),
    p('force', 'NUMBER', 'Newtons.', true),
    p('duration', 'NUMBER', 'Seconds to hold the force.', true),
  ]),
  skill('drill', 'Drill a hole into an object.', [
    object(),
    p('diameter', 'NUMBER', 'Metres.'),
    p('depth', 'NUMBER', 'Metres.'),
    position(),
  ]),
  skill('screw', 'Drive a screw into an object.', [
    object(),
    partner(),
    p('screwType', 'STRING', 'Screw designation, e.g. "M4x12".', true),
    p('torque', 'NUMBER', 'Newton-metres.', true),
    position(),
  ]),
  skill('cut', 'Cut an object.', [
    object(),
    p('length', 'NUMBER', 'Metres; cut length or cut-off position.', true),
    p('program', 'STRING', 'Robot-side cutting program / path.', true),
  ]),
  skill('engrave', 'Engrave text into an object.', [
    object(),
    p('text', 'STRING', 'Text to engrave.'),
    p('font', 'STRING', 'Font name.', true),
    position(),
  ]),
];

/** Pseudo action type for move queries: parameters `to` (required) and `from` (default: current node). */
export const MOVE_QUERY_TYPE = 'move';
export const MOVE_QUERY_PARAMETERS: readonly ActionParameterDeclaration[] = [
  p('to', 'STRING', 'Target nodeId.'),
  p('from', 'STRING', 'Start nodeId; default: the robot’s lastNodeId.', true),
];

const queryParameters: ActionParameterDeclaration[] = [
  p('actionType', 'STRING', 'Action type asked about, e.g. "glue", or "move".'),
  p('actionParameters', 'ARRAY', 'The [{key, value}] the action would be sent with.', true),
  p('nodeId', 'STRING', 'Node where the action would run; default: the robot’s lastNodeId.', true),
];

/** Feasibility / duration questions, answered in state.actionStates[actionId].resultDescription. */
export const QUERY_ACTIONS: readonly AgvActionDeclaration[] = [
  {
    actionType: 'canPerform',
    actionDescription: 'Could this robot perform actionType with actionParameters (at nodeId)? Side-effect free.',
    actionScopes: ['INSTANT'],
    actionParameters: queryParameters,
    resultDescription:
      'JSON {"feasible":true,"durationS"?:number} | {"feasible":false,"reason":string,"detail"?:string,"refusal"?:object}',
    blockingTypes: ['NONE'],
  },
  {
    actionType: 'estimateDuration',
    actionDescription: 'How long would actionType with actionParameters (at nodeId) take? Side-effect free.',
    actionScopes: ['INSTANT'],
    actionParameters: queryParameters,
    resultDescription:
      'JSON {"feasible":true,"durationS":number} | {"feasible":false,"reason":string,"detail"?:string,"refusal"?:object}',
    blockingTypes: ['NONE'],
  },
];

export type QueryActionType = 'canPerform' | 'estimateDuration';

export interface QueryRequest {
  /** Skill to ask about, or "move". */
  readonly actionType: string;
  readonly actionParameters?: Action['actionParameters'];
  readonly nodeId?: string;
  /** Default: a fresh UUID. Keep it: the answer is correlated by this id. */
  readonly actionId?: string;
}

/** The instant action to send in InstantActions.actions[]. blockingType NONE: it must not disturb a running order. */
export function queryAction(kind: QueryActionType, request: QueryRequest): Action {
  const actionParameters: NonNullable<Action['actionParameters']> = [{ key: 'actionType', value: request.actionType }];
  if (request.actionParameters) actionParameters.push({ key: 'actionParameters', value: request.actionParameters });
  if (request.nodeId !== undefined) actionParameters.push({ key: 'nodeId', value: request.nodeId });
  return { actionType: kind, actionId: request.actionId ?? randomUUID(), blockingType: 'NONE', actionParameters };
}

export type QueryResult =
  | { readonly feasible: true; readonly durationS?: number }
  | { readonly feasible: false; readonly reason: string; readonly detail?: string; readonly refusal?: Refusal };

/** Robot side: the text to put into resultDescription of the FINISHED query action. */
export function formatQueryResult(result: QueryResult): string {
  return JSON.stringify(result);
}

export type QueryAnswer =
  | { readonly status: 'pending'; readonly actionStatus: string }
  | { readonly status: 'answered'; readonly result: QueryResult }
  | { readonly status: 'failed'; readonly code: 'query_failed' | 'invalid_result'; readonly message: string };

/**
 * Fleet side: the answer to query `actionId` in a state message, or undefined if the state does not
 * mention it yet. FAILED means the robot could not evaluate the question (see state.errors for the
 * reference to actionId); an infeasible action is a FINISHED answer with feasible:false.
 */
export function queryAnswer(state: Pick<State, 'actionStates'>, actionId: string): QueryAnswer | undefined {
  const s = state.actionStates.find((a) => a.actionId === actionId);
  if (!s) return undefined;
  if (s.actionStatus === 'FAILED')
    return { status: 'failed', code: 'query_failed', message: s.resultDescription ?? 'query action FAILED' };
  if (s.actionStatus !== 'FINISHED') return { status: 'pending', actionStatus: s.actionStatus };
  return parseQueryResult(s.resultDescription ?? '');
}

function parseQueryResult(text: string): QueryAnswer {
  const bad = (why: string): QueryAnswer => ({
    status: 'failed',
    code: 'invalid_result',
    message: `${why}: ${text.slice(0, 200)}`,
  });
  let v: unknown;
  try {
    v = JSON.parse(text);
  } catch {
    return bad('resultDescription is not JSON');
  }
  if (typeof v !== 'object' || v === null) return bad('resultDescription is not an object');
  const r = v as { feasible?: unknown; durationS?: unknown; reason?: unknown; detail?: unknown };
  if (r.feasible === true) {
    if (r.durationS === undefined) return { status: 'answered', result: { feasible: true } };
    if (typeof r.durationS !== 'number' || !Number.isFinite(r.durationS) || r.durationS < 0)
      return bad('durationS must be a number ≥ 0');
    return { status: 'answered', result: { feasible: true, durationS: r.durationS } };
  }
  if (r.feasible === false && typeof r.reason === 'string') {
    const detail = typeof r.detail === 'string' ? { detail: r.detail } : {};
    // A refusal the fleet cannot read is left out: the words (reason, detail) still say why.
    const refusal = refusalOf((v as { refusal?: unknown }).refusal);
    return {
      status: 'answered',
      result: { feasible: false, reason: r.reason, ...detail, ...(refusal ? { refusal } : {}) },
    };
  }
  return bad('expected {"feasible":true,…} or {"feasible":false,"reason":…}');
}

/** A robot's refusal as data, checked field by field (a robot's message is untrusted input); undefined unless well-formed. */
function refusalOf(v: unknown): Refusal | undefined {
  if (typeof v !== 'object' || v === null || Array.isArray(v)) return undefined;
  const r = v as Record<string, unknown>;
  const text = (x: unknown): x is string => typeof x === 'string' && x.length > 0 && x.length <= 200;
  const kg = (x: unknown): x is number => typeof x === 'number' && Number.isFinite(x) && x >= 0;
  switch (r['code']) {
    case 'too_heavy':
      return text(r['object']) && kg(r['weightKg']) && kg(r['payloadKg'])
        ? { code: 'too_heavy', object: r['object'], weightKg: r['weightKg'], payloadKg: r['payloadKg'] }
        : undefined;
    case 'wrong_gripper':
      if (!text(r['object']) || !text(r['needed']) || (r['has'] !== undefined && !text(r['has']))) return undefined;
      return {
        code: 'wrong_gripper',
        object: r['object'],
        needed: r['needed'],
        ...(r['has'] !== undefined ? { has: r['has'] as string } : {}),
      };
    case 'robot_not_allowed': {
      const allowed = r['allowed'];
      return Array.isArray(allowed) && allowed.length > 0 && allowed.length <= 20 && allowed.every(text)
        ? { code: 'robot_not_allowed', allowed: allowed as string[] }
        : undefined;
    }
    default:
      return undefined;
  }
}

export type ParameterIssueCode =
  | 'missing_parameter'
  | 'unknown_parameter'
  | 'duplicate_parameter'
  | 'wrong_parameter_type';

export interface ParameterIssue {
  readonly code: ParameterIssueCode;
  readonly key: string;
  readonly message: string;
}

function hasType(value: ActionParameterValue, type: ValueDataType): boolean {
  switch (type) {
    case 'BOOL':
      return typeof value === 'boolean';
    case 'NUMBER':
    case 'FLOAT':
      return typeof value === 'number' && Number.isFinite(value);
    case 'INTEGER':
      return Number.isInteger(value);
    case 'STRING':
      return typeof value === 'string';
    case 'ARRAY':
      return Array.isArray(value);
    case 'OBJECT':
      return typeof value === 'object' && value !== null && !Array.isArray(value);
  }
}

/**
 * Checks an action's parameters against its declaration (ours or from a robot's factsheet).
 * The schema cannot do this: it allows any key with any value (PROTOCOL-NOTES §1.9 "gaps").
 */
export function checkActionParameters(
  action: Pick<Action, 'actionParameters'>,
  declaration: Pick<AgvActionDeclaration, 'actionParameters'>,
): ParameterIssue[] {
  const issues: ParameterIssue[] = [];
  const declared = new Map((declaration.actionParameters ?? []).map((d) => [d.key, d]));
  const seen = new Set<string>();
  for (const { key, value } of action.actionParameters ?? []) {
    if (seen.has(key)) issues.push({ code: 'duplicate_parameter', key, message: `parameter "${key}" given twice` });
    seen.add(key);
    const d = declared.get(key);
    if (!d) issues.push({ code: 'unknown_parameter', key, message: `parameter "${key}" is not declared` });
    else if (!hasType(value, d.valueDataType))
      issues.push({ code: 'wrong_parameter_type', key, message: `parameter "${key}" must be ${d.valueDataType}` });
  }
  for (const d of declared.values()) {
    if (!d.isOptional && !seen.has(d.key))
      issues.push({ code: 'missing_parameter', key: d.key, message: `parameter "${d.key}" is required` });
  }
  return issues;
}
