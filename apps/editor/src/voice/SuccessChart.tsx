import { useEffect, useMemo, useState } from 'react';
import { useT } from '../i18n/useT.ts';
import { dialogueApi, type UtteranceRecord } from '../api/dialogue.ts';
import { recordSuccess, rollingRate, type RatePoint } from './successRate.ts';
import { useVoice } from './voiceStore.ts';

/** Requests per point of the sliding window. */
const WINDOW = 10;
const W = 560;
const H = 180;
const PAD = { left: 40, right: 14, top: 12, bottom: 26 };

/**
 * The success rate of requests over time (thesis ch. 8.3, Fig. 98: about 65 % at first, 90 % after
 * exploring), for this session and over all sessions the server keeps records of. Drawn as SVG.
 */
export function SuccessChart() {
  const t = useT();
  const requests = useVoice((s) => s.requests);
  const [records, setRecords] = useState<readonly UtteranceRecord[] | null>(null);
  // The server's records are re-read whenever this session ends a request or gives feedback.
  useEffect(() => {
    let live = true;
    const load = () => {
      dialogueApi
        .utterances()
        .then((r) => live && setRecords(r))
        .catch(() => live && setRecords(null));
    };
    load();
    const unsubscribe = useVoice.subscribe((s, before) => {
      if (s.requests !== before.requests) load();
    });
    return () => {
      live = false;
      unsubscribe();
    };
  }, []);
  const session = useMemo(
    () =>
      rollingRate(
        requests.map((r) => r.success),
        WINDOW,
      ),
    [requests],
  );
  const all = useMemo(
    () =>
      rollingRate(
        (records ?? []).map(recordSuccess).filter((x): x is boolean => x !== null),
        WINDOW,
      ),
    [records],
  );
  const n = Math.max(session.length, all.length, WINDOW);
  const x = (i: number) => PAD.left + ((i - 1) / Math.max(1, n - 1)) * (W - PAD.left - PAD.right);
  const y = (rate: number) => PAD.top + (1 - rate) * (H - PAD.top - PAD.bottom);
  const path = (points: readonly RatePoint[]) =>
    points.map((p, i) => `${i ? 'L' : 'M'}${x(p.n).toFixed(1)},${y(p.rate).toFixed(1)}`).join(' ');
  const last = (points: readonly RatePoint[]) => points[points.length - 1];
  const ticks = [0, 0.25, 0.5, 0.75, 1];
  const sLast = last(session);
  const aLast = last(all);
  return (
    <section className="voice-card chart" aria-label={t('voice.chart')}>
      <header>
        <h2>{t('voice.chart')}</h2>
        <div className="chart-legend">
          <span className="key session" data-testid="voice.chart.session">
            {t('voice.chart.session')}:{' '}
            {sLast ? t('voice.chart.rate', { rate: Math.round(sLast.rate * 100), n: requests.length }) : '–'}
          </span>
          {records ? (
            <span className="key all" data-testid="voice.chart.all">
              {t('voice.chart.all')}:{' '}
              {aLast ? t('voice.chart.rate', { rate: Math.round(aLast.rate * 100), n: all.length }) : '–'}
            </span>
          ) : null}
        </div>
      </header>
      <svg
        viewBox={`0 0 ${W} ${H}`}
        className="chart-svg"
        role="img"
        aria-label={t('voice.chart.help', { window: WINDOW })}
        data-testid="voice.chart"
      >
        {ticks.map((v) => (
          <g key={v}>
            <line x1={PAD.left} x2={W - PAD.right} y1={y(v)} y2={y(v)} className="grid" />
            <text x={PAD.left - 6} y={y(v) + 4} textAnchor="end" className="tick">
              {Math.round(v * 100)} %
            </text>
          </g>
        ))}
        {/* The study's two anchors (Fig. 98). */}
        {[0.65, 0.9].map((v) => (
          <g key={v}>
            <line x1={PAD.left} x2={W - PAD.right} y1={y(v)} y2={y(v)} className="study" />
            <text x={W - PAD.right - 2} y={y(v) - 3} textAnchor="end" className="study-label">
              {t('voice.chart.study')} {Math.round(v * 100)} %
            </text>
          </g>
        ))}
        <text x={W - PAD.right} y={H - 6} textAnchor="end" className="tick">
          {n} {t('voice.chart.requests')}
        </text>
        <text x={PAD.left} y={H - 6} className="tick">
          1
        </text>
        {all.length ? <path d={path(all)} className="series all" /> : null}
        {session.length ? <path d={path(session)} className="series session" /> : null}
        {session.map((p) => (
          <circle
            key={p.n}
            cx={x(p.n)}
            cy={y(p.rate)}
            r={3}
            className={`dot session ${requests[p.n - 1]?.success ? 'ok' : 'bad'}`}
          />
        ))}
        {session.length === 0 && all.length === 0 ? (
          <text x={W / 2} y={H / 2} textAnchor="middle" className="tick">
            {t('voice.chart.empty')}
          </text>
        ) : null}
      </svg>
      <p className="muted chart-help">{t('voice.chart.help', { window: WINDOW })}</p>
    </section>
  );
}
