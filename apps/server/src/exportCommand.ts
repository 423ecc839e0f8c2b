import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { formatIssue, type KnowledgeBase, type TaskLibrary } from '@skillflow/core';
import { buildCorpora, checkIntentOverlap, exportRasa, exportTrsx, mixLocale, validateRasaConfig, validateRasaDomain, validateRasaNlu, validateTrsx } from '@skillflow/nlu-export';
import { loadScenarioDir } from './scenario.ts';

export type ExportFormat = 'rasa' | 'mix';

export interface NluExport {
  /** Relative path → file text. */
  readonly files: Record<string, string>;
  /** Validation problems of the produced files (empty when every file validates). */
  readonly problems: readonly string[];
  readonly warnings: readonly string[];
}

/**
 * The training corpora of a scenario in Rasa 3.x or Cerence Mix (TRSX) form, each file checked by
 * its validator — the same function serves the CLI and the HTTP API.
 */
export function exportNlu(kb: KnowledgeBase, library: TaskLibrary, format: ExportFormat, name = 'skillflow'): NluExport {
  const corpora = buildCorpora(kb, library);
  const warnings = checkIntentOverlap(corpora).map((w) => w.message);
  const files: Record<string, string> = {};
  const problems: string[] = [];
  if (format === 'rasa') {
    const r = exportRasa(corpora);
    Object.assign(files, r.files);
    warnings.push(...r.warnings.map((w) => w.message));
    for (const [path, text] of Object.entries(r.files)) {
      const check = path.endsWith('nlu.yml') ? validateRasaNlu : path.endsWith('domain.yml') ? validateRasaDomain : path.endsWith('config.yml') ? validateRasaConfig : undefined;
      for (const p of check?.(text) ?? []) problems.push(`${path}: ${p.message}`);
    }
  } else {
    for (const corpus of corpora) {
      const locale = mixLocale(corpus.lang) ?? corpus.lang;
      const path = `${name}.${locale}.trsx`;
      files[path] = exportTrsx(corpus);
      for (const p of validateTrsx(files[path]!)) problems.push(`${path}: ${p.message}`);
    }
  }
  return { files, problems, warnings };
}

/** `skillflow export rasa|mix --models DIR --out PATH` */
export function exportCommand(args: readonly string[], out = process.stdout, err = process.stderr): number {
  const [format, ...rest] = args;
  if (format !== 'rasa' && format !== 'mix') {
    err.write("skillflow export: the format is 'rasa' or 'mix'\n");
    return 2;
  }
  const { values } = parseArgs({ args: rest, options: { models: { type: 'string', default: 'models/mrk40' }, out: { type: 'string' } }, strict: true });
  if (!values.out) {
    err.write('skillflow export: --out PATH is required\n');
    return 2;
  }
  const scenario = loadScenarioDir(resolve(values.models));
  if (!scenario.ok) {
    for (const i of scenario.issues) err.write(`${formatIssue(i)}\n`);
    return 1;
  }
  const name = resolve(values.models).split(/[\\/]/).pop() ?? 'skillflow';
  const result = exportNlu(scenario.value.kb, scenario.value.library, format, name);
  for (const w of result.warnings) err.write(`warning: ${w}\n`);
  for (const [path, text] of Object.entries(result.files)) {
    const target = join(values.out, path);
    mkdirSync(dirname(target), { recursive: true });
    writeFileSync(target, text);
    out.write(`${target}\n`);
  }
  for (const p of result.problems) err.write(`invalid: ${p}\n`);
  return result.problems.length ? 1 : 0;
}
