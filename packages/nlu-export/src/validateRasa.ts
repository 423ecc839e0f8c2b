// Validation of Rasa 3.x files against Rasa's own schemas (copied verbatim in rasaSchemas.ts) with a
// port of pykwalify, plus the checks RasaYAMLReader makes while reading (format version, examples
// that do not start with '-', malformed entity annotations, inconsistent synonyms).
import yaml from 'js-yaml';
import type { ValidationProblem } from './problems.ts';
import { compilePykwalifySchema, validatePykwalify, type CompiledSchema } from './pykwalify.ts';
import { readRasaNlu } from './rasaReader.ts';
import { DOMAIN_SCHEMA_YAML, MODEL_CONFIG_SCHEMA_YAML, NLU_SCHEMA_YAML, RESPONSES_SCHEMA_YAML } from './rasaSchemas.ts';

/** rasa/shared/constants.py LATEST_TRAINING_DATA_FORMAT_VERSION */
export const RASA_TRAINING_DATA_FORMAT_VERSION = '3.1';

const compiled = new Map<string, CompiledSchema>();
/** Compiled lazily and cached: module load stays free of work. */
function schema(name: 'nlu' | 'domain' | 'config'): CompiledSchema {
  let s = compiled.get(name);
  if (s === undefined) {
    const main = name === 'nlu' ? NLU_SCHEMA_YAML : name === 'domain' ? DOMAIN_SCHEMA_YAML : MODEL_CONFIG_SCHEMA_YAML;
    // rasa/shared/utils/validation.py validate_yaml_schema merges the responses schema into every schema.
    s = compilePykwalifySchema(yaml.load(main), yaml.load(RESPONSES_SCHEMA_YAML));
    compiled.set(name, s);
  }
  return s;
}

function parse(text: string): { data: unknown } | { problem: ValidationProblem } {
  try {
    // Rasa reads YAML 1.2 (ruamel); js-yaml's default schema is YAML 1.2 core, duplicate keys throw in both.
    const data = yaml.load(text);
    if (data === undefined || data === null)
      return {
        problem: { source: 'yaml', path: '', message: 'the file is empty (pykwalify: no source data was loaded)' },
      };
    return { data };
  } catch (e) {
    return { problem: { source: 'yaml', path: '', message: `YAML syntax error: ${(e as Error).message}` } };
  }
}

function schemaProblems(data: unknown, name: 'nlu' | 'domain' | 'config'): ValidationProblem[] {
  return validatePykwalify(data, schema(name)).map((p) => ({ source: 'schema', path: p.path, message: p.message }));
}

/** rasa/shared/utils/validation.py validate_training_data_format_version */
function versionProblems(data: unknown): ValidationProblem[] {
  if (typeof data !== 'object' || data === null || Array.isArray(data))
    return [{ source: 'reader', path: '', message: 'the top level of the file is not a mapping' }];
  const v = (data as Record<string, unknown>)['version'];
  if (v === undefined || v === null || v === '') return [];
  const s = String(v).replace(/^["']+|["']+$/g, '');
  const parsed = /^\d+(\.\d+)*$/.test(s) ? s.split('.').map(Number) : undefined;
  if (parsed === undefined)
    return [{ source: 'reader', path: '/version', message: `'${s}' is not a valid format version` }];
  const latest = RASA_TRAINING_DATA_FORMAT_VERSION.split('.').map(Number);
  for (let i = 0; i < Math.max(parsed.length, latest.length); i++) {
    const a = parsed[i] ?? 0;
    const b = latest[i] ?? 0;
    if (a > b)
      return [
        {
          source: 'reader',
          path: '/version',
          message: `format version '${s}' is greater than Rasa 3.x's ${RASA_TRAINING_DATA_FORMAT_VERSION}; Rasa ignores the file`,
        },
      ];
    if (a < b)
      return [
        {
          source: 'reader',
          path: '/version',
          message: `format version '${s}' is lower than ${RASA_TRAINING_DATA_FORMAT_VERSION}; Rasa warns`,
        },
      ];
  }
  return [];
}

/** Problems of a Rasa NLU training data file (nlu.yml); empty = valid for Rasa 3.x. */
export function validateRasaNlu(yamlText: string): ValidationProblem[] {
  const r = parse(yamlText);
  if ('problem' in r) return [r.problem];
  const problems = schemaProblems(r.data, 'nlu');
  if (problems.length > 0) return problems; // Rasa stops at a schema error
  problems.push(...versionProblems(r.data));
  problems.push(
    ...readRasaNlu(r.data).warnings.map((message): ValidationProblem => ({ source: 'reader', path: '/nlu', message })),
  );
  return problems;
}

/** Problems of a Rasa domain file (domain.yml) against Rasa's domain schema. */
export function validateRasaDomain(yamlText: string): ValidationProblem[] {
  const r = parse(yamlText);
  if ('problem' in r) return [r.problem];
  const problems = schemaProblems(r.data, 'domain');
  if (problems.length > 0) return problems;
  return versionProblems(r.data);
}

/**
 * Problems of a Rasa model configuration (config.yml) against Rasa's config schema, plus what
 * `rasa train nlu` needs: a language and a pipeline of named components.
 */
export function validateRasaConfig(yamlText: string): ValidationProblem[] {
  const r = parse(yamlText);
  if ('problem' in r) return [r.problem];
  const problems = schemaProblems(r.data, 'config');
  if (problems.length > 0) return problems;
  const d = r.data as Record<string, unknown>;
  if (typeof d['language'] !== 'string' || d['language'] === '')
    problems.push({ source: 'reader', path: '/language', message: "'rasa train nlu' needs a language" });
  if (!Array.isArray(d['pipeline']) || d['pipeline'].length === 0)
    problems.push({ source: 'reader', path: '/pipeline', message: 'the NLU pipeline is empty' });
  return problems;
}
