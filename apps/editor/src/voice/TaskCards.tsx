import { useEffect, useState } from 'react';
import { Icon } from '../icons/Icon.tsx';
import { useLang, useT, type Translate } from '../i18n/useT.ts';
import type { MessageKey } from '../i18n/messages.ts';
import { useCatalogue } from '../store/catalogue.ts';
import { useDisplayNames } from '../floor/useDisplayNames.ts';
import { useVoice, type RunCard, type WorkerStepCard } from './voiceStore.ts';

const ENDED = new Set(['done', 'failed', 'cancelled']);

/** "about 2 min" / "about 40 s". */
export function duration(t: Translate, seconds: number): string {
  return seconds >= 90
    ? t('voice.minutes', { n: Math.round(seconds / 60) })
    : t('voice.seconds', { n: Math.max(1, Math.round(seconds)) });
}

/** The worker's own steps the robots wait for (interaction nodes): the text and a done button. */
export function WorkerSteps() {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const all = useVoice((s) => s.steps);
  const steps = all.filter((x) => x.state === 'waiting');
  const done = useVoice((s) => s.stepDone);
  if (!steps.length) return null;
  const text = (x: WorkerStepCard) =>
    typeof x.text === 'string' ? x.text : (x.text[lang] ?? x.text['en'] ?? Object.values(x.text)[0] ?? '');
  return (
    <section className="voice-card steps" aria-label={t('voice.yourStep')}>
      {steps.map((x) => (
        <div className="worker-step" key={`${x.run}/${x.step}`} data-testid={`voice.step.${x.step}`}>
          <div>
            <small>
              {t('voice.yourStep')} · {t('voice.stepWaiting')}
            </small>
            <p lang={lang}>{text(x)}</p>
            {x.error ? <p className="error-text">{t('voice.stepFailed', { message: x.error })}</p> : null}
          </div>
          <div className="answer-row">
            {x.expects === 'answer' && x.options?.length ? (
              x.options.map((o) => (
                <button
                  key={o}
                  type="button"
                  className="btn big"
                  onClick={() => void done(x.run, x.step, o)}
                  data-testid="voice.step.answer"
                >
                  {o}
                </button>
              ))
            ) : (
              <button
                type="button"
                className="btn big primary"
                onClick={() => void done(x.run, x.step)}
                data-testid="voice.step.done"
              >
                <Icon name="check" size={22} />
                {t('voice.stepDone')}
              </button>
            )}
          </div>
        </div>
      ))}
    </section>
  );
}

/** The tasks this session started: progress while they run, green/red feedback once they end. */
export function TaskCards() {
  const t = useT();
  const runs = useVoice((s) => s.runs);
  const [, tick] = useState(0);
  const running = runs.some((r) => !ENDED.has(r.view?.state ?? 'planning'));
  useEffect(() => {
    if (!running) return;
    const timer = setInterval(() => tick((n) => n + 1), 1000);
    return () => clearInterval(timer);
  }, [running]);
  return (
    <section className="voice-card tasks" aria-label={t('voice.tasks')}>
      <header>
        <h2>{t('voice.tasks')}</h2>
      </header>
      {runs.length === 0 ? <p className="muted empty-line">{t('voice.tasks.none')}</p> : null}
      <div className="task-list">
        {[...runs].reverse().map((r) => (
          <Task key={r.id} run={r} />
        ))}
      </div>
    </section>
  );
}

function Task({ run }: { readonly run: RunCard }) {
  const t = useT();
  const names = useDisplayNames();
  const skills = useCatalogue();
  const feedback = useVoice((s) => s.feedback);
  const view = run.view;
  const state = view?.state ?? 'planning';
  const steps = view?.steps ?? [];
  const finished = steps.filter((s) => s.status === 'finished').length;
  const current = steps.filter((s) => s.status === 'sent');
  const ended = ENDED.has(state);
  const left = timeLeft(run);
  return (
    <article className={`task-card ${state}`} data-testid="voice.task" data-state={state} data-run={run.id}>
      <header>
        <b>{run.title}</b>
        <span className={`state-chip ${state}`} data-testid="voice.task.state">
          {t(`voice.task.${state}` as MessageKey)}
        </span>
      </header>
      {steps.length ? (
        <div
          className="progress"
          role="progressbar"
          aria-valuemin={0}
          aria-valuemax={steps.length}
          aria-valuenow={finished}
        >
          <div style={{ width: `${(100 * finished) / steps.length}%` }} />
        </div>
      ) : null}
      <div className="task-meta">
        {steps.length ? (
          <span data-testid="voice.task.steps">{t('voice.task.steps', { done: finished, total: steps.length })}</span>
        ) : null}
        {!ended && current.length
          ? current.map((s) => (
              <span key={s.key} data-testid="voice.task.now">
                <Icon name="robot" size={14} />{' '}
                {t('voice.task.now', {
                  robot: names(s.robot),
                  action: t('voice.action', { skill: skills.skillLabel(s.skill), location: names(s.location) }),
                })}
              </span>
            ))
          : null}
        {!ended && left !== null ? (
          <span data-testid="voice.task.left">{t('voice.task.left', { time: duration(t, left) })}</span>
        ) : null}
      </div>
      {state === 'failed' && view?.reason ? <p className="error-text">{view.reason}</p> : null}
      {ended && state !== 'cancelled' ? (
        run.feedback === 'none' ? (
          <div className="feedback" data-testid="voice.feedback">
            <span>{t('voice.feedback.ask')}</span>
            <button
              type="button"
              className="btn big good"
              onClick={() => void feedback(run.id, true)}
              data-testid="voice.feedback.right"
            >
              <Icon name="thumbs-up" size={20} />
              {t('voice.feedback.right')}
            </button>
            <button
              type="button"
              className="btn big bad"
              onClick={() => void feedback(run.id, false)}
              data-testid="voice.feedback.wrong"
            >
              <Icon name="thumbs-down" size={20} />
              {t('voice.feedback.wrong')}
            </button>
          </div>
        ) : (
          <p className="muted feedback-given" data-testid="voice.feedback.given" data-feedback={run.feedback}>
            <Icon name={run.feedback === 'right' ? 'thumbs-up' : 'thumbs-down'} size={14} />{' '}
            {t('voice.feedback.thanks')}
          </p>
        )
      ) : null}
    </article>
  );
}

/**
 * Seconds left by the plan's estimate: the plan's end minus where the run is on the plan's time
 * line (the running step's planned start plus the time it has run, or the last finished step's end).
 */
function timeLeft(run: RunCard): number | null {
  const plan = run.view?.plan;
  if (!plan || !run.view) return null;
  const at = (key: string) => plan.steps.find((p) => p.key === key);
  const now = Date.now();
  let position = 0;
  for (const s of run.view.steps) {
    const p = at(s.key);
    if (!p) continue;
    if (s.status === 'finished') position = Math.max(position, p.endS);
    else if (s.status === 'sent')
      position = Math.max(position, Math.min(p.endS, p.startS + (now - (run.sentAt[s.key] ?? now)) / 1000));
  }
  return Math.max(0, plan.estimatedDurationS - position);
}
