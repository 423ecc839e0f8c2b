import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import type { SourceFile } from '@skillflow/core';
import { KB_FILES } from '../scenario.ts';

export type ScenarioFileKind = (typeof KB_FILES)[number] | 'planner';

/** The texts the server loaded its KB and planner settings from, so a browser can load the same. */
export async function readScenarioSources(
  dir: string,
  displayPath: (path: string) => string,
): Promise<Record<ScenarioFileKind, SourceFile | null>> {
  const out = {} as Record<ScenarioFileKind, SourceFile | null>;
  for (const kind of [...KB_FILES, 'planner'] as const) {
    const path = join(dir, `${kind}.yaml`);
    try {
      out[kind] = { path: displayPath(path), text: await readFile(path, 'utf8') };
    } catch (e) {
      if ((e as NodeJS.ErrnoException).code !== 'ENOENT') throw e;
      out[kind] = null;
    }
  }
  return out;
}
