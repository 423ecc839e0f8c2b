import express, { type NextFunction, type Request, type RequestHandler, type Response } from 'express';
import { z } from 'zod';
import { HttpError } from './errors.ts';

/**
 * The one boundary where request bodies enter the server. Every body is parsed with a size limit,
 * measured for depth and node count without recursion (a body nested 100 000 deep must not
 * overflow a stack anywhere later, e.g. in JSON.stringify when it is stored), and then checked
 * against the route's zod schema before a route sees it. Routes read only the schema's output.
 */
export const MAX_BODY_BYTES = 1024 * 1024;
/** Deepest nesting any route needs (a task graph from the editor is well under 20). */
export const MAX_JSON_DEPTH = 64;
/** Objects, arrays and values in one body. */
export const MAX_JSON_NODES = 100_000;

/** Why a parsed JSON value is too deep or too big, or null. Iterative: never recurses. */
export function jsonShapeProblem(value: unknown, maxDepth = MAX_JSON_DEPTH, maxNodes = MAX_JSON_NODES): string | null {
  const stack: [unknown, number][] = [[value, 1]];
  let nodes = 0;
  while (stack.length) {
    const [v, depth] = stack.pop()!;
    if (++nodes > maxNodes) return `the body has more than ${maxNodes} values`;
    if (v === null || typeof v !== 'object') continue;
    if (depth > maxDepth) return `the body is nested more than ${maxDepth} levels deep`;
    for (const child of Array.isArray(v) ? v : Object.values(v))
      if (child !== null && typeof child === 'object') stack.push([child, depth + 1]);
      else nodes++;
  }
  return null;
}

/** express.json with the limits above; only `application/json` bodies are parsed (a form post is no body). */
export function jsonBodies(): RequestHandler[] {
  return [
    express.json({ limit: MAX_BODY_BYTES, strict: true }),
    (req: Request, _res: Response, next: NextFunction) => {
      const why = req.body === undefined ? null : jsonShapeProblem(req.body);
      next(why ? new HttpError(400, 'body_too_complex', why) : undefined);
    },
  ];
}

/** Characters that have no place in anything a person typed: C0/C1 controls (tab and newline aside), NUL, bidi overrides. */
export const UNSAFE_TEXT = /(?![\t\n\r])[\p{Cc}\u202a-\u202e\u2066-\u2069\u200e\u200f\u061c\ufeff]/u;

const safeText = (max: number, what: string) =>
  z
    .string({ error: `${what} must be a string` })
    .min(1, `${what} must not be empty`)
    .max(max, `${what} must be at most ${max} characters`)
    .refine((s) => !UNSAFE_TEXT.test(s), `${what} must not contain control characters or text-direction overrides`);

/** Ids of tasks, sessions, runs: what a model file or the server made, never free text. */
const id = (what: string) =>
  z
    .string({ error: `${what} must be a string` })
    .min(1, `${what} must not be empty`)
    .max(200, `${what} must be at most 200 characters`)
    .refine((s) => !UNSAFE_TEXT.test(s), `${what} must not contain control characters`);

/** A language tag as the scenario's sentences use them (en, de, en-US); checked against the scenario by the route. */
export const LangTag = z
  .string({ error: "'lang' must be a language tag such as 'en'" })
  .regex(/^[a-z]{2,3}(?:-[A-Za-z0-9]{2,8})?$/, "'lang' must be a language tag such as 'en' or 'de'");

/** Task arguments: parameter name → a name of the KB or a number; flat, as TaskCall has them. */
export const TaskArgs = z
  .record(
    z
      .string()
      .min(1)
      .max(100, 'parameter names are at most 100 characters')
      .regex(/^[A-Za-z_][A-Za-z0-9_]*$/, 'parameter names are letters, digits and _'),
    z.union([safeText(500, 'an argument'), z.number().finite()], {
      error: 'each argument must be a name (string) or a number',
    }),
    { error: "'args' must be an object of parameter → value" },
  )
  .refine((a) => Object.keys(a).length <= 50, 'at most 50 arguments');

export const TaskCallBody = z.object(
  { task: id("'task'"), args: TaskArgs.optional() },
  { error: 'expected a JSON object body' },
);
/** A task graph in the task file's data shape (`TaskFile`): checked by core, here only that it is an object. */
const TaskGraph = z.record(z.string(), z.unknown(), {
  error: "'draft' must be a task graph object (the task file's data)",
});
/**
 * POST /api/plan: a task call, which oracle answers (`model`: the robots' models; `fleet`: the
 * robot services online), the graph as drawn in place of the library's task (`draft`), and the
 * language of the display names in the answer.
 */
export const PlanBody = TaskCallBody.extend({
  oracle: z.enum(['model', 'fleet'], { error: "'oracle' must be 'model' or 'fleet'" }).optional(),
  draft: TaskGraph.optional(),
  lang: LangTag.optional(),
}).strict();
/** POST /api/preflight: a task call, optionally on the graph as drawn. */
export const PreflightBody = TaskCallBody.extend({ draft: TaskGraph.optional(), lang: LangTag.optional() }).strict();
export const ResolveBody = z.object(
  { action: z.enum(['retry', 'skip', 'replan', 'abort'], { error: "'action' must be retry, skip, replan or abort" }) },
  { error: 'expected a JSON object body' },
);
/** cancel, pause, resume: nothing to say, but if there is a body it is an object. */
export const NoBody = z.union([z.undefined(), z.object({})], { error: 'expected no body or a JSON object' });
export const ParseBody = z.object(
  { text: safeText(2000, "'text'"), lang: LangTag.optional() },
  { error: 'expected a JSON object body' },
);
export const UtteranceBody = ParseBody;
export const FeedbackBody = z.object(
  { correct: z.boolean({ error: "'correct' must be true or false" }) },
  { error: 'expected a JSON object body' },
);
export const EntitySpan = z.object(
  {
    start: z.number().int().min(0).max(500),
    end: z.number().int().min(1).max(500),
    entity: z
      .string()
      .min(1)
      .max(100)
      .regex(/^[A-Za-z_][A-Za-z0-9_]*$/, 'entity names are letters, digits and _'),
  },
  { error: 'each entity must be {start, end, entity}' },
);
export const AdoptBody = z.object(
  {
    text: safeText(500, "'text'"),
    task: id("'task'"),
    lang: LangTag.optional(),
    entities: z
      .array(EntitySpan, { error: "'entities' must be a list of {start, end, entity}" })
      .max(20, 'at most 20 entities')
      .optional(),
  },
  { error: 'expected a JSON object body' },
);
export const LoginBody = z.object(
  { user: id("'user'"), password: z.string({ error: "'password' must be a string" }).min(1).max(1000) },
  { error: 'expected a JSON object body' },
);
/** The dialogue over WebSocket: one message is one turn. */
export const DialogueMessage = z.object(
  { text: safeText(2000, "'text'"), lang: LangTag.optional() },
  { error: 'expected JSON {text, lang}' },
);

/** The route's body, as its schema says, or a 400 naming the first field that is wrong. */
export function bodyOf<S extends z.ZodType>(schema: S, req: Request): z.output<S> {
  return valid(schema, req.body);
}

export function valid<S extends z.ZodType>(schema: S, value: unknown): z.output<S> {
  const r = schema.safeParse(value);
  if (r.success) return r.data;
  const issue = r.error.issues[0]!;
  const path = issue.path.map(String).join('.');
  // Messages written for a field name it; zod's own ones get the path in front.
  const message =
    /^('|each |at most|expected|parameter)/.test(issue.message) || !path
      ? issue.message
      : `'${path}': ${issue.message}`;
  throw new HttpError(400, 'bad_request', message);
}
