import { useCallback, useEffect, useMemo, useRef, useState } from 'react';
import { Icon } from '../icons/Icon.tsx';
import { useLang, useT } from '../i18n/useT.ts';
import type { MessageKey } from '../i18n/messages.ts';
import { navigate, routePath } from '../app/router.ts';
import { studio } from '../api/studio.ts';
import { useCatalogue } from '../store/catalogue.ts';
import { useLoadedKb } from '../kb/kbModel.ts';
import { clearOverlay, useCanvasOverlay, type NodeOverlay, type Resolution } from '../try/overlayStore.ts';
import {
  ganttRows,
  formatSeconds,
  nodeKeyLabel,
  planByNode,
  topNodeOf,
  WORKER_COLOUR,
  WORKER_ROW,
} from '../try/planView.ts';
import { Gantt } from '../try/Gantt.tsx';
import { robotColour } from '../try/robotColours.ts';
import { useFleetOrder } from '../try/useFleetOrder.ts';
import { RunCanvas, useTaskGraph } from './RunCanvas.tsx';
import { useRunEvents } from './useRunEvents.ts';
import { eventTimes, isEnded, nodeStates, planProgress, snapshot } from './runState.ts';
import { describeEvent, formatArgs } from './describeEvent.ts';
import { sayRunMessage } from './runMessage.ts';
import { parameterName, taskName, valueName } from './runNames.ts';
import { startedByText, runDuration } from './RunsPage.tsx';
import './runs.css';

/**
 * One run on its task's canvas: live while it runs (nodes light up as the server reports them,
 * pause, resume, cancel, a blocked task's choices on its node), a replay once it has ended — the
 * timeline scrubber sets how far the events are applied, the canvas and the schedule follow.
 */
export function RunView({ id }: { readonly id: string }) {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const names = useCatalogue();
  const kb = useLoadedKb();
  const fleet = useFleetOrder();
  const { status, error, run, events, noHistory, setRun } = useRunEvents(id);
  const { task, error: taskError } = useTaskGraph(run?.task);
  const [pos, setPos] = useState<number | null>(null);
  const [playing, setPlaying] = useState(false);
  const [busy, setBusy] = useState<string | null>(null);
  const [actionError, setActionError] = useState<string | null>(null);
  const [now, setNow] = useState(() => Date.now());
  const name = useCallback((x: string) => valueName(kb, x, lang), [kb, lang]);

  // null = follow the end (live); a number = that many events applied.
  const at = pos === null ? events.length : Math.min(pos, events.length);
  const shown = useMemo(() => events.slice(0, at), [events, at]);
  const snap = useMemo(() => snapshot(shown, lang), [shown, lang]);
  const final = useMemo(() => snapshot(events, lang), [events, lang]);
  const times = useMemo(() => eventTimes(events), [events]);
  const runState = final.state ?? run?.state ?? null;
  const ended = isEnded(runState);
  const live = pos === null && !ended;
  const plan = final.plan ?? run?.plan ?? null;
  const runTask = run?.task;
  const runArgs = run?.args;
  const eventNames = useMemo(() => {
    const skills = new Map((plan?.steps ?? []).map((s) => [s.key, s.skill]));
    return {
      name,
      skill: names.skillLabel,
      node: (key: string) => nodeKeyLabel(key, task),
      stepSkill: (key: string) => skills.get(key),
      // The run's own task with its arguments ("Uhr 0815 prüfen"); another one by its words alone.
      task: (id: string) => taskName(kb, id, id === runTask ? (runArgs ?? {}) : {}, lang),
      param: (p: string) => parameterName(kb, task, p, lang),
    };
  }, [plan, task, name, names.skillLabel, kb, lang, runTask, runArgs]);
  /** A reason of the run in words: its message when the server sent one, else its text as it is. */
  const reasonIn = useCallback(
    (why: unknown, text: string) => sayRunMessage(why, t, eventNames, lang) ?? { text },
    [t, eventNames, lang],
  );

  // While live, the schedule's "now" moves with the clock.
  useEffect(() => {
    if (!live) return;
    const timer = setInterval(() => setNow(Date.now()), 500);
    return () => clearInterval(timer);
  }, [live]);

  // Replay: step through the events, faster where the run waited long.
  useEffect(() => {
    if (!playing) return;
    if (at >= events.length) {
      setPlaying(false);
      setPos(null);
      return;
    }
    const gap = (times[at] ?? 0) - (times[at - 1] ?? 0);
    const timer = setTimeout(() => setPos(at + 1), Math.min(700, 120 + gap * 40));
    return () => clearTimeout(timer);
  }, [playing, at, events.length, times]);

  const resolve = useRef<(a: Resolution) => void>(() => {});
  resolve.current = (action) => {
    setBusy(action);
    setActionError(null);
    studio.resolve(id, action).then(
      (r) => {
        setBusy(null);
        setRun(r);
      },
      (e: Error) => {
        setBusy(null);
        setActionError(e.message);
      },
    );
  };

  // Where the run is: the node of the latest event that named one of the task's nodes.
  const follow = useMemo(() => {
    if (!task) return undefined;
    const ids = new Set<string>(task.nodes.map((n) => n.id));
    for (let i = shown.length - 1; i >= 0; i--) {
      const e = shown[i]!;
      const key =
        typeof e['node'] === 'string'
          ? (e['node'] as string)
          : typeof e['step'] === 'string'
            ? (e['step'] as string)
            : undefined;
      const top = key ? topNodeOf(key) : undefined;
      if (top && ids.has(top)) return top;
    }
    return undefined;
  }, [shown, task]);

  // The run on the canvas: state per node, the chosen robots, a blocked task's choices.
  useEffect(() => {
    if (!task) return;
    const ids = task.nodes.map((n) => n.id);
    const states = nodeStates(snap, ids);
    const planned = plan ? planByNode(plan, task) : new Map();
    const nodes: Record<string, NodeOverlay> = {};
    for (const n of ids) {
      const s = states.get(n);
      const p = planned.get(n);
      if (!s && !p) continue;
      const blockedHere =
        live &&
        snap.blocked?.step &&
        (snap.blocked.step === n || snap.blocked.step.startsWith(`${n}:`) || snap.blocked.step.startsWith(`${n}/`));
      nodes[n] = {
        ...(p
          ? {
              robots: p.robots.map((r: string) =>
                r === WORKER_ROW
                  ? { id: r, name: t('gantt.worker'), colour: WORKER_COLOUR }
                  : { id: r, name: name(r), colour: robotColour(r, fleet) },
              ),
            }
          : {}),
        ...(s ? { state: s.state } : {}),
        // Where inside a subtask call the run is: the action's skill, else the inner node's id (the card names the call).
        ...(s && (s.detail || s.inner)
          ? {
              detail: [
                s.inner
                  ? eventNames.stepSkill(s.inner)
                    ? names.skillLabel(eventNames.stepSkill(s.inner)!)
                    : s.inner.split(/[:/]/).pop()
                  : '',
                s.detail ? reasonIn(s.why, s.detail).text : '',
              ]
                .filter(Boolean)
                .join(' · '),
            }
          : {}),
        ...(blockedHere
          ? {
              choices: {
                options: snap.blocked!.options,
                reason: reasonIn(snap.blocked!.why, snap.blocked!.reason).text,
              },
            }
          : {}),
      };
    }
    useCanvasOverlay.setState({ task: task.id, nodes, dim: false, resolve: (a) => resolve.current(a) });
  }, [task, snap, plan, live, fleet, name, t, names.skillLabel, eventNames, reasonIn]);
  useEffect(() => () => clearOverlay(), []);
  // The timeline's current event stays in view (the newest one while live).
  const list = useRef<HTMLOListElement>(null);
  useEffect(() => {
    // The list's items are the events in order: event `at` (1-based) is the current one.
    list.current?.children.item(at - 1)?.scrollIntoView({ block: 'nearest' });
  }, [at]);

  if (status === 'missing') return <Empty text={t('run.missing', { id })} />;
  if (status === 'failed') return <Empty text={t('run.loadFailed', { message: error ?? '' })} />;
  if (status === 'loading' || !run) return <Empty text={t('run.loading')} muted />;

  const steer = async (verb: 'pause' | 'resume' | 'cancel') => {
    setBusy(verb);
    setActionError(null);
    try {
      setRun(await studio.steer(id, verb));
    } catch (e) {
      setActionError((e as Error).message);
    } finally {
      setBusy(null);
    }
  };
  const paused = run.paused ?? final.paused;
  const chart = plan ? ganttRows(plan) : null;
  const shownAt = live ? now : Date.parse(shown.at(-1)?.at ?? '') || now;
  const clock = planProgress(shown, plan, shownAt);
  // The run's reason, said from its message: the run's own (the server keeps it with the run), or
  // its last state change's; the English text only for a run stored before there were messages.
  const reason = run.reason
    ? reasonIn(run.why ?? (final.reason === run.reason ? final.why : undefined), run.reason)
    : null;

  return (
    <div className="run-view" data-testid="run.view" data-run={id} data-state={runState ?? ''}>
      <header className="run-head">
        <a
          href={routePath({ name: 'runs' })}
          className="btn ghost sm"
          onClick={(e) => {
            e.preventDefault();
            navigate({ name: 'runs' });
          }}
          data-testid="run.back"
        >
          <Icon name="chevron-right" size={14} />
          {t('runs.title')}
        </a>
        <h1>
          <span title={run.task} data-testid="run.task">
            {eventNames.task(run.task)}
          </span>
          <span className="run-args">{formatArgs(run.args ?? {}, name, eventNames.param)}</span>
        </h1>
        <span className={`run-state st-${runState}`} data-testid="run.state" data-state={runState ?? ''}>
          {runState ? t(`run.state.${runState}` as MessageKey) : '–'}
          {paused && !ended ? ` · ${t('run.paused')}` : ''}
        </span>
        <span className="muted run-meta">
          {startedByText(run, t)} · {run.createdAt ? new Date(run.createdAt).toLocaleString(lang) : ''} ·{' '}
          {runDuration(run, t) ?? ''}
        </span>
        <span className="grow" />
        {!ended ? (
          <>
            {paused ? (
              <button
                type="button"
                className="btn"
                onClick={() => void steer('resume')}
                disabled={!!busy}
                data-testid="run.resume"
              >
                <Icon name="start-run" size={14} />
                {t('run.resume')}
              </button>
            ) : (
              <button
                type="button"
                className="btn"
                onClick={() => void steer('pause')}
                disabled={!!busy || runState === 'planning'}
                data-testid="run.pause"
              >
                <Icon name="pause" size={14} />
                {t('run.pause')}
              </button>
            )}
            <button
              type="button"
              className="btn danger"
              onClick={() => void steer('cancel')}
              disabled={!!busy}
              data-testid="run.cancel"
            >
              <Icon name="stop-run" size={14} />
              {t('run.cancel')}
            </button>
          </>
        ) : null}
        <a
          className="btn ghost"
          href={routePath({ name: 'editor', task: run.task })}
          onClick={(e) => {
            e.preventDefault();
            navigate({ name: 'editor', task: run.task });
          }}
        >
          <Icon name="editor" size={14} />
          {t('run.openTask')}
        </a>
      </header>
      {actionError ? (
        <div className="run-error" data-testid="run.actionError">
          {actionError}
        </div>
      ) : null}
      {reason && ended ? (
        <div className={`run-reason st-${runState}`} data-testid="run.reason">
          {reason.text}
          {reason.detail ? (
            <span className="run-detail" data-testid="run.reason.detail">
              {reason.detail}
            </span>
          ) : null}
        </div>
      ) : null}
      <div className="run-body">
        <div className="run-main">
          <div className="run-canvas">
            {task ? (
              <RunCanvas task={task} follow={follow} />
            ) : (
              <Empty
                text={taskError ? t('run.taskMissing', { task: run.task, message: taskError }) : t('run.loading')}
                muted
              />
            )}
            {noHistory ? <div className="run-note">{t('run.noHistory')}</div> : null}
          </div>
          <div className="run-scrubber" data-testid="run.timeline">
            <button
              type="button"
              className="btn ghost sm icon"
              onClick={() => {
                setPlaying(false);
                setPos(0);
              }}
              title={t('run.toStart')}
              aria-label={t('run.toStart')}
              data-testid="run.toStart"
            >
              <Icon name="undo" size={14} />
            </button>
            <button
              type="button"
              className="btn sm"
              onClick={() => {
                if (playing) setPlaying(false);
                else {
                  if (at >= events.length) setPos(0);
                  else setPos(at);
                  setPlaying(true);
                }
              }}
              disabled={!events.length || live}
              data-testid="run.replay"
            >
              <Icon name={playing ? 'pause' : 'start-run'} size={13} />
              {playing ? t('run.replay.pause') : t('run.replay')}
            </button>
            <input
              type="range"
              min={0}
              max={events.length}
              value={at}
              onChange={(e) => {
                setPlaying(false);
                const v = Number(e.target.value);
                setPos(v >= events.length ? null : v);
              }}
              aria-label={t('run.scrubber')}
              data-testid="run.scrubber"
            />
            <span className="run-pos mono" data-testid="run.position">
              {t('run.position', { at, n: events.length, time: formatSeconds(at ? (times[at - 1] ?? 0) : 0) })}
            </span>
            <button
              type="button"
              className={`btn sm ${pos === null ? 'on' : ''}`}
              onClick={() => {
                setPlaying(false);
                setPos(null);
              }}
              data-testid="run.live"
              aria-pressed={pos === null}
            >
              {ended ? t('run.end') : t('run.live')}
            </button>
          </div>
          {chart ? (
            <div className="run-gantt">
              <Gantt
                rows={chart.rows}
                endS={Math.max(chart.endS, clock ?? 0)}
                colour={(r) => robotColour(r, fleet)}
                name={name}
                skillLabel={names.skillLabel}
                {...(clock !== undefined ? { nowS: clock } : {})}
                stepStates={snap.steps}
                testid="run.gantt"
              />
            </div>
          ) : null}
        </div>
        <aside className="run-side">
          <div className="panel-head">
            <span className="grow">{t('run.events', { n: events.length })}</span>
          </div>
          <ol className="run-events scroll" ref={list} data-testid="run.events">
            {events.map((e, i) => {
              const line = describeEvent(e, t, eventNames, lang);
              return (
                // biome-ignore lint/a11y/useKeyWithClickEvents: a click on an event is the pointer's way to go to it; the keyboard's is the timeline slider and the player's buttons
                <li
                  key={e.seq ?? `i${i}`}
                  className={`${i < at ? 'past' : 'future'} ${i === at - 1 ? 'current' : ''} ${line.tone ?? ''}`}
                  onClick={() => {
                    setPlaying(false);
                    setPos(i + 1 >= events.length ? null : i + 1);
                  }}
                  data-testid="run.event"
                  data-seq={e.seq ?? ''}
                  data-type={e.type}
                  data-node={line.node ?? ''}
                  data-state={typeof e['state'] === 'string' ? (e['state'] as string) : ''}
                >
                  <span className="t mono">{formatSeconds(times[i] ?? 0)}</span>
                  <Icon name={line.icon} size={13} />
                  <span className="x" {...(line.detail ? { title: line.detail } : {})}>
                    {line.text}
                    {line.detail ? (
                      <span className="run-detail" data-testid="run.event.detail">
                        {line.detail}
                      </span>
                    ) : null}
                  </span>
                </li>
              );
            })}
          </ol>
          {snap.speech.length ? (
            <div className="run-speech" data-testid="run.speech">
              <div className="panel-head">
                <span className="grow">{t('run.said')}</span>
              </div>
              <ul>
                {snap.speech.slice(-4).map((s) => (
                  <li key={s.seq}>“{reasonIn(s.message, s.text).text}”</li>
                ))}
              </ul>
            </div>
          ) : null}
        </aside>
      </div>
    </div>
  );
}

function Empty({ text, muted }: { readonly text: string; readonly muted?: boolean }) {
  return (
    <div className="centered">
      <div className={`empty ${muted ? 'muted' : ''}`}>{text}</div>
    </div>
  );
}
