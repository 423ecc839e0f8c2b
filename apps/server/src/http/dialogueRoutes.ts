import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import type express from 'express';
import { entryOf, loadTaskFile, saveTaskFile, validateTask, type EntryNode } from '@skillflow/core';
import { buildCorpora } from '@skillflow/nlu-export';
import { DialogueSessions } from '../dialogue/sessions.ts';
import type { AppContext } from './context.ts';

/**
 * The dialogue over HTTP (thesis §5.2): each utterance goes through the NLU engine and the pure
 * dialogue state machine of core (apps/server/src/dialogue/sessions.ts); `start_task` effects become
 * task runs of the executor, whose events the session then hears. What the system says between
 * turns (status speech, the worker's own steps) is in the session's transcript and pushed to its
 * WebSocket (`/api/dialogue/ws`).
 */
export function mountDialogue(app: express.Express, ctx: AppContext, fail: (status: number, code: string, message: string) => never): DialogueSessions {
  const sessions = ctx.dialogue ?? new DialogueSessions({ kb: ctx.kb, library: ctx.library, nlu: ctx.nlu });
  if (!ctx.dialogue && ctx.executor) sessions.attach(ctx.executor);
  const sessionId = (req: express.Request) => {
    const id = String(req.params['session']);
    if (id.length > 200) fail(400, 'bad_request', 'a session id has at most 200 characters');
    return id;
  };

  app.post('/api/dialogue/:session/utterance', async (req, res) => {
    const b = req.body as Record<string, unknown> | undefined;
    const text = b?.['text'];
    if (typeof text !== 'string' || text.length === 0 || text.length > 2000) fail(400, 'bad_request', "'text' must be a non-empty string of at most 2000 characters");
    res.json(await sessions.turn(sessionId(req), text as string, typeof b?.['lang'] === 'string' ? (b['lang'] as string) : 'en'));
  });

  app.post('/api/dialogue/:session/feedback', (req, res) => {
    const session = sessionId(req);
    const correct = (req.body as Record<string, unknown> | undefined)?.['correct'];
    if (!sessions.has(session)) fail(404, 'unknown_session', `no dialogue session '${session}'`);
    if (typeof correct !== 'boolean') fail(400, 'bad_request', "'correct' must be true or false");
    res.json(sessions.feedback(session, correct as boolean));
  });

  // What the session heard and said, from a transcript position on (a tab that reconnects misses nothing).
  app.get('/api/dialogue/:session/transcript', (req, res) => {
    const session = sessionId(req);
    const after = Number(req.query['after'] ?? 0);
    if (!Number.isInteger(after) || after < 0) fail(400, 'bad_request', "'after' must be a transcript position (a whole number ≥ 0)");
    const t = sessions.transcript(session, after);
    if (!t) fail(404, 'unknown_session', `no dialogue session '${session}'`);
    res.json(t);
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
    res.json(sessions.records(req.query['problems'] === 'true'));
  });
  return sessions;
}
