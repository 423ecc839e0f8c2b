import { useLayoutEffect, useRef, useState, type MouseEvent } from 'react';
import { useLang, useT } from '../i18n/useT.ts';
import {
  formatSeconds,
  textIn,
  timeTicks,
  WORKER_COLOUR,
  WORKER_ROW,
  type GanttBar,
  type GanttRow,
} from './planView.ts';
import { keyed } from '../shell/keyed.ts';

const LABEL_W = 150;
const ROW_H = 30;
const BAR_H = 18;
const AXIS_H = 22;
const PAD_R = 16;

export interface GanttProps {
  readonly rows: readonly GanttRow[];
  readonly endS: number;
  readonly colour: (robot: string) => string;
  readonly name: (id: string) => string;
  readonly skillLabel: (skill: string) => string;
  /** A "now" line (seconds since the plan's start), for a run in progress or a replay. */
  readonly nowS?: number;
  /** Bars of these step keys are drawn as done / failed (a run). */
  readonly stepStates?: ReadonlyMap<string, string>;
  readonly onStep?: (key: string) => void;
  readonly testid?: string;
}

/**
 * The chosen plan over time: one row per robot, each action a bar in the robot's colour, each
 * drive a hatched bar of its own (so a planner sees that a robot drives 12 m first), a time axis
 * in seconds, details on hover. Plain SVG: sized to its container.
 */
export function Gantt({
  rows,
  endS,
  colour,
  name,
  skillLabel,
  nowS,
  stepStates,
  onStep,
  testid = 'gantt',
}: GanttProps) {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const wrap = useRef<HTMLDivElement>(null);
  const [width, setWidth] = useState(0);
  const [hovered, setHover] = useState<{ bar: GanttBar; x: number; y: number; rows: readonly GanttRow[] } | null>(null);
  // A tip belongs to the rows it was shown on: a new plan drops it.
  const hover = hovered?.rows === rows ? hovered : null;
  useLayoutEffect(() => {
    const el = wrap.current;
    if (!el) return;
    setWidth(el.clientWidth);
    const ro = new ResizeObserver(() => setWidth(el.clientWidth));
    ro.observe(el);
    return () => ro.disconnect();
  }, []);
  const span = Math.max(endS, 1);
  const plotW = Math.max(width - LABEL_W - PAD_R, 40);
  const x = (s: number) => LABEL_W + (s / span) * plotW;
  const ticks = timeTicks(span, plotW);
  const height = AXIS_H + rows.length * ROW_H + 6;

  const show = (bar: GanttBar) => (e: MouseEvent) => {
    const box = wrap.current!.getBoundingClientRect();
    setHover({ bar, x: e.clientX - box.left, y: e.clientY - box.top, rows });
  };

  return (
    // biome-ignore lint/a11y/noStaticElementInteractions: leaving the chart hides the pointer's hover tip; the chart has no control of its own here
    <div className="gantt" ref={wrap} data-testid={testid} onMouseLeave={() => setHover(null)}>
      {width > 0 ? (
        <svg width={width} height={height} role="img" aria-label={t('gantt.label')}>
          <defs>
            {rows.map((r) => (
              <pattern
                key={r.robot}
                id={`travel-${cssId(r.robot)}`}
                width="6"
                height="6"
                patternUnits="userSpaceOnUse"
                patternTransform="rotate(45)"
              >
                <rect width="6" height="6" fill="#fff" />
                <rect width="3" height="6" fill={colour(r.robot)} opacity="0.55" />
              </pattern>
            ))}
          </defs>
          {ticks.map((s) => (
            <g key={s}>
              <line x1={x(s)} x2={x(s)} y1={AXIS_H - 4} y2={height} className="gantt-grid" />
              <text x={x(s)} y={AXIS_H - 8} className="gantt-tick" textAnchor={s === 0 ? 'start' : 'middle'}>
                {s} s
              </text>
            </g>
          ))}
          {rows.map((r, i) => {
            const y = AXIS_H + i * ROW_H;
            // The worker's row: their steps in a colour no robot gets, labelled in the page's language.
            const hue = r.robot === WORKER_ROW ? WORKER_COLOUR : colour(r.robot);
            const title = r.robot === WORKER_ROW ? t('gantt.worker') : name(r.robot);
            return (
              <g key={r.robot} data-testid={`${testid}.row.${r.robot}`}>
                <rect x={0} y={y} width={width} height={ROW_H} className={i % 2 ? 'gantt-band odd' : 'gantt-band'} />
                <circle cx={12} cy={y + ROW_H / 2} r={5} fill={hue} />
                <text x={24} y={y + ROW_H / 2 + 4} className="gantt-robot">
                  {clip(title, 17)}
                </text>
                {keyed(r.bars, (b) => (b.kind === 'travel' ? `travel:${b.startS}` : `${b.kind}:${b.step.key}`)).map(
                  ({ key, item: b }) => {
                    const bx = x(b.startS);
                    const bw = Math.max(x(b.endS) - bx, 2);
                    const by = y + (ROW_H - BAR_H) / 2;
                    const state = b.kind === 'action' ? stepStates?.get(b.step.key) : undefined;
                    const label =
                      b.kind === 'action'
                        ? skillLabel(b.step.skill)
                        : b.kind === 'worker'
                          ? textIn(b.step.text, lang)
                          : `${b.travel.distanceM.toFixed(1)} m`;
                    return (
                      // biome-ignore lint/a11y/noStaticElementInteractions: a pointer aid: hovering a bar shows its tip, a click selects its step; keyboard access to the chart is not built yet
                      <g
                        key={key}
                        className={`gantt-bar ${b.kind} ${state ? `st-${state}` : ''}`}
                        onMouseMove={show(b)}
                        onClick={b.kind === 'action' && onStep ? () => onStep(b.step.key) : undefined}
                        data-testid={
                          b.kind === 'travel'
                            ? `${testid}.travel.${b.travel.beforeStep}`
                            : `${testid}.${b.kind === 'worker' ? 'worker' : 'step'}.${b.step.key}`
                        }
                        data-robot={r.robot}
                      >
                        <rect
                          x={bx}
                          y={by}
                          width={bw}
                          height={BAR_H}
                          rx={3}
                          fill={b.kind === 'travel' ? `url(#travel-${cssId(r.robot)})` : hue}
                          stroke={hue}
                          strokeWidth={b.kind === 'travel' ? 1 : 0}
                        />
                        {/* A skill or a distance fits or is left to the tooltip; what the worker is asked is clipped to fit. */}
                        {bw > label.length * 6.2 + 8 || (b.kind === 'worker' && bw > 40) ? (
                          <text
                            x={bx + 5}
                            y={by + BAR_H / 2 + 4}
                            className={b.kind === 'travel' ? 'gantt-label dark' : 'gantt-label'}
                          >
                            {b.kind === 'worker' ? clip(label, Math.floor((bw - 8) / 6.2)) : label}
                          </text>
                        ) : null}
                      </g>
                    );
                  },
                )}
              </g>
            );
          })}
          {nowS !== undefined ? (
            <line
              x1={x(Math.min(nowS, span))}
              x2={x(Math.min(nowS, span))}
              y1={AXIS_H - 4}
              y2={height}
              className="gantt-now"
              data-testid={`${testid}.now`}
            />
          ) : null}
        </svg>
      ) : null}
      {hover ? (
        <div
          className="gantt-tip"
          style={{ left: Math.min(hover.x + 12, Math.max(width - 260, 0)), top: hover.y + 14 }}
          data-testid={`${testid}.tip`}
        >
          {hover.bar.kind === 'action' ? (
            <>
              <b>
                {skillLabel(hover.bar.step.skill)} · {name(hover.bar.step.location)}
              </b>
              <div>{name(hover.bar.step.robot)}</div>
              <div className="mono muted">{hover.bar.step.key}</div>
              {Object.keys(hover.bar.step.inputs).length ? (
                <div>
                  {Object.entries(hover.bar.step.inputs)
                    .map(([k, v]) => `${k}: ${typeof v === 'string' ? name(v) : JSON.stringify(v)}`)
                    .join(', ')}
                </div>
              ) : null}
            </>
          ) : hover.bar.kind === 'worker' ? (
            <>
              <b>{t('gantt.workerStep')}</b>
              <div>“{textIn(hover.bar.step.text, lang)}”</div>
              <div className="mono muted">{hover.bar.step.key}</div>
              {hover.bar.step.walkS > 0 ? (
                <div>{t('gantt.walk', { time: formatSeconds(hover.bar.step.walkS) })}</div>
              ) : null}
            </>
          ) : (
            <>
              <b>{t('gantt.travel', { from: name(hover.bar.travel.from), to: name(hover.bar.travel.to) })}</b>
              <div>{name(hover.bar.travel.robot)}</div>
              <div>{t('gantt.distance', { m: hover.bar.travel.distanceM.toFixed(1) })}</div>
            </>
          )}
          <div className="muted">
            {formatSeconds(hover.bar.startS)} – {formatSeconds(hover.bar.endS)} (
            {formatSeconds(hover.bar.endS - hover.bar.startS)})
          </div>
        </div>
      ) : null}
    </div>
  );
}

const cssId = (s: string) => s.replace(/[^A-Za-z0-9_-]/g, '_');
const clip = (s: string, n: number) => (s.length > n ? `${s.slice(0, n - 1)}…` : s);
