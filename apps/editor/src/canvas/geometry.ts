/**
 * Sizes of what the canvas draws, computed rather than measured, so that automatic layout,
 * containers and handle positions agree before the browser has rendered anything (and a
 * 300-node task lays out without a measuring pass). The CSS in `canvas.css` uses the same numbers.
 */
export const NODE = {
  width: 240,
  header: 30,
  titleTop: 6,
  title: 22,
  line: 18,
  maxLines: 3,
  bodyBottom: 6,
  handlesPad: 4,
  handleRow: 22,
} as const;

/**
 * A connection handle: a 10 px square (canvas.css) centred on the inner edge of the card's 1 px
 * border, left for the incoming one, right for each outgoing one.
 */
export const HANDLE = { size: 10, border: 1 } as const;

export const CONTAINER = {
  header: 38,
  /** Room on the left inside for the branch handles and their labels. */
  handleColumn: 112,
  padTop: 18,
  padRight: 28,
  padBottom: 22,
  branchRow: 30,
  minWidth: 300,
} as const;

export interface CardGeometry {
  readonly width: number;
  readonly height: number;
  /** Vertical centre of the incoming handle. */
  readonly inputY: number;
  /** Vertical centre of each outgoing handle row, in handle order. */
  readonly handleY: readonly number[];
}

/** A node card with `lines` lines of key parameters and `handles` outgoing handles. */
export function cardGeometry(lines: number, handles: number): CardGeometry {
  const shown = Math.min(lines, NODE.maxLines);
  const body = NODE.header + NODE.titleTop + NODE.title + shown * NODE.line + NODE.bodyBottom;
  const handleY = Array.from(
    { length: handles },
    (_, i) => body + 1 + NODE.handlesPad + i * NODE.handleRow + NODE.handleRow / 2,
  );
  const height = handles ? body + 1 + NODE.handlesPad * 2 + handles * NODE.handleRow : body;
  // The incoming handle is level with the first outgoing one, so a chain of steps lays out as a
  // straight line instead of a staircase.
  return { width: NODE.width, height, inputY: handleY[0] ?? NODE.header + NODE.titleTop + NODE.title / 2, handleY };
}

export interface Rect {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

/** Where React Flow finds a card's handles, relative to its corner, without measuring the page. */
export interface HandleBox {
  readonly id: string;
  readonly type: 'source' | 'target';
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

/** The handle boxes of a card `width` wide: the incoming one at `inputY`, outgoing ones at their rows. */
export function cardHandles(
  width: number,
  inputY: number | null,
  outgoing: readonly { readonly id: string; readonly y: number }[],
): HandleBox[] {
  const half = HANDLE.size / 2;
  const box = (id: string, type: HandleBox['type'], centreX: number, centreY: number): HandleBox => ({
    id,
    type,
    x: centreX - half,
    y: centreY + HANDLE.border - half,
    width: HANDLE.size,
    height: HANDLE.size,
  });
  const boxes = outgoing.map((h) => box(h.id, 'source', width - HANDLE.border, h.y));
  if (inputY !== null) boxes.unshift(box('in', 'target', HANDLE.border, inputY));
  return boxes;
}
