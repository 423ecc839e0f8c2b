/**
 * The workpiece of the voice study (thesis ch. 8, `models/workshop`) as a drawing: it grows on a
 * grid like the game Snake. Each attached part records `attached_to` (the workpiece), `grid_x` /
 * `grid_y` (its cell, y upwards), `neighbour` (the part it was attached to), `method` (glue or
 * screw) and its `colour`; its shape comes from its concept (`shape` property: ball, rectangle).
 * Pure: the same function checks the drawing against the server's state in the e2e tests.
 */
export interface PartLike {
  readonly id: string;
  readonly name: string;
  readonly concepts: readonly string[];
  readonly properties: Readonly<Record<string, unknown>>;
}

export interface PlacedPart {
  readonly id: string;
  readonly name: string;
  readonly x: number;
  readonly y: number;
  readonly shape: 'ball' | 'rectangle' | 'part';
  readonly colour: string;
  readonly neighbour: string | null;
  readonly method: string | null;
}

export interface WorkpieceDrawing {
  readonly parts: readonly PlacedPart[];
  readonly minX: number;
  readonly maxX: number;
  readonly minY: number;
  readonly maxY: number;
  /** The part added last (the snake's head). */
  readonly head: string | null;
}

function shapeOf(p: PartLike): PlacedPart['shape'] {
  const s = p.properties['shape'];
  if (s === 'ball' || p.concepts.includes('Ball')) return 'ball';
  if (s === 'rectangle' || p.concepts.includes('Rectangle')) return 'rectangle';
  return 'part';
}

/** Whether an instance is a workpiece (something parts are attached to on a grid). */
export function isWorkpiece(p: PartLike): boolean {
  return p.concepts.includes('Workpiece') || 'part_count' in p.properties || 'last_part' in p.properties;
}

/** The parts attached to `workpiece`, each on its grid cell. */
export function drawWorkpiece(workpiece: PartLike, things: Iterable<PartLike>): WorkpieceDrawing {
  const parts: PlacedPart[] = [];
  for (const p of things) {
    if (p.properties['attached_to'] !== workpiece.id) continue;
    const x = Number(p.properties['grid_x']);
    const y = Number(p.properties['grid_y']);
    if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
    parts.push({
      id: p.id,
      name: p.name,
      x,
      y,
      shape: shapeOf(p),
      colour: typeof p.properties['colour'] === 'string' ? (p.properties['colour'] as string) : 'black',
      neighbour: typeof p.properties['neighbour'] === 'string' ? (p.properties['neighbour'] as string) : null,
      method: typeof p.properties['method'] === 'string' ? (p.properties['method'] as string) : null,
    });
  }
  parts.sort((a, b) => a.y - b.y || a.x - b.x || a.id.localeCompare(b.id));
  const xs = parts.map((p) => p.x);
  const ys = parts.map((p) => p.y);
  const head =
    typeof workpiece.properties['last_part'] === 'string' ? (workpiece.properties['last_part'] as string) : null;
  return {
    parts,
    minX: Math.min(0, ...xs),
    maxX: Math.max(0, ...xs),
    minY: Math.min(0, ...ys),
    maxY: Math.max(0, ...ys),
    head,
  };
}

/** CSS colours of the scenario's colour words (unknown words are used as CSS colours as they are). */
const COLOURS: Readonly<Record<string, string>> = {
  black: '#2a2f3a',
  red: '#d8453b',
  blue: '#2f6fdf',
  green: '#2f9e5b',
  yellow: '#e8c02a',
  white: '#f4f5f7',
  orange: '#ee8a2a',
  grey: '#8a93a3',
  gray: '#8a93a3',
};

export function cssColour(colour: string): string {
  return COLOURS[colour] ?? (/^[a-z]+$|^#[0-9a-f]{3,8}$/i.test(colour) ? colour : '#8a93a3');
}
