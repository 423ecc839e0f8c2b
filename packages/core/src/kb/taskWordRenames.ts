/**
 * A task's words follow its renames. `vocabulary.yaml` keeps a task's spoken phrases under the
 * task's id and its nodes' texts in further languages under the nodes' ids (`tasks.<task>.say.<node>`).
 * A planner who renames a task or a node in the editor means the same task and the same node: their
 * translations must move with them, or the worker hears the source language again and the Wörter
 * tab shows a translation of nothing.
 */

/** What one save renamed: the task itself (`to`), and its nodes, all at once (`from` → `to`). */
export interface TaskRename {
  readonly task: string;
  readonly to?: string;
  readonly nodes?: readonly { readonly from: string; readonly to: string }[];
}

export interface FollowedRenames {
  /** The vocabulary file's data with the words under their new ids. */
  readonly data: Record<string, unknown>;
  /** What moved, as `tasks.<task>` or `tasks.<task>.say.<node>` → the new id, for the planner to read. */
  readonly moved: readonly { readonly from: string; readonly to: string }[];
}

type Data = Record<string, unknown>;

const isMap = (v: unknown): v is Data => v !== null && typeof v === 'object' && !Array.isArray(v);

/** The same keys and values in the same order, `rename` applied to the keys (a renamed key keeps its place). */
function renameKeys(map: Data, rename: (key: string) => string): Data {
  const out: Data = {};
  for (const [k, v] of Object.entries(map)) {
    const to = rename(k);
    // A renamed key wins over a stale one of that name (words of a node deleted before): they are
    // the words of the node that now has the name.
    if (to === k && Object.hasOwn(out, k)) continue;
    out[to] = v;
  }
  return out;
}

/**
 * The vocabulary file's data (as parsed from `vocabulary.yaml`) with the task's words moved to its
 * new ids; `undefined` when none of its words moves. Node renames apply at once, as a mapping
 * (a ↔ b swaps their texts); a node renamed to an id whose words are still in the file (a node
 * deleted before) takes that id's place.
 */
export function followTaskRenames(file: unknown, rename: TaskRename): FollowedRenames | undefined {
  if (!isMap(file) || !isMap(file['tasks'])) return undefined;
  const tasks = file['tasks'];
  const words = tasks[rename.task];
  if (!isMap(words)) return undefined;
  const moved: { from: string; to: string }[] = [];
  const byNode = new Map((rename.nodes ?? []).filter((n) => n.from !== n.to).map((n) => [n.from, n.to]));
  let next: Data = words;
  if (byNode.size && isMap(words['say'])) {
    const say = words['say'];
    const carried = Object.keys(say).filter((k) => byNode.has(k));
    if (carried.length) {
      next = { ...words, say: renameKeys(say, (k) => byNode.get(k) ?? k) };
      for (const k of carried)
        moved.push({ from: `tasks.${rename.task}.say.${k}`, to: `tasks.${rename.task}.say.${byNode.get(k)}` });
    }
  }
  const taskTo = rename.to !== undefined && rename.to !== rename.task ? rename.to : undefined;
  if (taskTo !== undefined) moved.push({ from: `tasks.${rename.task}`, to: `tasks.${taskTo}` });
  if (!moved.length) return undefined;
  const renamedTasks = renameKeys(tasks, (k) => (k === rename.task && taskTo !== undefined ? taskTo : k));
  renamedTasks[taskTo ?? rename.task] = next;
  return { data: { ...file, tasks: renamedTasks }, moved };
}
