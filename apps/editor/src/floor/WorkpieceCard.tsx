import { useT } from '../i18n/useT.ts';
import { useFloor } from './floorStore.ts';
import { cssColour, drawWorkpiece, isWorkpiece, type PartLike, type WorkpieceDrawing } from './workpiece.ts';
import { useDisplayNames } from './useDisplayNames.ts';
import './floor.css';

const CELL = 46;

/**
 * The detailed display of the workpiece (thesis ch. 8, Fig. 93): its parts on the grid as they
 * were attached, in their colours, glued or screwed to their neighbour. Drawn are the workpieces
 * that have parts (or the first one, while none has); the blank ones are named in one line, so a
 * stack of blanks does not push the rest of the panel out of sight. `compact` (the voice tab)
 * leaves that line out.
 */
export function WorkpieceCard({ compact = false }: { readonly compact?: boolean }) {
  const t = useT();
  const names = useDisplayNames();
  const objects = useFloor((s) => s.objects);
  const all = [...objects.values()].filter(isWorkpiece);
  const drawn = all.map((w) => ({ w, d: drawWorkpiece(w, objects.values()) }));
  const shown = drawn.some((x) => x.d.parts.length) ? drawn.filter((x) => x.d.parts.length) : drawn.slice(0, 1);
  const blank = drawn.filter((x) => !shown.includes(x));
  if (!shown.length) return null;
  return (
    <section className="voice-card workpieces" aria-label={t('floor.workpiece')}>
      {shown.map(({ w, d }) => (
        <Workpiece key={w.id} workpiece={w} drawing={d} />
      ))}
      {!compact && blank.length ? (
        <p className="muted workpieces-blank" data-testid="floor.workpieces.blank">
          {t('floor.workpiece.blank', { names: blank.map(({ w }) => names(w.id)).join(', ') })}
        </p>
      ) : null}
    </section>
  );
}

function Workpiece({ workpiece, drawing }: { readonly workpiece: PartLike; readonly drawing: WorkpieceDrawing }) {
  const t = useT();
  const names = useDisplayNames();
  const cols = drawing.maxX - drawing.minX + 1;
  const rows = drawing.maxY - drawing.minY + 1;
  const w = Math.max(3, cols) * CELL;
  const h = Math.max(2, rows) * CELL;
  // Centre the grid when it is smaller than the minimum drawing.
  const ox = (w - cols * CELL) / 2;
  const oy = (h - rows * CELL) / 2;
  const cx = (x: number) => ox + (x - drawing.minX) * CELL + CELL / 2;
  // y grows upwards on the grid, downwards on the screen.
  const cy = (y: number) => oy + (drawing.maxY - y) * CELL + CELL / 2;
  const byId = new Map(drawing.parts.map((p) => [p.id, p]));
  return (
    <div className="workpiece" data-testid={`floor.workpiece.${workpiece.id}`} data-parts={drawing.parts.length}>
      <header>
        <h2>{names(workpiece.id)}</h2>
        <span className="muted">
          {drawing.parts.length
            ? t(drawing.parts.length === 1 ? 'floor.workpiece.onePart' : 'floor.workpiece.parts', {
                n: drawing.parts.length,
              })
            : t('floor.workpiece.empty')}
        </span>
      </header>
      <svg
        viewBox={`0 0 ${w} ${h}`}
        className="workpiece-svg"
        style={{ maxWidth: `${Math.max(w, 200)}px` }}
        role="img"
        aria-label={names(workpiece.id)}
      >
        {Array.from({ length: Math.max(3, cols) + 1 }, (_, i) => i * CELL).map((x) => (
          <line key={`v${x}`} x1={x} x2={x} y1={0} y2={h} className="cell-line" />
        ))}
        {Array.from({ length: Math.max(2, rows) + 1 }, (_, i) => i * CELL).map((y) => (
          <line key={`h${y}`} x1={0} x2={w} y1={y} y2={y} className="cell-line" />
        ))}
        {drawing.parts.map((p) => {
          const n = p.neighbour ? byId.get(p.neighbour) : undefined;
          if (!n) return null;
          return (
            <line
              key={`j${p.id}`}
              x1={cx(n.x)}
              y1={cy(n.y)}
              x2={cx(p.x)}
              y2={cy(p.y)}
              className={`joint ${p.method ?? ''}`}
            />
          );
        })}
        {drawing.parts.map((p) => {
          const fill = cssColour(p.colour);
          return (
            <g
              key={p.id}
              className={`part ${p.id === drawing.head ? 'head' : ''}`}
              data-testid={`floor.part.${p.id}`}
              data-x={p.x}
              data-y={p.y}
              data-colour={p.colour}
              data-shape={p.shape}
            >
              <title>{`${names(p.id)} (${p.x}, ${p.y})${p.method ? ` · ${t(p.method === 'screw' ? 'floor.screw' : 'floor.glue')}` : ''}`}</title>
              {p.shape === 'ball' ? (
                <circle cx={cx(p.x)} cy={cy(p.y)} r={CELL * 0.4} fill={fill} />
              ) : (
                <rect
                  x={cx(p.x) - CELL * 0.42}
                  y={cy(p.y) - CELL * 0.3}
                  width={CELL * 0.84}
                  height={CELL * 0.6}
                  rx={4}
                  fill={fill}
                />
              )}
            </g>
          );
        })}
        {drawing.parts.map((p) => {
          const n = p.neighbour ? byId.get(p.neighbour) : undefined;
          if (!n || p.method !== 'screw') return null;
          // A screw head where the two parts meet.
          const mx = (cx(n.x) + cx(p.x)) / 2;
          const my = (cy(n.y) + cy(p.y)) / 2;
          return (
            <g key={`s${p.id}`} className="screw">
              <circle cx={mx} cy={my} r={5} />
              <line x1={mx - 3} x2={mx + 3} y1={my} y2={my} />
            </g>
          );
        })}
      </svg>
    </div>
  );
}
