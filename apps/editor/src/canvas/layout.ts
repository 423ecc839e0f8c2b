import type { ElkExtendedEdge, ElkNode, ElkPort } from 'elkjs/lib/elk-api.js';
import { elkEngine, LAYERED } from './elkEngine.ts';
import type { CoreIssue, TaskDefinition } from '@skillflow/core';
import { handlesOf } from '../model/registry.ts';
import { CONTAINER } from './geometry.ts';
import { toFlow, type TaskNodeData } from './toFlow.ts';
import { fromFileData } from '../model/fileData.ts';
import type { TaskFileData } from '../api/client.ts';

export type { TaskFileData };

const BRANCH_SOURCE = '__branches__';

/**
 * Automatic layout with elkjs (layered, left to right), one port per transition at the handle it
 * is drawn from, so edges leave in handle order. It reads the card geometry the canvas draws, so
 * it lives with the canvas, and runs in the server's warm layout thread (`apps/server/src/layout`). Containers are laid out from the inside out:
 * a selector's or parallel's branches first, with a stand-in for its branch handles on the left,
 * then the container as one box of that size in the graph around it. Returns the new absolute
 * position of every node; containers get the top-left corner the canvas draws them at.
 */
export async function layoutTask(task: TaskDefinition): Promise<Map<string, { x: number; y: number }>> {
  const ELK = await elkEngine();
  const flow = toFlow(task, { lang: 'en', more: (n) => `+${n}` });
  const data = new Map<string, TaskNodeData>(flow.nodes.map((n) => [n.id, n.data]));
  const { parentOf, childrenOf, innerFirst } = flow.containment;
  const byId = new Map(task.nodes.map((n) => [n.id as string, n]));
  /** The member of `members` that holds `id` (itself, or the container it is drawn in). */
  const lift = (id: string, members: ReadonlySet<string>): string | undefined => {
    for (let cur: string | undefined = id; cur; cur = parentOf.get(cur)) if (members.has(cur)) return cur;
    return undefined;
  };
  const sizes = new Map<string, { width: number; height: number }>();
  /** Positions of a container's members relative to its first member's corner. */
  const inner = new Map<string, Map<string, { x: number; y: number }>>();

  const elkNode = (id: string): ElkNode => {
    const d = data.get(id)!;
    const size = sizes.get(id) ?? { width: d.width, height: d.height };
    const isBox = childrenOf.has(id);
    const ports: ElkPort[] = [];
    if (d.inputY !== null)
      ports.push({
        id: `${id}|in`,
        x: 0,
        y: isBox ? CONTAINER.header / 2 : d.inputY,
        width: 1,
        height: 1,
        layoutOptions: { 'elk.port.side': 'WEST' },
      });
    for (const h of d.handles) {
      if (isBox && h.kind === 'branch') continue;
      ports.push({
        id: `${id}|${h.id}`,
        x: size.width - 1,
        y: isBox ? CONTAINER.header / 2 : h.y,
        width: 1,
        height: 1,
        layoutOptions: { 'elk.port.side': 'EAST' },
      });
    }
    return { id, width: size.width, height: size.height, ports, layoutOptions: { 'elk.portConstraints': 'FIXED_POS' } };
  };

  /** Lays out `members`; `branchStarts` adds the container's branch handles as a source on the left. */
  const layoutRegion = async (members: readonly string[], branchStarts?: readonly string[]) => {
    const set = new Set(members);
    const children = members.map(elkNode);
    const edges: ElkExtendedEdge[] = [];
    const seen = new Set<string>();
    for (const n of task.nodes) {
      const from = lift(n.id, set);
      if (!from) continue;
      for (const h of handlesOf(n)) {
        if (!h.target || !byId.has(h.target)) continue;
        const to = lift(h.target, set);
        if (!to || to === from) continue;
        // An edge leaving a container from inside is drawn from its continuation.
        const port = from === n.id ? h.id : 'next';
        const key = `${from}|${port}>${to}`;
        if (seen.has(key)) continue;
        seen.add(key);
        const sourcePort = children.find((c) => c.id === from)!.ports!.some((p) => p.id === `${from}|${port}`)
          ? `${from}|${port}`
          : from;
        edges.push({
          id: `e${edges.length}`,
          sources: [sourcePort],
          targets: [data.get(to)!.inputY !== null ? `${to}|in` : to],
        });
      }
    }
    if (branchStarts) {
      children.unshift({
        id: BRANCH_SOURCE,
        width: 1,
        height: Math.max(1, branchStarts.length) * CONTAINER.branchRow,
        ports: branchStarts.map((_, i) => ({
          id: `${BRANCH_SOURCE}|${i}`,
          x: 0,
          y: i * CONTAINER.branchRow + CONTAINER.branchRow / 2,
          width: 1,
          height: 1,
          layoutOptions: { 'elk.port.side': 'EAST' },
        })),
        layoutOptions: { 'elk.portConstraints': 'FIXED_POS', 'elk.layered.layering.layerConstraint': 'FIRST' },
      });
      branchStarts.forEach((start, i) => {
        const to = lift(start, set);
        if (to)
          edges.push({
            id: `b${i}`,
            sources: [`${BRANCH_SOURCE}|${i}`],
            targets: [data.get(to)!.inputY !== null ? `${to}|in` : to],
          });
      });
    }
    const out = await ELK.layout({ id: 'root', layoutOptions: LAYERED, children, edges });
    const pos = new Map<string, { x: number; y: number }>();
    for (const c of out.children ?? []) if (c.id !== BRANCH_SOURCE) pos.set(c.id, { x: c.x ?? 0, y: c.y ?? 0 });
    return pos;
  };

  for (const id of innerFirst) {
    const members = childrenOf.get(id) ?? [];
    if (!members.length) continue;
    const starts = handlesOf(byId.get(id)!)
      .filter((h) => h.kind === 'branch' && h.target)
      .map((h) => h.target!);
    const pos = await layoutRegion(members, starts);
    const minX = Math.min(...members.map((m) => pos.get(m)!.x));
    const minY = Math.min(...members.map((m) => pos.get(m)!.y));
    const rel = new Map(members.map((m) => [m, { x: pos.get(m)!.x - minX, y: pos.get(m)!.y - minY }]));
    inner.set(id, rel);
    const w = Math.max(...members.map((m) => rel.get(m)!.x + (sizes.get(m)?.width ?? data.get(m)!.width)));
    const h = Math.max(...members.map((m) => rel.get(m)!.y + (sizes.get(m)?.height ?? data.get(m)!.height)));
    const branchRows = Math.max(1, starts.length + 1) * CONTAINER.branchRow;
    sizes.set(id, {
      width: Math.max(CONTAINER.minWidth, CONTAINER.handleColumn + w + CONTAINER.padRight),
      height: CONTAINER.header + CONTAINER.padTop + Math.max(h, branchRows) + CONTAINER.padBottom,
    });
  }

  const top = task.nodes.filter((n) => !parentOf.has(n.id)).map((n) => n.id as string);
  const topPos = await layoutRegion(top);
  const result = new Map<string, { x: number; y: number }>();
  const place = (id: string, at: { x: number; y: number }) => {
    result.set(id, { x: Math.round(at.x), y: Math.round(at.y) });
    const rel = inner.get(id);
    if (!rel) return;
    const origin = { x: at.x + CONTAINER.handleColumn, y: at.y + CONTAINER.header + CONTAINER.padTop };
    for (const [m, p] of rel) place(m, { x: origin.x + p.x, y: origin.y + p.y });
  };
  const margin = 40;
  for (const id of top) {
    const p = topPos.get(id)!;
    place(id, { x: p.x + margin, y: p.y + margin });
  }
  return result;
}

/**
 * The layout of a task as its file holds it (the server's layout thread runs this): positions by
 * node id, or the file's problems.
 */
export async function layoutOfFile(
  data: TaskFileData,
): Promise<
  { ok: true; positions: Map<string, { x: number; y: number }> } | { ok: false; issues: readonly CoreIssue[] }
> {
  const parsed = fromFileData(data);
  return parsed.ok ? { ok: true, positions: await layoutTask(parsed.task) } : parsed;
}
