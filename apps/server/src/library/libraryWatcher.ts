import { watch, type FSWatcher } from 'node:fs';
import { stat } from 'node:fs/promises';
import { join } from 'node:path';

/**
 * Watches a model folder — the tasks folder, or the scenario folder with its KB files — and
 * reports each YAML file that changed, was added or removed, once
 * things have settled: editors save in bursts (truncate + write, several `change` events) or
 * replace the file by renaming a new one over it (the name is briefly gone), so a name is reported
 * `settleMs` after its last event, and a name that is missing or empty then is looked at once more
 * before it counts as removed or emptied. What changed is for `onChange` to find out (it reads the file).
 */
export function watchModelFolder(
  dir: string,
  onChange: (name: string) => void,
  options: { settleMs?: number; log?: (line: string) => void } = {},
): { close(): void } {
  const settleMs = options.settleMs ?? 60;
  const timers = new Map<string, NodeJS.Timeout>();
  let watcher: FSWatcher | undefined;
  let closed = false;

  const settle = (name: string, secondLook: boolean) => {
    clearTimeout(timers.get(name));
    timers.set(
      name,
      setTimeout(() => {
        timers.delete(name);
        if (closed) return;
        stat(join(dir, name)).then(
          // An empty file is most likely one being written (truncated, its text not yet there, on a
          // busy machine longer than `settleMs`): looked at once more before it counts.
          (s) => (s.size === 0 && !secondLook ? settle(name, true) : onChange(name)),
          () => (secondLook ? onChange(name) : settle(name, true)),
        );
      }, settleMs),
    );
  };

  try {
    watcher = watch(dir, { persistent: false }, (_event, name) => {
      if (typeof name !== 'string' || !/^[^.].*\.ya?ml$/.test(name)) return;
      settle(name, false);
    });
    watcher.on('error', (e) => options.log?.(`folder watcher (${dir}): ${e.message}`));
  } catch (e) {
    options.log?.(`cannot watch ${dir} for changes: ${(e as Error).message}`);
  }
  return {
    close() {
      closed = true;
      for (const t of timers.values()) clearTimeout(t);
      timers.clear();
      watcher?.close();
    },
  };
}
