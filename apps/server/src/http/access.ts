import type { IncomingMessage } from 'node:http';
import type { NextFunction, Request, Response } from 'express';
import { HttpError } from './errors.ts';
import { rememberAuth as rememberPrincipal, roleAtLeast, type Auth, type Principal, type Role } from './auth.ts';

/**
 * Who may use which route: one table, one middleware (SECURITY.md "Roles"). A route not in the
 * table is still covered — GET/HEAD need a viewer, every other method a planner — so a route
 * added later is safe before anyone declares it. `public` needs no sign-in; `own` means a worker
 * may act only on task runs they started (planners on any).
 *
 * - planner: edit models, export, adopt utterances, admit robots, everything below;
 * - worker: the voice tab (dialogue, parse), start callable tasks, plan, steer their own runs;
 * - viewer: read.
 */
export interface RouteRule {
  readonly method: 'GET' | 'POST' | 'PUT' | 'PATCH' | 'DELETE' | 'WS';
  /** `/api/tasks/:id/cancel`; `:x` is one path segment, a trailing `*` any rest. */
  readonly path: string;
  readonly role: Role | 'public';
  readonly own?: 'task_run';
}

export const ROUTE_ROLES: readonly RouteRule[] = [
  { method: 'GET', path: '/api/health', role: 'public' },
  { method: 'GET', path: '/api/session', role: 'public' },
  { method: 'POST', path: '/api/login', role: 'public' },
  { method: 'POST', path: '/api/logout', role: 'public' },
  { method: 'POST', path: '/api/tasks', role: 'worker' },
  { method: 'POST', path: '/api/tasks/:id/cancel', role: 'worker', own: 'task_run' },
  { method: 'POST', path: '/api/tasks/:id/pause', role: 'worker', own: 'task_run' },
  { method: 'POST', path: '/api/tasks/:id/resume', role: 'worker', own: 'task_run' },
  { method: 'POST', path: '/api/tasks/:id/resolve', role: 'worker', own: 'task_run' },
  // The worker at the workplace confirms their step, whoever started the run.
  { method: 'POST', path: '/api/tasks/:id/steps/:step/done', role: 'worker' },
  { method: 'POST', path: '/api/plan', role: 'worker' },
  // Reads only: whoever may look at a task or a run may have it laid out.
  { method: 'POST', path: '/api/layout', role: 'viewer' },
  { method: 'POST', path: '/api/nlu/parse', role: 'worker' },
  { method: 'POST', path: '/api/dialogue/:session/utterance', role: 'worker' },
  { method: 'POST', path: '/api/dialogue/:session/feedback', role: 'worker' },
  { method: 'GET', path: '/api/dialogue/utterances', role: 'planner' },
  { method: 'POST', path: '/api/dialogue/utterances/adopt', role: 'planner' },
  { method: 'GET', path: '/api/export/*', role: 'planner' },
  { method: 'POST', path: '/api/robots/:serial/approve', role: 'planner' },
  { method: 'WS', path: '/api/events', role: 'viewer' },
  { method: 'WS', path: '/api/dialogue/ws', role: 'worker' },
  { method: 'WS', path: '/api/speech/ws', role: 'worker' },
];

/** The rule for a method and path: declared, else the default by method. Paths compare as Express routes them (case-insensitive, trailing slash ignored). */
export function ruleFor(method: string, path: string, rules: readonly RouteRule[] = ROUTE_ROLES): RouteRule {
  const m = method.toUpperCase() === 'HEAD' ? 'GET' : method.toUpperCase();
  const p = normalize(path);
  const found = rules.find((r) => r.method === m && matches(r.path, p));
  if (found) return found;
  // The editor's own files (the single-page app) are public: it asks for sign-in itself.
  if (!p.startsWith('/api/') && p !== '/api' && m !== 'WS')
    return { method: m as RouteRule['method'], path: p, role: 'public' };
  return { method: m as RouteRule['method'], path: p, role: m === 'GET' || m === 'WS' ? 'viewer' : 'planner' };
}

function normalize(path: string): string {
  return `/${path.split('?')[0]!.split('/').filter(Boolean).join('/')}`.toLowerCase();
}

function matches(pattern: string, path: string): boolean {
  const want = pattern.toLowerCase().split('/').filter(Boolean);
  const got = path.split('/').filter(Boolean);
  for (let i = 0; i < want.length; i++) {
    if (want[i] === '*') return got.length >= i;
    if (i >= got.length) return false;
    if (!want[i]!.startsWith(':') && want[i] !== got[i]) return false;
  }
  return want.length === got.length;
}

/** Why `who` may not use `rule`: status, code and message; null when allowed. */
export function refusal(
  who: Principal | null,
  rule: RouteRule,
): { status: 401 | 403; code: string; message: string } | null {
  if (rule.role === 'public') return null;
  if (!who)
    return { status: 401, code: 'unauthenticated', message: 'sign in first (POST /api/login) or send a bearer token' };
  if (!roleAtLeast(who.role, rule.role))
    return {
      status: 403,
      code: 'forbidden_role',
      message: `this needs the ${rule.role} role; ${who.user ?? 'you'} ${who.via === 'token' ? 'holds a token of' : 'is signed in as'} ${who.role}`,
    };
  return null;
}

export interface AccessOptions {
  readonly auth: Auth;
  /** Who started a task run (for `own` rules); undefined = unknown run (the route answers 404). */
  readonly runOwner: (id: string) => string | null | undefined;
}

/** The one middleware: identifies the request and applies its route's rule. */
export function accessControl(options: AccessOptions) {
  return (req: Request, _res: Response, next: NextFunction): void => {
    const who = options.auth.identify(req);
    rememberPrincipal(req, who);
    const rule = ruleFor(req.method, req.path);
    const no = refusal(who, rule);
    if (no) {
      next(new HttpError(no.status, no.code, no.message));
      return;
    }
    if (rule.own === 'task_run' && who && who.role !== 'planner') {
      const id = safeDecode(req.path.split('/').filter(Boolean)[2] ?? '');
      const owner = options.runOwner(id);
      if (owner !== undefined && owner !== who.user) {
        next(
          new HttpError(403, 'not_your_run', `task run '${id}' was started by someone else; a planner can act on it`),
        );
        return;
      }
    }
    next();
  };
}

function safeDecode(segment: string): string {
  try {
    return decodeURIComponent(segment);
  } catch {
    return segment;
  }
}

/** For WebSocket upgrades: the same rule and principal, as a refusal or null. */
export function upgradeRefusal(
  auth: Auth,
  req: IncomingMessage,
  pathname: string,
): { status: 401 | 403; code: string; message: string } | null {
  const who = auth.identify(req);
  rememberPrincipal(req, who);
  return refusal(who, ruleFor('WS', pathname));
}
