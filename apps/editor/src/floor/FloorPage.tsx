import { useMemo } from 'react';
import type { LocationView, RobotView } from '../api/client.ts';
import { useT } from '../i18n/useT.ts';
import { useCatalogue } from '../store/catalogue.ts';
import { useScenario } from '../store/scenarioStore.ts';
import { useFloor, type FloorObject } from './floorStore.ts';
import { useFloorLive } from './useFloorLive.ts';
import { useDisplayNames } from './useDisplayNames.ts';
import { WorkpieceCard } from './WorkpieceCard.tsx';
import { cssColour, drawWorkpiece, isWorkpiece } from './workpiece.ts';
import './floor.css';

/** Pixels per metre of the floor plan (the SVG scales to its box). */
const PX = 44;
const MARGIN_M = 2.6;

type RobotStatus = 'offline' | 'busy' | 'idle';

function statusOf(r: RobotView): RobotStatus {
  if (!r.online) return 'offline';
  return r.currentAction ? 'busy' : 'idle';
}

/**
 * The floor view (issue 11): the scenario's locations on a 2D map in metres, the robots where they
 * are (busy, idle, offline; the action they do) and the objects, moving as the event stream says
 * actions start and finish and the KB changes. Workpieces are drawn as they grow.
 */
export function FloorPage() {
  const t = useT();
  useFloorLive();
  const locations = useScenario((s) => s.locations);
  const robots = useScenario((s) => s.robots);
  const objects = useFloor((s) => s.objects);
  const heading = useFloor((s) => s.heading);
  const names = useDisplayNames();
  const skills = useCatalogue();
  const placed = locations.filter((l): l is LocationView & { position: readonly [number, number] } =>
    Array.isArray(l.position),
  );
  const bounds = useMemo(() => {
    const xs = placed.map((l) => l.position[0]);
    const ys = placed.map((l) => l.position[1]);
    // Robots' names stand right of their station (robotXY): the rightmost station keeps room for the longest.
    const label = Math.max(0, ...robots.map((r) => names(r.id).length)) * 7.5;
    const right = Math.max(MARGIN_M, (PX * 1.25 + 18 + 17 + label + 10) / PX);
    return {
      minX: Math.min(...xs) - MARGIN_M,
      maxX: Math.max(...xs) + right,
      minY: Math.min(...ys) - MARGIN_M,
      maxY: Math.max(...ys) + MARGIN_M,
    };
  }, [placed, robots, names]);
  const byId = new Map(placed.map((l) => [l.id, l]));
  const robotIds = new Set(robots.map((r) => r.id));
  const locationIds = new Set(locations.map((l) => l.id));
  // Map x to the right, y upwards (metres), as the model's positions are meant.
  const sx = (x: number) => (x - bounds.minX) * PX;
  const sy = (y: number) => (bounds.maxY - y) * PX;
  const w = (bounds.maxX - bounds.minX) * PX;
  const h = (bounds.maxY - bounds.minY) * PX;

  const at = (id: string | null | undefined) => (id ? byId.get(id) : undefined);
  const robotPlace = (r: RobotView) => heading[r.id] ?? (typeof r.location === 'string' ? r.location : undefined);
  const robotsAt = new Map<string, RobotView[]>();
  for (const r of robots) {
    const place = robotPlace(r);
    if (place && byId.has(place)) robotsAt.set(place, [...(robotsAt.get(place) ?? []), r]);
  }
  // Locations are instances of the KB too; they are the stations, not things on them.
  const things = [...objects.values()].filter((o) => !locationIds.has(o.id));
  // A part attached to a workpiece is drawn on the workpiece's small grid, not a second time beside it.
  const onWorkpiece = (o: FloorObject) => {
    const wp = o.properties['attached_to'];
    return typeof wp === 'string' && objects.has(wp) && isWorkpiece(objects.get(wp)!);
  };
  const mapped = things.filter((o) => !onWorkpiece(o));
  const loose = mapped.filter((o) => at(o.location));
  const objectsAt = new Map<string, FloorObject[]>();
  for (const o of loose) objectsAt.set(o.location!, [...(objectsAt.get(o.location!) ?? []), o]);
  const carried = new Map<string, FloorObject[]>();
  for (const o of mapped)
    if (o.location && robotIds.has(o.location)) carried.set(o.location, [...(carried.get(o.location) ?? []), o]);

  // Robots stand in a column to the right of their station, names to their right.
  const robotXY = (r: RobotView): [number, number] | null => {
    const l = at(robotPlace(r));
    if (!l) return null;
    const here = robotsAt.get(l.id) ?? [];
    const i = here.indexOf(r);
    return [sx(l.position[0]) + PX * 1.25 + 18, sy(l.position[1]) - PX * 0.9 + 14 + i * 30];
  };

  // Where each object is drawn: in rows at its place, beside the robot carrying it.
  const objectXY = new Map<string, [number, number]>();
  const perRow = 6;
  for (const [place, list] of objectsAt) {
    const l = byId.get(place)!;
    const x = sx(l.position[0]);
    const y = sy(l.position[1]);
    const parts = list.filter((o) => !isWorkpiece(o));
    const wps = list.filter(isWorkpiece);
    const rows = Math.ceil(parts.length / perRow);
    parts.forEach((o, i) => {
      const col = i % perRow;
      const row = Math.floor(i / perRow);
      const inRow = Math.min(perRow, parts.length - row * perRow);
      objectXY.set(o.id, [x - ((inRow - 1) * 13) / 2 + col * 13, y - 2 + row * 13 - (rows - 1) * 6.5]);
    });
    wps.forEach((o, i) => {
      objectXY.set(o.id, [x + (i - (wps.length - 1) / 2) * 30, y + PX * 0.55]);
    });
  }
  for (const r of robots) {
    const xy = robotXY(r);
    if (!xy) continue;
    (carried.get(r.id) ?? []).forEach((o, i) => {
      objectXY.set(o.id, [xy[0] + 15 + i * 11, xy[1] - 12]);
    });
  }

  const hasWorkpieces = [...objects.values()].some(isWorkpiece);
  if (!placed.length)
    return (
      <div className="centered">
        <div className="empty" data-testid="view.floor">
          <p>{t('floor.noPositions')}</p>
        </div>
      </div>
    );

  return (
    <div className="floor" data-testid="view.floor">
      <div className={`floor-map-wrap ${w >= 2 * h ? 'wide' : ''}`}>
        <svg
          className="floor-map"
          style={{ aspectRatio: `${w} / ${h}` }}
          viewBox={`0 0 ${w} ${h}`}
          preserveAspectRatio="xMidYMid meet"
          role="img"
          aria-label={t('floor.title')}
          data-testid="floor.map"
        >
          <defs>
            <pattern
              id="floor-grid"
              width={PX}
              height={PX}
              patternUnits="userSpaceOnUse"
              x={sx(Math.ceil(bounds.minX))}
              y={sy(Math.floor(bounds.maxY))}
            >
              <path d={`M ${PX} 0 L 0 0 0 ${PX}`} className="grid-line" />
            </pattern>
          </defs>
          <rect x={0} y={0} width={w} height={h} fill="url(#floor-grid)" className="floor-bg" />
          <g className="scale" transform={`translate(${PX * 0.4}, ${h - PX * 0.4})`}>
            <line x1={0} x2={PX * 2} y1={0} y2={0} />
            <line x1={0} x2={0} y1={-4} y2={4} />
            <line x1={PX * 2} x2={PX * 2} y1={-4} y2={4} />
            <text x={PX} y={-7} textAnchor="middle">
              {t('floor.metres', { n: 2 })}
            </text>
          </g>
          {placed.map((l) => {
            const x = sx(l.position[0]);
            const y = sy(l.position[1]);
            return (
              <g key={l.id} className="location" data-testid={`floor.location.${l.id}`}>
                <rect
                  x={x - PX * 1.25}
                  y={y - PX * 0.9}
                  width={PX * 2.5}
                  height={PX * 1.8}
                  rx={10}
                  className="station"
                />
                {l.number !== undefined ? (
                  <text x={x - PX * 1.25 + 9} y={y - PX * 0.9 + 17} className="station-number">
                    {l.number}
                  </text>
                ) : null}
                <text x={x} y={y - PX * 0.9 - 8} textAnchor="middle" className="station-name">
                  {names(l.id)}
                </text>
              </g>
            );
          })}
          {robots.map((r) => {
            const xy = robotXY(r);
            if (!xy) return null;
            const status = statusOf(r);
            const moving = heading[r.id] !== undefined;
            return (
              <g
                key={r.id}
                className={`robot ${status} ${moving ? 'moving' : ''}`}
                style={{ transform: `translate(${xy[0]}px, ${xy[1]}px)` }}
                data-testid={`floor.robot.${r.id}`}
                data-status={status}
                data-location={robotPlace(r) ?? ''}
              >
                <title>{`${names(r.id)} · ${t(`floor.${status}`)}`}</title>
                <circle r={12} className="robot-body" />
                <rect x={-6} y={-5} width={12} height={9} rx={2} className="robot-face" />
                <circle cx={-2.5} cy={-1} r={1.3} className="robot-eye" />
                <circle cx={2.5} cy={-1} r={1.3} className="robot-eye" />
                <text x={17} y={4} className="robot-name">
                  {names(r.id)}
                </text>
              </g>
            );
          })}
          {/* One layer for every object, keyed by id, so a move between places is animated. */}
          {[...objectXY].map(([id, [x, y]]) => {
            const o = objects.get(id)!;
            return isWorkpiece(o) ? (
              <g
                key={id}
                data-testid={`floor.object.${id}`}
                data-location={o.location ?? ''}
                className="object workpiece-glyph"
                style={{ transform: `translate(${x}px, ${y}px)` }}
              >
                <title>{names(id)}</title>
                <MiniWorkpiece wp={o} objects={objects} />
              </g>
            ) : (
              <ObjectGlyph key={id} o={o} x={x} y={y} name={names(id)} />
            );
          })}
        </svg>
      </div>
      <aside className="floor-side">
        {hasWorkpieces ? <WorkpieceCard /> : null}
        <section className="voice-card">
          <header>
            <h2>{t('floor.robots')}</h2>
          </header>
          <ul className="floor-list" data-testid="floor.robots">
            {robots.map((r) => {
              const status = statusOf(r);
              const a = r.currentAction;
              const place = typeof r.location === 'string' ? r.location : null;
              return (
                <li key={r.id} data-testid={`floor.robotItem.${r.id}`} data-status={status}>
                  <span className={`dot ${status === 'offline' ? 'offline' : 'online'} ${status}`} />
                  <b>{names(r.id)}</b>
                  <span className="muted">
                    {t(`floor.${status}`)}
                    {heading[r.id]
                      ? ` · ${t('floor.moving', { location: names(heading[r.id]!) })}`
                      : place
                        ? ` · ${t('floor.at', { location: names(place) })}`
                        : ''}
                  </span>
                  {a ? (
                    <span className="action">
                      {t('voice.action', { skill: skills.skillLabel(a.skill), location: names(a.location) })}
                    </span>
                  ) : null}
                </li>
              );
            })}
          </ul>
        </section>
        <section className="voice-card">
          <header>
            <h2>{t('floor.objects')}</h2>
          </header>
          <ul className="floor-list" data-testid="floor.objects">
            {things
              .filter((o) => o.location)
              .map((o) => (
                <li key={o.id} data-testid={`floor.objectItem.${o.id}`} data-location={o.location ?? ''}>
                  <span
                    className="swatch"
                    style={{ background: cssColour(String(o.properties['colour'] ?? 'grey')) }}
                  />
                  <b>{names(o.id)}</b>
                  <span className="muted">
                    {byId.has(o.location!)
                      ? t('floor.at', { location: names(o.location!) })
                      : t('floor.on', { object: names(o.location!) })}
                  </span>
                </li>
              ))}
          </ul>
        </section>
      </aside>
    </div>
  );
}

function ObjectGlyph({
  o,
  x,
  y,
  name,
}: {
  readonly o: FloorObject;
  readonly x: number;
  readonly y: number;
  readonly name: string;
}) {
  const colour = typeof o.properties['colour'] === 'string' ? cssColour(o.properties['colour'] as string) : '#8a93a3';
  const ball = o.concepts.includes('Ball') || o.properties['shape'] === 'ball';
  return (
    <g
      className="object"
      data-testid={`floor.object.${o.id}`}
      data-location={o.location ?? ''}
      style={{ transform: `translate(${x}px, ${y}px)` }}
    >
      <title>{name}</title>
      {ball ? <circle r={5} fill={colour} /> : <rect x={-5} y={-4} width={10} height={8} rx={1.5} fill={colour} />}
    </g>
  );
}

/** The workpiece's grid in small, at its place on the map, centred on its parts. */
function MiniWorkpiece({
  wp,
  objects,
}: {
  readonly wp: FloorObject;
  readonly objects: ReadonlyMap<string, FloorObject>;
}) {
  const drawing = drawWorkpiece(wp, objects.values());
  const c = 9;
  if (!drawing.parts.length) return <rect x={-8} y={-5} width={16} height={10} rx={2} className="workpiece-base" />;
  const mx = (drawing.minX + drawing.maxX) / 2;
  const my = (drawing.minY + drawing.maxY) / 2;
  return (
    <g>
      {drawing.parts.map((p) => {
        const gx = (p.x - mx) * c;
        const gy = -(p.y - my) * c;
        const fill = cssColour(p.colour);
        return p.shape === 'ball' ? (
          <circle key={p.id} cx={gx} cy={gy} r={c / 2 - 0.5} fill={fill} />
        ) : (
          <rect key={p.id} x={gx - c / 2 + 0.5} y={gy - c / 2 + 1.5} width={c - 1} height={c - 3} rx={1} fill={fill} />
        );
      })}
    </g>
  );
}
