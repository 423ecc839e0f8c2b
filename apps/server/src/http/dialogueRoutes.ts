import type express from 'express';
import { entryOf, type EntryNode } from '@skillflow/core';
import { buildCorpora, corpusLanguages } from '@skillflow/nlu-export';
import type { AppContext } from './context.ts';
import { DialogueSessions, type SpeechPush } from '../dialogue/sessions.ts';
import { AdoptBody, bodyOf, DialogueMessage, FeedbackBody, valid } from './bodies.ts';
import { HttpError } from './errors.ts';
import { authOf, type Principal } from './auth.ts';
import { limiter, type RateLimits } from './rateLimits.ts';

/** Bounds of the sessions' memory (kept by apps/server/src/dialogue/sessions.ts). */
export { MAX_RECORDS, MAX_SESSIONS } from '../dialogue/sessions.ts';
/** Sentences one task may have per language; adopting more is refused (the corpus and the file stay bounded). */
export const MAX_SENTENCES_PER_LANGUAGE = 200;

/**
 * A language the scenario has sentences in, as a client may name it (`de`, `de-DE`); none given =
 * English if the scenario has it. Anything else is a 400, never a key into the task file.
 */
export function languageCheck(library: AppContext['library']): (lang: string | undefined) => string {
  const languages = corpusLanguages(library);
  const fallback = languages.includes('en') ? 'en' : (languages[0] ?? 'en');
  return (lang) => {
    if (lang === undefined) return fallback;
    const found = languages.find((l) => l === lang) ?? languages.find((l) => l === lang.split('-')[0]);
    if (!found)
      throw new HttpError(
        400,
        'unknown_language',
        `'lang' must be one of ${languages.join(', ')} (the languages of this scenario), got '${lang}'`,
      );
    return found;
  };
}

/**
 * The dialogue over HTTP (thesis §5.2): each utterance goes through the NLU engine and the pure
 * dialogue state machine of core, in a session of `DialogueSessions` (apps/server/src/dialogue),
 * which also hears the executor's events of the runs it started. What the system says between
 * turns (status speech, the worker's own steps) is in the session's transcript and pushed to its
 * WebSocket (`/api/dialogue/ws`). One turn, for HTTP and the WebSocket alike: `message` is
 * `{text, lang}`, checked here.
 */
export type DialogueTurn = (who: Principal | null, session: string, message: unknown) => Promise<object>;
/** A voice tab listening to its session between turns; returns the unsubscribe. */
export type DialogueListen = (
  who: Principal | null,
  session: string,
  lang: string | undefined,
  push: (p: SpeechPush) => void,
) => () => void;

/** The dialogue's routes; returns the turn and the listening hook the WebSocket uses. */
export function mountDialogue(
  app: express.Express,
  ctx: AppContext,
  limits: RateLimits,
): { turn: DialogueTurn; listen: DialogueListen; sessions: DialogueSessions } {
  const sessions = ctx.dialogue ?? new DialogueSessions({ kb: ctx.kb, library: ctx.library, nlu: ctx.nlu });
  if (!ctx.dialogue && ctx.executor) sessions.attach(ctx.executor);
  const scenarioLang = languageCheck(ctx.library);
  // With sign-in on, each user's sessions are their own: another worker cannot speak into them.
  const id = (who: Principal | null, session: string) => ({ user: who?.user ?? null, session: session.slice(0, 200) });

  const turn: DialogueTurn = async (who, session, message) => {
    const { text, lang: asked } = valid(DialogueMessage, message);
    return sessions.turn(id(who, session), text, scenarioLang(asked));
  };
  const listen: DialogueListen = (who, session, lang, push) => sessions.listen(id(who, session), lang, push);

  const dialogueLimit = limiter(limits.dialoguePerMinute, 'dialogue');
  app.post('/api/dialogue/:session/utterance', dialogueLimit, async (req, res) => {
    res.json(await turn(authOf(req) ?? null, String(req.params['session']), req.body));
  });

  app.post('/api/dialogue/:session/feedback', dialogueLimit, (req, res) => {
    const session = id(authOf(req) ?? null, String(req.params['session']));
    const { correct } = bodyOf(FeedbackBody, req);
    const result = sessions.feedback(session, correct);
    if (!result) throw new HttpError(404, 'unknown_session', `no dialogue session '${session.session}'`);
    res.json(result);
  });

  // What the session heard and said from a transcript position on: a tab that reconnects misses nothing.
  app.get('/api/dialogue/:session/transcript', (req, res) => {
    const session = id(authOf(req) ?? null, String(req.params['session']));
    const after = Number(req.query['after'] ?? 0);
    if (!Number.isInteger(after) || after < 0)
      throw new HttpError(400, 'bad_request', "'after' must be a transcript position (a whole number ≥ 0)");
    const t = sessions.transcript(session, after);
    if (!t) throw new HttpError(404, 'unknown_session', `no dialogue session '${session.session}'`);
    res.json(t);
  });

  /**
   * Learning from use (thesis ch. 8): adds an utterance, its entities annotated as the task's
   * parameters, to the task's sentences — in the task file — and retrains the NLU engine.
   * Entities come from the request, or from the NLU engine's parse when it gives none. The file is
   * saved through the task library (the editor's saves: validated against the whole library,
   * comments kept, written atomically, one at a time); a save that lost a race with another one is
   * made again on the newer version, so two adopts at once both land. Training runs in the NLU
   * engine's worker thread.
   */
  app.post('/api/dialogue/utterances/adopt', limiter(limits.adoptPerMinute, 'adopt'), async (req, res) => {
    const b = bodyOf(AdoptBody, req);
    const text = b.text;
    if (/[{}[\]]/.test(text))
      throw new HttpError(
        400,
        'bad_request',
        "'text' must not contain { } [ ]: they mark parameters and entities in sentences",
      );
    if (!text.trim()) throw new HttpError(400, 'bad_request', "'text' must not be blank");
    const lang = scenarioLang(b.lang);
    const taskId = b.task;
    const callableEntry = () => {
      const loaded = ctx.library.getLoaded(taskId);
      const entry = loaded ? entryOf(loaded.task) : undefined;
      if (!loaded || !entry?.callable) throw new HttpError(404, 'unknown_task', `no callable task '${taskId}'`);
      return entry;
    };
    callableEntry();
    const spans =
      b.entities ??
      (await ctx.nlu.parse(text, lang)).entities.map((e) => ({ start: e.start, end: e.end, entity: e.entity }));
    const store = ctx.libraryServices?.store;
    if (!store) throw new HttpError(503, 'no_library', 'this server cannot save task files');
    for (let attempt = 0; ; attempt++) {
      const entry = callableEntry();
      const sentence = annotate(text, spans, entry, taskId);
      const existing = entry.sentences[lang] ?? [];
      if (existing.includes(sentence)) return void res.json({ task: taskId, lang, sentence, added: false });
      if (existing.length >= MAX_SENTENCES_PER_LANGUAGE)
        throw new HttpError(
          409,
          'too_many_sentences',
          `'${taskId}' already has ${existing.length} ${lang} sentences, the most one task may have`,
        );
      const snapshot = store.get(taskId);
      const data = structuredClone(snapshot.data) as {
        nodes?: Record<string, { sentences?: Record<string, string[]> }>;
      };
      const node = data.nodes?.[entry.id];
      if (!node) throw new HttpError(409, 'task_changed', `'${taskId}' has no entry node '${entry.id}' any more`);
      node.sentences = { ...node.sentences, [lang]: [...(node.sentences?.[lang] ?? []), sentence] };
      try {
        await store.save(taskId, snapshot.version, data);
      } catch (e) {
        // Someone saved the task in between (the editor, another adopt): do it again on theirs.
        if (e instanceof HttpError && e.code === 'version_mismatch' && attempt < 5) continue;
        if (e instanceof HttpError && e.status === 422) throw new HttpError(422, 'invalid_sentence', e.message);
        throw e;
      }
      await (ctx.retrainNlu ? ctx.retrainNlu() : ctx.nlu.train(buildCorpora(ctx.kb, ctx.library)));
      return void res.json({ task: taskId, lang, sentence, added: true });
    }
  });

  // Learning from use (thesis ch. 8): what was said, how it was understood, and how it ended.
  app.get('/api/dialogue/utterances', (req, res) => {
    res.json(sessions.records(req.query['problems'] === 'true'));
  });
  return { turn, listen, sessions };
}

/** The utterance as a sentence template: each entity span becomes the first free parameter of its kind (objects → object parameters …). */
function annotate(
  text: string,
  spans: readonly { start: number; end: number; entity: string }[],
  entry: EntryNode,
  taskId: string,
): string {
  const kindOf = (p: EntryNode['parameters'][number]) =>
    p.type === 'object' || p.type === 'location' || p.type === 'number' ? p.type : p.name;
  const used = new Set<string>();
  const placed: { start: number; end: number; name: string }[] = [];
  let lastEnd = 0;
  for (const span of [...spans].sort((x, y) => x.start - y.start)) {
    if (span.start < lastEnd) throw new HttpError(422, 'unplaceable_entity', `entities overlap at ${span.start}`);
    const p = entry.parameters.find((q) => !used.has(q.name) && (kindOf(q) === span.entity || q.name === span.entity));
    if (!p || span.start < 0 || span.end > text.length || span.start >= span.end)
      throw new HttpError(
        422,
        'unplaceable_entity',
        `no free parameter of '${taskId}' takes a '${span.entity}' (at ${span.start}–${span.end})`,
      );
    used.add(p.name);
    placed.push({ start: span.start, end: span.end, name: p.name });
    lastEnd = span.end;
  }
  let sentence = text;
  for (const p of [...placed].sort((x, y) => y.start - x.start))
    sentence = `${sentence.slice(0, p.start)}{${p.name}}${sentence.slice(p.end)}`;
  return sentence.trim();
}
