import { randomBytes } from 'node:crypto';
import { type FileHandle, link, open, rename, rm } from 'node:fs/promises';
import { basename, dirname, join } from 'node:path';

/**
 * Writes `text` to `path` so that a reader (another editor, the file watcher, a crash) sees either
 * the old file or the new one, never half of it: a temporary file in the same folder (a rename
 * across file systems would not be atomic), flushed to disk, then renamed over the target, then
 * the folder flushed so the rename itself survives a power cut.
 *
 * With `exclusive`, an existing target is an error (`EEXIST`): creating a task must not replace a
 * file someone just wrote.
 */
export async function writeFileAtomic(
  path: string,
  text: string,
  options: { exclusive?: boolean } = {},
): Promise<void> {
  // Dot-prefixed, so that the library watcher and `ls` pass over it.
  const temp = join(dirname(path), `.${basename(path)}.${process.pid}.${randomBytes(6).toString('hex')}.tmp`);
  const file = await open(temp, 'wx', 0o644);
  try {
    await file.writeFile(text, 'utf8');
    await file.sync();
  } catch (e) {
    await file.close();
    await rm(temp, { force: true });
    throw e;
  }
  await file.close();
  try {
    // A hard link fails with EEXIST instead of replacing, in one step; rename replaces.
    if (options.exclusive) await link(temp, path);
    else await rename(temp, path);
  } finally {
    await rm(temp, { force: true });
  }
  await syncFolder(dirname(path));
}

/** Removes a file and flushes its folder. */
export async function removeFileDurably(path: string): Promise<void> {
  await rm(path);
  await syncFolder(dirname(path));
}

async function syncFolder(folder: string): Promise<void> {
  let handle: FileHandle | undefined;
  try {
    handle = await open(folder, 'r');
    await handle.sync();
  } catch {
    // Some platforms cannot open or flush a directory; the file itself is flushed already.
  } finally {
    await handle?.close();
  }
}
