import type { Express, Response } from 'express';
import JSZip from 'jszip';
import { buildCorpus, corpusLanguages, exportTrsx } from '@skillflow/nlu-export';
import { buildNluExports, exportNlu, trsxFileName, type NluExports } from '../exportCommand.ts';
import type { AppContext } from './context.ts';
import { HttpError } from './errors.ts';

/** Examples of an intent shown in the preview. */
const PREVIEW_SAMPLES = 8;

/**
 * Export by button (issue 16): a preview (examples per intent and language, the overlap warnings,
 * the validation problems), the Rasa project as a zip and the Mix TRSX files, built from the live
 * KB and library at the moment of the request. The CLI writes the same files (`skillflow export`).
 */
export function mountExport(app: Express, ctx: AppContext): void {
  const scenario = () => ctx.scenarioDir.split(/[\\/]/).filter(Boolean).pop() ?? 'skillflow';
  const build = () => buildNluExports(ctx.kb, ctx.library, scenario());

  app.get('/api/export/preview', (_req, res) => {
    res.json(preview(build()));
  });

  app.get('/api/export/rasa.zip', async (_req, res) => {
    await sendZip(res, `${scenario()}-rasa.zip`, build().rasa.files);
  });

  app.get('/api/export/mix.zip', async (_req, res) => {
    await sendZip(res, `${scenario()}-mix.zip`, build().mix.files);
  });

  app.get('/api/export/mix/:file', (req, res) => {
    const file = req.params['file']!;
    // Which language the name asks for, before anything is built: `<scenario>.<locale>.trsx`.
    const names = new Map(corpusLanguages(ctx.library).map((lang) => [trsxFileName(scenario(), lang), lang]));
    const lang = names.get(file);
    if (lang === undefined)
      throw new HttpError(
        404,
        'unknown_file',
        `no TRSX file '${file.slice(0, 100)}' (there are ${[...names.keys()].join(', ')})`,
      );
    res
      .set('Content-Disposition', attachment(file))
      .type('application/xml')
      .send(exportTrsx(buildCorpus(ctx.kb, ctx.library, lang)));
  });

  // The files as JSON (what the API offered before the downloads).
  app.get('/api/export/:format', (req, res) => {
    const format = req.params['format'];
    if (format !== 'rasa' && format !== 'mix')
      throw new HttpError(
        404,
        'unknown_format',
        `no export format '${String(format).slice(0, 40)}' (rasa, mix, rasa.zip, mix.zip, preview)`,
      );
    res.json(exportNlu(ctx.kb, ctx.library, format, scenario()));
  });
}

/** The preview's JSON: per intent and language its number of examples and a few of them. */
export function preview(all: NluExports) {
  return {
    intents: all.reports.flatMap((r) =>
      r.corpus.intents.map((i) => ({
        task: i.name,
        lang: r.corpus.lang,
        examples: i.examples.length,
        samples: i.examples.slice(0, PREVIEW_SAMPLES).map((e) => e.text),
      })),
    ),
    overlaps: all.overlaps.map((w) => ({
      a: w.intents[0],
      b: w.intents[1],
      lang: w.lang,
      kind: w.kind,
      sentences: w.sentences,
      ...(w.example ? { example: w.example } : {}),
      ...(w.words ? { words: w.words } : {}),
      message: w.message,
    })),
    problems: all.problems,
    warnings: all.warnings,
    files: { rasa: Object.keys(all.rasa.files).sort(), mix: Object.keys(all.mix.files).sort() },
  };
}

async function sendZip(res: Response, name: string, files: Record<string, string>): Promise<void> {
  const zip = new JSZip();
  for (const [path, text] of Object.entries(files).sort(([a], [b]) => (a < b ? -1 : 1))) zip.file(path, text);
  const body = await zip.generateAsync({ type: 'nodebuffer', compression: 'DEFLATE', platform: 'UNIX' });
  res.set('Content-Disposition', attachment(name)).type('application/zip').send(body);
}

/** `attachment; filename=…` with a plain ASCII name and the exact one for browsers that read RFC 5987. */
function attachment(name: string): string {
  const ascii = name.replace(/[^A-Za-z0-9._-]/g, '_');
  return `attachment; filename="${ascii}"; filename*=UTF-8''${encodeURIComponent(name)}`;
}
