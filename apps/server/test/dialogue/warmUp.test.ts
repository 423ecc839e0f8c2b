// The dialogue's warm-up at server start (issue 13): it runs every callable task's first sentence
// through the real NLU engine and the dialogue, and must leave no trace a worker or the fleet
// could notice — no run started, no session, no utterance recorded for learning from use.
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { buildCorpora } from '@skillflow/nlu-export';
import { entryOf, type TaskCall } from '@skillflow/core';
import { DialogueSessions } from '../../src/dialogue/sessions.ts';
import type { Executor } from '../../src/execution/executor.ts';
import type { TaskRun } from '../../src/execution/run.ts';
import { EmbeddedNluEngine } from '../../src/nlu/embedded/index.ts';
import { loadScenarioDir } from '../../src/scenario.ts';
import { REPO } from '../helpers.ts';

let scenario: Extract<ReturnType<typeof loadScenarioDir>, { ok: true }>['value'];
let nlu: EmbeddedNluEngine;

beforeAll(async () => {
  const r = loadScenarioDir(join(REPO, 'models/mrk40'));
  if (!r.ok) throw new Error(r.issues.map((i) => i.message).join('\n'));
  scenario = r.value;
  nlu = new EmbeddedNluEngine();
  await nlu.train(buildCorpora(scenario.kb, scenario.library));
});

describe('the dialogue warm-up', () => {
  it('goes through every callable task in every language, and starts nothing, keeps nothing', async () => {
    const submitted: TaskCall[] = [];
    const executor = {
      submit(call: TaskCall): TaskRun {
        submitted.push(call);
        return { id: `run-${submitted.length}`, call, state: 'planning', steps: [], events: [] } as unknown as TaskRun;
      },
    } as unknown as Executor;
    const sessions = new DialogueSessions({ kb: scenario.kb, library: scenario.library, nlu });
    sessions.attach(executor);
    const sentences = scenario.library
      .tasks()
      .flatMap((t) => Object.values(entryOf(t)?.callable ? entryOf(t)!.sentences : {}))
      .filter((s) => s.length > 0).length;

    expect(await sessions.warmUp()).toBe(sentences);
    expect(submitted).toEqual([]);
    expect(sessions.records()).toEqual([]);
    expect(sessions.transcript({ user: null, session: 'warm-up' })).toBeUndefined();

    // A worker afterwards is understood as before: the task starts, once.
    const turn = await sessions.turn({ user: null, session: 'tab-1' }, 'check the EdelGold B-', 'en');
    expect(turn.started.map((s) => s.task)).toEqual(['inspect_object']);
    expect(submitted.map((c) => c.task)).toEqual(['inspect_object']);
  });

  it('stops when the server closes', async () => {
    const sessions = new DialogueSessions({ kb: scenario.kb, library: scenario.library, nlu });
    expect(await sessions.warmUp(() => true)).toBe(0);
  });
});
