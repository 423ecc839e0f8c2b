import type express from 'express';
import { dialogueExpectsAnswer, dialogueStep, entryOf, initialDialogueState, type DialogueState, type EntryNode, type UtteranceRecord } from '@skillflow/core';
import { buildCorpora, corpusLanguages } from '@skillflow/nlu-export';
import type { AppContext } from './context.ts';
import { AdoptBody, bodyOf, DialogueMessage, FeedbackBody, valid } from './bodies.ts';
import { HttpError } from './errors.ts';
import { authOf, type Principal } from './auth.ts';
import { limiter, type RateLimits } from './rateLimits.ts';

/** Conversations kept at once (a voice tab each); the oldest is forgotten first. */
export const MAX_SESSIONS = 1000;
/** Utterance records kept for learning from use; the oldest go first, so memory stays bounded. */
export const MAX_RECORDS = 5000;
/** Sentences one task may have per language; adopting more is refused (the corpus and the file stay bounded). */
export const MAX_SENTENCES_PER_LANGUAGE = 200;

/**
 * The dialogue over HTTP (thesis §5.2): each utterance goes through the NLU engine and the pure
 * dialogue state machine of core; `start_task` effects become task runs of the executor, and the
 * utterance records (parse, outcome, feedback) are kept so misunderstood sentences can be found.
 * One turn, for HTTP and the WebSocket alike: `message` is `{text, lang}`, checked here.
 */
export type DialogueTurn = (who: Principal | null, session: string, message: unknown) => Promise<object>;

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
    if (!found) throw new HttpError(400, 'unknown_language', `'lang' must be one of ${languages.join(', ')} (the languages of this scenario), got '${lang}'`);
    return found;
  };
}

/** Bounded insertion-ordered map: setting a new key past `max` drops the oldest. */
function bounded<K, V>(max: number): Map<K, V> {
  const m = new Map<K, V>();
  const set = m.set.bind(m);
  m.set = (k: K, v: V) => {
    if (!m.has(k) && m.size >= max) m.delete(m.keys().next().value as K);
    return set(k, v);
  };
  return m;
}

export function mountDialogue(app: express.Express, ctx: AppContext, limits: RateLimits): DialogueTurn {
  const states = bounded<string, DialogueState>(MAX_SESSIONS);
  const records = bounded<string, UtteranceRecord>(MAX_RECORDS);
  const scenarioLang = languageCheck(ctx.library);
  // With sign-in on, each user's sessions are their own: another worker cannot speak into them.
  const sessionKey = (who: Principal | null, session: string) => (who?.user ? `${who.user}\u0000${session}` : session);

  const turn: DialogueTurn = async (who, session, message) => {
    const { text, lang: asked } = valid(DialogueMessage, message);
    const lang = scenarioLang(asked);
    const key = sessionKey(who, session);
    const state = states.get(key) ?? initialDialogueState(lang === 'de' ? 'de' : 'en');
    const parse = await ctx.nlu.parse(text, lang);
    const input = dialogueExpectsAnswer(state) ? { kind: 'answer' as const, text, lang, parse } : { kind: 'utterance' as const, text, lang, parse };
    const result = dialogueStep(state, input, { kb: ctx.kb, library: ctx.library });
    states.set(key, result.state);
    const started: { run: string | null; task: string; args: Record<string, unknown> }[] = [];
    for (const effect of result.effects) {
      if (effect.kind === 'start_task') {
        const run = ctx.executor?.submit({ task: effect.task, args: effect.args }, { by: who?.user ?? null });
        started.push({ run: run?.id ?? null, task: effect.task, args: { ...effect.args } });
      } else records.set(`${key}:${effect.record.request}`, effect.record);
    }
    return { replies: result.replies, phase: result.state.phase, started, parse };
  };

  const dialogueLimit = limiter(limits.dialoguePerMinute, 'dialogue');
  app.post('/api/dialogue/:session/utterance', dialogueLimit, async (req, res) => {
    res.json(await turn(authOf(req) ?? null, req.params['session']!, req.body));
  });

  app.post('/api/dialogue/:session/feedback', dialogueLimit, (req, res) => {
    const key = sessionKey(authOf(req) ?? null, req.params['session']!);
    const state = states.get(key);
    if (!state) throw new HttpError(404, 'unknown_session', `no dialogue session '${req.params['session']!.slice(0, 200)}'`);
    const { correct } = bodyOf(FeedbackBody, req);
    const result = dialogueStep(state, { kind: 'feedback', correct }, { kb: ctx.kb, library: ctx.library });
    states.set(key, result.state);
    for (const effect of result.effects) if (effect.kind === 'record_utterance') records.set(`${key}:${effect.record.request}`, effect.record);
    res.json({ replies: result.replies, phase: result.state.phase });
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
    if (/[{}[\]]/.test(text)) throw new HttpError(400, 'bad_request', "'text' must not contain { } [ ]: they mark parameters and entities in sentences");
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
    const spans = b.entities ?? (await ctx.nlu.parse(text, lang)).entities.map((e) => ({ start: e.start, end: e.end, entity: e.entity }));
    const store = ctx.libraryServices?.store;
    if (!store) throw new HttpError(503, 'no_library', 'this server cannot save task files');
    for (let attempt = 0; ; attempt++) {
      const entry = callableEntry();
      const sentence = annotate(text, spans, entry, taskId);
      const existing = entry.sentences[lang] ?? [];
      if (existing.includes(sentence)) return void res.json({ task: taskId, lang, sentence, added: false });
      if (existing.length >= MAX_SENTENCES_PER_LANGUAGE) throw new HttpError(409, 'too_many_sentences', `'${taskId}' already has ${existing.length} ${lang} sentences, the most one task may have`);
      const snapshot = store.get(taskId);
      const data = structuredClone(snapshot.data) as { nodes?: Record<string, { sentences?: Record<string, string[]> }> };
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
    const onlyProblems = req.query['problems'] === 'true';
    const list = [...records.values()].filter((r) => !onlyProblems || r.outcome !== 'started' || r.feedback === false);
    res.json(list);
  });
  return turn;
}

/** The utterance as a sentence template: each entity span becomes the first free parameter of its kind (objects → object parameters …). */
function annotate(text: string, spans: readonly { start: number; end: number; entity: string }[], entry: EntryNode, taskId: string): string {
  const kindOf = (p: EntryNode['parameters'][number]) => (p.type === 'object' || p.type === 'location' || p.type === 'number' ? p.type : p.name);
  const used = new Set<string>();
  const placed: { start: number; end: number; name: string }[] = [];
  let lastEnd = 0;
  for (const span of [...spans].sort((x, y) => x.start - y.start)) {
    if (span.start < lastEnd) throw new HttpError(422, 'unplaceable_entity', `entities overlap at ${span.start}`);
    const p = entry.parameters.find((q) => !used.has(q.name) && (kindOf(q) === span.entity || q.name === span.entity));
    if (!p || span.start < 0 || span.end > text.length || span.start >= span.end) throw new HttpError(422, 'unplaceable_entity', `no free parameter of '${taskId}' takes a '${span.entity}' (at ${span.start}–${span.end})`);
    used.add(p.name);
    placed.push({ start: span.start, end: span.end, name: p.name });
    lastEnd = span.end;
  }
  let sentence = text;
  for (const p of [...placed].sort((x, y) => y.start - x.start)) sentence = `${sentence.slice(0, p.start)}{${p.name}}${sentence.slice(p.end)}`;
  return sentence.trim();
}
