import type { Express, Request } from 'express';
import { z } from 'zod';
import { entryOf } from '@skillflow/core';
import type { Executor } from '../execution/executor.ts';
import type { TaskRun } from '../execution/run.ts';
import type { AppContext } from './context.ts';
import { HttpError } from './errors.ts';
import { bodyOf, NoBody, ResolveBody, TaskCallBody, UNSAFE_TEXT } from './bodies.ts';
import { authOf } from './auth.ts';

/** Events one page of `GET /api/events` and `GET /api/tasks/:id/events` holds at most. */
export const EVENTS_PAGE = 1000;

/** Who started a run, as the caller says: a voice session, the editor, or (default) other software. The user comes from sign-in, never from the body. */
const StartedByBody = z.discriminatedUnion(
  'kind',
  [
    z
      .object({
        kind: z.literal('voice'),
        session: z
          .string()
          .min(1)
          .max(200)
          .refine((s) => !UNSAFE_TEXT.test(s), 'the session must not contain control characters'),
      })
      .strict(),
    z.object({ kind: z.literal('editor') }).strict(),
    z.object({ kind: z.literal('api') }).strict(),
  ],
  { error: "'startedBy' must be {kind: 'voice', session}, {kind: 'editor'} or {kind: 'api'}" },
);
const StartBody = TaskCallBody.extend({ startedBy: StartedByBody.optional() });
const StepDoneBody = z.union(
  [
    z.undefined(),
    z
      .object({
        answer: z
          .string({ error: "'answer' must be a string" })
          .min(1, "'answer' must not be empty")
          .max(200, "'answer' must be at most 200 characters")
          .refine((s) => !UNSAFE_TEXT.test(s), "'answer' must not contain control characters")
          .optional(),
      })
      .strict(),
  ],
  { error: 'expected no body or a JSON object {answer?}' },
);

/** `?after=SEQ`: a non-negative integer, 0 when absent. */
function afterOf(req: Request): number {
  const raw = req.query['after'];
  if (raw === undefined) return 0;
  if (typeof raw !== 'string' || !/^\d{1,15}$/.test(raw))
    throw new HttpError(400, 'bad_request', "'after' must be a sequence number (a non-negative integer)");
  return Number(raw);
}

/** A run as the run list shows it. */
export function runSummary(t: TaskRun) {
  const ended = t.endedAt !== undefined ? Date.parse(t.endedAt) : undefined;
  return {
    id: t.id,
    task: t.call.task,
    args: t.call.args,
    state: t.state,
    startedBy: t.startedBy,
    createdAt: t.createdAt,
    ...(t.endedAt !== undefined
      ? { endedAt: t.endedAt, durationSeconds: Math.round((ended! - Date.parse(t.createdAt)) / 100) / 10 }
      : {}),
  };
}

/** A run with its plan, steps and path (`GET /api/tasks/:id` and the answers of the steering routes). */
function runView(t: TaskRun) {
  return {
    ...runSummary(t),
    paused: t.paused ?? false,
    reason: t.reason ?? null,
    // The reason as data (a run message), for a client that says it in its user's language.
    why: t.why ?? null,
    plan: t.plan ?? null,
    steps: t.steps,
    nodes: t.nodes ?? [],
  };
}

/**
 * Task runs (thesis §6.4): start, list, steer, answer a blocked one, confirm a worker's step, and
 * the events of a run or of all runs after a sequence number, from the store, so that a page that
 * reconnects misses nothing and an ended run can be replayed.
 */
export function mountRuns(app: Express, ctx: AppContext): void {
  const executor = (): Executor => {
    if (!ctx.executor) throw new HttpError(503, 'no_executor', 'task execution is not available on this server');
    return ctx.executor;
  };
  const runOf = (id: string) => {
    const t = executor().get(id);
    if (!t) throw new HttpError(404, 'unknown_task_run', `no task run '${id}'`);
    return t;
  };

  // Starts a callable task: plan against the robots that are online, then execute.
  app.post('/api/tasks', (req, res) => {
    const { task: taskId, args, startedBy } = bodyOf(StartBody, req);
    const task = ctx.library.get(taskId);
    if (!task || !entryOf(task)?.callable) throw new HttpError(404, 'unknown_task', `no callable task '${taskId}'`);
    const run = executor().submit(
      { task: taskId, args: args ?? {} },
      { by: authOf(req)?.user ?? null, ...(startedBy ? { startedBy } : {}) },
    );
    res.status(202).json({ id: run.id, state: run.state });
  });
  app.get('/api/tasks', (_req, res) => {
    res.json(executor().list().map(runSummary));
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
    if (!offered.includes(action))
      throw new HttpError(409, 'not_offered', `task run '${t.id}' offers ${offered.join(', ')}, not ${action}`);
    executor().resolve(t.id, action);
    res.json(runView(t));
  });
  // The worker has done their step (a button in the voice tab, or software at the workplace).
  app.post('/api/tasks/:id/steps/:step/done', (req, res) => {
    const t = runOf(req.params['id']!);
    const key = req.params['step']!;
    const answer = bodyOf(StepDoneBody, req)?.answer;
    const step = executor().workerStep(t.id, key);
    if (!step) throw new HttpError(404, 'unknown_step', `task run '${t.id}' has no worker step '${key}'`);
    if (step.state !== 'waiting')
      throw new HttpError(
        409,
        'not_waiting',
        `the worker step '${key}' is ${step.state ?? 'not reached yet'}, not waiting`,
      );
    if (step.expects === 'answer' && !step.options?.some((o) => o.toLowerCase() === answer?.trim().toLowerCase())) {
      throw new HttpError(
        400,
        'not_an_option',
        `the step expects one of ${step.options?.map((o) => `'${o}'`).join(', ')} as its answer`,
        { options: step.options ?? [] },
      );
    }
    if (!executor().workerStepDone(t.id, key, answer))
      throw new HttpError(409, 'not_waiting', `the worker step '${key}' is not waiting`);
    res.json(runView(t));
  });

  // Replay and catching up: the events of one run, or of every run, after a sequence number.
  app.get('/api/tasks/:id/events', (req, res) => {
    const id = req.params['id']!;
    const after = afterOf(req);
    if (!executor().knows(id)) throw new HttpError(404, 'unknown_task_run', `no task run '${id}'`);
    const { events, more } = executor().eventsAfter(after, { run: id, limit: EVENTS_PAGE });
    res.json({ events, last: events.at(-1)?.seq ?? after, more });
  });
  app.get('/api/events', (req, res) => {
    const after = afterOf(req);
    const { events, more } = executor().eventsAfter(after, { limit: EVENTS_PAGE });
    res.json({ events, last: events.at(-1)?.seq ?? Math.max(after, 0), more });
  });
}
