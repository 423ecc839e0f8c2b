import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import type express from 'express';
import { dialogueExpectsAnswer, dialogueStep, entryOf, initialDialogueState, loadTaskFile, saveTaskFile, validateTask, type DialogueState, type EntryNode, type UtteranceRecord } from '@skillflow/core';
import { buildCorpora } from '@skillflow/nlu-export';
import type { AppContext } from './context.ts';

/** One conversation per session id (a worker's voice tab), and the utterance records for learning. */
interface DialogueSessions {
  readonly states: Map<string, DialogueState>;
  readonly records: Map<string, UtteranceRecord>;
}

const MAX_SESSIONS = 1000;

/**
 * The dialogue over HTTP (thesis §5.2): each utterance goes through the NLU engine and the pure
 * dialogue state machine of core; `start_task` effects become task runs of the executor, and the
 * utterance records (parse, outcome, feedback) are kept so misunderstood sentences can be found.
 */
export type DialogueTurn = (session: string, text: unknown, lang: unknown) => Promise<object>;

export function mountDialogue(app: express.Express, ctx: AppContext, fail: (status: number, code: string, message: string) => never): DialogueTurn {
  const sessions: DialogueSessions = { states: new Map(), records: new Map() };

  /** One turn of a session, for HTTP and the WebSocket alike. */
  const turn: DialogueTurn = async (session, text, langIn) => {
    if (typeof text !== 'string' || text.length === 0 || text.length > 2000) fail(400, 'bad_request', "'text' must be a non-empty string of at most 2000 characters");
    const lang = typeof langIn === 'string' ? langIn : 'en';
    if (!sessions.states.has(session) && sessions.states.size >= MAX_SESSIONS) sessions.states.delete(sessions.states.keys().next().value!);
    const state = sessions.states.get(session) ?? initialDialogueState(lang === 'de' ? 'de' : 'en');
    const parse = await ctx.nlu.parse(text as string, lang);
    const input = dialogueExpectsAnswer(state) ? { kind: 'answer' as const, text: text as string, lang, parse } : { kind: 'utterance' as const, text: text as string, lang, parse };
    const result = dialogueStep(state, input, { kb: ctx.kb, library: ctx.library });
    sessions.states.set(session, result.state);
    const started: { run: string | null; task: string; args: Record<string, unknown> }[] = [];
    for (const effect of result.effects) {
      if (effect.kind === 'start_task') {
        const run = ctx.executor?.submit({ task: effect.task, args: effect.args });
        started.push({ run: run?.id ?? null, task: effect.task, args: { ...effect.args } });
      } else sessions.records.set(`${session}:${effect.record.request}`, effect.record);
    }
    return { replies: result.replies, phase: result.state.phase, started, parse };
  };

  app.post('/api/dialogue/:session/utterance', async (req, res) => {
    const b = req.body as Record<string, unknown> | undefined;
    res.json(await turn(req.params['session']!, b?.['text'], b?.['lang']));
  });

  app.post('/api/dialogue/:session/feedback', (req, res) => {
    const session = req.params['session']!;
    const state = sessions.states.get(session);
    if (!state) fail(404, 'unknown_session', `no dialogue session '${session}'`);
    const correct = (req.body as Record<string, unknown> | undefined)?.['correct'];
    if (typeof correct !== 'boolean') fail(400, 'bad_request', "'correct' must be true or false");
    const result = dialogueStep(state!, { kind: 'feedback', correct: correct as boolean }, { kb: ctx.kb, library: ctx.library });
    sessions.states.set(session, result.state);
    for (const effect of result.effects) if (effect.kind === 'record_utterance') sessions.records.set(`${session}:${effect.record.request}`, effect.record);
    res.json({ replies: result.replies, phase: result.state.phase });
  });

  /**
   * Learning from use (thesis ch. 8): adds an utterance, its entities annotated as the task's
   * parameters, to the task's sentences — in the task file — and retrains the NLU engine.
   * Entities come from the request, or from the NLU engine's parse when it gives none.
   */
  app.post('/api/dialogue/utterances/adopt', async (req, res) => {
    const b = req.body as Record<string, unknown> | undefined;
    const text = b?.['text'];
    const taskId = b?.['task'];
    const lang = typeof b?.['lang'] === 'string' ? (b['lang'] as string) : 'en';
    if (typeof text !== 'string' || !text.trim() || text.length > 500) fail(400, 'bad_request', "'text' must be a non-empty string of at most 500 characters");
    if (typeof taskId !== 'string') fail(400, 'bad_request', "'task' must be a task id");
    const loaded = ctx.library.getLoaded(taskId as string);
    const entry = loaded ? entryOf(loaded.task) : undefined;
    if (!loaded || !entry?.callable) fail(404, 'unknown_task', `no callable task '${taskId}'`);
    const given = b?.['entities'];
    const spans = Array.isArray(given)
      ? (given as { start: number; end: number; entity: string }[])
      : (await ctx.nlu.parse(text as string, lang)).entities.map((e) => ({ start: e.start, end: e.end, entity: e.entity }));
    // Each entity fills the first parameter of its kind not yet used (objects → object parameters …).
    const kindOf = (p: EntryNode['parameters'][number]) => (p.type === 'object' || p.type === 'location' || p.type === 'number' ? p.type : p.name);
    const used = new Set<string>();
    const placed: { start: number; end: number; name: string }[] = [];
    for (const span of [...spans].sort((x, y) => x.start - y.start)) {
      const p = entry!.parameters.find((q) => !used.has(q.name) && (kindOf(q) === span.entity || q.name === span.entity));
      if (!p || span.start < 0 || span.end > (text as string).length || span.start >= span.end) fail(422, 'unplaceable_entity', `no free parameter of '${taskId}' takes a '${span.entity}' (at ${span.start}–${span.end})`);
      used.add(p!.name);
      placed.push({ start: span.start, end: span.end, name: p!.name });
    }
    let sentence = text as string;
    for (const p of [...placed].sort((x, y) => y.start - x.start)) sentence = `${sentence.slice(0, p.start)}{${p.name}}${sentence.slice(p.end)}`;
    sentence = sentence.trim();
    const existing = entry!.sentences[lang] ?? [];
    const added = !existing.includes(sentence);
    const sentences: Record<string, readonly string[]> = { ...entry!.sentences, [lang]: added ? [...existing, sentence] : existing };
    const task = { ...loaded!.task, nodes: loaded!.task.nodes.map((n) => (n.id === entry!.id ? { ...entry!, sentences } : n)) };
    const fileText = saveTaskFile(task);
    const reloaded = loadTaskFile({ path: loaded!.file, text: fileText });
    if (!reloaded.ok) fail(422, 'invalid_sentence', reloaded.issues.map((i) => i.message).join('; '));
    const previous = loaded!;
    ctx.library.replace(reloaded.ok ? reloaded.value : previous);
    const problems = validateTask(taskId as string, ctx.library, ctx.kb).filter((i) => i.severity !== 'warning');
    if (problems.length) {
      ctx.library.replace(previous);
      fail(422, 'invalid_sentence', problems.map((i) => i.message).join('; '));
    }
    if (added) {
      writeFileSync(join(ctx.scenarioDir, 'tasks', `${taskId}.yaml`), fileText);
      await ctx.nlu.train(buildCorpora(ctx.kb, ctx.library));
    }
    res.json({ task: taskId, lang, sentence, added });
  });

  // Learning from use (thesis ch. 8): what was said, how it was understood, and how it ended.
  app.get('/api/dialogue/utterances', (req, res) => {
    const onlyProblems = req.query['problems'] === 'true';
    const list = [...sessions.records.values()].filter((r) => !onlyProblems || r.outcome !== 'started' || r.feedback === false);
    res.json(list);
  });
  return turn;
}
