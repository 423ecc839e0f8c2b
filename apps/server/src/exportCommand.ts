import { existsSync, mkdirSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { formatIssue, type KnowledgeBase, type TaskLibrary } from '@skillflow/core';
import { buildCorpora, checkIntentOverlap, exportRasa, exportTrsx, mixLocale, validateRasaConfig, validateRasaDomain, validateRasaNlu, validateTrsx } from '@skillflow/nlu-export';
import { DEFAULT_MODELS, loadScenarioDir } from './scenario.ts';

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
  const { values } = parseArgs({ args: rest, options: { models: { type: 'string', default: DEFAULT_MODELS }, out: { type: 'string' } }, strict: true });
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
  const targets = exportTargets(format, values.out, Object.keys(result.files));
  if (!targets.ok) {
    err.write(`skillflow export: ${targets.message}\n`);
    return 2;
  }
  if (targets.note) err.write(`${targets.note}\n`);
  for (const w of result.warnings) err.write(`warning: ${w}\n`);
  for (const [path, text] of Object.entries(result.files)) {
    const target = targets.paths.get(path)!;
    mkdirSync(dirname(target), { recursive: true });
    writeFileSync(target, text);
    out.write(`${target}\n`);
  }
  for (const p of result.problems) err.write(`invalid: ${p}\n`);
  return result.problems.length ? 1 : 0;
}

/**
 * Where each exported file goes. `--out` is a folder, except for Mix when it names a `.trsx`
 * file: that file with one language, or one file per language beside it (`mix.eng-USA.trsx`,
 * said so). A Rasa project is several files, so a file name for it is refused with the reason.
 */
export function exportTargets(format: ExportFormat, outPath: string, files: readonly string[]): { ok: true; paths: Map<string, string>; note?: string } | { ok: false; message: string } {
  const asFile = /\.trsx$/i.test(outPath);
  if (format === 'rasa' && /\.(ya?ml|json|zip|tar(\.gz)?|tgz)$/i.test(outPath)) {
    return { ok: false, message: `a Rasa project is several files (${files.join(', ')}); --out names the folder to write them to, not '${outPath}'` };
  }
  if (existsSync(outPath) && !statSync(outPath).isDirectory() && !asFile) return { ok: false, message: `--out '${outPath}' is a file; give a folder` };
  if (format !== 'mix' || !asFile) return { ok: true, paths: new Map(files.map((f) => [f, join(outPath, f)])) };
  if (existsSync(outPath) && statSync(outPath).isDirectory()) return { ok: false, message: `--out '${outPath}' is a folder; name a new .trsx file or the folder without .trsx` };
  if (files.length === 1) return { ok: true, paths: new Map([[files[0]!, outPath]]) };
  // One TRSX file holds one language: name each after the requested file and its locale.
  const base = outPath.replace(/\.trsx$/i, '');
  const paths = new Map(files.map((f) => [f, `${base}.${f.replace(/^.*?\.([^.]+)\.trsx$/, '$1')}.trsx`]));
  return { ok: true, paths, note: `a TRSX file holds one language and the scenario has ${files.length}: writing ${[...paths.values()].join(' and ')} instead of ${outPath}` };
}
