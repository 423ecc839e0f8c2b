// Every bundled task survives the editor's wire format, and validates the same unsaved as saved.
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { loadTaskFile, taskFromFileData, taskToFileData, validateTask, validateTaskGraph } from '@skillflow/core';
import { loadScenarioDir } from '../src/scenario.ts';
import { REPO } from './helpers.ts';

describe.each(['mrk40', 'workshop'])('the %s tasks as file data', (scenario) => {
  const dir = join(REPO, 'models', scenario);
  const loaded = loadScenarioDir(dir);
  if (!loaded.ok) throw new Error(JSON.stringify(loaded.issues));
  const { library, kb } = loaded.value;
  for (const name of readdirSync(join(dir, 'tasks')).filter((f) => f.endsWith('.yaml'))) {
    it(`${name}: JSON over the wire gives back the same task, and it validates as in the library`, () => {
      const r = loadTaskFile({ path: name, text: readFileSync(join(dir, 'tasks', name), 'utf8') });
      if (!r.ok) throw new Error(JSON.stringify(r.issues));
      const back = taskFromFileData(JSON.parse(JSON.stringify(taskToFileData(r.value.task))));
      expect(back).toEqual({ ok: true, value: r.value.task });
      const strip = (i: { file?: string; line?: number }) => ({ ...i, file: undefined, line: undefined });
      expect(validateTaskGraph(r.value.task, { library, kb }).map(strip)).toEqual(
        validateTask(r.value.task.id, library, kb).map(strip),
      );
    });
  }
});
