import type { Express, Request, Response } from 'express';
import {
  explainRunnersUp,
  idsOfPlan,
  loadTaskFile,
  memoizedOracle,
  modelOracle,
  planNames,
  planTask,
  preflightTask,
  refusalsOf,
  saveTaskFile,
  taskFromFileData,
  TaskLibrary,
  validateTaskGraph,
  withDisplayNames,
  type KnowledgeBase,
  type PlanIssue,
  type TaskIssue,
} from '@skillflow/core';
import type { AppContext } from './context.ts';
import { HttpError } from './errors.ts';
import { bodyOf, PlanBody, PreflightBody } from './bodies.ts';
import { limiter } from './rateLimits.ts';
import { authOf, roleAtLeast } from './auth.ts';

/** Pre-flight lists paths, it does not search them: a tighter bound than planning's. */
const PREFLIGHT_SIMULATION = { maxTotalSteps: 200_000 };

/**
 * Try (issue 16): `POST /api/plan` plans a task call — the library's task or the graph as drawn
 * (`draft`, unsaved) — and says why the plan looks as it does; `POST /api/preflight` lists every
 * path of the task simulated on a copy of the KB. Neither changes anything.
 */
export function mountPlanning(app: Express, ctx: AppContext, perMinute: number): void {
  const limit = limiter(perMinute, 'planning');

  app.post('/api/plan', limit, async (req, res) => {
    const { task, args, oracle: which = 'model', draft, lang } = bodyOf(PlanBody, req);
    const kb = ctx.kb;
    const library = draft ? withDraft(req, ctx.library, kb, task, draft) : ctx.library;
    // `model`: the robots' models for the whole fleet; `fleet`: the robot services online, asked
    // over MQTT, as execution does. Both with what execution plans with (the executor's context:
    // work queued on the robots, usage learned), so a try costs what the run will. The answer
    // says which (basis), so a try and a run can be told apart.
    if (which === 'fleet' && !ctx.executor)
      throw new HttpError(
        503,
        'no_fleet',
        'planning with the fleet needs the robot services, which this server does not connect to',
      );
    const context = ctx.executor?.planContext(which) ?? { kb, library, oracle: modelOracle(kb), config: ctx.planner };
    const robots: string[] = context.robots ? [...context.robots] : [...kb.getRobots()].map((r) => r.id as string);
    const oracle = memoizedOracle(context.oracle);
    const result = await planTask({ ...context, kb, library, oracle, robots }, { task, args: args ?? {} });
    if (!result.ok)
      return void sendJson(res.status(422), {
        code: result.issue.code,
        message: speakable(kb, result.issue.message, robots, lang),
        issue: issueView(kb, result.issue, robots, lang),
      });
    const plan = result.plan;
    const refusals = await refusalsOf({ kb, library, oracle, robots, ...(lang ? { lang } : {}) }, plan);
    sendJson(res, {
      ...plan,
      steps: plan.steps.map((s) => ({ ...s, node: s.key, nodeId: s.node, taskId: s.task })),
      refusals,
      runnersUp: explainRunnersUp(kb, plan, robots, lang),
      basis: { ...plan.basis, oracle: which },
      names: planNames(kb, idsOfPlan(kb, plan, robots), lang),
      draft: draft !== undefined,
    });
  });

  app.post('/api/preflight', limit, (req, res) => {
    const { task, args, draft, lang } = bodyOf(PreflightBody, req);
    const kb = ctx.kb;
    const library = draft ? withDraft(req, ctx.library, kb, task, draft) : ctx.library;
    const r = preflightTask(
      library,
      kb,
      { task, args: args ?? {} },
      { simulation: PREFLIGHT_SIMULATION, ...(lang ? { lang } : {}) },
    );
    if (!r.ok) return void sendJson(res.status(422), { code: r.issue.code, message: r.issue.message, issue: r.issue });
    sendJson(res, { ...r.value, draft: draft !== undefined });
  });
}

/**
 * The library with the graph as drawn in place of the task `id`: it must be a task graph
 * (`taskFromFileData`) of that id without errors against the KB and the other tasks; else 422
 * `invalid_task` with the issues (lines as in the file a save would write).
 */
function withDraft(
  req: Request,
  library: TaskLibrary,
  kb: KnowledgeBase,
  id: string,
  draft: Record<string, unknown>,
): TaskLibrary {
  // Workers plan the library's tasks (the voice tab); drawing graphs is a planner's work.
  const who = authOf(req);
  if (who && !roleAtLeast(who.role, 'planner'))
    throw new HttpError(
      403,
      'forbidden_role',
      `planning a drawn graph needs the planner role; ${who.user ?? 'you'} ${who.via === 'token' ? 'holds a token of' : 'is signed in as'} ${who.role}`,
    );
  if (draft['id'] !== id)
    throw new HttpError(
      400,
      'id_mismatch',
      `the draft's id (${JSON.stringify(draft['id'])}) must be the task planned, '${id}'`,
    );
  const task = taskFromFileData(draft);
  if (!task.ok)
    throw new HttpError(
      422,
      'invalid_task',
      `the drawn graph of '${id}' is not a task graph: ${task.issues[0]?.message ?? 'invalid'}`,
      { issues: task.issues },
    );
  const loaded = loadTaskFile({ path: `${id} (as drawn)`, text: saveTaskFile(task.value) });
  if (!loaded.ok)
    throw new HttpError(
      422,
      'invalid_task',
      `the drawn graph of '${id}' is not a task graph: ${loaded.issues[0]?.message ?? 'invalid'}`,
      { issues: loaded.issues },
    );
  const tasks = library
    .ids()
    .filter((t) => t !== id)
    .map((t) => library.getLoaded(t)!);
  const candidate = new TaskLibrary([...tasks, loaded.value]);
  const errors = validateTaskGraph(loaded.value.task, { library: candidate, kb, locate: loaded.value }).filter(
    (i: TaskIssue) => i.severity !== 'warning',
  );
  if (errors.length)
    throw new HttpError(
      422,
      'invalid_task',
      `the drawn graph of '${id}' cannot be planned: ${errors.length} problem${errors.length === 1 ? '' : 's'} (first: ${errors[0]!.message})`,
      { issues: errors },
    );
  return candidate;
}

/** A message of the planner with robots, places and objects by their display names. */
function speakable(kb: KnowledgeBase, text: string, robots: readonly string[], lang: string | undefined): string {
  const ids = new Set<string>(robots);
  for (const l of kb.getLocations()) ids.add(l.id);
  for (const i of kb.getInstances()) if (text.includes(i.id)) ids.add(i.id);
  return withDisplayNames(text, planNames(kb, ids, lang));
}

/** The 422's issue for people and programs: messages in display names, `unmatched` kept as data. */
function issueView(
  kb: KnowledgeBase,
  issue: PlanIssue,
  robots: readonly string[],
  lang: string | undefined,
): PlanIssue {
  if (issue.code === 'no_capable_robots' && issue.unmatched)
    return {
      ...issue,
      message: speakable(kb, issue.message, robots, lang),
      unmatched: { ...issue.unmatched, message: speakable(kb, issue.unmatched.message, robots, lang) },
    };
  return { ...issue, message: speakable(kb, issue.message, robots, lang) };
}

/** JSON in which every Map is a plain object and every Set an array (never `{}`). */
export function sendJson(res: Response, body: unknown): void {
  res
    .type('application/json')
    .send(
      JSON.stringify(body, (_key, value: unknown) =>
        value instanceof Map ? Object.fromEntries(value) : value instanceof Set ? [...value] : value,
      ),
    );
}
