// The NLU engine in its worker thread answers exactly as the embedded engine does in-process.
import { describe, expect, it } from 'vitest';
import { fileURLToPath } from 'node:url';
import { buildCorpora } from '@skillflow/nlu-export';
import { loadScenarioDir } from '../scenario.ts';
import { EmbeddedNluEngine } from '../nlu/embedded/index.ts';
import { WorkerNluEngine } from './index.ts';

describe('WorkerNluEngine', () => {
  it('trains and parses in a worker thread with the same answers as in-process', async () => {
    const s = loadScenarioDir(fileURLToPath(new URL('../../../../models/mrk40', import.meta.url)));
    if (!s.ok) throw new Error('scenario');
    const corpora = buildCorpora(s.value.kb, s.value.library);
    const local = new EmbeddedNluEngine();
    await local.train(corpora);
    const worker = new WorkerNluEngine();
    try {
      await worker.train(corpora);
      for (const [text, lang] of [
        ['please bring me the gold housing', 'en'],
        ['bitte bring mir das goldene Gehäuse', 'de'],
        ['what a nice day', 'en'],
        ['', 'fr'],
      ] as const) {
        expect(await worker.parse(text, lang)).toEqual(local.parse(text, lang));
      }
    } finally {
      await worker.close();
    }
    await expect(worker.parse('x', 'en')).rejects.toThrow(/closed/);
  });
});
