import type { TaskIssue } from '@skillflow/core';
import { edgeId, type NodeMarks } from '../canvas/toFlow.ts';

/** A problem as the editor shows it: on the canvas and in the problems panel. */
export interface Problem {
  readonly id: string;
  readonly source: 'task' | 'fleet';
  readonly severity: 'error' | 'warning';
  readonly code: string;
  readonly message: string;
  readonly node?: string;
  /** The faulty transition, as the canvas names edges (`source:handle`). */
  readonly edge?: string;
  /** The node the faulty transition leaves, and its handle. */
  readonly edgeSource?: string;
  readonly handle?: string;
  readonly path?: readonly (string | number)[];
}

/** Core's validation issues of the working copy (the same checks the server runs) as the editor shows them. */
export function taskProblems(issues: readonly TaskIssue[]): Problem[] {
  return issues.map((i, k) => ({
    id: `task:${k}:${i.code}:${i.node ?? ''}:${(i.path ?? []).join('.')}`,
    source: 'task',
    severity: i.severity === 'warning' ? 'warning' : 'error',
    code: i.code,
    // The panel and the node show which node it is; the message need not repeat it.
    message:
      i.node && i.message.startsWith(`node '${i.node}': `) ? i.message.slice(`node '${i.node}': `.length) : i.message,
    ...(i.node ? { node: i.node } : {}),
    ...(i.edge ? { edge: edgeId(i.edge.source, i.edge.handle), edgeSource: i.edge.source, handle: i.edge.handle } : {}),
    ...(i.path ? { path: i.path } : {}),
  }));
}

/** Problems grouped per node for the canvas marks; edge problems also mark their handle. */
export function marksOf(problems: readonly Problem[]): { nodes: Map<string, NodeMarks>; edges: Set<string> } {
  const nodes = new Map<string, { errors: string[]; warnings: string[]; handles: Set<string> }>();
  const edges = new Set<string>();
  for (const p of problems) {
    const owner = p.node ?? p.edgeSource;
    if (p.edge) edges.add(p.edge);
    if (!owner) continue;
    let m = nodes.get(owner);
    if (!m) {
      m = { errors: [], warnings: [], handles: new Set() };
      nodes.set(owner, m);
    }
    (p.severity === 'error' ? m.errors : m.warnings).push(p.message);
    if (p.handle) m.handles.add(p.handle);
  }
  return { nodes, edges };
}
