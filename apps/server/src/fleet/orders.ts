// Order acceptance checks of the simulated robot (VDA 5050 2.1 §6.6.2 Figure 8, §6.6.4): what
// makes a robot reject an order before taking it into its buffer. Pure functions over the order
// and the robot's profile; the robot turns the returned errors into state.errors warnings.
import {
  checkActionParameters,
  MOVE_QUERY_TYPE,
  type Action,
  type ErrorReference,
  type Order,
  type VdaError,
} from '../mqtt/vda5050.ts';
import { skillDeclaration, type RobotProfile } from './profile.ts';

/** Error types used by the simulated robot; the 2.1 names where the spec has one. */
export const ERROR_TYPES = {
  /** 2.1 §6.6.4.1: malformed order (schema, or nodes/edges that do not form a path). */
  validation: 'validationError',
  /** 2.1 §6.6.4.2: actions it cannot perform, fields it cannot use; also: busy with another order. */
  order: 'orderError',
  /** 2.1 §6.6.4.3: outdated or non-stitching order update. */
  orderUpdate: 'orderUpdateError',
  /** 2.1 §6.6.3.2. */
  noOrderToCancel: 'noOrderToCancel',
  /** An instant action the robot does not know or that is not allowed as instant action. */
  instantAction: 'instantActionError',
  /** A failed action or travel whose failure is not one of the skill's modelled outcomes. */
  actionFailed: 'actionFailed',
} as const;

export const ref = (referenceKey: string, referenceValue: string): ErrorReference => ({ referenceKey, referenceValue });

/** All simulated-robot errors are WARNINGs: the robot can take a new order right away (2.1 has no level in between). */
export function warning(errorType: string, errorDescription: string, errorReferences: ErrorReference[]): VdaError {
  return { errorType, errorLevel: 'WARNING', errorReferences, errorDescription };
}

/**
 * Structure the schema cannot express (2.1 §6.6.1): nodes and edges alternate along one path,
 * sequenceIds increase, nothing released follows something unreleased, actionIds are unique.
 */
export function checkOrderShape(order: Order): VdaError | undefined {
  const why = orderShapeProblem(order);
  return why === undefined ? undefined : warning(ERROR_TYPES.validation, why, [ref('orderId', order.orderId)]);
}

/** What is wrong with the order's structure, if anything. (No closure per call: every order comes through here.) */
function orderShapeProblem(order: Order): string | undefined {
  const { nodes, edges } = order;
  if (nodes.length === 0) return 'an order needs at least one node';
  if (edges.length !== nodes.length - 1)
    return `${nodes.length} nodes need ${nodes.length - 1} edges, got ${edges.length}`;
  if (!nodes[0]!.released) return 'the first node must be released';
  let lastSeq = -1;
  let horizon = false;
  for (let i = 0; i < nodes.length; i++) {
    const node = nodes[i]!;
    const edge = i > 0 ? edges[i - 1]! : undefined;
    if (edge) {
      if (edge.startNodeId !== nodes[i - 1]!.nodeId || edge.endNodeId !== node.nodeId) {
        return `edge ${edge.edgeId} must lead from ${nodes[i - 1]!.nodeId} to ${node.nodeId}`;
      }
      if (edge.sequenceId <= lastSeq) return `sequenceId of edge ${edge.edgeId} must be greater than ${lastSeq}`;
      lastSeq = edge.sequenceId;
      if (edge.released && (horizon || !node.released))
        return `edge ${edge.edgeId} is released but a node it touches is not`;
      horizon ||= !edge.released;
    }
    if (node.sequenceId <= lastSeq) return `sequenceId of node ${node.nodeId} must be greater than ${lastSeq}`;
    lastSeq = node.sequenceId;
    if (node.released && horizon)
      return `node ${node.nodeId} (sequenceId ${node.sequenceId}) is released after the horizon began`;
    horizon ||= !node.released;
  }
  // One pass with a set: every order a robot takes comes through here (and large ones are quadratic otherwise).
  const ids = new Set<string>();
  for (const part of [nodes, edges])
    for (const element of part)
      for (const action of element.actions) {
        if (ids.has(action.actionId)) return `actionId ${action.actionId} occurs twice`;
        ids.add(action.actionId);
      }
  return undefined;
}

/**
 * What this robot cannot do in the order, from node `fromIndex` on (0 for a new order, 1 for an
 * update, whose first node is the stitching node already on the robot). `start` is where travel to
 * nodes[fromIndex] begins: the robot's position for a new order.
 */
export function checkOrderCapabilities(
  profile: RobotProfile,
  order: Order,
  fromIndex: number,
  start: string | undefined,
): VdaError[] {
  const errors: VdaError[] = [];
  const orderRef = ref('orderId', order.orderId);
  const moves = profile.skills.get(MOVE_QUERY_TYPE);
  for (let i = fromIndex; i < order.nodes.length; i++) {
    const node = order.nodes[i]!;
    const edge = i > 0 ? order.edges[i - 1] : undefined;
    // Travel: along the edge, or, for the first node of a new order away from the robot, on a path
    // the robot plans itself (asyncapi: "a one-node order at B for a robot that plans its own path").
    const travels = edge !== undefined || node.nodeId !== start;
    if (travels && !moves?.locations.includes(node.nodeId)) {
      const refs = [orderRef, ref('nodeId', node.nodeId), ...(edge ? [ref('edgeId', edge.edgeId)] : [])];
      const why = moves
        ? `${profile.id} cannot go to ${node.nodeId}; it moves within ${moves.locations.join(', ')}`
        : `${profile.id} does not move; it is at ${start ?? 'an unknown place'}`;
      errors.push(warning(ERROR_TYPES.order, why, refs));
    }
    if (edge && edge.actions.length > 0) {
      errors.push(
        warning(ERROR_TYPES.order, 'edge actions are not supported; put actions on nodes', [
          orderRef,
          ref('edgeId', edge.edgeId),
        ]),
      );
    }
    for (const action of node.actions) errors.push(...checkNodeAction(profile, action, node.nodeId, order.orderId));
  }
  return errors;
}

function checkNodeAction(profile: RobotProfile, action: Action, nodeId: string, orderId: string): VdaError[] {
  const refs = [ref('orderId', orderId), ref('actionId', action.actionId), ref('nodeId', nodeId)];
  const bad = (why: string) => [warning(ERROR_TYPES.order, why, refs)];
  if (action.actionType === MOVE_QUERY_TYPE)
    return bad('move is not an action: send an edge to the target node, or a one-node order at it');
  const skill = profile.skills.get(action.actionType);
  if (!skill) return bad(`${profile.id} has no action '${action.actionType}' (see its factsheet)`);
  if (!skill.locations.includes(nodeId))
    return bad(`${profile.id} cannot ${action.actionType} at ${nodeId}; only at ${skill.locations.join(', ')}`);
  const declaration = skillDeclaration(action.actionType);
  if (declaration.blockingTypes && !declaration.blockingTypes.includes(action.blockingType)) {
    return bad(
      `blockingType ${action.blockingType} is not allowed for ${action.actionType} (allowed: ${declaration.blockingTypes.join(', ')})`,
    );
  }
  return checkActionParameters(action, declaration).map((i) =>
    warning(ERROR_TYPES.order, i.message, [...refs, ref('actionParameter', i.key)]),
  );
}
