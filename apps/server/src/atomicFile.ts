import { closeSync, fsyncSync, mkdirSync, openSync, renameSync, rmSync, writeSync } from 'node:fs';
import { randomBytes } from 'node:crypto';
import { basename, dirname, join, resolve } from 'node:path';

/**
 * Writes a file so that a reader (or a crash) sees the old content or the new, never half of
 * either: the text goes to a temporary file in the same folder, is flushed to disk, and is renamed
 * over the target. `mode` applies to a file created here (credentials: 0o600).
 */
export function writeFileAtomic(path: string, text: string, options: { readonly mode?: number } = {}): void {
  mkdirSync(dirname(path), { recursive: true });
  const temp = join(dirname(path), `.${basename(path)}.${randomBytes(6).toString('hex')}.tmp`);
  const fd = openSync(temp, 'wx', options.mode ?? 0o644);
  try {
    try {
      writeSync(fd, text);
      fsyncSync(fd);
    } finally {
      closeSync(fd);
    }
  } catch (e) {
    rmSync(temp, { force: true });
    throw e;
  }
  try {
    renameSync(temp, path);
  } catch (e) {
    rmSync(temp, { force: true });
    throw e;
  }
}

const queues = new Map<string, Promise<unknown>>();

/**
 * Runs `update` for one file after every update of that file queued before it has finished, so
 * read → change → write sequences of two requests cannot interleave and lose one of them.
 */
export function serializedUpdate<T>(path: string, update: () => Promise<T> | T): Promise<T> {
  const key = resolve(path);
  const previous = queues.get(key) ?? Promise.resolve();
  const run = previous.then(update, update);
  const settled = run.then(
    () => undefined,
    () => undefined,
  );
  queues.set(key, settled);
  void settled.then(() => {
    if (queues.get(key) === settled) queues.delete(key);
  });
  return run;
}
