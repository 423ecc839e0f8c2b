// The worker's own steps (issue 11), the dialogue's half, built against the runs contract
// (/work/wt/CONTRACT-runs.md): the executor announces `worker_step` events and takes
// `workerStepDone(run, step, answer?)`. Until the executor emits them, the events are given here
// exactly as the contract writes them, to the real sessions with the real NLU engine; the
// executor's side is a stand-in that records what the dialogue asks of it.
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { buildCorpora } from '@skillflow/nlu-export';
import type { TaskCall } from '@skillflow/core';
import { DialogueSessions, type SpeechPush } from '../../src/dialogue/sessions.ts';
import type { Executor } from '../../src/execution/executor.ts';
import type { ExecutionEvent, TaskRun } from '../../src/execution/run.ts';
import { EmbeddedNluEngine } from '../../src/nlu/embedded/index.ts';
import { loadScenarioDir } from '../../src/scenario.ts';
import { REPO } from '../helpers.ts';

/** What the dialogue asked of the executor. */
interface Calls {
  submitted: { call: TaskCall; origin: unknown }[];
  done: { run: string; step: string; answer?: string }[];
  cancelled: string[];
}

let sessions: DialogueSessions;
let calls: Calls;
let nlu: EmbeddedNluEngine;
let scenario: Extract<ReturnType<typeof loadScenarioDir>, { ok: true }>['value'];

beforeAll(async () => {
  const r = loadScenarioDir(join(REPO, 'models/workshop'));
  if (!r.ok) throw new Error(r.issues.map((i) => i.message).join('\n'));
  scenario = r.value;
  nlu = new EmbeddedNluEngine();
  await nlu.train(buildCorpora(scenario.kb, scenario.library));
});

function fresh(): void {
  calls = { submitted: [], done: [], cancelled: [] };
  let n = 0;
  const executor = {
    submit(call: TaskCall, origin: unknown): TaskRun {
      calls.submitted.push({ call, origin });
      const run = { id: `run-${++n}`, call, state: 'planning', steps: [], events: [] } as unknown as TaskRun;
      sessions.hear({ type: 'task_created', task: run.id, call, ...(origin as object) } as ExecutionEvent);
      return run;
    },
    cancel(run: string) {
      calls.cancelled.push(run);
      return true;
    },
    workerStepDone(run: string, step: string, answer?: string) {
      calls.done.push({ run, step, ...(answer !== undefined ? { answer } : {}) });
      return true;
    },
  } as unknown as Executor;
  sessions = new DialogueSessions({ kb: scenario.kb, library: scenario.library, nlu, workerLocation: 'Workbench' });
  sessions.attach(executor);
}

function tab(session: string, lang: string): SpeechPush[] {
  const heard: SpeechPush[] = [];
  sessions.listen({ user: null, session }, lang, (p) => heard.push(p));
  return heard;
}

const waiting = (run: string, step: string, text: unknown, extra: object = {}) =>
  ({
    type: 'worker_step',
    task: run,
    step,
    node: 'bring_part/arrived',
    text,
    state: 'waiting',
    expects: 'done',
    timeoutSeconds: 120,
    ...extra,
  }) as unknown as ExecutionEvent;

describe('worker steps through the dialogue sessions', () => {
  it('a German tab hears its step in German, says "fertig", and the executor is told which step is done', async () => {
    fresh();
    const heard = tab('bank-1', 'de');
    const turn = await sessions.turn({ user: null, session: 'bank-1' }, 'bring mir Kugel 3', 'de');
    expect(turn.started).toEqual([{ run: 'run-1', task: 'bring_part', args: { part: 'Ball 3' } }]);
    // The runs contract: the dialogue says who started the run.
    expect(calls.submitted[0]!.origin).toEqual({ by: null, startedBy: { kind: 'voice', session: 'bank-1' } });
    // The step as the executor renders it, with ids and in the model's English.
    sessions.hear(waiting('run-1', 'arrived#1', 'The Ball 3 is on the workbench.'));
    expect(heard.flatMap((p) => p.replies.map((r) => r.text))).toEqual([
      'Kugel 3 liegt auf der Werkbank. Sagen Sie „fertig“, wenn Sie so weit sind.',
    ]);
    const done = await sessions.turn({ user: null, session: 'bank-1' }, 'fertig', 'de');
    expect(done.replies.map((r) => r.text)).toEqual(['Danke, ich mache weiter.']);
    expect(calls.done).toEqual([{ run: 'run-1', step: 'arrived#1' }]);
    // The executor confirms; nothing more is said.
    sessions.hear({ ...(waiting('run-1', 'arrived#1', '') as object), state: 'done' } as unknown as ExecutionEvent);
    expect(heard).toHaveLength(1);
  });

  it('events heard soon (as the server reports them) are said after the stretch of work, in order, and before the next turn reads the session', async () => {
    fresh();
    const heard = tab('bank-1', 'de');
    await sessions.turn({ user: null, session: 'bank-1' }, 'bring mir Kugel 3', 'de');
    sessions.hearSoon(waiting('run-1', 'arrived#1', 'The Ball 3 is on the workbench.'));
    // Not yet: the run's first orders go out in this stretch.
    expect(heard).toEqual([]);
    await new Promise((r) => setImmediate(r));
    expect(heard.flatMap((p) => p.replies.map((r) => r.text))).toEqual([
      'Kugel 3 liegt auf der Werkbank. Sagen Sie „fertig“, wenn Sie so weit sind.',
    ]);
    // The step ends and another begins; the worker's "fertig" comes before the loop is free:
    // the turn hears both first, so the answer goes to the step that waits now.
    sessions.hearSoon({ ...(waiting('run-1', 'arrived#1', '') as object), state: 'done' } as unknown as ExecutionEvent);
    sessions.hearSoon(waiting('run-1', 'arrived#2', 'The Ball 3 is on the workbench.'));
    const done = await sessions.turn({ user: null, session: 'bank-1' }, 'fertig', 'de');
    expect(done.replies.map((r) => r.text)).toEqual(['Danke, ich mache weiter.']);
    expect(calls.done).toEqual([{ run: 'run-1', step: 'arrived#2' }]);
    // Said in the order the executor reported: the first step done, then the second one.
    expect(heard.map((p) => p.replies.map((r) => r.text))).toEqual([
      ['Kugel 3 liegt auf der Werkbank. Sagen Sie „fertig“, wenn Sie so weit sind.'],
      ['Danke, ich mache weiter.'],
      ['Kugel 3 liegt auf der Werkbank. Sagen Sie „fertig“, wenn Sie so weit sind.'],
    ]);
  });

  it('a step nobody confirms in time is said to wait for a decision (transfer of control)', async () => {
    fresh();
    const heard = tab('bank-2', 'en');
    await sessions.turn({ user: null, session: 'bank-2' }, 'bring me ball 4', 'en');
    sessions.hear(waiting('run-1', 'arrived#1', { en: 'Please take the Ball 4.', de: 'Bitte nehmen Sie Kugel 4.' }));
    sessions.hear({
      ...(waiting('run-1', 'arrived#1', '') as object),
      state: 'timed_out',
    } as unknown as ExecutionEvent);
    expect(heard.flatMap((p) => p.replies.map((r) => r.text))).toEqual([
      'Please take the Ball 4. Say "done" when you have finished.',
      'Nobody confirmed the step in time, so "bring Ball 4 to the workbench" waits for a decision.',
    ]);
    expect((await sessions.turn({ user: null, session: 'bank-2' }, 'done', 'en')).replies.map((r) => r.key)).toEqual([
      'worker_step_nothing',
    ]);
    expect(calls.done).toEqual([]);
  });

  it("steps of a run no voice tab started reach the tabs at the workplace; other sessions' runs stay theirs", async () => {
    fresh();
    const here = tab('bank-3', 'de');
    const other = tab('bank-4', 'en');
    // A run from the editor: its worker step goes to every tab at the workbench.
    sessions.hear({
      type: 'task_created',
      task: 'editor-run',
      call: { task: 'bring_part', args: { part: 'Ball 5' } },
      startedBy: { kind: 'editor' },
      by: null,
    } as ExecutionEvent);
    sessions.hear(
      waiting('editor-run', 's1', 'The Ball 5 is on the workbench.', { expects: 'answer', options: ['yes', 'no'] }),
    );
    expect(here.flatMap((p) => p.replies.map((r) => r.text))).toEqual([
      'Kugel 5 liegt auf der Werkbank. (yes oder no)',
    ]);
    expect(other.flatMap((p) => p.replies.map((r) => r.text))).toEqual(['The Ball 5 is on the workbench. (yes or no)']);
    const answered = await sessions.turn({ user: null, session: 'bank-4' }, 'yes', 'en');
    expect(answered.replies.map((r) => r.key)).toEqual(['worker_step_thanks']);
    expect(calls.done).toEqual([{ run: 'editor-run', step: 's1', answer: 'yes' }]);
    // A run bank-3 started is not heard by bank-4.
    await sessions.turn({ user: null, session: 'bank-3' }, 'bring mir Kugel 6', 'de');
    const before = other.length;
    sessions.hear(waiting('run-1', 'arrived#1', 'The Ball 6 is on the workbench.'));
    expect(other).toHaveLength(before);
    expect(here.at(-1)!.replies.map((r) => r.text)).toEqual([
      'Kugel 6 liegt auf der Werkbank. Sagen Sie „fertig“, wenn Sie so weit sind.',
    ]);
  });
});
