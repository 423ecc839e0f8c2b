import type { Edge, Node, Position } from '@xyflow/react';
import { isEntry, type TaskDefinition, type TaskNode } from '@skillflow/core';
import type { Lang } from '../i18n/messages.ts';
import { handlesOf, kindOf, say, type NodeHandle } from '../model/registry.ts';
import { containment, type Containment } from '../model/containment.ts';
import { cardGeometry, cardHandles, CONTAINER, NODE, type Rect } from './geometry.ts';
import { headerText, summaryLines, type CardTranslation, type SummaryLine } from './summary.ts';

/** Problems of one node as the canvas marks them. */
export interface NodeMarks {
  readonly errors: readonly string[];
  readonly warnings: readonly string[];
  /** Handles with a problem (an unconnected required transition, a dangling target). */
  readonly handles: ReadonlySet<string>;
}

export interface HandleView {
  readonly id: string;
  readonly label: string;
  readonly kind: NodeHandle['kind'];
  readonly connected: boolean;
  readonly required: boolean;
  readonly adds: boolean;
  /** Vertical centre relative to the node's top. */
  readonly y: number;
  readonly problem: boolean;
}

export interface TaskNodeData extends Record<string, unknown> {
  readonly node: TaskNode;
  readonly header: string;
  readonly title: string;
  /** Set when the title is a label, so the id is shown as well. */
  readonly idHint?: string;
  readonly icon: string;
  readonly colour: string;
  readonly lines: readonly SummaryLine[];
  readonly handles: readonly HandleView[];
  readonly inputY: number | null;
  readonly marks: NodeMarks | undefined;
  readonly width: number;
  readonly height: number;
}

export type TaskFlowNode = Node<TaskNodeData, 'task' | 'container'>;

export interface EdgeData extends Record<string, unknown> {
  readonly kind: NodeHandle['kind'];
  readonly label: string;
  readonly problem: boolean;
}
export type TaskFlowEdge = Edge<EdgeData>;

export interface FlowProjection {
  readonly nodes: readonly TaskFlowNode[];
  readonly edges: readonly TaskFlowEdge[];
  readonly containment: Containment;
  /** Absolute rectangle of every node (containers included). */
  readonly rects: ReadonlyMap<string, Rect>;
}

export interface ProjectionOptions {
  readonly lang: Lang;
  readonly marks?: ReadonlyMap<string, NodeMarks>;
  /** Edges (`source:handle`) to draw as faulty. */
  readonly edgeProblems?: ReadonlySet<string>;
  readonly more: (n: number) => string;
  /** A spoken node's text in the UI language, where the vocabulary has one; else the card shows the model's own. */
  readonly translation?: (node: TaskNode) => CardTranslation | undefined;
}

/** The id of the edge drawn for a node's handle; problems name edges this way too. */
export const edgeId = (source: string, handle: string) => `${source}:${handle}`;

/** Whether a node is drawn as a container (its kind declares branch regions). */
export const isContainer = (node: TaskNode) => typeof kindOf(node).block === 'function';

/**
 * React Flow's nodes and edges for a task: a projection of the domain task, never edited in
 * place. Cards carry their kind's icon, colour, title, key parameters and one labelled handle
 * per transition; selector and parallel nodes become containers sized around their branches.
 * Positions in the task are absolute; a node inside a container gets a position relative to it.
 */
export function toFlow(task: TaskDefinition, options: ProjectionOptions): FlowProjection {
  const { lang } = options;
  const c = containment(task);
  const byId = new Map<string, TaskNode>(task.nodes.map((n) => [n.id, n]));
  const rects = new Map<string, Rect>();
  const data = new Map<string, TaskNodeData>();

  const base = (n: TaskNode) => {
    const kind = kindOf(n);
    const marks = options.marks?.get(n.id);
    return {
      node: n,
      header: headerText(n, lang),
      title: n.label || n.id,
      ...(n.label && n.label !== n.id ? { idHint: n.id } : {}),
      icon: kind.palette.icon,
      colour: kind.palette.colour,
      marks,
      handleView: (h: NodeHandle, y: number): HandleView => ({
        id: h.id,
        label: say(h.label, lang),
        kind: h.kind,
        connected: !!h.target,
        required: h.required,
        adds: !!h.adds,
        y,
        problem: !!marks?.handles.has(h.id) || (!!h.target && !byId.has(h.target)),
      }),
    };
  };

  // Cards first: their size depends only on themselves.
  for (const n of task.nodes) {
    if (isContainer(n)) continue;
    const handles = handlesOf(n);
    const lines = summaryLines(n, lang, NODE.maxLines, options.more, options.translation?.(n));
    const g = cardGeometry(lines.length, handles.length);
    const b = base(n);
    const pos = n.position ?? { x: 0, y: 0 };
    rects.set(n.id, { x: pos.x, y: pos.y, width: g.width, height: g.height });
    const { handleView, ...rest } = b;
    data.set(n.id, {
      ...rest,
      lines,
      handles: handles.map((h, i) => handleView(h, g.handleY[i]!)),
      inputY: isEntry(n) ? null : g.inputY,
      width: g.width,
      height: g.height,
    });
  }

  // Containers from the innermost out, each around its children.
  for (const id of c.innerFirst) {
    const n = byId.get(id)!;
    const handles = handlesOf(n);
    const kids = (c.childrenOf.get(id) ?? []).map((k) => rects.get(k)!).filter(Boolean);
    const branchHandles = handles.filter((h) => h.kind === 'branch');
    const others = handles.filter((h) => h.kind !== 'branch');
    const minInner = CONTAINER.padTop + Math.max(1, branchHandles.length) * CONTAINER.branchRow + CONTAINER.padBottom;
    let rect: Rect;
    if (kids.length) {
      const minX = Math.min(...kids.map((r) => r.x));
      const minY = Math.min(...kids.map((r) => r.y));
      const maxX = Math.max(...kids.map((r) => r.x + r.width));
      const maxY = Math.max(...kids.map((r) => r.y + r.height));
      const x = minX - CONTAINER.handleColumn;
      const y = minY - CONTAINER.header - CONTAINER.padTop;
      rect = {
        x,
        y,
        width: Math.max(CONTAINER.minWidth, maxX + CONTAINER.padRight - x),
        height: Math.max(CONTAINER.header + minInner, maxY + CONTAINER.padBottom - y),
      };
    } else {
      const pos = n.position ?? { x: 0, y: 0 };
      rect = { x: pos.x, y: pos.y, width: CONTAINER.minWidth, height: CONTAINER.header + minInner };
    }
    rects.set(id, rect);
    // A branch handle sits level with the input of its branch's first node, when that is inside.
    const used: number[] = [];
    const branchY = (h: NodeHandle, i: number): number => {
      const first = h.target && c.parentOf.get(h.target) === id ? rects.get(h.target) : undefined;
      let y = first
        ? first.y - rect.y + (data.get(h.target!)?.inputY ?? CONTAINER.header / 2)
        : CONTAINER.header + CONTAINER.padTop + i * CONTAINER.branchRow + CONTAINER.branchRow / 2;
      while (used.some((u) => Math.abs(u - y) < CONTAINER.branchRow - 4)) y += CONTAINER.branchRow;
      used.push(y);
      return y;
    };
    const b = base(n);
    const { handleView, ...rest } = b;
    const views = [
      ...branchHandles.filter((h) => !h.adds).map((h, i) => handleView(h, branchY(h, i))),
      ...branchHandles
        .filter((h) => h.adds)
        .map((h) =>
          handleView(
            h,
            Math.max(
              CONTAINER.header + CONTAINER.padTop + CONTAINER.branchRow / 2,
              ...used.map((u) => u + CONTAINER.branchRow),
            ),
          ),
        ),
      ...others.map((h) => handleView(h, CONTAINER.header / 2)),
    ];
    const maxHandle = Math.max(...views.map((v) => v.y));
    if (maxHandle + CONTAINER.branchRow / 2 + CONTAINER.padBottom > rect.height) {
      rect = { ...rect, height: maxHandle + CONTAINER.branchRow / 2 + CONTAINER.padBottom };
      rects.set(id, rect);
    }
    data.set(id, {
      ...rest,
      lines: [],
      handles: views,
      inputY: CONTAINER.header / 2,
      width: rect.width,
      height: rect.height,
    });
  }

  // Parents before children, as React Flow requires.
  const depth = (id: string): number => {
    let d = 0;
    for (let p = c.parentOf.get(id); p; p = c.parentOf.get(p)) d++;
    return d;
  };
  const ordered = [...task.nodes].map((n, i) => ({ n, i, d: depth(n.id) })).sort((a, b) => a.d - b.d || a.i - b.i);
  const nodes: TaskFlowNode[] = ordered.map(({ n }) => {
    const r = rects.get(n.id)!;
    const parent = c.parentOf.get(n.id);
    const pr = parent ? rects.get(parent)! : undefined;
    const d = data.get(n.id)!;
    return {
      id: n.id,
      type: isContainer(n) ? 'container' : 'task',
      position: pr ? { x: r.x - pr.x, y: r.y - pr.y } : { x: r.x, y: r.y },
      ...(parent ? { parentId: parent } : {}),
      data: d,
      width: r.width,
      height: r.height,
      initialWidth: r.width,
      initialHeight: r.height,
      // A card's size and handles are known from its geometry, so React Flow need not render a
      // card to measure it (with visible-only rendering, cards off screen are never rendered).
      // Told both, it does not measure at all. Containers place their handles with CSS and are measured.
      ...(isContainer(n)
        ? { dragHandle: '.container-header' }
        : {
            measured: { width: r.width, height: r.height },
            handles: cardHandles(r.width, d.inputY, d.handles).map((h) => ({
              ...h,
              // Position.Right / Position.Left, without loading React Flow where this runs (the server's layout thread).
              position: (h.type === 'source' ? 'right' : 'left') as Position,
            })),
          }),
    };
  });

  const edges: TaskFlowEdge[] = [];
  for (const n of task.nodes) {
    for (const h of handlesOf(n)) {
      if (!h.target || !byId.has(h.target)) continue;
      const id = edgeId(n.id, h.id);
      const problem = !!options.edgeProblems?.has(id);
      edges.push({
        id,
        source: n.id,
        sourceHandle: h.id,
        target: h.target,
        targetHandle: 'in',
        type: 'transition',
        data: { kind: h.kind, label: say(h.label, lang), problem },
        className: `edge-${h.kind}${problem ? ' edge-problem' : ''}`,
      });
    }
  }
  return { nodes, edges, containment: c, rects };
}
