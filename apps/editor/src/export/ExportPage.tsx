import { useCallback, useEffect, useMemo, useState } from 'react';
import { Icon } from '../icons/Icon.tsx';
import { useT } from '../i18n/useT.ts';
import { LANGS } from '../i18n/messages.ts';
import { ApiError } from '../api/client.ts';
import { useServerEvents, type ServerEvent } from '../api/events.ts';
import { studio, type ExportFiles, type ExportPreview } from '../api/studio.ts';
import { scenarioName, useScenario } from '../store/scenarioStore.ts';
import './export.css';
import { keyed } from '../shell/keyed.ts';

type Format = 'rasa' | 'mix';
const order = (lang: string) => {
  const i = (LANGS as readonly string[]).indexOf(lang);
  return i < 0 ? LANGS.length : i;
};
const DOWNLOADS: Readonly<Record<Format, string>> = { rasa: '/api/export/rasa.zip', mix: '/api/export/mix.zip' };

/** `attachment; filename="mrk40-rasa.zip"` → `mrk40-rasa.zip`. */
function fileNameOf(disposition: string | null, fallback: string): string {
  const m = disposition ? /filename\*?=(?:UTF-8'')?"?([^";]+)"?/i.exec(disposition) : null;
  return m ? decodeURIComponent(m[1]!) : fallback;
}

/**
 * Exporting the NLU training data by button: a preview first — the examples per task and
 * language with counts, sentences that collide once filled with names, the exporters' validation
 * problems — then the Rasa project and the Cerence Mix TRSX files as downloads.
 */
export function ExportPage() {
  const t = useT();
  const dir = useScenario((s) => s.dir);
  const [preview, setPreview] = useState<ExportPreview | null>(null);
  const [previewError, setPreviewError] = useState<{ message: string; missing: boolean } | null>(null);
  const [legacy, setLegacy] = useState<ExportFiles | null>(null);
  const [lang, setLang] = useState<string>('all');
  const [open, setOpen] = useState<string | null>(null);
  const [busy, setBusy] = useState<Format | null>(null);
  const [done, setDone] = useState<Partial<Record<Format, string>>>({});
  const [downloadError, setDownloadError] = useState<string | null>(null);

  const load = useCallback(async () => {
    try {
      setPreview(await studio.exportPreview());
      setPreviewError(null);
    } catch (e) {
      // Before issue 16 the server answers 404 here (no route, or `/api/export/:format` refusing 'preview').
      const missing = e instanceof ApiError && e.status === 404;
      setPreviewError({ message: (e as Error).message, missing });
      // Without the preview route, the export's own problems and warnings still say what is wrong.
      if (missing) studio.exportFiles('rasa').then(setLegacy, () => setLegacy(null));
    }
  }, []);
  useEffect(() => {
    void load();
  }, [load]);
  // Sentences and names change with the task library and the KB.
  const onEvent = useCallback(
    (e: ServerEvent) => {
      if (e.type === 'library_changed' || e.type === 'kb_file_changed') void load();
    },
    [load],
  );
  useServerEvents(onEvent);

  /** Downloads the zip of a format, or one file of it (a TRSX file per language). */
  const download = async (format: Format, file?: string) => {
    setBusy(format);
    setDownloadError(null);
    try {
      const r = await fetch(file ? `/api/export/mix/${encodeURIComponent(file)}` : DOWNLOADS[format], {
        credentials: 'same-origin',
      });
      if (!r.ok) {
        let message = `${r.status} ${r.statusText}`;
        try {
          message = ((await r.json()) as { message?: string }).message ?? message;
        } catch {
          /* not JSON */
        }
        throw new Error(message);
      }
      const name = fileNameOf(
        r.headers.get('content-disposition'),
        file ?? `${scenarioName(dir) || 'skillflow'}-${format}.zip`,
      );
      const url = URL.createObjectURL(await r.blob());
      const a = document.createElement('a');
      a.href = url;
      a.download = name;
      document.body.appendChild(a);
      a.click();
      a.remove();
      setTimeout(() => URL.revokeObjectURL(url), 10_000);
      setDone((d) => ({ ...d, [format]: name }));
    } catch (e) {
      setDownloadError(
        t('export.downloadFailed', { format: format === 'rasa' ? 'Rasa' : 'Mix', message: (e as Error).message }),
      );
    } finally {
      setBusy(null);
    }
  };

  // The UI's languages first, in their order; others after them.
  const langs = useMemo(
    () =>
      [...new Set(preview?.intents.map((i) => i.lang) ?? [])].sort((a, b) => order(a) - order(b) || a.localeCompare(b)),
    [preview],
  );
  const intents = (preview?.intents ?? []).filter((i) => lang === 'all' || i.lang === lang);
  const tasks = [...new Set(intents.map((i) => i.task))].sort();
  const problems = preview
    ? preview.problems.map((p) => (typeof p === 'string' ? p : p.file ? `${p.file}: ${p.message}` : p.message))
    : (legacy?.problems ?? []);
  const overlaps = preview?.overlaps ?? [];
  const warnings = (preview ? (preview.warnings ?? []) : (legacy?.warnings ?? []))
    .map((w) => (typeof w === 'string' ? { message: w } : w))
    .filter((w) => lang === 'all' || !('lang' in w) || !w.lang || w.lang === lang);
  const total = intents.reduce((n, i) => n + i.examples, 0);

  return (
    <div className="page" data-testid="view.export">
      <div className="page-inner">
        <h1>{t('export.title')}</h1>
        <p className="sub">{t('export.help')}</p>

        <div className="export-buttons">
          <div className="export-card">
            <div>
              <h2>{t('export.rasa')}</h2>
              <p>{t('export.rasaHelp')}</p>
            </div>
            <button
              type="button"
              className="btn primary"
              onClick={() => void download('rasa')}
              disabled={busy !== null}
              data-testid="export.rasa"
            >
              <Icon name="download" size={14} />
              {busy === 'rasa' ? t('export.preparing') : t('export.download')}
            </button>
            {done.rasa ? (
              <span className="ok-text" data-testid="export.rasa.done">
                {t('export.downloaded', { file: done.rasa })}
              </span>
            ) : null}
          </div>
          <div className="export-card">
            <div>
              <h2>{t('export.mix')}</h2>
              <p>{t('export.mixHelp')}</p>
              {preview?.files?.mix.length ? (
                <div className="export-files" data-testid="export.mix.files">
                  <span className="muted">{t('export.oneFile')}</span>
                  {preview.files.mix.map((f) => (
                    <button
                      type="button"
                      key={f}
                      className="linklike mono"
                      onClick={() => void download('mix', f)}
                      disabled={busy !== null}
                      data-testid={`export.mix.file.${f}`}
                    >
                      {f}
                    </button>
                  ))}
                </div>
              ) : null}
            </div>
            <button
              type="button"
              className="btn primary"
              onClick={() => void download('mix')}
              disabled={busy !== null}
              data-testid="export.mix"
            >
              <Icon name="download" size={14} />
              {busy === 'mix' ? t('export.preparing') : t('export.download')}
            </button>
            {done.mix ? (
              <span className="ok-text" data-testid="export.mix.done">
                {t('export.downloaded', { file: done.mix })}
              </span>
            ) : null}
          </div>
        </div>
        {downloadError ? (
          <div className="run-error" data-testid="export.error">
            {downloadError}
          </div>
        ) : null}

        <section className="section" data-testid="export.preview">
          <header className="row">
            <div className="grow">
              <h2>{t('export.examples')}</h2>
              <p>
                {preview
                  ? t('export.examplesHelp', { n: total, tasks: tasks.length })
                  : previewError?.missing
                    ? t('export.previewMissing')
                    : previewError
                      ? t('export.previewFailed', { message: previewError.message })
                      : t('app.loading')}
              </p>
            </div>
            {langs.length > 1 ? (
              <fieldset className="segmented" aria-label={t('inspector.sentences.language')}>
                {['all', ...langs].map((l) => (
                  <button
                    type="button"
                    key={l}
                    aria-pressed={lang === l}
                    className={lang === l ? 'on' : ''}
                    onClick={() => setLang(l)}
                    data-testid={`export.lang.${l}`}
                  >
                    {l === 'all' ? t('export.allLanguages') : l.toUpperCase()}
                  </button>
                ))}
              </fieldset>
            ) : null}
          </header>
          {preview ? (
            <div className="table-wrap">
              <table className="grid" data-testid="export.intents">
                <thead>
                  <tr>
                    <th>{t('export.intent')}</th>
                    {(lang === 'all' ? langs : [lang]).map((l) => (
                      <th key={l}>{t('export.examplesIn', { lang: l.toUpperCase() })}</th>
                    ))}
                    <th />
                  </tr>
                </thead>
                <tbody>
                  {tasks.map((task) => {
                    const rows = intents.filter((i) => i.task === task);
                    return (
                      <FragmentRows
                        key={task}
                        task={task}
                        rows={rows}
                        langs={lang === 'all' ? langs : [lang]}
                        open={open === task}
                        onToggle={() => setOpen(open === task ? null : task)}
                      />
                    );
                  })}
                </tbody>
              </table>
            </div>
          ) : null}
        </section>
        <div className="export-checks">
          <section className="section" data-testid="export.problems">
            <header>
              <h2>
                {t('export.problems')}{' '}
                {problems.length ? (
                  <span className="badge danger">{problems.length}</span>
                ) : (
                  <span className="badge success">0</span>
                )}
              </h2>
              <p>{t('export.problemsHelp')}</p>
            </header>
            {problems.length ? (
              <ul className="export-list">
                {keyed(problems, (p) => p).map(({ key, item: p }) => (
                  <li key={key} className="bad">
                    <Icon name="error" size={13} /> {p}
                  </li>
                ))}
              </ul>
            ) : (
              <p className="pad ok-text" data-testid="export.problems.none">
                <Icon name="check-circle" size={13} /> {t('export.noProblems')}
              </p>
            )}
          </section>

          <section className="section" data-testid="export.overlaps">
            <header>
              <h2>
                {t('export.overlaps')}{' '}
                {overlaps.length + warnings.length ? (
                  <span className="badge warning">{overlaps.length + warnings.length}</span>
                ) : null}
              </h2>
              <p>{t('export.overlapsHelp')}</p>
            </header>
            {overlaps.length || warnings.length ? (
              <ul className="export-list">
                {keyed(overlaps, (o) => `${o.lang}:${o.a}:${o.b}:${o.message}`).map(({ key, item: o }) => (
                  <li key={key} className="warn" data-testid="export.overlap">
                    <Icon name="warning" size={13} />
                    <div>
                      <b className="mono">{o.a}</b> ↔ <b className="mono">{o.b}</b>{' '}
                      <span className="badge neutral">{o.lang}</span>
                      <div>{o.message}</div>
                      {o.sentences?.length ? (
                        <ul className="samples">
                          {o.sentences.slice(0, 4).map((s) => (
                            <li key={s}>“{s}”</li>
                          ))}
                        </ul>
                      ) : null}
                    </div>
                  </li>
                ))}
                {keyed(warnings, (w) => w.message).map(({ key, item: w }) => (
                  <li key={`w:${key}`} className="warn" data-testid="export.warning">
                    <Icon name="warning" size={13} />
                    <div>
                      {'task' in w && w.task ? <b className="mono">{w.task}</b> : null}{' '}
                      {'lang' in w && w.lang ? <span className="badge neutral">{w.lang}</span> : null}
                      <div>{w.message}</div>
                    </div>
                  </li>
                ))}
              </ul>
            ) : (
              <p className="pad muted">{t('export.noOverlaps')}</p>
            )}
          </section>
        </div>
      </div>
    </div>
  );
}

function FragmentRows({
  task,
  rows,
  langs,
  open,
  onToggle,
}: {
  task: string;
  rows: ExportPreview['intents'];
  langs: readonly string[];
  open: boolean;
  onToggle: () => void;
}) {
  const t = useT();
  return (
    <>
      <tr className="clickable" onClick={onToggle} data-testid={`export.intent.${task}`}>
        <th className="mono">{task}</th>
        {langs.map((l) => {
          const r = rows.find((x) => x.lang === l);
          return (
            <td key={l} data-testid={`export.count.${task}.${l}`}>
              {r ? r.examples : <span className="muted">–</span>}
            </td>
          );
        })}
        <td className="muted">
          <Icon name={open ? 'chevron-down' : 'chevron-right'} size={13} /> {open ? t('export.hide') : t('export.show')}
        </td>
      </tr>
      {open ? (
        <tr className="samples-row">
          <td colSpan={langs.length + 2}>
            <div className="samples-grid" style={{ gridTemplateColumns: `repeat(${langs.length}, minmax(0, 1fr))` }}>
              {langs.map((l) => (
                <ul key={l} className="samples" data-testid={`export.samples.${task}.${l}`}>
                  {keyed(rows.find((x) => x.lang === l)?.samples ?? [], (s) => s).map(({ key, item: s }) => (
                    <li key={key}>{s}</li>
                  ))}
                </ul>
              ))}
            </div>
          </td>
        </tr>
      ) : null}
    </>
  );
}
