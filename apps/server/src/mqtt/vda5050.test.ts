import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { sampleMessages } from './fixtures.ts';
import {
  buildTopic,
  checkActionParameters,
  checkMessage,
  MOVE_QUERY_PARAMETERS,
  createHeaderFactory,
  parseTopic,
  QUERY_ACTIONS,
  queryAction,
  queryAnswer,
  SKILL_ACTIONS,
  topicFilter,
  validateIncoming,
  VDA_TOPICS,
  type VdaTopic,
} from './vda5050.ts';

const robot = { manufacturer: 'KIT', serialNumber: 'arm-01' };
const buf = (v: unknown) => Buffer.from(JSON.stringify(v));
const samples = sampleMessages(robot);

describe('topics', () => {
  it('builds and parses <interfaceName>/<majorVersion>/<manufacturer>/<serialNumber>/<topic>', () => {
    expect(buildTopic(robot, 'order')).toBe('uagv/v2/KIT/arm-01/order');
    expect(parseTopic('uagv/v2/KIT/arm-01/state')).toEqual({ ok: true, robot, topic: 'state' });
    expect(topicFilter({ topic: 'state' })).toBe('uagv/v2/+/+/state');
  });

  it('supports a multi-level interface name prefix', () => {
    const opts = { interfaceName: 'site-1/uagv' };
    expect(parseTopic(buildTopic(robot, 'factsheet', opts), opts)).toEqual({ ok: true, robot, topic: 'factsheet' });
  });

  it.each([
    'uagv/v2/KIT/arm-01',
    'uagv/v3/KIT/arm-01/state',
    'other/v2/KIT/arm-01/state',
    'uagv/v2/KIT/arm-01/status',
    'uagv/v2/KIT/arm 01/state',
    'uagv/v2//arm-01/state',
    'x/uagv/v2/KIT/arm-01/state',
  ])('rejects %s as unknown_topic', (t) => {
    expect(parseTopic(t)).toMatchObject({ ok: false, code: 'unknown_topic' });
  });

  it('refuses to build a topic from an unusable id', () => {
    expect(() => buildTopic({ manufacturer: 'KIT', serialNumber: 'a/b' }, 'order')).toThrow(RangeError);
    expect(() => buildTopic({ manufacturer: '+', serialNumber: 'a' }, 'order')).toThrow(RangeError);
  });
});

describe('header factory', () => {
  it('counts headerId per robot and topic and uses the injected clock', () => {
    let t = Date.parse('2025-01-01T00:00:00.000Z');
    const headers = createHeaderFactory({
      now: () => {
        t += 10;
        return new Date(t);
      },
    });
    const other = { manufacturer: 'KIT', serialNumber: 'arm-02' };
    expect(headers.next(robot, 'order')).toEqual({
      headerId: 0,
      timestamp: '2025-01-01T00:00:00.010Z',
      version: '2.1.0',
      manufacturer: 'KIT',
      serialNumber: 'arm-01',
    });
    expect(headers.next(robot, 'order').headerId).toBe(1);
    expect(headers.next(robot, 'instantActions').headerId).toBe(0);
    expect(headers.next(other, 'order').headerId).toBe(0);
    expect(headers.next(robot, 'order')).toMatchObject({ headerId: 2, timestamp: '2025-01-01T00:00:00.050Z' });
  });

  it('wraps at uint32', () => {
    const headers = createHeaderFactory({ firstHeaderId: 0xffffffff });
    expect(headers.next(robot, 'state').headerId).toBe(0xffffffff);
    expect(headers.next(robot, 'state').headerId).toBe(0);
  });
});

describe('validateIncoming', () => {
  const topics: Array<[VdaTopic, unknown]> = [
    ['order', samples.order],
    ['instantActions', samples.instantActions],
    ['state', samples.state],
    ['connection', samples.connection],
    ['connection', samples.brokenConnection],
    ['factsheet', samples.factsheet],
    ['visualization', samples.visualization],
  ];

  it.each(topics)('accepts a valid %s message', (topic, message) => {
    const r = validateIncoming(buildTopic(robot, topic), buf(message));
    expect(r).toEqual({ ok: true, robot, topic, message });
  });

  it('accepts a visualization message without the optional header fields', () => {
    const message = { agvPosition: samples.visualization.agvPosition! };
    expect(validateIncoming(buildTopic(robot, 'visualization'), buf(message))).toEqual({
      ok: true,
      robot,
      topic: 'visualization',
      message,
    });
  });

  it('accepts PAUSED (missing from the 2.1.0 schema enum, listed in the text)', () => {
    const r = validateIncoming(buildTopic(robot, 'state'), buf(samples.state));
    expect(r.ok && r.topic === 'state' && r.message.actionStates[0]!.actionStatus).toBe('PAUSED');
  });

  it('accepts factsheet blockingTypes arrays and still checks their items', () => {
    const bad = structuredClone(samples.factsheet);
    bad.protocolFeatures.agvActions[0]!.blockingTypes = ['HARD', 'SOMETIMES' as 'HARD'];
    expect(validateIncoming(buildTopic(robot, 'factsheet'), buf(bad))).toMatchObject({
      ok: false,
      code: 'invalid_value',
    });
  });

  it('rejects a message of the wrong kind (connection on the state topic) as missing_field', () => {
    const r = validateIncoming(buildTopic(robot, 'state'), buf(samples.connection));
    expect(r).toMatchObject({ ok: false, code: 'missing_field' });
    expect(!r.ok && r.issues?.[0]?.keyword).toBe('required');
  });

  it('rejects wrong types as wrong_type', () => {
    expect(validateIncoming(buildTopic(robot, 'order'), buf({ ...samples.order, headerId: '7' }))).toMatchObject({
      ok: false,
      code: 'wrong_type',
    });
    expect(validateIncoming(buildTopic(robot, 'state'), buf({ ...samples.state, driving: 'no' }))).toMatchObject({
      ok: false,
      code: 'wrong_type',
    });
    expect(validateIncoming(buildTopic(robot, 'state'), buf([samples.state]))).toMatchObject({
      ok: false,
      code: 'wrong_type',
    });
  });

  it('rejects out-of-enum values and bad timestamps as invalid_value', () => {
    expect(
      validateIncoming(buildTopic(robot, 'connection'), buf({ ...samples.connection, connectionState: 'BROKEN' })),
    ).toMatchObject({
      ok: false,
      code: 'invalid_value',
    });
    expect(
      validateIncoming(buildTopic(robot, 'connection'), buf({ ...samples.connection, timestamp: 'yesterday' })),
    ).toMatchObject({
      ok: false,
      code: 'invalid_value',
    });
  });

  it('rejects a 1 MB payload before parsing it', () => {
    // Not JSON at all: proves the size check runs first.
    const r = validateIncoming(buildTopic(robot, 'state'), Buffer.alloc(1024 * 1024, 0x7b));
    expect(r).toMatchObject({ ok: false, code: 'payload_too_large' });
    expect(validateIncoming(buildTopic(robot, 'state'), buf(samples.state), { maxPayloadBytes: 100 })).toMatchObject({
      code: 'payload_too_large',
    });
  });

  it.each([['{"headerId": 1,'], ['not json'], ['\u0000'], ['{"a":1}{"b":2}']])(
    'rejects malformed JSON %j as invalid_json',
    (text) => {
      expect(validateIncoming(buildTopic(robot, 'state'), Buffer.from(text))).toMatchObject({
        ok: false,
        code: 'invalid_json',
      });
    },
  );

  it('rejects invalid UTF-8 as invalid_json', () => {
    expect(validateIncoming(buildTopic(robot, 'state'), Buffer.from([0x22, 0xff, 0xfe, 0x22]))).toMatchObject({
      ok: false,
      code: 'invalid_json',
    });
  });

  it('rejects an unknown topic layout as unknown_topic', () => {
    expect(validateIncoming('uagv/v2/KIT/state', buf(samples.state))).toMatchObject({
      ok: false,
      code: 'unknown_topic',
    });
    expect(validateIncoming('uagv/v2/KIT/arm-01/telemetry', buf(samples.state))).toMatchObject({
      ok: false,
      code: 'unknown_topic',
    });
  });

  it('reports an empty payload (retained message cleared) as empty_payload', () => {
    expect(validateIncoming(buildTopic(robot, 'factsheet'), Buffer.alloc(0))).toMatchObject({
      ok: false,
      code: 'empty_payload',
    });
  });

  it('rejects a payload whose header names another robot as topic_mismatch', () => {
    const r = validateIncoming(
      buildTopic({ manufacturer: 'KIT', serialNumber: 'arm-02' }, 'state'),
      buf(samples.state),
    );
    expect(r).toMatchObject({ ok: false, code: 'topic_mismatch' });
  });

  it('rejects a non-2.x version as unsupported_version', () => {
    expect(
      validateIncoming(buildTopic(robot, 'connection'), buf({ ...samples.connection, version: '3.0.0' })),
    ).toMatchObject({
      ok: false,
      code: 'unsupported_version',
    });
  });

  it('never throws, whatever the input', () => {
    const inputs: Array<[string, Buffer]> = [
      ['', Buffer.alloc(0)],
      ['////', Buffer.from('null')],
      [buildTopic(robot, 'state'), Buffer.from('null')],
      [buildTopic(robot, 'order'), Buffer.from('{"__proto__":{"x":1}}')],
      [buildTopic(robot, 'order'), Buffer.from('1e999999')],
    ];
    for (const [t, p] of inputs) expect(validateIncoming(t, p).ok).toBe(false);
  });

  it('checkMessage validates outgoing messages too', () => {
    expect(checkMessage('order', samples.order)).toBeUndefined();
    expect(checkMessage('order', { ...samples.order, nodes: 'none' })).toMatchObject({ code: 'wrong_type' });
  });
});

describe('skills and queries', () => {
  const asyncapi = readFileSync(new URL('../../protocol/asyncapi.yaml', import.meta.url), 'utf8');

  it('declares every skill the brief lists, valid as factsheet agvActions', () => {
    expect(SKILL_ACTIONS.map((a) => a.actionType).sort()).toEqual(
      [
        'grab',
        'store',
        'place',
        'paint',
        'glue',
        'inspect',
        'magnetize',
        'press',
        'drill',
        'screw',
        'cut',
        'engrave',
      ].sort(),
    );
    expect(checkMessage('factsheet', samples.factsheet)).toBeUndefined();
  });

  /** Text of the YAML mapping `name:` at 4-space indent under components.schemas, up to its next sibling. */
  const schemaBlock = (name: string): string => {
    const start = asyncapi.indexOf(`\n    ${name}:\n`);
    expect(start, `components.schemas.${name} in asyncapi.yaml`).toBeGreaterThan(0);
    const rest = asyncapi.slice(start + 1);
    const end = rest.slice(1).search(/\n {0,4}\S/);
    return end < 0 ? rest : rest.slice(0, end + 1);
  };
  const jsonType = {
    BOOL: 'boolean',
    NUMBER: 'number',
    FLOAT: 'number',
    INTEGER: 'integer',
    STRING: 'string',
    OBJECT: '',
    ARRAY: 'array',
  } as const;

  it('asyncapi.yaml documents the same actions, parameters, types and required sets as skills.ts', () => {
    const entries = [
      ...[...SKILL_ACTIONS, ...QUERY_ACTIONS].map((a) => ({
        block: `${a.actionType}Action`,
        type: a.actionType as string | undefined,
        params: a.actionParameters ?? [],
      })),
      { block: 'moveQuery', type: undefined, params: MOVE_QUERY_PARAMETERS },
    ];
    for (const { block, type, params } of entries) {
      const text = schemaBlock(block);
      if (type) expect(text, block).toContain(`actionType: { const: ${type} }`);
      const listed = [...text.matchAll(/^\s+- \$ref: '#\/components\/schemas\/param_(\w+)'$/gm)].map((m) => m[1]);
      const required = [...text.matchAll(/contains: \{ \$ref: '#\/components\/schemas\/param_(\w+)' \}/g)].map(
        (m) => m[1],
      );
      expect(listed.sort(), `${block} parameters`).toEqual(params.map((p) => p.key).sort());
      expect(required.sort(), `${block} required parameters`).toEqual(
        params
          .filter((p) => !p.isOptional)
          .map((p) => p.key)
          .sort(),
      );
      for (const p of params) {
        const param = schemaBlock(`param_${p.key}`);
        expect(param, `param_${p.key}`).toContain(`'[${p.valueDataType}]`);
        if (jsonType[p.valueDataType])
          expect(param, `param_${p.key}`).toContain(`value: { type: ${jsonType[p.valueDataType]}`);
      }
    }
    for (const t of VDA_TOPICS) expect(asyncapi).toContain(`address: uagv/v2/{manufacturer}/{serialNumber}/${t}\n`);
  });

  it('checks action parameters against a declaration', () => {
    const paint = SKILL_ACTIONS.find((a) => a.actionType === 'paint')!;
    expect(
      checkActionParameters(
        {
          actionParameters: [
            { key: 'object', value: 'p1' },
            { key: 'colour', value: 'red' },
          ],
        },
        paint,
      ),
    ).toEqual([]);
    const issues = checkActionParameters(
      {
        actionParameters: [
          { key: 'object', value: 3 },
          { key: 'coats', value: 1.5 },
          { key: 'gloss', value: true },
          { key: 'object', value: 'p' },
        ],
      },
      paint,
    );
    expect(issues.map((i) => `${i.code}:${i.key}`).sort()).toEqual(
      [
        'duplicate_parameter:object',
        'missing_parameter:colour',
        'unknown_parameter:gloss',
        'wrong_parameter_type:coats',
        'wrong_parameter_type:object',
      ].sort(),
    );
  });

  it('correlates canPerform / estimateDuration answers by actionId', () => {
    const ask = queryAction('estimateDuration', {
      actionType: 'move',
      actionParameters: [{ key: 'to', value: 'station-b' }],
    });
    expect(ask).toMatchObject({ actionType: 'estimateDuration', blockingType: 'NONE' });
    expect(ask.actionId).toMatch(/^[0-9a-f-]{36}$/);
    const state = (actionStatus: 'RUNNING' | 'FINISHED' | 'FAILED', resultDescription?: string) => ({
      actionStates: [
        { actionId: ask.actionId, actionStatus, ...(resultDescription === undefined ? {} : { resultDescription }) },
      ],
    });
    expect(queryAnswer({ actionStates: [] }, ask.actionId)).toBeUndefined();
    expect(queryAnswer(state('RUNNING'), ask.actionId)).toEqual({ status: 'pending', actionStatus: 'RUNNING' });
    expect(queryAnswer(state('FINISHED', '{"feasible":true,"durationS":12.5}'), ask.actionId)).toEqual({
      status: 'answered',
      result: { feasible: true, durationS: 12.5 },
    });
    expect(queryAnswer(state('FINISHED', '{"feasible":false,"reason":"out_of_reach"}'), ask.actionId)).toEqual({
      status: 'answered',
      result: { feasible: false, reason: 'out_of_reach' },
    });
    // A refusal as data is kept when well-formed; one the fleet cannot read is dropped, the words stay.
    const heavy = { code: 'too_heavy', object: 'EdelGold B-', weightKg: 0.35, payloadKg: 0.15 };
    const said = (refusal: unknown) =>
      queryAnswer(
        state('FINISHED', JSON.stringify({ feasible: false, reason: 'too_heavy', detail: 'too heavy', refusal })),
        ask.actionId,
      );
    expect(said(heavy)).toEqual({
      status: 'answered',
      result: { feasible: false, reason: 'too_heavy', detail: 'too heavy', refusal: heavy },
    });
    expect(said({ code: 'robot_not_allowed', allowed: ['Kuka'] })).toMatchObject({
      result: { refusal: { code: 'robot_not_allowed', allowed: ['Kuka'] } },
    });
    for (const bad of [
      { ...heavy, weightKg: '0.35' },
      { ...heavy, payloadKg: -1 },
      { code: 'wrong_gripper', object: 'EdelGold B-', needed: 'textile', has: 7 },
      { code: 'robot_not_allowed', allowed: [] },
      { code: 'teleported', object: 'EdelGold B-' },
      'too_heavy',
      null,
    ])
      expect(said(bad), JSON.stringify(bad)).toEqual({
        status: 'answered',
        result: { feasible: false, reason: 'too_heavy', detail: 'too heavy' },
      });
    expect(queryAnswer(state('FINISHED', 'yes'), ask.actionId)).toMatchObject({
      status: 'failed',
      code: 'invalid_result',
    });
    expect(queryAnswer(state('FAILED'), ask.actionId)).toMatchObject({ status: 'failed', code: 'query_failed' });
    // The answer in the sample state message survives a round trip through validation.
    const r = validateIncoming(buildTopic(robot, 'state'), buf(samples.state));
    const queried = samples.instantActions.actions[0]!.actionId;
    expect(r.ok && r.topic === 'state' && queryAnswer(r.message, queried)).toEqual({
      status: 'answered',
      result: { feasible: false, reason: 'colour_unavailable' },
    });
  });
});
