import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { watchModelFolder } from './libraryWatcher.ts';

describe('watching a model folder', () => {
  it('reports a file written, and one emptied on purpose (after a second look), each with what it holds then', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skillflow-watch-'));
    const seen: string[] = [];
    let told: (() => void) | undefined;
    const w = watchModelFolder(
      dir,
      (name) => {
        seen.push(`${name}: ${JSON.stringify(readFileSync(join(dir, name), 'utf8'))}`);
        told?.();
      },
      { settleMs: 20 },
    );
    try {
      const next = () => new Promise<void>((resolve) => (told = resolve));
      let reported = next();
      writeFileSync(join(dir, 'a.yaml'), 'id: a\n');
      await reported;
      reported = next();
      writeFileSync(join(dir, 'a.yaml'), '');
      await reported;
      expect(seen).toEqual(['a.yaml: "id: a\\n"', 'a.yaml: ""']);
    } finally {
      w.close();
    }
  });
});
