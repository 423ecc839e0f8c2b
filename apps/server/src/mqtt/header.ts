// VDA 5050 header factory (2.1 §6.4): headerId is counted per topic (+1 for every message sent,
// received or not), timestamp is ISO 8601 UTC. The clock is injected so tests and replays are
// deterministic.
import { VDA5050_VERSION, type Header, type RobotId, type TopicMessageMap, type VdaTopic } from './vda5050Types.ts';

export interface HeaderFactoryOptions {
  readonly now?: () => Date;
  /** Protocol version written into every header; default "2.1.0". */
  readonly version?: string;
  /** First headerId per topic; default 0. Set it when resuming a counter after a restart. */
  readonly firstHeaderId?: number;
}

export interface HeaderFactory {
  /** Next header for `topic` of `robot`; each (robot, topic) pair has its own counter. */
  next(robot: RobotId, topic: VdaTopic): Header;
  /** Header + body, e.g. `stamp(robot, 'order', { orderId, orderUpdateId, nodes, edges })`. */
  stamp<T extends VdaTopic>(robot: RobotId, topic: T, body: Omit<TopicMessageMap[T], keyof Header>): TopicMessageMap[T];
}

export function createHeaderFactory(options: HeaderFactoryOptions = {}): HeaderFactory {
  const { now, version = VDA5050_VERSION, firstHeaderId = 0 } = options;
  const counters = new Map<string, number>();
  // Formatting a timestamp cost as much as the rest of a header; a busy fleet sends many per millisecond.
  let lastMs = Number.NaN;
  let lastIso = '';
  const timestamp = (): string => {
    const ms = now ? now().getTime() : Date.now();
    if (ms !== lastMs) {
      lastIso = new Date(ms).toISOString(); // throws on an invalid date, as before
      lastMs = ms;
    }
    return lastIso;
  };
  const next = (robot: RobotId, topic: VdaTopic): Header => {
    // '/' cannot occur in a valid manufacturer or serial, so the key is unambiguous.
    const key = `${robot.manufacturer}/${robot.serialNumber}/${topic}`;
    const headerId = counters.get(key) ?? firstHeaderId;
    counters.set(key, (headerId + 1) >>> 0); // uint32 in the schema text: wrap rather than overflow
    return {
      headerId,
      timestamp: timestamp(),
      version,
      manufacturer: robot.manufacturer,
      serialNumber: robot.serialNumber,
    };
  };
  return {
    next,
    // Not `{ ...header, ...body }`: a spread of bodies of every message kind is a slow path in V8
    // (4 µs a message against 1 µs).
    stamp: (robot, topic, body) => Object.assign(next(robot, topic), body) as TopicMessageMap[typeof topic],
  };
}
