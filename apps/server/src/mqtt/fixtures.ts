// Realistic, schema-valid VDA 5050 v2.1.0 messages for tests, benches and fake robots.
import { createHeaderFactory, type HeaderFactory } from './header.ts';
import { formatQueryResult, queryAction, QUERY_ACTIONS, SKILL_ACTIONS } from './skills.ts';
import type { Connection, Factsheet, InstantActions, Order, RobotId, State, Visualization } from './vda5050Types.ts';

export interface SampleMessages {
  order: Order;
  instantActions: InstantActions;
  state: State;
  connection: Connection;
  brokenConnection: Connection;
  factsheet: Factsheet;
  visualization: Visualization;
}

export function sampleMessages(
  robot: RobotId,
  headers: HeaderFactory = createHeaderFactory({ now: () => new Date('2025-01-02T03:04:05.678Z') }),
): SampleMessages {
  const order = headers.stamp(robot, 'order', {
    orderId: 'task-42',
    orderUpdateId: 0,
    nodes: [
      {
        nodeId: 'station-a',
        sequenceId: 0,
        released: true,
        nodePosition: { x: 1.5, y: 2, theta: 0, mapId: 'hall-1' },
        actions: [
          {
            actionType: 'grab',
            actionId: '3f0c6a4e-0d4b-4a8e-9a57-1d3c2b1a0f01',
            blockingType: 'HARD',
            actionParameters: [{ key: 'object', value: 'part-7' }],
          },
        ],
      },
      {
        nodeId: 'station-b',
        sequenceId: 2,
        released: false, // horizon: held until a dependency on another robot finishes
        actions: [
          {
            actionType: 'glue',
            actionId: '3f0c6a4e-0d4b-4a8e-9a57-1d3c2b1a0f02',
            blockingType: 'HARD',
            actionParameters: [
              { key: 'object', value: 'part-7' },
              { key: 'to', value: 'part-8' },
            ],
          },
        ],
      },
    ],
    edges: [
      {
        edgeId: 'station-a->station-b',
        sequenceId: 1,
        released: false,
        startNodeId: 'station-a',
        endNodeId: 'station-b',
        actions: [],
      },
    ],
  });

  const query = queryAction('canPerform', {
    actionId: '9d1e7c55-5a3c-4bb0-8d8e-6f2a1c0b0001',
    actionType: 'paint',
    actionParameters: [
      { key: 'object', value: 'part-7' },
      { key: 'colour', value: 'RAL 3020' },
    ],
  });
  const instantActions = headers.stamp(robot, 'instantActions', {
    actions: [query, { actionType: 'startPause', actionId: 'pause-1', blockingType: 'HARD' }],
  });

  const state = headers.stamp(robot, 'state', {
    orderId: 'task-42',
    orderUpdateId: 0,
    lastNodeId: 'station-a',
    lastNodeSequenceId: 0,
    driving: false,
    paused: true,
    operatingMode: 'AUTOMATIC',
    nodeStates: [{ nodeId: 'station-b', sequenceId: 2, released: false }],
    edgeStates: [{ edgeId: 'station-a->station-b', sequenceId: 1, released: false }],
    agvPosition: { x: 1.5, y: 2, theta: 0, mapId: 'hall-1', positionInitialized: true },
    actionStates: [
      { actionId: '3f0c6a4e-0d4b-4a8e-9a57-1d3c2b1a0f01', actionType: 'grab', actionStatus: 'PAUSED' },
      { actionId: '3f0c6a4e-0d4b-4a8e-9a57-1d3c2b1a0f02', actionType: 'glue', actionStatus: 'WAITING' },
      {
        actionId: query.actionId,
        actionType: 'canPerform',
        actionStatus: 'FINISHED',
        resultDescription: formatQueryResult({ feasible: false, reason: 'colour_unavailable' }),
      },
    ],
    batteryState: { batteryCharge: 81.5, charging: false },
    errors: [
      {
        errorType: 'gripperSlip',
        errorLevel: 'WARNING',
        errorReferences: [{ referenceKey: 'actionId', referenceValue: '3f0c6a4e-0d4b-4a8e-9a57-1d3c2b1a0f01' }],
        errorDescription: 'object slipped, regrasping',
      },
    ],
    safetyState: { eStop: 'NONE', fieldViolation: false },
  });

  const connection = headers.stamp(robot, 'connection', { connectionState: 'ONLINE' });
  const brokenConnection = headers.stamp(robot, 'connection', { connectionState: 'CONNECTIONBROKEN' });

  const factsheet = headers.stamp(robot, 'factsheet', {
    typeSpecification: {
      seriesName: 'skillflow-arm',
      agvKinematic: 'OMNI',
      agvClass: 'CARRIER',
      maxLoadMass: 5,
      localizationTypes: ['NATURAL'],
      navigationTypes: ['AUTONOMOUS'],
    },
    physicalParameters: {
      speedMin: 0,
      speedMax: 1.2,
      accelerationMax: 0.5,
      decelerationMax: 0.8,
      heightMax: 1.6,
      width: 0.6,
      length: 0.8,
    },
    protocolLimits: {
      maxStringLens: {},
      maxArrayLens: {},
      timing: { minOrderInterval: 0.5, minStateInterval: 0.1, defaultStateInterval: 30 },
    },
    protocolFeatures: { optionalParameters: [], agvActions: [...SKILL_ACTIONS, ...QUERY_ACTIONS] },
    agvGeometry: {},
    loadSpecification: {},
  });

  const visualization = headers.stamp(robot, 'visualization', {
    agvPosition: { x: 1.5, y: 2, theta: 0, mapId: 'hall-1', positionInitialized: true },
    velocity: { vx: 0, vy: 0, omega: 0 },
  });

  return { order, instantActions, state, connection, brokenConnection, factsheet, visualization };
}
