// Answers the instant-action queries canPerform / estimateDuration (asyncapi: "Feasibility and
// duration queries"). Side-effect free. The answer is FINISHED with a queryResult JSON in
// resultDescription, including for "no"; only a question the robot cannot read is FAILED.
import type { KnowledgeBase } from '@skillflow/core';
import {
  checkActionParameters,
  MOVE_QUERY_PARAMETERS,
  MOVE_QUERY_TYPE,
  QUERY_ACTIONS,
  type Action,
  type ActionParameter,
  type QueryResult,
} from '../mqtt/vda5050.ts';
import { assessAction, inputsOf } from './assess.ts';
import { skillDeclaration, type RobotProfile } from './profile.ts';

export type QueryOutcome =
  | { readonly ok: true; readonly result: QueryResult }
  | { readonly ok: false; readonly message: string };

export function isQueryAction(actionType: string): actionType is 'canPerform' | 'estimateDuration' {
  return actionType === 'canPerform' || actionType === 'estimateDuration';
}

/**
 * @param here where the robot is (its own belief): the default nodeId, and the default `from` of
 *   move queries.
 */
export function answerQuery(
  kb: KnowledgeBase,
  profile: RobotProfile,
  query: Action,
  here: string | undefined,
): QueryOutcome {
  const declaration = QUERY_ACTIONS.find((q) => q.actionType === query.actionType);
  if (!declaration) return { ok: false, message: `'${query.actionType}' is not a query` };
  const issues = checkActionParameters(query, declaration);
  if (issues.length) return { ok: false, message: issues.map((i) => i.message).join('; ') };
  const param = (key: string) => query.actionParameters?.find((p) => p.key === key)?.value;
  const actionType = param('actionType') as string;
  const parameters = (param('actionParameters') ?? []) as ActionParameter[];
  if (!parameters.every((p) => typeof p === 'object' && p !== null && typeof p.key === 'string' && 'value' in p)) {
    return { ok: false, message: 'actionParameters must be [{key, value}]' };
  }
  const nodeId = (param('nodeId') as string | undefined) ?? here;

  // Parameters are checked against the queried action's declaration, exactly as an order would be:
  // a "yes" must mean the same action would be accepted.
  const subject =
    actionType === MOVE_QUERY_TYPE ? { actionParameters: [...MOVE_QUERY_PARAMETERS] } : skillDeclaration(actionType);
  if (profile.skills.has(actionType)) {
    const bad = checkActionParameters({ actionParameters: parameters }, subject);
    if (bad.length)
      return answered({ feasible: false, reason: 'invalid_parameters', detail: bad.map((i) => i.message).join('; ') });
  }
  const inputs = inputsOf(parameters);
  let question: Parameters<typeof assessAction>[2];
  if (actionType === MOVE_QUERY_TYPE) {
    const to = inputs['to'];
    const from = typeof inputs['from'] === 'string' ? inputs['from'] : here;
    const moves = profile.skills.get(MOVE_QUERY_TYPE);
    if (moves && typeof inputs['from'] === 'string' && !moves.locations.includes(inputs['from'])) {
      return answered({
        feasible: false,
        reason: 'out_of_reach',
        detail: `${profile.id} cannot start from ${inputs['from']}; it moves within ${moves.locations.join(', ')}`,
      });
    }
    question = {
      skill: MOVE_QUERY_TYPE,
      location: typeof to === 'string' ? to : '',
      inputs: {},
      ...(from !== undefined ? { from } : {}),
    };
  } else {
    if (nodeId === undefined)
      return answered({
        feasible: false,
        reason: 'out_of_reach',
        detail: `${profile.id} does not know where it is; give nodeId`,
      });
    question = { skill: actionType, location: nodeId, inputs };
  }
  const a = assessAction(kb, profile, question);
  if (!a.feasible)
    return answered({
      feasible: false,
      reason: a.reason,
      detail: a.detail,
      ...(a.refusal ? { refusal: a.refusal } : {}),
    });
  return answered({ feasible: true, durationS: a.durationS });
}

function answered(result: QueryResult): QueryOutcome {
  return { ok: true, result };
}
