import type { NodeId, TaskDefinition, TaskNode } from '@skillflow/core';
import { blockOf, handlesOf } from './registry.ts';

/**
 * Which container (skill selector or parallel node) each node is drawn in. A container holds the
 * regions of its branches: every node reachable from a branch's first node without passing its
 * join (`next`). Nested blocks nest: a node belongs to the innermost block whose region holds it.
 * Faulty graphs (a branch looping back, branches sharing nodes) still get a tree: smaller regions
 * nest in larger ones, and a container is never inside itself.
 */
export interface Containment {
  /** Node id → id of the container it is drawn in (absent: top level). */
  readonly parentOf: ReadonlyMap<string, string>;
  /** Container id → its direct children, in task order. */
  readonly childrenOf: ReadonlyMap<string, readonly string[]>;
  /** Containers from the innermost out (children before parents), for bottom-up sizing. */
  readonly innerFirst: readonly string[];
}

function region(
  start: readonly NodeId[],
  stop: NodeId,
  byId: ReadonlyMap<string, TaskNode>,
  self: string,
): Set<string> {
  const seen = new Set<string>();
  const stack: string[] = start.filter((s) => s && s !== stop && s !== self);
  while (stack.length) {
    const id = stack.pop()!;
    if (seen.has(id) || id === self || id === stop) continue;
    const node = byId.get(id);
    if (!node) continue;
    seen.add(id);
    for (const h of handlesOf(node)) if (h.target && !seen.has(h.target)) stack.push(h.target);
  }
  return seen;
}

export function containment(task: TaskDefinition): Containment {
  const byId = new Map<string, TaskNode>(task.nodes.map((n) => [n.id, n]));
  const regions = new Map<string, Set<string>>();
  for (const n of task.nodes) {
    const block = blockOf(n);
    if (block) regions.set(n.id, region(block.branches, block.join, byId, n.id));
  }
  const order = [...regions.keys()].sort((a, b) => regions.get(a)!.size - regions.get(b)!.size || (a < b ? -1 : 1));
  const rank = new Map(order.map((id, i) => [id, i]));
  const parentOf = new Map<string, string>();
  for (const n of task.nodes) {
    // The innermost container holding it; a container only nests in one ranked after it.
    const own = rank.get(n.id) ?? -1;
    const holder = order.find((c) => c !== n.id && rank.get(c)! > own && regions.get(c)!.has(n.id));
    if (holder) parentOf.set(n.id, holder);
  }
  const childrenOf = new Map<string, string[]>(order.map((c) => [c, []]));
  for (const n of task.nodes) {
    const p = parentOf.get(n.id);
    if (p) childrenOf.get(p)!.push(n.id);
  }
  return { parentOf, childrenOf, innerFirst: order };
}

/** The node and, for a container, everything drawn inside it. */
export function withDescendants(id: string, c: Containment): string[] {
  const out = [id];
  for (let i = 0; i < out.length; i++) out.push(...(c.childrenOf.get(out[i]!) ?? []));
  return out;
}
