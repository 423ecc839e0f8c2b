import { useLayoutEffect, useRef, useState, type PointerEvent } from 'react';
import { useT } from '../i18n/useT.ts';

export interface PlanLocation {
  readonly id: string;
  readonly name: string;
  readonly number?: number | undefined;
  readonly position?: readonly [number, number] | undefined;
  readonly zones: readonly string[];
}

export interface PlanRobot {
  readonly id: string;
  readonly name: string;
  readonly location: string;
  readonly colour: string;
}

const ZONE_COLOURS = ['#e0b422', '#1f9db0', '#8460b5', '#3f9a4a', '#cf5fa8'];
const PAD = 36;
const SNAP = 0.5;

/**
 * The locations on the floor plan, in metres (x to the right, y up), with the zones each belongs
 * to and the robots standing there. A location can be dragged to a new position (snapped to half
 * metres) when `onMove` is given.
 */
export function FloorPlan({
  locations,
  robots,
  selected,
  onSelect,
  onMove,
}: {
  readonly locations: readonly PlanLocation[];
  readonly robots: readonly PlanRobot[];
  readonly selected: string | null;
  readonly onSelect: (id: string) => void;
  readonly onMove?: (id: string, position: [number, number]) => void;
}) {
  const t = useT();
  const wrap = useRef<HTMLDivElement>(null);
  const [width, setWidth] = useState(0);
  const [drag, setDrag] = useState<{ id: string; pos: [number, number] } | null>(null);
  useLayoutEffect(() => {
    const el = wrap.current;
    if (!el) return;
    setWidth(el.clientWidth);
    const ro = new ResizeObserver(() => setWidth(el.clientWidth));
    ro.observe(el);
    return () => ro.disconnect();
  }, []);
  const placed = locations.filter((l) => l.position);
  const xs = placed.map((l) => l.position![0]);
  const ys = placed.map((l) => l.position![1]);
  const minX = Math.floor(Math.min(0, ...xs)) - 1;
  const maxX = Math.ceil(Math.max(10, ...xs)) + 1;
  const minY = Math.floor(Math.min(0, ...ys)) - 1;
  const maxY = Math.ceil(Math.max(10, ...ys)) + 1;
  // As tall as the floor's proportions ask for at this width, within reason.
  const height = Math.round(
    Math.min(520, Math.max(260, ((width - 2 * PAD) * (maxY - minY)) / (maxX - minX) + 2 * PAD)),
  );
  const scale = Math.max(4, Math.min((width - 2 * PAD) / (maxX - minX), (height - 2 * PAD) / (maxY - minY)));
  // Centred when the height, not the width, limits the scale.
  const offX = Math.max(0, (width - 2 * PAD - (maxX - minX) * scale) / 2);
  const sx = (x: number) => PAD + offX + (x - minX) * scale;
  const sy = (y: number) => height - PAD - (y - minY) * scale;
  const toMetres = (px: number, py: number): [number, number] => [
    Math.round(((px - PAD - offX) / scale + minX) / SNAP) * SNAP,
    Math.round(((height - PAD - py) / scale + minY) / SNAP) * SNAP,
  ];
  const zones = [...new Set(locations.flatMap((l) => l.zones))];
  const zoneColour = (z: string) => ZONE_COLOURS[zones.indexOf(z) % ZONE_COLOURS.length]!;
  const step = scale >= 30 ? 1 : scale >= 14 ? 2 : 5;
  const gridX: number[] = [];
  for (let x = Math.ceil(minX / step) * step; x <= maxX; x += step) gridX.push(x);
  const gridY: number[] = [];
  for (let y = Math.ceil(minY / step) * step; y <= maxY; y += step) gridY.push(y);

  const point = (e: PointerEvent) => {
    const box = (e.currentTarget as Element).closest('svg')!.getBoundingClientRect();
    return toMetres(e.clientX - box.left, e.clientY - box.top);
  };

  return (
    <div className="floor-plan" ref={wrap} data-testid="kb.floorPlan">
      {width > 0 ? (
        <svg
          width={width}
          height={height}
          role="img"
          aria-label={t('kb.location.plan')}
          onPointerMove={(e) => drag && setDrag({ id: drag.id, pos: point(e) })}
          onPointerUp={() => {
            if (drag && onMove) onMove(drag.id, drag.pos);
            setDrag(null);
          }}
        >
          <rect
            x={sx(minX)}
            y={sy(maxY)}
            width={(maxX - minX) * scale}
            height={(maxY - minY) * scale}
            className="fp-floor"
          />
          {gridX.map((x) => (
            <g key={`x${x}`}>
              <line x1={sx(x)} x2={sx(x)} y1={sy(minY)} y2={sy(maxY)} className="fp-grid" />
              <text x={sx(x)} y={sy(minY) + 14} className="fp-axis" textAnchor="middle">
                {x}
              </text>
            </g>
          ))}
          {gridY.map((y) => (
            <g key={`y${y}`}>
              <line x1={sx(minX)} x2={sx(maxX)} y1={sy(y)} y2={sy(y)} className="fp-grid" />
              <text x={sx(minX) - 6} y={sy(y) + 4} className="fp-axis" textAnchor="end">
                {y}
              </text>
            </g>
          ))}
          <text x={sx(maxX)} y={sy(minY) + 28} className="fp-axis" textAnchor="end">
            {t('kb.location.metres')}
          </text>
          {placed.map((l) => {
            const pos = drag?.id === l.id ? drag.pos : l.position!;
            const cx = sx(pos[0]);
            const cy = sy(pos[1]);
            const here = robots.filter((r) => r.location === l.id);
            return (
              <g
                key={l.id}
                className={`fp-loc ${selected === l.id ? 'active' : ''} ${onMove ? 'movable' : ''}`}
                transform={`translate(${cx},${cy})`}
                onPointerDown={(e) => {
                  onSelect(l.id);
                  if (!onMove) return;
                  (e.currentTarget as Element).closest('svg')!.setPointerCapture(e.pointerId);
                  setDrag({ id: l.id, pos: l.position as [number, number] });
                }}
                data-testid={`kb.floorPlan.loc.${l.id}`}
              >
                {l.zones.map((z, i) => (
                  <circle key={z} r={17 + i * 4} className="fp-zone" stroke={zoneColour(z)} />
                ))}
                <circle r={13} className="fp-dot" />
                <text y={4} className="fp-num" textAnchor="middle">
                  {l.number ?? '•'}
                </text>
                <text y={-22 - l.zones.length * 4} className="fp-name" textAnchor="middle">
                  {l.name}
                </text>
                {drag?.id === l.id ? (
                  <text y={32} className="fp-coord" textAnchor="middle">
                    {pos[0]}, {pos[1]} m
                  </text>
                ) : null}
                {here.map((r, i) => (
                  <g key={r.id} transform={`translate(${18 + i * 12},${10})`}>
                    <title>{r.name}</title>
                    <rect x={-5} y={-5} width={10} height={10} rx={2} fill={r.colour} stroke="#fff" strokeWidth={1.5} />
                  </g>
                ))}
              </g>
            );
          })}
        </svg>
      ) : null}
      <div className="fp-legend">
        {zones.map((z) => (
          <span key={z}>
            <span className="swatch ring" style={{ borderColor: zoneColour(z) }} /> {t('kb.location.zone', { zone: z })}
          </span>
        ))}
        {robots.length ? <span className="muted">{t('kb.location.robotsHint')}</span> : null}
        {locations.length > placed.length ? (
          <span className="muted">{t('kb.location.unplaced', { n: locations.length - placed.length })}</span>
        ) : null}
      </div>
    </div>
  );
}
