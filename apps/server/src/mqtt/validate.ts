// Validation of VDA 5050 v2.1.0 messages arriving from MQTT. Untrusted input: every check returns
// data, nothing throws. The vendored schemas are read from disk and compiled once, at import.
import { readFileSync } from 'node:fs';
import Ajv2020Module, { type ErrorObject, type ValidateFunction } from 'ajv/dist/2020.js';
import addFormatsModule from 'ajv-formats';
import { parseTopic, type TopicOptions } from './topics.ts';
import type { RobotId, TopicMessageMap, VdaTopic } from './vda5050Types.ts';

export const DEFAULT_MAX_PAYLOAD_BYTES = 256 * 1024;

export type ValidationErrorCode =
  | 'payload_too_large'
  | 'unknown_topic'
  /** Zero-length payload: on a retained topic this is the broker clearing the retained message. */
  | 'empty_payload'
  | 'invalid_json'
  /** A required field is absent (typically: message of another kind sent to this topic). */
  | 'missing_field'
  | 'wrong_type'
  /** Right type, disallowed value: enum, format (date-time), minimum/maximum. */
  | 'invalid_value'
  /** manufacturer/serialNumber in the payload differ from the topic levels. */
  | 'topic_mismatch'
  | 'unsupported_version'
  | 'internal_error';

export interface SchemaIssue {
  /** JSON pointer into the message, e.g. "/actionStates/0/actionStatus". */
  readonly path: string;
  readonly keyword: string;
  readonly message: string;
}

export type ValidMessage = {
  [T in VdaTopic]: {
    readonly ok: true;
    readonly robot: RobotId;
    readonly topic: T;
    readonly message: TopicMessageMap[T];
  };
}[VdaTopic];

export interface ValidationFailure {
  readonly ok: false;
  readonly code: ValidationErrorCode;
  readonly message: string;
  readonly issues?: readonly SchemaIssue[];
}

export type ValidationResult = ValidMessage | ValidationFailure;

export interface ValidateOptions extends TopicOptions {
  /** Payloads larger than this are rejected before decoding; default 256 KiB. */
  readonly maxPayloadBytes?: number;
}

// ---- schema loading (once) --------------------------------------------------------------------

const SCHEMA_DIR = new URL('../../protocol/vda5050/v2.1.0/', import.meta.url);

type JsonObject = { [key: string]: unknown };

/**
 * In-memory fixes for defects in the vendored 2.1.0 files (see protocol/vda5050/v2.1.0/SOURCE.md).
 * Throws if a path moved: a changed schema must fail loudly at startup, not validate wrongly.
 */
function patchSchemas(topic: VdaTopic, schema: JsonObject): JsonObject {
  const at = (obj: unknown, ...path: string[]): JsonObject => {
    let cur = obj;
    for (const p of path) cur = (cur as JsonObject | undefined)?.[p];
    if (typeof cur !== 'object' || cur === null) throw new Error(`${topic}.schema: no ${path.join('.')}`);
    return cur as JsonObject;
  };
  if (topic === 'state') {
    // The 2.1.0 text (§6.11) lists PAUSED; the schema enum forgot it.
    const status = at(schema, 'properties', 'actionStates', 'items', 'properties', 'actionStatus');
    const values = status['enum'] as string[];
    if (!values.includes('PAUSED')) status['enum'] = [...values, 'PAUSED'];
  }
  if (topic === 'factsheet') {
    // `enum` sits on the array itself, which rejects every non-empty blockingTypes array.
    const agvAction = at(schema, 'properties', 'protocolFeatures', 'properties', 'agvActions', 'items', 'properties');
    const bt = at(agvAction, 'blockingTypes');
    if (bt['type'] === 'array' && Array.isArray(bt['enum'])) {
      agvAction['blockingTypes'] = {
        type: 'array',
        description: bt['description'],
        items: { type: 'string', enum: bt['enum'] },
      };
    }
  }
  return schema;
}

// ajv and ajv-formats are CommonJS; under NodeNext the class/function is the `.default` export.
const Ajv2020 = Ajv2020Module.default;
const addFormats = addFormatsModule.default;

function compileSchemas(): Record<VdaTopic, ValidateFunction> {
  // strict: unknown keywords are errors, except the two annotations the VDA files use.
  const ajv = new Ajv2020({ strict: true, allowUnionTypes: true, allErrors: false });
  addFormats(ajv);
  ajv.addVocabulary(['subtopic', 'unit']);
  const compile = (topic: VdaTopic): ValidateFunction => {
    const raw = JSON.parse(readFileSync(new URL(`${topic}.schema`, SCHEMA_DIR), 'utf8')) as JsonObject;
    return ajv.compile(patchSchemas(topic, raw));
  };
  return {
    order: compile('order'),
    instantActions: compile('instantActions'),
    state: compile('state'),
    connection: compile('connection'),
    factsheet: compile('factsheet'),
    visualization: compile('visualization'),
  };
}

const validators = compileSchemas();

// ---- validation -------------------------------------------------------------------------------

const utf8 = new TextDecoder('utf-8', { fatal: true });

function fail(code: ValidationErrorCode, message: string, issues?: readonly SchemaIssue[]): ValidationFailure {
  return issues ? { ok: false, code, message, issues } : { ok: false, code, message };
}

function codeFor(error: ErrorObject): ValidationErrorCode {
  if (error.keyword === 'required') return 'missing_field';
  if (error.keyword === 'type') return 'wrong_type';
  return 'invalid_value';
}

/**
 * Checks an already-parsed value against the schema of `topic` (also useful for messages we are
 * about to send). Returns undefined when valid.
 */
export function checkMessage(topic: VdaTopic, value: unknown): ValidationFailure | undefined {
  const validate = validators[topic];
  if (validate(value)) return undefined;
  const issues = (validate.errors ?? []).map((e) => ({
    path: e.instancePath || '/',
    keyword: e.keyword,
    message: e.message ?? e.keyword,
  }));
  const first = validate.errors?.[0];
  const code = first ? codeFor(first) : 'invalid_value';
  return fail(code, `${topic}: ${issues.map((i) => `${i.path} ${i.message}`).join('; ')}`, issues);
}

/** Validates one MQTT message. Never throws. */
export function validateIncoming(topic: string, payload: Buffer, options: ValidateOptions = {}): ValidationResult {
  try {
    const max = options.maxPayloadBytes ?? DEFAULT_MAX_PAYLOAD_BYTES;
    // Before decoding: a hostile or broken robot must not make us parse megabytes.
    if (payload.byteLength > max)
      return fail('payload_too_large', `payload is ${payload.byteLength} bytes, limit ${max}`);

    const parsed = parseTopic(topic, options);
    if (!parsed.ok) return fail(parsed.code, parsed.message);
    if (payload.byteLength === 0) return fail('empty_payload', `empty payload on ${topic}`);

    let value: unknown;
    try {
      value = JSON.parse(utf8.decode(payload));
    } catch (err) {
      return fail('invalid_json', `not UTF-8 JSON: ${(err as Error).message}`);
    }

    const schemaFailure = checkMessage(parsed.topic, value);
    if (schemaFailure) return schemaFailure;

    // The schema has passed, so header fields are strings where present (visualization may omit them).
    const message = value as { manufacturer?: string; serialNumber?: string; version?: string };
    const { manufacturer, serialNumber } = parsed.robot;
    if (
      (message.manufacturer ?? manufacturer) !== manufacturer ||
      (message.serialNumber ?? serialNumber) !== serialNumber
    ) {
      return fail(
        'topic_mismatch',
        `payload says ${message.manufacturer}/${message.serialNumber}, topic says ${manufacturer}/${serialNumber}`,
      );
    }
    if (message.version !== undefined && !/^2\.\d+\.\d+$/.test(message.version)) {
      return fail(
        'unsupported_version',
        `version "${message.version}" is not 2.x.y (validated against the 2.1.0 schemas)`,
      );
    }
    return { ok: true, robot: parsed.robot, topic: parsed.topic, message } as ValidMessage;
  } catch (err) {
    return fail('internal_error', `validator failed: ${(err as Error)?.message ?? String(err)}`);
  }
}
