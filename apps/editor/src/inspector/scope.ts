import {
  entryOf,
  inferType,
  kindOf,
  parameterExprType,
  parseExpression,
  type ExprType,
  type TaskDefinition,
} from '@skillflow/core';

/** A variable a planner can use in the task's expressions, with its static type where known. */
export interface ScopeVariable {
  readonly name: string;
  readonly type: ExprType;
  readonly origin: 'parameter' | 'assigned';
}

/**
 * Variables in scope, flow-insensitively as validation sees them: the entry's parameters and
 * every variable a node declares (through the registry's `declares`), with their types.
 */
export function variablesInScope(task: TaskDefinition): ScopeVariable[] {
  const out = new Map<string, ScopeVariable>();
  for (const p of entryOf(task)?.parameters ?? [])
    out.set(p.name, { name: p.name, type: parameterExprType(p.type), origin: 'parameter' });
  const types = new Map<string, ExprType>([...out.values()].map((v) => [v.name, v.type]));
  for (const n of task.nodes) {
    const declares = kindOf(n).declares;
    for (const d of declares ? declares(n) : []) {
      if (out.has(d.name)) continue;
      let type: ExprType = d.type ?? 'unknown';
      if (!d.type && d.inferFrom) {
        const ast = parseExpression(d.inferFrom);
        if (ast.ok) type = inferType(ast.ast, types).type;
      }
      types.set(d.name, type);
      out.set(d.name, { name: d.name, type, origin: 'assigned' });
    }
  }
  return [...out.values()];
}
