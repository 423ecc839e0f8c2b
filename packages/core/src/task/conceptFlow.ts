import { parse, type Expr } from '../expr/index.ts';
import { kindOf } from './kinds/index.ts';
import type { NodeId, TaskDefinition, TaskNode } from './model.ts';

/** Per variable, the concepts an `is` test on the way made sure it has. */
export type Narrowing = ReadonlyMap<string, ReadonlySet<string>>;

/**
 * What `is` conditions tell at each node, on every way to it (thesis §4.5.6): after the `then` of
 * `object is PressableEntity` the object is one, until something assigns the variable again. A
 * forward data-flow over the graph; where ways meet, only what holds on all of them stays. Nodes
 * not reachable from `start` are absent.
 */
export function narrowingByNode(
  task: TaskDefinition,
  byId: ReadonlyMap<string, TaskNode>,
  start: NodeId,
): Map<NodeId, Narrowing> {
  const facts = new Map<NodeId, Narrowing>([[start, new Map()]]);
  const work: NodeId[] = [start];
  // Each node's fact only shrinks after its first visit, so this ends; the bound is a safety net.
  for (let budget = task.nodes.length * 64; work.length && budget > 0; budget--) {
    const id = work.pop()!;
    const node = byId.get(id);
    if (!node) continue;
    const kind = kindOf(node);
    const here = new Map(facts.get(id)!);
    for (const d of kind.declares?.(node) ?? []) here.delete(d.name);
    const guards = kind.guards?.(node) ?? [];
    for (const h of kind.handles(node)) {
      if (!h.target || !byId.has(h.target)) continue;
      const out = new Map([...here].map(([k, v]) => [k, new Set(v)]));
      for (const g of guards.filter((x) => x.handle === h.id)) {
        for (const [variable, concept] of guardFacts(g.condition, g.holds))
          out.set(variable, new Set([...(out.get(variable) ?? []), concept]));
      }
      const before = facts.get(h.target);
      const met = before === undefined ? out : meet(before, out);
      if (before === undefined || !sameFacts(before, met)) {
        facts.set(h.target, met);
        work.push(h.target);
      }
    }
  }
  return facts;
}

/** `(variable, concept)` pairs a condition guarantees when it holds (or, `holds` false, when it does not). */
export function guardFacts(condition: string, holds: boolean): [string, string][] {
  const r = parse(condition);
  return r.ok ? guardFactsOf(r.ast, holds) : [];
}

/** `guardFacts` of a parsed condition. */
export function guardFactsOf(ast: Expr, holds: boolean): [string, string][] {
  const out: [string, string][] = [];
  const visit = (e: Expr, positive: boolean): void => {
    if (e.kind === 'is' && e.subject.kind === 'variable' && e.negated !== positive)
      out.push([e.subject.name, e.concept]);
    else if (e.kind === 'unary' && e.operator === 'not') visit(e.operand, !positive);
    // `a and b` holding makes both hold; `a or b` failing makes both fail.
    else if (e.kind === 'binary' && ((positive && e.operator === 'and') || (!positive && e.operator === 'or'))) {
      visit(e.left, positive);
      visit(e.right, positive);
    }
  };
  visit(ast, holds);
  return out;
}

function meet(a: Narrowing, b: Narrowing): Narrowing {
  const out = new Map<string, Set<string>>();
  for (const [k, va] of a) {
    const vb = b.get(k);
    if (!vb) continue;
    const both = new Set([...va].filter((c) => vb.has(c)));
    if (both.size) out.set(k, both);
  }
  return out;
}

function sameFacts(a: Narrowing, b: Narrowing): boolean {
  if (a.size !== b.size) return false;
  for (const [k, va] of a) {
    const vb = b.get(k);
    if (!vb || vb.size !== va.size || [...va].some((c) => !vb.has(c))) return false;
  }
  return true;
}
