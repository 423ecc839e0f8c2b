// VDA 5050 topic layout: <interfaceName>/<majorVersion>/<manufacturer>/<serialNumber>/<topic>
// (2.1 §6.2–6.5; PROTOCOL-NOTES §1.2). interfaceName may span several levels ("the prefix may
// change for cloud brokers"), so parsing anchors on the last four levels.
import type { RobotId, VdaTopic } from './vda5050Types.ts';

export const DEFAULT_INTERFACE_NAME = 'uagv';
export const DEFAULT_MAJOR_VERSION = 'v2';

export const VDA_TOPICS = [
  'order',
  'instantActions',
  'state',
  'connection',
  'factsheet',
  'visualization',
] as const satisfies readonly VdaTopic[];

/**
 * Publish settings per topic (2.1 §6.2 table). QoS 0 everywhere except the connection topic: the
 * fleet side resends an order until `state` reflects it, which QoS 1 would not replace anyway
 * (a PUBACK only proves the broker has it, not the robot).
 */
export const TOPIC_PUBLISH: Readonly<
  Record<VdaTopic, { readonly qos: 0 | 1; readonly retain: boolean; readonly from: 'fleet' | 'robot' }>
> = {
  order: { qos: 0, retain: false, from: 'fleet' },
  instantActions: { qos: 0, retain: false, from: 'fleet' },
  state: { qos: 0, retain: false, from: 'robot' },
  visualization: { qos: 0, retain: false, from: 'robot' },
  connection: { qos: 1, retain: true, from: 'robot' },
  factsheet: { qos: 0, retain: true, from: 'robot' },
};

export interface TopicOptions {
  readonly interfaceName?: string;
  readonly majorVersion?: string;
}

/** serialNumber charset from the spec: A-Z a-z 0-9 _ . : - */
const SERIAL_RE = /^[A-Za-z0-9_.:-]+$/;
/** No level may be empty or contain MQTT separators/wildcards or '$'. */
const LEVEL_RE = /^[^/+#$]+$/;

export type TopicParseResult =
  | { readonly ok: true; readonly robot: RobotId; readonly topic: VdaTopic }
  | { readonly ok: false; readonly code: 'unknown_topic'; readonly message: string };

/** Why a robot id cannot be used in a topic, or undefined if it can. */
export function robotIdProblem(robot: RobotId): string | undefined {
  if (!LEVEL_RE.test(robot.manufacturer))
    return `manufacturer "${robot.manufacturer}" must be non-empty without / + # $`;
  if (!SERIAL_RE.test(robot.serialNumber))
    return `serialNumber "${robot.serialNumber}" may only use A-Z a-z 0-9 _ . : -`;
  return undefined;
}

/**
 * Builds a concrete topic. Throws RangeError on an unusable robot id: that is a bug in the caller
 * (ids come from configuration or from parseTopic, which already checked them).
 */
export function buildTopic(robot: RobotId, topic: VdaTopic, options: TopicOptions = {}): string {
  const problem = robotIdProblem(robot);
  if (problem) throw new RangeError(problem);
  const { interfaceName = DEFAULT_INTERFACE_NAME, majorVersion = DEFAULT_MAJOR_VERSION } = options;
  return `${interfaceName}/${majorVersion}/${robot.manufacturer}/${robot.serialNumber}/${topic}`;
}

/** Subscription filter; omitted parts become '+', e.g. `uagv/v2/+/+/state`. */
export function topicFilter(
  parts: { readonly manufacturer?: string; readonly serialNumber?: string; readonly topic?: VdaTopic } = {},
  options: TopicOptions = {},
): string {
  const { interfaceName = DEFAULT_INTERFACE_NAME, majorVersion = DEFAULT_MAJOR_VERSION } = options;
  return `${interfaceName}/${majorVersion}/${parts.manufacturer ?? '+'}/${parts.serialNumber ?? '+'}/${parts.topic ?? '+'}`;
}

/** Topics parsed before (results are immutable), by interface name, major version and topic. */
const parsedTopics = new Map<string, TopicParseResult>();
/** Beyond this many (topics are the senders' to choose) the memory starts afresh. */
const MAX_PARSED_TOPICS = 10_000;

/** Every message is parsed by topic, and a fleet uses a few topics per robot: each is parsed once. */
export function parseTopic(topic: string, options: TopicOptions = {}): TopicParseResult {
  const { interfaceName = DEFAULT_INTERFACE_NAME, majorVersion = DEFAULT_MAJOR_VERSION } = options;
  // Lengths first: no interface name, version and topic can spell another's key.
  const key = `${interfaceName.length}:${interfaceName}${majorVersion.length}:${majorVersion}${topic}`;
  let result = parsedTopics.get(key);
  if (result) return result;
  result = parseTopicLevels(topic, interfaceName, majorVersion);
  if (parsedTopics.size >= MAX_PARSED_TOPICS) parsedTopics.clear();
  parsedTopics.set(key, result);
  return result;
}

function parseTopicLevels(topic: string, interfaceName: string, majorVersion: string): TopicParseResult {
  const fail = (why: string): TopicParseResult => ({
    ok: false,
    code: 'unknown_topic',
    message: `${why}: "${topic.slice(0, 200)}"`,
  });
  const levels = topic.split('/');
  if (levels.length < 5) return fail('expected <interfaceName>/<majorVersion>/<manufacturer>/<serialNumber>/<topic>');
  const [major, manufacturer, serialNumber, leaf] = levels.slice(-4) as [string, string, string, string];
  if (levels.slice(0, -4).join('/') !== interfaceName) return fail(`interface name is not "${interfaceName}"`);
  if (major !== majorVersion) return fail(`major version is not "${majorVersion}"`);
  if (!(VDA_TOPICS as readonly string[]).includes(leaf)) return fail(`unknown topic leaf "${leaf}"`);
  const robot = Object.freeze({ manufacturer, serialNumber });
  const problem = robotIdProblem(robot);
  if (problem) return fail(problem);
  return Object.freeze({ ok: true, robot, topic: leaf as VdaTopic });
}
