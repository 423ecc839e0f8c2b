import type { TaskNode } from '../model.ts';
import type { FieldPath } from './types.ts';

/** The value at a field descriptor's `path` in a node; undefined when it is not set. */
export function readNodeField(node: TaskNode, path: FieldPath): unknown {
  let v: unknown = node;
  for (const key of path) {
    if (v === null || typeof v !== 'object' || !Object.hasOwn(v, key)) return undefined;
    v = (v as Record<string | number, unknown>)[key];
  }
  return v;
}

/**
 * A copy of `node` with the value at `path` replaced (undefined removes an optional field); the
 * node itself is not changed. The editor writes inspector input with it, as a `node_update`.
 */
export function writeNodeField<N extends TaskNode>(node: N, path: FieldPath, value: unknown): N {
  if (path.length === 0) throw new Error('writeNodeField: empty path');
  if (path[0] === 'id' || path[0] === 'type')
    throw new Error(`writeNodeField: '${String(path[0])}' cannot be edited as a field`);
  return write(node, path, value) as N;
}

function write(container: unknown, path: FieldPath, value: unknown): unknown {
  const [key, ...rest] = path as [string | number, ...(string | number)[]];
  const inner =
    container !== null && typeof container === 'object' && Object.hasOwn(container, key)
      ? (container as Record<string | number, unknown>)[key]
      : undefined;
  const next = rest.length === 0 ? value : write(inner ?? (typeof rest[0] === 'number' ? [] : {}), rest, value);
  if (Array.isArray(container)) {
    const copy = [...container];
    if (next === undefined) copy.splice(key as number, 1);
    else copy[key as number] = next;
    return copy;
  }
  const copy: Record<string | number, unknown> = { ...(container as object) };
  if (next === undefined) delete copy[key];
  else copy[key] = next;
  return copy;
}
