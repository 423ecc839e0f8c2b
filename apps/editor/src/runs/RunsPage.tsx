import { useCallback, useEffect, useMemo, useState } from 'react';
import { Icon } from '../icons/Icon.tsx';
import { useLang, useT, type Translate } from '../i18n/useT.ts';
import type { MessageKey } from '../i18n/messages.ts';
import { navigate, routePath } from '../app/router.ts';
import { useServerEvents, type ServerEvent } from '../api/events.ts';
import { studio, type RunState, type RunSummary } from '../api/studio.ts';
import { useLoadedKb } from '../kb/kbModel.ts';
import { formatSeconds } from '../try/planView.ts';
import { formatArgs } from './describeEvent.ts';
import { parameterName, valueName } from './runNames.ts';
import { isEnded } from './runState.ts';
import './runs.css';

/** Who started a run, in words: a voice session, the editor (and who), or software. */
export function startedByText(run: RunSummary, t: Translate): string {
  const by = run.startedBy;
  if (!by) return t('runs.by.unknown');
  if (typeof by === 'string') return t('runs.by.user', { user: by });
  if (by.kind === 'voice') return t('runs.by.voice', { session: by.session ?? '' });
  const user = 'user' in by && by.user ? by.user : null;
  if (by.kind === 'editor') return user ? t('runs.by.editorUser', { user }) : t('runs.by.editor');
  return user ? t('runs.by.apiUser', { user }) : t('runs.by.api');
}

/** How long it took (or has been running), when the server says when it started. */
export function runDuration(run: RunSummary, t: Translate, now = Date.now()): string | null {
  if (typeof run.durationSeconds === 'number') return formatSeconds(run.durationSeconds);
  if (!run.createdAt) return null;
  const start = Date.parse(run.createdAt);
  const end = run.endedAt ? Date.parse(run.endedAt) : isEnded(run.state) ? NaN : now;
  if (!Number.isFinite(start) || !Number.isFinite(end)) return null;
  const s = formatSeconds((end - start) / 1000);
  return run.endedAt || isEnded(run.state) ? s : t('runs.sofar', { time: s });
}

const STATES: readonly RunState[] = ['planning', 'queued', 'running', 'blocked', 'done', 'failed', 'cancelled'];

/**
 * Every run the server knows, newest first: state, task, arguments, who started it and how long it
 * took; opening one shows it live or replays it.
 */
export function RunsPage() {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const kb = useLoadedKb();
  const [runs, setRuns] = useState<readonly RunSummary[] | null>(null);
  const [error, setError] = useState<string | null>(null);
  const [filter, setFilter] = useState<RunState | 'all'>('all');
  const [now, setNow] = useState(Date.now());
  const load = useCallback(async () => {
    try {
      setRuns(await studio.runs());
      setError(null);
    } catch (e) {
      setError((e as Error).message);
    }
  }, []);
  useEffect(() => {
    void load();
  }, [load]);
  const onEvent = useCallback(
    (e: ServerEvent) => {
      if (e.type === 'task_created' || e.type === 'task_state') void load();
    },
    [load],
  );
  useServerEvents(onEvent);
  // Durations of running tasks tick.
  const running = runs?.some((r) => !isEnded(r.state)) ?? false;
  useEffect(() => {
    if (!running) return;
    const timer = setInterval(() => setNow(Date.now()), 1000);
    return () => clearInterval(timer);
  }, [running]);

  const shown = useMemo(() => {
    const list = [...(runs ?? [])].filter((r) => filter === 'all' || r.state === filter);
    // Newest first when the server says when; otherwise in the server's order, reversed.
    return list.every((r) => r.createdAt)
      ? list.sort((a, b) => Date.parse(b.createdAt!) - Date.parse(a.createdAt!))
      : list.reverse();
  }, [runs, filter]);
  const name = (id: string) => valueName(kb, id, lang);
  // The list has no task graphs: a parameter by its name in the scenario's words.
  const param = (p: string) => parameterName(kb, null, p, lang);

  return (
    <div className="page" data-testid="view.runs">
      <div className="page-inner">
        <div className="page-title-row">
          <h1>{t('runs.title')}</h1>
          <span className="grow" />
          <label className="muted" htmlFor="runs-filter">
            {t('runs.filter')}
          </label>
          <select
            id="runs-filter"
            className="select"
            value={filter}
            onChange={(e) => setFilter(e.target.value as RunState | 'all')}
            data-testid="runs.filter"
          >
            <option value="all">{t('runs.filter.all')}</option>
            {STATES.map((s) => (
              <option key={s} value={s}>
                {t(`run.state.${s}` as MessageKey)}
              </option>
            ))}
          </select>
          <button
            type="button"
            className="btn ghost icon"
            onClick={() => void load()}
            title={t('runs.refresh')}
            aria-label={t('runs.refresh')}
          >
            <Icon name="refresh" size={14} />
          </button>
        </div>
        <p className="sub">{t('runs.help')}</p>
        {error ? <div className="run-error">{t('runs.loadFailed', { message: error })}</div> : null}
        {runs === null && !error ? <div className="empty muted">{t('run.loading')}</div> : null}
        {runs && shown.length === 0 ? (
          <div className="section">
            <div className="empty" data-testid="runs.none">
              <Icon name="runs" size={32} />
              <p>{runs.length ? t('runs.noneMatch') : t('runs.none')}</p>
            </div>
          </div>
        ) : null}
        {shown.length ? (
          <div className="section">
            <div className="table-wrap">
              <table className="grid runs-table" data-testid="runs.table">
                <thead>
                  <tr>
                    <th>{t('runs.col.state')}</th>
                    <th>{t('runs.col.task')}</th>
                    <th>{t('runs.col.args')}</th>
                    <th>{t('runs.col.by')}</th>
                    <th>{t('runs.col.started')}</th>
                    <th>{t('runs.col.duration')}</th>
                  </tr>
                </thead>
                <tbody>
                  {shown.map((r) => (
                    <tr
                      key={r.id}
                      className="clickable"
                      onClick={() => navigate({ name: 'run', id: r.id })}
                      data-testid={`runs.row.${r.id}`}
                      data-state={r.state}
                    >
                      <td>
                        <span className={`run-state st-${r.state}`}>{t(`run.state.${r.state}` as MessageKey)}</span>
                      </td>
                      <th>
                        <a
                          href={routePath({ name: 'run', id: r.id })}
                          onClick={(e) => e.preventDefault()}
                          className="mono"
                        >
                          {r.task}
                        </a>
                      </th>
                      <td className="runs-args">
                        {r.args ? formatArgs(r.args, name, param) : <span className="muted">–</span>}
                      </td>
                      <td>{startedByText(r, t)}</td>
                      <td>
                        {r.createdAt ? new Date(r.createdAt).toLocaleString(lang) : <span className="muted">–</span>}
                      </td>
                      <td className="mono">{runDuration(r, t, now) ?? <span className="muted">–</span>}</td>
                    </tr>
                  ))}
                </tbody>
              </table>
            </div>
          </div>
        ) : null}
      </div>
    </div>
  );
}
