import express from 'express';
import { entryOf, modelOracle, planTask } from '@skillflow/core';
import { exportNlu } from '../exportCommand.ts';
import { languageCheck, mountDialogue, type DialogueTurn } from './dialogueRoutes.ts';
import { mountLibrary } from './libraryRoutes.ts';
import type { TaskRun } from '../execution/executor.ts';
import { mountEditorAssets } from './editorAssets.ts';
import type { AppContext } from './context.ts';
import { errorHandler, HttpError } from './errors.ts';
import { bodyOf, jsonBodies, LoginBody, NoBody, ParseBody, ResolveBody, TaskCallBody } from './bodies.ts';
import { securityHeaders } from './securityHeaders.ts';
import { accessControl } from './access.ts';
import { authOf, createAuth, setSessionCookie } from './auth.ts';
import { DEFAULT_RATE_LIMITS, limiter } from './rateLimits.ts';
import { mountSpeech } from '../speech/speechRoutes.ts';

export type { AppContext } from './context.ts';
export { HttpError } from './errors.ts';

export function createApp(ctx: AppContext): express.Express & { dialogueTurn?: DialogueTurn; speechSocket?: ReturnType<typeof mountSpeech> } {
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
  app.use(accessControl({ auth, runOwner: (id) => (ctx.executor?.get(id) ? (ctx.executor.get(id)!.startedBy ?? null) : undefined) }));
  app.use(jsonBodies());

  app.get('/api/health', (_req, res) => {
    res.json({ status: 'ok', scenario: ctx.scenarioDir });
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
    if (!auth.enabled) throw new HttpError(409, 'auth_off', 'this server runs without sign-in (loopback, no users configured)');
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
    res.json({ id: inst.id, name: inst.name, concepts: inst.concepts, synonyms: inst.synonyms, properties, origins, location: ctx.kb.locationOf(id) ?? null });
  });

  app.get('/api/robots', (_req, res) => {
    const presence = new Map((ctx.gateway?.robots() ?? []).map((p) => [p.robot.serialNumber, p]));
    const running = new Map((ctx.executor?.list() ?? []).flatMap((t) => t.steps.filter((s) => s.status === 'sent').map((s) => [s.robot, { task: t.id, step: s.key, skill: s.skill, location: s.location }] as const)));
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

  const executor = () => {
    if (!ctx.executor) throw new HttpError(503, 'no_executor', 'task execution is not available on this server');
    return ctx.executor;
  };
  const runView = (t: TaskRun) => ({ id: t.id, task: t.call.task, args: t.call.args, state: t.state, paused: t.paused ?? false, reason: t.reason ?? null, startedBy: t.startedBy ?? null, plan: t.plan ?? null, steps: t.steps });
  const runOf = (id: string) => {
    const t = executor().get(id);
    if (!t) throw new HttpError(404, 'unknown_task_run', `no task run '${id}'`);
    return t;
  };

  // Starts a callable task: plan against the robots that are online, then execute.
  app.post('/api/tasks', (req, res) => {
    const { task: taskId, args } = bodyOf(TaskCallBody, req);
    const task = ctx.library.get(taskId);
    if (!task || !entryOf(task)?.callable) throw new HttpError(404, 'unknown_task', `no callable task '${taskId}'`);
    const run = executor().submit({ task: taskId, args: args ?? {} }, { by: authOf(req)?.user ?? null });
    res.status(202).json({ id: run.id, state: run.state });
  });
  app.get('/api/tasks', (_req, res) => {
    res.json(executor().list().map((t) => ({ id: t.id, task: t.call.task, state: t.state })));
  });
  app.get('/api/tasks/:id', (req, res) => {
    res.json(runView(runOf(req.params['id']!)));
  });
  const steer = (verb: 'cancel' | 'pause' | 'resume') =>
    app.post(`/api/tasks/:id/${verb}`, (req, res) => {
      const t = runOf(req.params['id']!);
      bodyOf(NoBody, req);
      const done = verb === 'cancel' ? executor().cancel(t.id) : executor().pause(t.id, verb === 'pause');
      if (!done) throw new HttpError(409, 'not_running', `task run '${t.id}' is ${t.state}`);
      res.json(runView(t));
    });
  steer('cancel');
  steer('pause');
  steer('resume');
  // Transfer of control: answer a blocked task with retry, skip, replan or abort.
  app.post('/api/tasks/:id/resolve', (req, res) => {
    const t = runOf(req.params['id']!);
    const { action } = bodyOf(ResolveBody, req);
    const offered = executor().options(t.id);
    if (!offered) throw new HttpError(409, 'not_blocked', `task run '${t.id}' is ${t.state}, not blocked`);
    if (!offered.includes(action)) throw new HttpError(409, 'not_offered', `task run '${t.id}' offers ${offered.join(', ')}, not ${action}`);
    executor().resolve(t.id, action);
    res.json(runView(t));
  });

  app.get('/api/locations', (_req, res) => {
    res.json([...ctx.kb.getLocations()]);
  });

  app.get('/api/library', (_req, res) => {
    res.json(
      ctx.library.tasks().map((t) => {
        const entry = entryOf(t);
        return { id: t.id, description: t.description ?? null, callable: entry?.callable ?? false, parameters: entry?.parameters ?? [], sentences: entry?.sentences ?? {} };
      }),
    );
  });

  // Plans a task call against the robots' models without running it (what `skillflow plan` does).
  app.post('/api/plan', async (req, res) => {
    const { task, args } = bodyOf(TaskCallBody, req);
    const result = await planTask({ kb: ctx.kb, library: ctx.library, oracle: modelOracle(ctx.kb), config: ctx.planner }, { task, args: args ?? {} });
    if (result.ok) res.json(result.plan);
    else res.status(422).json({ code: result.issue.code, message: result.issue.message, issue: result.issue });
  });

  app.get('/api/export/:format', (req, res) => {
    const format = req.params['format'];
    if (format !== 'rasa' && format !== 'mix') throw new HttpError(404, 'unknown_format', `no export format '${format}' (rasa, mix)`);
    res.json(exportNlu(ctx.kb, ctx.library, format, ctx.scenarioDir.split(/[\\/]/).pop() ?? 'skillflow'));
  });

  const parseLang = languageCheck(ctx.library);
  app.post('/api/nlu/parse', limiter(limits.parsePerMinute, 'parse'), async (req, res) => {
    const { text, lang } = bodyOf(ParseBody, req);
    res.json(await ctx.nlu.parse(text, parseLang(lang)));
  });

  if (ctx.libraryServices) mountLibrary(app, ctx, ctx.libraryServices);

  const dialogueTurn = mountDialogue(app, ctx, limits);
  const speechSocket = mountSpeech(app);

  // The browser editor, at `/` and every other path outside `/api` (it routes them itself).
  mountEditorAssets(app);
  // Anything not served above (an API route, a missing asset) is a JSON 404, never Express's HTML page.
  app.use((req) => {
    throw new HttpError(404, 'not_found', `no route ${req.method} ${req.originalUrl.slice(0, 200)}`);
  });
  app.use(errorHandler);
  return Object.assign(app, { dialogueTurn, speechSocket });
}
