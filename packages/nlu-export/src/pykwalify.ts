// A faithful port of the parts of pykwalify (Grokzen/pykwalify, pykwalify/core.py and rule.py, 1.8
// line) that Rasa's schemas use, so that exports are checked against Rasa's own schema files rather than
// against our reading of them. Semantics kept on purpose, quirks included:
//   - a rule without `type` is `str`; `required` only checks that a map key is present; `nullable`
//     defaults to true and a null value then passes every type check;
//   - `allowempty: true` lets a map have keys the schema does not name (and makes any rule with it a
//     map rule); when a map has `regex;(…)` keys, an unnamed key must match one of them (pykwalify
//     tests `any(regex_mappings)`, which is true whenever regex keys exist);
//   - a sequence item is valid if it matches any (`matching: any`, the default), all, or `*` of the
//     item rules; an item's errors are reported only if it failed;
//   - `include: name` refers to a top-level `schema;name` partial;
//   - `func:` calls an extension; Rasa's only one, `require_response_keys`, is built in.
// Keywords no Rasa schema uses (`assert`, `timestamp`, `date`, `unique` on maps, …) are rejected when
// a schema is compiled, so a future schema change cannot be silently misread.

export interface SchemaProblem {
  /** pykwalify path, e.g. `/nlu/3/intent`. */
  readonly path: string;
  readonly message: string;
}

interface Rule {
  type: string;
  required: boolean;
  nullable: boolean;
  allowemptyMap: boolean;
  mapping: Map<string, Rule> | null;
  regexMappings: Array<{ key: string; regex: RegExp; rule: Rule }>;
  sequence: Rule[] | null;
  matching: 'any' | 'all' | '*';
  matchingRule: 'any' | 'all';
  include: string | null;
  func: string | null;
  enum: unknown[] | null;
  pattern: RegExp | null;
  range: { min?: number; max?: number; minEx?: number; maxEx?: number } | null;
  unique: boolean;
}

const KNOWN_KEYS = new Set([
  'type',
  'required',
  'req',
  'nullable',
  'allowempty',
  'mapping',
  'map',
  'sequence',
  'seq',
  'matching',
  'matching-rule',
  'include',
  'func',
  'enum',
  'pattern',
  'range',
  'unique',
  'desc',
  'example',
  'name',
  'version',
]);
const TYPES = new Set(['str', 'int', 'float', 'number', 'bool', 'map', 'seq', 'text', 'any', 'scalar', 'none', 'enum']);

/** Compiles a pykwalify schema (already parsed from YAML) into rules. */
function compile(schema: unknown, where: string): Rule {
  if (typeof schema !== 'object' || schema === null || Array.isArray(schema))
    throw new Error(`pykwalify schema: rule at ${where} is not a map`);
  const s = schema as Record<string, unknown>;
  for (const k of Object.keys(s))
    if (!KNOWN_KEYS.has(k)) throw new Error(`pykwalify schema: unsupported keyword '${k}' at ${where}`);
  // No `type`: a rule with a mapping is a map, one with a sequence a seq, anything else a str.
  const type =
    s['type'] !== undefined
      ? String(s['type'])
      : s['mapping'] !== undefined || s['map'] !== undefined
        ? 'map'
        : s['sequence'] !== undefined || s['seq'] !== undefined
          ? 'seq'
          : 'str';
  if (!TYPES.has(type)) throw new Error(`pykwalify schema: unsupported type '${type}' at ${where}`);
  const rule: Rule = {
    type,
    required: s['required'] === true || s['req'] === true,
    nullable: s['nullable'] === undefined ? true : s['nullable'] === true,
    allowemptyMap: s['allowempty'] === true,
    mapping: null,
    regexMappings: [],
    sequence: null,
    matching: (s['matching'] as Rule['matching'] | undefined) ?? 'any',
    matchingRule: (s['matching-rule'] as Rule['matchingRule'] | undefined) ?? 'any',
    include: typeof s['include'] === 'string' ? s['include'] : null,
    func: typeof s['func'] === 'string' ? s['func'] : null,
    enum: Array.isArray(s['enum']) ? (s['enum'] as unknown[]) : null,
    pattern: typeof s['pattern'] === 'string' ? new RegExp(`^(?:${s['pattern']})`, 'u') : null,
    range: null,
    unique: s['unique'] === true,
  };
  const map = s['mapping'] ?? s['map'];
  if (map !== undefined) {
    if (typeof map !== 'object' || map === null) throw new Error(`pykwalify schema: mapping at ${where} is not a map`);
    rule.mapping = new Map();
    for (const [k, v] of Object.entries(map as Record<string, unknown>)) {
      const sub = compile(v, `${where}/${k}`);
      if (k.startsWith('regex;') || k.startsWith('re;')) {
        const body = k.slice(k.indexOf(';') + 1);
        if (!body.startsWith('(') || !body.endsWith(')'))
          throw new Error(`pykwalify schema: regex key '${k}' must be 'regex;(…)'`);
        rule.regexMappings.push({ key: k, regex: new RegExp(body.slice(1, -1), 'u'), rule: sub });
      }
      rule.mapping.set(k, sub);
    }
  }
  const seq = s['sequence'] ?? s['seq'];
  if (seq !== undefined) {
    if (!Array.isArray(seq) || seq.length === 0)
      throw new Error(`pykwalify schema: sequence at ${where} must list at least one rule`);
    rule.sequence = seq.map((r, i) => compile(r, `${where}/${i}`));
  }
  if (s['range'] !== undefined) {
    const r = s['range'] as Record<string, number>;
    rule.range = {
      ...(r['min'] !== undefined ? { min: r['min'] } : {}),
      ...(r['max'] !== undefined ? { max: r['max'] } : {}),
      ...(r['min-ex'] !== undefined ? { minEx: r['min-ex'] } : {}),
      ...(r['max-ex'] !== undefined ? { maxEx: r['max-ex'] } : {}),
    };
  }
  return rule;
}

// pykwalify/types.py: booleans are never ints or numbers, text is a string or a number.
const isMap = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null && !Array.isArray(v);
const isInt = (v: unknown) => typeof v === 'number' && Number.isInteger(v);
const isNumber = (v: unknown) => typeof v === 'number';
const TYPE_CHECKS: Record<string, (v: unknown) => boolean> = {
  str: (v) => typeof v === 'string',
  int: isInt,
  // js-yaml (like Python) reads `1.0` as a float, but JavaScript has one number type; a number that is
  // not an integer is a float, an integer written with a decimal point cannot be told apart here.
  float: isNumber,
  number: isNumber,
  bool: (v) => typeof v === 'boolean',
  text: (v) => typeof v === 'string' || typeof v === 'number',
  any: () => true,
  scalar: (v) => !Array.isArray(v) && !isMap(v) && v !== null,
  none: (v) => v === null || v === undefined,
  enum: (v) => typeof v === 'string',
  map: isMap,
  seq: Array.isArray,
};

type Extension = (value: unknown, path: string) => string | true;

/** rasa/shared/utils/pykwalify_extensions.py */
const EXTENSIONS: Record<string, Extension> = {
  require_response_keys(value) {
    if (!Array.isArray(value)) return true;
    for (const response of value) {
      if (!isMap(response)) continue;
      if ((response['text'] === undefined || response['text'] === null) && !response['custom']) {
        return "Missing 'text' or 'custom' key in response or null 'text' value in response.";
      }
    }
    return true;
  },
};

function show(v: unknown): string {
  return typeof v === 'string' ? v : JSON.stringify(v);
}

class Validator {
  readonly errors: SchemaProblem[] = [];
  constructor(private readonly partials: ReadonlyMap<string, Rule>) {}

  validate(value: unknown, rule: Rule, path: string): void {
    if (rule.required && value === null && rule.type !== 'none') {
      this.errors.push({ path, message: `required.novalue : '${path}'` });
      return;
    }
    if (!rule.nullable && value === null && rule.type !== 'none') {
      this.errors.push({ path, message: `nullable.novalue : '${path}'` });
      return;
    }
    if (rule.include !== null) this.include(value, rule, path);
    else if (rule.sequence !== null) this.sequence(value, rule, path);
    else if (rule.mapping !== null || rule.allowemptyMap) this.mapping(value, rule, path);
    else this.scalar(value, rule, path);
  }

  private func(value: unknown, rule: Rule, path: string): void {
    if (rule.func === null) return;
    const ext = EXTENSIONS[rule.func];
    if (!ext) throw new Error(`pykwalify: did not find method '${rule.func}' in any loaded extension file`);
    const r = ext(value, path);
    if (r !== true) this.errors.push({ path, message: `${r}. Path: ${path}` });
  }

  private include(value: unknown, rule: Rule, path: string): void {
    const partial = this.partials.get(rule.include!);
    if (!partial) {
      this.errors.push({ path, message: `Cannot find partial schema with name '${rule.include}'. Path: '${path}'` });
      return;
    }
    this.validate(value, partial, path);
  }

  private sequence(value: unknown, rule: Rule, path: string): void {
    if (value === null || value === undefined) return;
    if (!Array.isArray(value)) {
      this.errors.push({ path, message: `Value '${show(value)}' is not a list. Value path: '${path}'` });
      return;
    }
    this.func(value, rule, path);
    const failed: SchemaProblem[][] = [];
    for (let i = 0; i < value.length; i++) {
      const perRule: SchemaProblem[][] = [];
      for (const r of rule.sequence!) {
        const sub = new Validator(this.partials);
        sub.validate(value[i], r, `${path}/${i}`);
        perRule.push(sub.errors);
        // pykwalify returns from the whole sequence check here (a map item rule without mapping).
        if (r.type === 'map' && r.mapping === null) return;
      }
      const ok =
        rule.matching === '*'
          ? true
          : rule.matching === 'all'
            ? perRule.every((e) => e.length === 0)
            : perRule.some((e) => e.length === 0);
      if (!ok) failed.push(perRule.flat());
    }
    if (rule.unique) {
      const seen = new Map<string, number>();
      value.forEach((v, j) => {
        if (v === null) return;
        const key = JSON.stringify(v);
        const prev = seen.get(key);
        if (prev !== undefined)
          this.errors.push({
            path: `${path}/${j}`,
            message: `Value '${show(v)}' is not unique. Previous path: '${path}/${prev}'. Path: '${path}/${j}'`,
          });
        else seen.set(key, j);
      });
    }
    for (const errs of failed) this.errors.push(...errs);
    if (rule.range) this.range(rule.range, value.length, path, 'seq');
  }

  private mapping(value: unknown, rule: Rule, path: string): void {
    if (!isMap(value)) {
      this.errors.push({ path, message: `Value '${show(value)}' is not a dict. Value path: '${path}'` });
      return;
    }
    if (rule.mapping === null) return;
    this.func(value, rule, path);
    if (rule.range) this.range(rule.range, Object.keys(value).length, path, 'map');
    for (const [k, rr0] of rule.mapping) {
      let rr = rr0;
      if (rr.include !== null) {
        const partial = this.partials.get(rr.include);
        if (!partial) {
          this.errors.push({ path, message: `Cannot find partial schema with name '${rr.include}'. Path: '${path}'` });
          return;
        }
        rr = partial;
      }
      const regex = rule.regexMappings.find((m) => m.key === k);
      const present = regex ? Object.keys(value).some((key) => regex.regex.test(key)) : k in value;
      if (rr.required && !present && k !== '=')
        this.errors.push({ path, message: `Cannot find required key '${k}'. Path: '${path}'` });
    }
    for (const [k, v] of Object.entries(value)) {
      const r = rule.mapping.get(k) ?? rule.mapping.get('=');
      if (r !== undefined) {
        this.validate(v, r, `${path}/${k}`);
      } else if (rule.regexMappings.length > 0) {
        let any = false;
        const results: boolean[] = [];
        for (const m of rule.regexMappings) {
          if (m.regex.test(k)) {
            this.validate(v, m.rule, `${path}/${k}`);
            results.push(true);
            any = true;
          } else results.push(false);
        }
        if (rule.matchingRule === 'any' && !any) {
          this.errors.push({
            path,
            message: `Key '${k}' does not match any regex '${rule.regexMappings
              .map((m) => m.regex.source)
              .sort()
              .join("' or '")}'. Path: '${path}'`,
          });
        } else if (rule.matchingRule === 'all' && !results.every((x) => x)) {
          this.errors.push({
            path,
            message: `Key '${k}' does not match all regex '${rule.regexMappings
              .map((m) => m.regex.source)
              .sort()
              .join("' and '")}'. Path: '${path}'`,
          });
        }
      } else if (!rule.allowemptyMap) {
        this.errors.push({ path, message: `Key '${k}' was not defined. Path: '${path}'` });
      }
    }
  }

  private scalar(value: unknown, rule: Rule, path: string): void {
    this.func(value, rule, path);
    if (value === null || value === undefined) return;
    if (rule.enum !== null && !rule.enum.includes(value))
      this.errors.push({ path, message: `Enum '${show(value)}' does not exist. Path: '${path}'` });
    const check = TYPE_CHECKS[rule.type]!;
    if (!check(value)) {
      this.errors.push({ path, message: `Value '${show(value)}' is not of type '${rule.type}'. Path: '${path}'` });
      return;
    }
    if (rule.pattern !== null && !(typeof value === 'string' && rule.pattern.test(value))) {
      this.errors.push({
        path,
        message: `Value '${show(value)}' does not match pattern '${rule.pattern.source}'. Path: '${path}'`,
      });
    }
    if (rule.range)
      this.range(rule.range, typeof value === 'string' ? value.length : (value as number), path, 'scalar');
  }

  private range(r: NonNullable<Rule['range']>, v: number, path: string, prefix: string): void {
    if (r.max !== undefined && r.max < v)
      this.errors.push({
        path,
        message: `Type '${prefix}' has size of '${v}', greater than max limit '${r.max}'. Path: '${path}'`,
      });
    if (r.min !== undefined && r.min > v)
      this.errors.push({
        path,
        message: `Type '${prefix}' has size of '${v}', less than min limit '${r.min}'. Path: '${path}'`,
      });
    if (r.maxEx !== undefined && r.maxEx <= v)
      this.errors.push({
        path,
        message: `Type '${prefix}' has size of '${v}', greater than or equals to max limit(exclusive) '${r.maxEx}'. Path: '${path}'`,
      });
    if (r.minEx !== undefined && r.minEx >= v)
      this.errors.push({
        path,
        message: `Type '${prefix}' has size of '${v}', less than or equals to min limit(exclusive) '${r.minEx}'. Path: '${path}'`,
      });
  }
}

export interface CompiledSchema {
  readonly root: Rule;
  readonly partials: ReadonlyMap<string, Rule>;
}

/**
 * Merges schema documents the way Rasa does (`dict(schema_content, **schema_utils_content)`) and
 * compiles them: top-level `schema;name` keys become partials, the rest is the root rule.
 */
export function compilePykwalifySchema(...documents: unknown[]): CompiledSchema {
  const merged: Record<string, unknown> = {};
  for (const d of documents) Object.assign(merged, d as Record<string, unknown>);
  const partials = new Map<string, Rule>();
  const root: Record<string, unknown> = {};
  for (const [k, v] of Object.entries(merged)) {
    if (k.startsWith('schema;')) partials.set(k.slice('schema;'.length), compile(v, `/${k}`));
    else root[k] = v;
  }
  return { root: compile(root, ''), partials };
}

/** Validates parsed YAML data against a compiled schema; an empty list means valid. */
export function validatePykwalify(data: unknown, schema: CompiledSchema): SchemaProblem[] {
  const v = new Validator(schema.partials);
  v.validate(data, schema.root, '');
  return v.errors;
}
