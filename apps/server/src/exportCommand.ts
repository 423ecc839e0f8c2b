import { existsSync, mkdirSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { formatIssue, type KnowledgeBase, type TaskLibrary } from '@skillflow/core';
import {
  buildCorpusReports,
  checkIntentOverlap,
  exportRasa,
  exportTrsx,
  mixLocale,
  validateRasaConfig,
  validateRasaDomain,
  validateRasaNlu,
  validateTrsx,
  type CorpusReport,
  type OverlapWarning,
} from '@skillflow/nlu-export';
import { DEFAULT_MODELS, loadScenarioDir } from './scenario.ts';

export type ExportFormat = 'rasa' | 'mix';

export interface NluExport {
  /** Relative path → file text. */
  readonly files: Record<string, string>;
  /** Validation problems of the produced files (empty when every file validates). */
  readonly problems: readonly string[];
  readonly warnings: readonly string[];
}

/** A validation problem of one exported file. */
export interface ExportProblem {
  readonly format: ExportFormat;
  readonly file: string;
  readonly message: string;
}

/** Both exports of a scenario at once, from one corpus build: what the editor previews and downloads. */
export interface NluExports {
  readonly reports: readonly CorpusReport[];
  readonly overlaps: readonly OverlapWarning[];
  readonly rasa: { readonly files: Record<string, string>; readonly warnings: readonly string[] };
  readonly mix: { readonly files: Record<string, string> };
  readonly problems: readonly ExportProblem[];
  /** Corpus warnings (a task without sentences, an ambiguous name …) and exporter warnings. */
  readonly warnings: readonly {
    readonly lang?: string;
    readonly task?: string;
    readonly code: string;
    readonly message: string;
  }[];
}

/**
 * The training corpora of a scenario in Rasa 3.x and Cerence Mix (TRSX) form, each file checked by
 * its validator, with the overlap warnings — the same function serves the CLI and the HTTP API.
 * `name` names the TRSX files (`<name>.<locale>.trsx`).
 */
export function buildNluExports(kb: KnowledgeBase, library: TaskLibrary, name = 'skillflow'): NluExports {
  const reports = buildCorpusReports(kb, library);
  const corpora = reports.map((r) => r.corpus);
  const problems: ExportProblem[] = [];
  const rasa = exportRasa(corpora);
  for (const [path, text] of Object.entries(rasa.files)) {
    const check = path.endsWith('nlu.yml')
      ? validateRasaNlu
      : path.endsWith('domain.yml')
        ? validateRasaDomain
        : path.endsWith('config.yml')
          ? validateRasaConfig
          : undefined;
    for (const p of check?.(text) ?? []) problems.push({ format: 'rasa', file: path, message: p.message });
  }
  const mix: Record<string, string> = {};
  for (const corpus of corpora) {
    const path = trsxFileName(name, corpus.lang);
    mix[path] = exportTrsx(corpus);
    for (const p of validateTrsx(mix[path]!)) problems.push({ format: 'mix', file: path, message: p.message });
  }
  return {
    reports,
    overlaps: checkIntentOverlap(reports, kb.vocabulary),
    rasa: { files: rasa.files, warnings: rasa.warnings.map((w) => w.message) },
    mix: { files: mix },
    problems,
    warnings: [
      ...reports.flatMap((r) =>
        r.warnings.map((w) => ({
          ...(w.lang ? { lang: w.lang } : {}),
          ...(w.task ? { task: w.task } : {}),
          code: w.code,
          message: w.message,
        })),
      ),
      ...rasa.warnings.map((w) => ({ lang: w.lang, code: w.code, message: w.message })),
    ],
  };
}

/** The TRSX file of one language: `<name>.<Mix locale>.trsx` (`mrk40.deu-DEU.trsx`). */
export function trsxFileName(name: string, lang: string): string {
  return `${name}.${mixLocale(lang) ?? lang}.trsx`;
}

/** One format of {@link buildNluExports}, as the CLI writes it. */
export function exportNlu(
  kb: KnowledgeBase,
  library: TaskLibrary,
  format: ExportFormat,
  name = 'skillflow',
): NluExport {
  const all = buildNluExports(kb, library, name);
  return {
    files: format === 'rasa' ? all.rasa.files : all.mix.files,
    problems: all.problems.filter((p) => p.format === format).map((p) => `${p.file}: ${p.message}`),
    warnings: [...all.overlaps.map((w) => w.message), ...(format === 'rasa' ? all.rasa.warnings : [])],
  };
}

/** `skillflow export rasa|mix --models DIR --out PATH` */
export function exportCommand(args: readonly string[], out = process.stdout, err = process.stderr): number {
  const [format, ...rest] = args;
  if (format !== 'rasa' && format !== 'mix') {
    err.write("skillflow export: the format is 'rasa' or 'mix'\n");
    return 2;
  }
  const { values } = parseArgs({
    args: rest,
    options: { models: { type: 'string', default: DEFAULT_MODELS }, out: { type: 'string' } },
    strict: true,
  });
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
export function exportTargets(
  format: ExportFormat,
  outPath: string,
  files: readonly string[],
): { ok: true; paths: Map<string, string>; note?: string } | { ok: false; message: string } {
  const asFile = /\.trsx$/i.test(outPath);
  if (format === 'rasa' && /\.(ya?ml|json|zip|tar(\.gz)?|tgz)$/i.test(outPath)) {
    return {
      ok: false,
      message: `a Rasa project is several files (${files.join(', ')}); --out names the folder to write them to, not '${outPath}'`,
    };
  }
  if (existsSync(outPath) && !statSync(outPath).isDirectory() && !asFile)
    return { ok: false, message: `--out '${outPath}' is a file; give a folder` };
  if (format !== 'mix' || !asFile) return { ok: true, paths: new Map(files.map((f) => [f, join(outPath, f)])) };
  if (existsSync(outPath) && statSync(outPath).isDirectory())
    return { ok: false, message: `--out '${outPath}' is a folder; name a new .trsx file or the folder without .trsx` };
  if (files.length === 1) return { ok: true, paths: new Map([[files[0]!, outPath]]) };
  // One TRSX file holds one language: name each after the requested file and its locale.
  const base = outPath.replace(/\.trsx$/i, '');
  const paths = new Map(files.map((f) => [f, `${base}.${f.replace(/^.*?\.([^.]+)\.trsx$/, '$1')}.trsx`]));
  return {
    ok: true,
    paths,
    note: `a TRSX file holds one language and the scenario has ${files.length}: writing ${[...paths.values()].join(' and ')} instead of ${outPath}`,
  };
}
