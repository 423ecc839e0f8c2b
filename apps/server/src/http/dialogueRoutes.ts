import type express from 'express';
import { dialogueExpectsAnswer, dialogueStep, initialDialogueState, type DialogueState, type UtteranceRecord } from '@skillflow/core';
import type { AppContext } from './app.ts';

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
export function mountDialogue(app: express.Express, ctx: AppContext, fail: (status: number, code: string, message: string) => never): void {
  const sessions: DialogueSessions = { states: new Map(), records: new Map() };

  app.post('/api/dialogue/:session/utterance', async (req, res) => {
    const session = req.params['session']!;
    const b = req.body as Record<string, unknown> | undefined;
    const text = b?.['text'];
    if (typeof text !== 'string' || text.length === 0 || text.length > 2000) fail(400, 'bad_request', "'text' must be a non-empty string of at most 2000 characters");
    const lang = typeof b?.['lang'] === 'string' ? (b['lang'] as string) : 'en';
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
    res.json({ replies: result.replies, phase: result.state.phase, started, parse });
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

  // Learning from use (thesis ch. 8): what was said, how it was understood, and how it ended.
  app.get('/api/dialogue/utterances', (req, res) => {
    const onlyProblems = req.query['problems'] === 'true';
    const list = [...sessions.records.values()].filter((r) => !onlyProblems || r.outcome !== 'started' || r.feedback === false);
    res.json(list);
  });
}
