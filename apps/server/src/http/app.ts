import express, { type Request } from 'express';
import { entryOf, modelOracle, planTask } from '@skillflow/core';
import { exportNlu } from '../exportCommand.ts';
import { mountDialogue } from './dialogueRoutes.ts';
import type { DialogueSessions } from '../dialogue/sessions.ts';
import { mountLibrary } from './libraryRoutes.ts';
import type { Resolution, TaskRun } from '../execution/executor.ts';
import { renderHomePage } from './homePage.ts';
import type { AppContext } from './context.ts';
import { errorHandler, HttpError } from './errors.ts';

export type { AppContext } from './context.ts';
export { HttpError } from './errors.ts';

function body(req: Request): Record<string, unknown> {
  const b: unknown = req.body;
  if (b === null || typeof b !== 'object' || Array.isArray(b)) throw new HttpError(400, 'bad_request', 'expected a JSON object body');
  return b as Record<string, unknown>;
}

export function createApp(ctx: AppContext): express.Express & { dialogue: DialogueSessions } {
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
  app.use(express.json({ limit: '1mb' }));

  app.get('/', (_req, res) => {
    res.type('html').send(renderHomePage(ctx));
  });

  app.get('/api/health', (_req, res) => {
    res.json({ status: 'ok', scenario: ctx.scenarioDir });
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
        location: ctx.kb.getProperty(r.id, 'location'),
        currentAction: running.get(r.id) ?? null,
        skills: Object.fromEntries([...r.skillset.values()].map((s) => [s.capability, [...s.locations]])),
      })),
    );
  });

  const executor = () => {
    if (!ctx.executor) throw new HttpError(503, 'no_executor', 'task execution is not available on this server');
    return ctx.executor;
  };
  const runView = (t: TaskRun) => ({ id: t.id, task: t.call.task, args: t.call.args, state: t.state, paused: t.paused ?? false, reason: t.reason ?? null, plan: t.plan ?? null, steps: t.steps });
  const runOf = (id: string) => {
    const t = executor().get(id);
    if (!t) throw new HttpError(404, 'unknown_task_run', `no task run '${id}'`);
    return t;
  };

  // Starts a callable task: plan against the robots that are online, then execute.
  app.post('/api/tasks', (req, res) => {
    const b = body(req);
    if (typeof b['task'] !== 'string') throw new HttpError(400, 'bad_request', "'task' must be a task id");
    const task = ctx.library.get(b['task']);
    if (!task || !entryOf(task)?.callable) throw new HttpError(404, 'unknown_task', `no callable task '${b['task']}'`);
    const args = (b['args'] ?? {}) as Record<string, string | number>;
    if (typeof args !== 'object' || Array.isArray(args)) throw new HttpError(400, 'bad_request', "'args' must be an object");
    const run = executor().submit({ task: b['task'], args });
    res.status(202).json({ id: run.id, state: run.state });
  });
  app.get('/api/tasks', (_req, res) => {
    res.json(executor().list().map((t) => ({ id: t.id, task: t.call.task, state: t.state })));
  });
  app.get('/api/tasks/:id', (req, res) => {
    res.json(runView(runOf(req.params['id']!)));
  });
  app.post('/api/tasks/:id/cancel', (req, res) => {
    const t = runOf(req.params['id']!);
    if (!executor().cancel(t.id)) throw new HttpError(409, 'not_running', `task run '${t.id}' is ${t.state}`);
    res.json(runView(t));
  });
  app.post('/api/tasks/:id/pause', (req, res) => {
    const t = runOf(req.params['id']!);
    if (!executor().pause(t.id, true)) throw new HttpError(409, 'not_running', `task run '${t.id}' is ${t.state}`);
    res.json(runView(t));
  });
  app.post('/api/tasks/:id/resume', (req, res) => {
    const t = runOf(req.params['id']!);
    if (!executor().pause(t.id, false)) throw new HttpError(409, 'not_running', `task run '${t.id}' is ${t.state}`);
    res.json(runView(t));
  });
  // Transfer of control: answer a blocked task with retry, skip, replan or abort.
  app.post('/api/tasks/:id/resolve', (req, res) => {
    const t = runOf(req.params['id']!);
    const action = body(req)['action'];
    if (!['retry', 'skip', 'replan', 'abort'].includes(action as string)) throw new HttpError(400, 'bad_request', "'action' must be retry, skip, replan or abort");
    if (!executor().resolve(t.id, action as Resolution)) throw new HttpError(409, 'not_blocked', `task run '${t.id}' is ${t.state}, not blocked`);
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
    const b = body(req);
    if (typeof b['task'] !== 'string') throw new HttpError(400, 'bad_request', "'task' must be a task id");
    const args = (b['args'] ?? {}) as Record<string, string | number>;
    if (typeof args !== 'object' || Array.isArray(args)) throw new HttpError(400, 'bad_request', "'args' must be an object");
    const result = await planTask({ kb: ctx.kb, library: ctx.library, oracle: modelOracle(ctx.kb), config: ctx.planner }, { task: b['task'], args });
    if (result.ok) res.json(result.plan);
    else res.status(422).json({ code: result.issue.code, message: result.issue.message, issue: result.issue });
  });

  app.get('/api/export/:format', (req, res) => {
    const format = req.params['format'];
    if (format !== 'rasa' && format !== 'mix') throw new HttpError(404, 'unknown_format', `no export format '${format}' (rasa, mix)`);
    res.json(exportNlu(ctx.kb, ctx.library, format, ctx.scenarioDir.split(/[\\/]/).pop() ?? 'skillflow'));
  });

  app.post('/api/nlu/parse', async (req, res) => {
    const b = body(req);
    if (typeof b['text'] !== 'string' || b['text'].length > 2000) throw new HttpError(400, 'bad_request', "'text' must be a string of at most 2000 characters");
    const lang = typeof b['lang'] === 'string' ? b['lang'] : 'en';
    res.json(await ctx.nlu.parse(b['text'], lang));
  });

  if (ctx.libraryServices) mountLibrary(app, ctx, ctx.libraryServices);

  const dialogue = mountDialogue(app, ctx, (status, code, message) => {
    throw new HttpError(status, code, message);
  });

  app.use('/api', (req) => {
    throw new HttpError(404, 'not_found', `no route ${req.method} ${req.originalUrl}`);
  });
  app.use(errorHandler);
  return Object.assign(app, { dialogue });
}

