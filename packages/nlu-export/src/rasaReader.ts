// A port of what Rasa 3.x does with an NLU YAML file after the schema check: RasaYAMLReader
// (rasa/shared/nlu/training_data/formats/rasa_yaml.py @057b082) and the entity annotation parser
// (rasa/shared/nlu/training_data/entities_parser.py). The validator uses it to find what Rasa would
// warn about or skip; tests use it to read exports back exactly the way Rasa does.
import { codePointOffset } from './text.ts';

/**
 * Rasa's ENTITY_REGEX. This is the newest variant (@2639d400, with the `[..][{..},{..}]` list branch);
 * it matches a superset of what older 3.x versions match, so text that is plain under it is plain
 * under every 3.x version.
 */
export const RASA_ENTITY_REGEX =
  /\[(?<entity_text>[^\]]+?)\](\((?<entity>[^:)]+?)(?::(?<value>[^)]+))?\)|\{(?<entity_dict>[^}]+?)\}|\[(?<list_entity_dicts>.*?)\])/gu;

export interface RasaEntity {
  readonly entity: string;
  readonly value: string;
  /** Code-point offsets into the plain text, as Rasa computes them. */
  readonly start: number;
  readonly end: number;
  readonly role?: string;
  readonly group?: string;
}

export interface RasaExample {
  /** The example as written (with annotations). */
  readonly raw: string;
  /** The plain text Rasa trains on. */
  readonly text: string;
  readonly entities: readonly RasaEntity[];
}

export interface RasaNluData {
  readonly version?: string;
  readonly intents: ReadonlyArray<{ readonly name: string; readonly examples: readonly RasaExample[] }>;
  /** Surface (as written) → canonical value, from `synonym:` items and from annotated values. */
  readonly synonyms: ReadonlyMap<string, string>;
  readonly lookups: ReadonlyArray<{ readonly name: string; readonly elements: readonly string[] }>;
  readonly regexes: ReadonlyArray<{ readonly name: string; readonly pattern: string }>;
  /** What Rasa would warn about (items skipped, examples dropped, inconsistent synonyms, …). */
  readonly warnings: readonly string[];
}

const STRIP = /^[\n\r ]+|[\n\r ]+$/g;

/** Parses the annotations of one example; throws like Rasa does on a malformed entity dict. */
export function parseRasaExample(raw: string): { text: string; entities: RasaEntity[]; problems: string[] } {
  const entities: RasaEntity[] = [];
  const problems: string[] = [];
  let text = '';
  let last = 0;
  for (const m of raw.matchAll(RASA_ENTITY_REGEX)) {
    const g = m.groups!;
    const entityText = g['entity_text']!;
    text += raw.slice(last, m.index);
    last = m.index + m[0].length;
    const start = text.length;
    text += entityText;
    const found: Array<{ entity: string; value: string; role?: string; group?: string }> = [];
    if (g['entity_dict'] !== undefined) {
      const d = parseEntityDict(`{${g['entity_dict']}}`, problems);
      if (d) found.push({ ...d, value: d.value ?? entityText });
    } else if (g['list_entity_dicts'] !== undefined) {
      let parsed: unknown;
      try {
        parsed = JSON.parse(`[${g['list_entity_dicts']}]`);
      } catch {
        problems.push(`incorrect entity list '[${g['list_entity_dicts']}]': not valid JSON`);
      }
      if (Array.isArray(parsed)) {
        for (const item of parsed) {
          const d = checkEntityDict(item, JSON.stringify(item), problems);
          if (d) found.push({ ...d, value: d.value ?? entityText });
        }
      }
    } else {
      found.push({ entity: g['entity']!, value: g['value'] ?? entityText });
    }
    for (const f of found) {
      entities.push({
        entity: f.entity,
        value: f.value,
        start: codePointOffset(text, start),
        end: codePointOffset(text, start) + [...entityText].length,
        ...(f.role !== undefined ? { role: f.role } : {}),
        ...(f.group !== undefined ? { group: f.group } : {}),
      });
    }
  }
  text += raw.slice(last);
  return { text, entities, problems };
}

function parseEntityDict(
  json: string,
  problems: string[],
): { entity: string; value?: string; role?: string; group?: string } | undefined {
  let data: unknown;
  try {
    data = JSON.parse(json);
  } catch {
    problems.push(`incorrect training data format ('${json}'): not valid JSON`);
    return undefined;
  }
  return checkEntityDict(data, json, problems);
}

/** Rasa's entity_dict_schema (rasa/shared/nlu/training_data/schemas/data_schema.py): entity required, all strings. */
function checkEntityDict(
  data: unknown,
  json: string,
  problems: string[],
): { entity: string; value?: string; role?: string; group?: string } | undefined {
  if (typeof data !== 'object' || data === null || Array.isArray(data)) {
    problems.push(`entity annotation '${json}' is not a JSON object`);
    return undefined;
  }
  const d = data as Record<string, unknown>;
  for (const key of ['entity', 'role', 'group', 'value']) {
    if (key in d && typeof d[key] !== 'string') {
      problems.push(`entity annotation '${json}': '${key}' must be a string`);
      return undefined;
    }
  }
  if (typeof d['entity'] !== 'string') {
    problems.push(`entity annotation '${json}' has no 'entity'`);
    return undefined;
  }
  return {
    entity: d['entity'],
    ...(typeof d['value'] === 'string' ? { value: d['value'] } : {}),
    ...(typeof d['role'] === 'string' ? { role: d['role'] } : {}),
    ...(typeof d['group'] === 'string' ? { group: d['group'] } : {}),
  };
}

/** Python's line boundaries (str.splitlines): \n \v \f \r, the file/group/record separators, NEL, LS, PS. */
const PYTHON_LINE_BREAKS = new Set([0x0a, 0x0b, 0x0c, 0x0d, 0x1c, 0x1d, 0x1e, 0x85, 0x2028, 0x2029]);

/** Python's str.splitlines(): \r\n is one break, no trailing empty line. */
function splitLines(s: string): string[] {
  const parts: string[] = [];
  let start = 0;
  for (let i = 0; i < s.length; i++) {
    const c = s.charCodeAt(i);
    if (!PYTHON_LINE_BREAKS.has(c)) continue;
    parts.push(s.slice(start, i));
    if (c === 0x0d && s.charCodeAt(i + 1) === 0x0a) i++;
    start = i + 1;
  }
  if (start < s.length) parts.push(s.slice(start));
  return parts;
}

/** RasaYAMLReader._parse_multiline_example: lines must start with '-', then strip("\n\r "). */
function multiline(item: string, examples: string, warnings: string[]): string[] {
  const out: string[] = [];
  for (const line of splitLines(examples)) {
    if (!line.startsWith('-')) {
      warnings.push(
        `the item '${item}' contains an example that doesn't start with a '-' symbol: '${line}'; it is skipped`,
      );
      continue;
    }
    out.push(line.slice(1).replace(STRIP, ''));
  }
  return out;
}

/**
 * Reads already-parsed YAML content the way RasaYAMLReader.reads does (after schema validation): the
 * reader takes the first key it finds in the order intent > synonym > regex > lookup.
 */
export function readRasaNlu(content: unknown): RasaNluData {
  const warnings: string[] = [];
  const intents: Array<{ name: string; examples: RasaExample[] }> = [];
  const synonyms = new Map<string, string>();
  const lookups: Array<{ name: string; elements: string[] }> = [];
  const regexes: Array<{ name: string; pattern: string }> = [];
  const addSynonym = (surface: string, value: string) => {
    const old = synonyms.get(surface);
    if (old !== undefined && old !== value) {
      warnings.push(`inconsistent entity synonyms: '${surface}' maps to '${old}' and to '${value}'`);
    }
    synonyms.set(surface, value);
  };
  const doc = (content ?? {}) as Record<string, unknown>;
  const version = typeof doc['version'] === 'string' ? doc['version'] : undefined;
  const items = Array.isArray(doc['nlu']) ? (doc['nlu'] as unknown[]) : [];
  for (const item of items) {
    if (typeof item !== 'object' || item === null || Array.isArray(item)) {
      warnings.push(`items under 'nlu' must be dictionaries; '${JSON.stringify(item)}' is skipped`);
      continue;
    }
    const it = item as Record<string, unknown>;
    if ('intent' in it) {
      const name = it['intent'];
      if (!name) {
        warnings.push('an intent has an empty name; it is skipped');
        continue;
      }
      const ex = it['examples'] ?? '';
      let texts: string[];
      if (Array.isArray(ex)) {
        texts = ex.filter((e) => e).map((e) => String((e as Record<string, unknown>)['text'] ?? '').replace(STRIP, ''));
      } else if (typeof ex === 'string') {
        texts = multiline(String(name), ex, warnings);
      } else {
        warnings.push(`unexpected examples block in intent '${String(name)}'; it is skipped`);
        continue;
      }
      if (texts.length === 0) warnings.push(`intent '${String(name)}' has no examples`);
      const examples: RasaExample[] = [];
      for (const raw of texts) {
        const parsed = parseRasaExample(raw);
        for (const p of parsed.problems) warnings.push(`intent '${String(name)}', example '${raw}': ${p}`);
        for (const e of parsed.entities) {
          const surface = [...parsed.text].slice(e.start, e.end).join('');
          if (surface !== e.value) addSynonym(surface, e.value);
        }
        examples.push({ raw, text: parsed.text, entities: parsed.entities });
      }
      const existing = intents.find((i) => i.name === String(name));
      if (existing) existing.examples.push(...examples);
      else intents.push({ name: String(name), examples });
    } else if ('synonym' in it) {
      const name = it['synonym'];
      const ex = it['examples'];
      if (!name) warnings.push('a synonym has an empty name; it is skipped');
      else if (!ex) warnings.push(`synonym '${String(name)}' has no examples; it is skipped`);
      else if (typeof ex !== 'string')
        warnings.push(`synonym '${String(name)}': unexpected examples block; it is skipped`);
      else for (const s of multiline(String(name), ex, warnings)) addSynonym(s, String(name));
    } else if ('regex' in it) {
      const name = it['regex'];
      const ex = it['examples'];
      if (!name || !ex || typeof ex !== 'string')
        warnings.push(`regex '${String(name)}' is empty or malformed; it is skipped`);
      else for (const p of multiline(String(name), ex, warnings)) regexes.push({ name: String(name), pattern: p });
    } else if ('lookup' in it) {
      const name = it['lookup'];
      const ex = it['examples'];
      if (!name || !ex || typeof ex !== 'string')
        warnings.push(`lookup '${String(name)}' is empty or malformed; it is skipped`);
      else {
        const elements = multiline(String(name), ex, warnings);
        const existing = lookups.find((l) => l.name === String(name));
        if (existing) existing.elements.push(...elements);
        else lookups.push({ name: String(name), elements });
      }
    } else {
      warnings.push(
        `could not find a supported key (intent, synonym, regex, lookup) in '${JSON.stringify(it)}'; it is skipped`,
      );
    }
  }
  return { ...(version !== undefined ? { version } : {}), intents, synonyms, lookups, regexes, warnings };
}
