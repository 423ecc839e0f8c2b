// TypeScript shapes of the VDA 5050 v2.1.0 messages we use, mirroring
// apps/server/protocol/vda5050/v2.1.0/*.schema (field names and optionality as there).
// Geometry/load blocks we never read are typed loosely rather than transcribed.

export const VDA5050_VERSION = '2.1.0';

/** Identifies one robot: the two robot-specific topic levels. */
export interface RobotId {
  readonly manufacturer: string;
  readonly serialNumber: string;
}

export interface Header {
  /** uint32, counted per topic (see header.ts). */
  headerId: number;
  /** ISO 8601 UTC. */
  timestamp: string;
  /** Protocol version, e.g. "2.1.0". */
  version: string;
  manufacturer: string;
  serialNumber: string;
}

export type BlockingType = 'NONE' | 'SOFT' | 'HARD';

/** Any JSON value except null (the schema's `value` type list has no null). */
export type ActionParameterValue = string | number | boolean | unknown[] | { [key: string]: unknown };

export interface ActionParameter {
  key: string;
  value: ActionParameterValue;
}

export interface Action {
  /** Predefined (pick, cancelOrder, …) or ours (grab, glue, canPerform, …; see skills.ts). */
  actionType: string;
  /** Unique; UUID. Correlates with State.actionStates[].actionId. */
  actionId: string;
  blockingType: BlockingType;
  actionDescription?: string;
  actionParameters?: ActionParameter[];
}

export interface NodePosition {
  x: number;
  y: number;
  theta?: number;
  allowedDeviationXY?: number;
  allowedDeviationTheta?: number;
  mapId: string;
  mapDescription?: string;
}

export interface OrderNode {
  /** Our station / location id. */
  nodeId: string;
  /** Counted across nodes and edges together: 0, 2, 4 … for nodes, 1, 3 … for edges. */
  sequenceId: number;
  nodeDescription?: string;
  /** false = horizon: announced, not executed until an order update releases it. */
  released: boolean;
  nodePosition?: NodePosition;
  actions: Action[];
}

export interface Trajectory {
  degree: number;
  knotVector: number[];
  controlPoints: Array<{ x: number; y: number; weight?: number }>;
}

export interface OrderEdge {
  edgeId: string;
  sequenceId: number;
  edgeDescription?: string;
  released: boolean;
  startNodeId: string;
  endNodeId: string;
  maxSpeed?: number;
  maxHeight?: number;
  minHeight?: number;
  orientation?: number;
  orientationType?: string;
  direction?: string;
  rotationAllowed?: boolean;
  maxRotationSpeed?: number;
  length?: number;
  trajectory?: Trajectory;
  corridor?: { leftWidth: number; rightWidth: number; corridorRefPoint?: 'KINEMATICCENTER' | 'CONTOUR' };
  actions: Action[];
}

export interface Order extends Header {
  orderId: string;
  /** uint32; higher = update of the same order. */
  orderUpdateId: number;
  zoneSetId?: string;
  /** ≥ 1 node; a single node with no edges is a valid order (stationary robots). */
  nodes: OrderNode[];
  /** Exactly nodes.length − 1. */
  edges: OrderEdge[];
}

export interface InstantActions extends Header {
  actions: Action[];
}

/** PAUSED is in the 2.1.0 text but missing from its state.schema enum; validate.ts patches that. */
export type ActionStatus = 'WAITING' | 'INITIALIZING' | 'RUNNING' | 'PAUSED' | 'FINISHED' | 'FAILED';

export interface ActionState {
  actionId: string;
  actionType?: string;
  actionDescription?: string;
  actionStatus: ActionStatus;
  /** Result text; for our canPerform/estimateDuration a JSON document (see skills.ts). */
  resultDescription?: string;
}

export type ErrorLevel = 'WARNING' | 'FATAL';

export interface ErrorReference {
  /** e.g. "actionId", "orderId", "nodeId". */
  referenceKey: string;
  referenceValue: string;
}

/** VDA 5050 `error` object (named so to avoid shadowing the global Error). */
export interface VdaError {
  errorType: string;
  errorLevel: ErrorLevel;
  errorReferences?: ErrorReference[];
  errorDescription?: string;
  errorHint?: string;
}

export interface Info {
  infoType: string;
  infoLevel: 'INFO' | 'DEBUG';
  infoReferences?: Array<{ referenceKey: string; referenceValue: string }>;
  infoDescription?: string;
}

export interface NodeState {
  nodeId: string;
  sequenceId: number;
  nodeDescription?: string;
  released: boolean;
  nodePosition?: { x: number; y: number; theta?: number; mapId: string };
}

export interface EdgeState {
  edgeId: string;
  sequenceId: number;
  edgeDescription?: string;
  released: boolean;
  trajectory?: Trajectory;
}

export interface AgvPosition {
  x: number;
  y: number;
  theta: number;
  mapId: string;
  mapDescription?: string;
  positionInitialized: boolean;
  localizationScore?: number;
  deviationRange?: number;
}

export interface Velocity {
  vx?: number;
  vy?: number;
  omega?: number;
}

export interface Load {
  loadId?: string;
  loadType?: string;
  loadPosition?: string;
  boundingBoxReference?: { x: number; y: number; z: number; theta?: number };
  loadDimensions?: { length: number; width: number; height?: number };
  weight?: number;
}

export type OperatingMode = 'AUTOMATIC' | 'SEMIAUTOMATIC' | 'MANUAL' | 'SERVICE' | 'TEACHIN';

export interface State extends Header {
  orderId: string;
  orderUpdateId: number;
  zoneSetId?: string;
  lastNodeId: string;
  lastNodeSequenceId: number;
  driving: boolean;
  paused?: boolean;
  newBaseRequest?: boolean;
  distanceSinceLastNode?: number;
  operatingMode: OperatingMode;
  nodeStates: NodeState[];
  edgeStates: EdgeState[];
  agvPosition?: AgvPosition;
  velocity?: Velocity;
  loads?: Load[];
  actionStates: ActionState[];
  batteryState: {
    batteryCharge: number;
    batteryVoltage?: number;
    batteryHealth?: number;
    charging: boolean;
    reach?: number;
  };
  errors: VdaError[];
  information?: Info[];
  safetyState: { eStop: 'AUTOACK' | 'MANUAL' | 'REMOTE' | 'NONE'; fieldViolation: boolean };
  maps?: Array<{ mapId: string; mapVersion: string; mapDescription?: string; mapStatus: 'ENABLED' | 'DISABLED' }>;
}

export type ConnectionState = 'ONLINE' | 'OFFLINE' | 'CONNECTIONBROKEN';

export interface Connection extends Header {
  connectionState: ConnectionState;
}

export type ValueDataType = 'BOOL' | 'NUMBER' | 'INTEGER' | 'FLOAT' | 'STRING' | 'OBJECT' | 'ARRAY';
export type ActionScope = 'INSTANT' | 'NODE' | 'EDGE';

export interface ActionParameterDeclaration {
  key: string;
  valueDataType: ValueDataType;
  description?: string;
  isOptional?: boolean;
}

/** One skill as the robot declares it: factsheet.protocolFeatures.agvActions[]. */
export interface AgvActionDeclaration {
  actionType: string;
  actionDescription?: string;
  actionScopes: ActionScope[];
  actionParameters?: ActionParameterDeclaration[];
  resultDescription?: string;
  blockingTypes?: BlockingType[];
}

type Loose = { [key: string]: unknown };

export interface Factsheet {
  /** In the factsheet the header fields headerId/timestamp are optional. */
  headerId?: number;
  timestamp?: string;
  version: string;
  manufacturer: string;
  serialNumber: string;
  typeSpecification: {
    seriesName: string;
    seriesDescription?: string;
    agvKinematic: 'DIFF' | 'OMNI' | 'THREEWHEEL';
    agvClass: 'FORKLIFT' | 'CONVEYOR' | 'TUGGER' | 'CARRIER';
    maxLoadMass: number;
    localizationTypes: Array<'NATURAL' | 'REFLECTOR' | 'RFID' | 'DMC' | 'SPOT' | 'GRID'>;
    navigationTypes: Array<'PHYSICAL_LINE_GUIDED' | 'VIRTUAL_LINE_GUIDED' | 'AUTONOMOUS'>;
  };
  physicalParameters: {
    speedMin: number;
    speedMax: number;
    accelerationMax: number;
    decelerationMax: number;
    heightMin?: number;
    heightMax: number;
    width: number;
    length: number;
  };
  protocolLimits: {
    maxStringLens: Loose;
    maxArrayLens: Loose;
    timing: {
      minOrderInterval: number;
      minStateInterval: number;
      defaultStateInterval?: number;
      visualizationInterval?: number;
    };
  };
  protocolFeatures: {
    optionalParameters: Array<{ parameter: string; support: 'SUPPORTED' | 'REQUIRED'; description?: string }>;
    agvActions: AgvActionDeclaration[];
  };
  agvGeometry: Loose;
  loadSpecification: Loose;
  vehicleConfig?: Loose;
}

export interface Visualization extends Partial<Header> {
  agvPosition?: AgvPosition;
  velocity?: Velocity;
}

/** Topic leaf → message type. */
export interface TopicMessageMap {
  order: Order;
  instantActions: InstantActions;
  state: State;
  connection: Connection;
  factsheet: Factsheet;
  visualization: Visualization;
}

export type VdaTopic = keyof TopicMessageMap;
