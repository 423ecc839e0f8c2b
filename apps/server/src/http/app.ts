import express from 'express';
import { entryOf } from '@skillflow/core';
import { languageCheck, mountDialogue, type DialogueListen, type DialogueTurn } from './dialogueRoutes.ts';
import { mountLibrary } from './libraryRoutes.ts';
import { mountRuns } from './runRoutes.ts';
import { mountPlanning } from './planRoutes.ts';
import { mountExport } from './exportRoutes.ts';
import { mountLayout } from './layoutRoutes.ts';
import { mountKnowledgeFiles } from './kbRoutes.ts';
import { mountEditorAssets } from './editorAssets.ts';
import type { AppContext } from './context.ts';
import { errorHandler, HttpError } from './errors.ts';
import { bodyOf, jsonBodies, LoginBody, NoBody, ParseBody } from './bodies.ts';
import { securityHeaders } from './securityHeaders.ts';
import { accessControl } from './access.ts';
import { authOf, createAuth, setSessionCookie } from './auth.ts';
import { DEFAULT_RATE_LIMITS, limiter } from './rateLimits.ts';
import { mountSpeech } from '../speech/speechRoutes.ts';

export type { AppContext } from './context.ts';
export { HttpError } from './errors.ts';

export function createApp(ctx: AppContext): express.Express & {
  dialogueTurn: DialogueTurn;
  dialogueListen: DialogueListen;
  speechSocket?: ReturnType<typeof mountSpeech>;
} {
  const app = express();
  app.disable('x-powered-by');
  // Host and Origin first: a request from a foreign page or under a rebound name gets nothing.
  const policy = ctx.requestPolicy;
  if (policy) {
    app.use((req, _res, next) => {
      const why = policy.check(req, !['GET', 'HEAD', 'OPTIONS'].includes(req.method));
      next(why ? new HttpError(403, 'forbidden_origin', why) : undefined);
    });
  }
  app.use(securityHeaders());
  const auth = ctx.auth ?? createAuth(null);
  const limits = { ...DEFAULT_RATE_LIMITS, ...ctx.rateLimits };
  // Who is asking, and whether their role may use this route (one table: access.ts).
  app.use(
    accessControl({
      auth,
      runOwner: (id) => (ctx.executor?.get(id) ? (ctx.executor.get(id)!.startedBy.user ?? null) : undefined),
    }),
  );
  app.use(jsonBodies());

  app.get('/api/health', (_req, res) => {
    res.json({ status: 'ok', scenario: ctx.scenarioDir, warmedUp: ctx.warmedUp?.() ?? true });
  });

  // Sign-in (SECURITY.md): a session cookie for browsers; tokens need none of this.
  app.get('/api/session', (req, res) => {
    const who = authOf(req);
    if (!auth.enabled) return void res.json({ user: null, role: 'planner', auth: false });
    if (!who) throw new HttpError(401, 'unauthenticated', 'not signed in');
    res.json({ user: who.user, role: who.role, auth: true });
  });
  app.post('/api/login', limiter(limits.loginPerMinute, 'sign-in'), async (req, res) => {
    const { user, password } = bodyOf(LoginBody, req);
    if (!auth.enabled)
      throw new HttpError(409, 'auth_off', 'this server runs without sign-in (loopback, no users configured)');
    const session = await auth.login(user, password);
    if (!session) throw new HttpError(401, 'bad_credentials', 'unknown user or wrong password');
    setSessionCookie(req, res, session.sid);
    res.json({ user: session.principal.user, role: session.principal.role, auth: true });
  });
  app.post('/api/logout', (req, res) => {
    auth.logout(req);
    setSessionCookie(req, res, null);
    res.json({ user: null, auth: auth.enabled });
  });

  app.get('/api/kb/concepts', (_req, res) => {
    res.json([...ctx.kb.tbox.getConcepts()]);
  });

  app.get('/api/kb/instances', (req, res) => {
    const concept = typeof req.query['concept'] === 'string' ? req.query['concept'] : undefined;
    const list = concept ? ctx.kb.instancesOf(concept) : [...ctx.kb.getInstances()];
    res.json(list.map((i) => ({ id: i.id, name: i.name, concepts: i.concepts })));
  });

  app.get('/api/kb/instances/:id', (req, res) => {
    const id = req.params['id']!;
    const inst = ctx.kb.getInstance(id);
    if (!inst) throw new HttpError(404, 'unknown_instance', `no instance '${id}'`);
    const properties: Record<string, unknown> = {};
    const origins: Record<string, unknown> = {};
    for (const p of ctx.kb.getPropertyNames(id)) {
      properties[p] = ctx.kb.getProperty(id, p);
      origins[p] = ctx.kb.getPropertyOrigins(id, p);
    }
    res.json({
      id: inst.id,
      name: inst.name,
      concepts: inst.concepts,
      synonyms: inst.synonyms,
      properties,
      origins,
      location: ctx.kb.locationOf(id) ?? null,
    });
  });

  app.get('/api/robots', (_req, res) => {
    const presence = new Map((ctx.gateway?.robots() ?? []).map((p) => [p.robot.serialNumber, p]));
    const running = new Map(
      (ctx.executor?.list() ?? []).flatMap((t) =>
        t.steps
          .filter((s) => s.status === 'sent')
          .map((s) => [s.robot, { task: t.id, step: s.key, skill: s.skill, location: s.location }] as const),
      ),
    );
    res.json(
      [...ctx.kb.getRobots()].map((r) => ({
        id: r.id,
        online: presence.get(r.id)?.online ?? false,
        // Online with its factsheet: the planner gives it work.
        ready: ctx.gateway?.onlineRobots().includes(r.id) ?? false,
        // Messages from its service that were dropped as invalid or as not following an order sent to it.
        ignoredMessages: presence.get(r.id)?.rejected ?? 0,
        location: ctx.kb.getProperty(r.id, 'location'),
        currentAction: running.get(r.id) ?? null,
        skills: Object.fromEntries([...r.skillset.values()].map((s) => [s.capability, [...s.locations]])),
      })),
    );
  });

  // Robot services the scenario does not list: seen with valid credentials, waiting for a planner.
  app.get('/api/robots/candidates', (_req, res) => {
    res.json(ctx.admission?.candidates() ?? []);
  });
  app.post('/api/robots/:serial/approve', (req, res) => {
    bodyOf(NoBody, req);
    if (!ctx.admission) throw new HttpError(503, 'no_fleet', 'this server has no fleet connection');
    const r = ctx.admission.approve(req.params['serial']!);
    if (!r.ok) throw new HttpError(r.status, r.code, r.message);
    res.json(r.value);
  });

  mountRuns(app, ctx);

  app.get('/api/locations', (_req, res) => {
    res.json([...ctx.kb.getLocations()]);
  });

  app.get('/api/library', (_req, res) => {
    res.json(
      ctx.library.tasks().map((t) => {
        const entry = entryOf(t);
        return {
          id: t.id,
          description: t.description ?? null,
          callable: entry?.callable ?? false,
          parameters: entry?.parameters ?? [],
          sentences: entry?.sentences ?? {},
        };
      }),
    );
  });

  // Try: plans and pre-flights, of saved tasks or graphs as drawn (planRoutes.ts).
  mountPlanning(app, ctx, limits.planPerMinute);
  // The editor's automatic layout, run warm on the server (layoutRoutes.ts).
  mountLayout(app, ctx, limits.layoutPerMinute);
  // NLU corpora: preview, Rasa zip, Mix TRSX (exportRoutes.ts).
  mountExport(app, ctx);

  const parseLang = languageCheck(ctx.library);
  app.post('/api/nlu/parse', limiter(limits.parsePerMinute, 'parse'), async (req, res) => {
    const { text, lang } = bodyOf(ParseBody, req);
    res.json(await ctx.nlu.parse(text, parseLang(lang)));
  });

  if (ctx.libraryServices) mountLibrary(app, ctx, ctx.libraryServices);
  if (ctx.libraryServices?.kbFiles) mountKnowledgeFiles(app, ctx.libraryServices.kbFiles);

  const { turn: dialogueTurn, listen: dialogueListen } = mountDialogue(app, ctx, limits);
  const speechSocket = mountSpeech(app);

  // The browser editor, at `/` and every other path outside `/api` (it routes them itself).
  mountEditorAssets(app);
  // Anything not served above (an API route, a missing asset) is a JSON 404, never Express's HTML page.
  app.use((req) => {
    throw new HttpError(404, 'not_found', `no route ${req.method} ${req.originalUrl.slice(0, 200)}`);
  });
  app.use(errorHandler);
  return Object.assign(app, { dialogueTurn, dialogueListen, speechSocket });
}
