import type { IncomingMessage } from 'node:http';
import { randomBytes } from 'node:crypto';
import type { Request, Response } from 'express';
import { roleAtLeast, verifyPassword, type Role, type UserDirectory } from './users.ts';

/**
 * Who is asking. With sign-in off (the server on loopback with no users file) everyone is an
 * anonymous planner, exactly as before authentication existed; with it on, a request is a user of
 * a browser session (cookie) or the holder of a bearer token, or nobody.
 */
export interface Principal {
  readonly user: string | null;
  readonly role: Role;
  readonly via: 'open' | 'session' | 'token';
}

export const SESSION_COOKIE = 'skillflow_session';
/** A session ends after this long without a request. */
export const SESSION_IDLE_MS = 8 * 60 * 60 * 1000;
const MAX_SESSIONS = 10_000;

export interface Auth {
  readonly enabled: boolean;
  /** The principal of a request (HTTP or WebSocket upgrade), or null when sign-in is on and it has none. */
  identify(req: IncomingMessage): Principal | null;
  /** Checks a password; on success a new session id and its principal. */
  login(user: string, password: string): Promise<{ readonly sid: string; readonly principal: Principal } | null>;
  /** Ends the request's session, if any. */
  logout(req: IncomingMessage): void;
}

const OPEN: Principal = { user: null, role: 'planner', via: 'open' };

/** Sign-in against `users`; `null` = sign-in off (loopback without configuration). */
export function createAuth(users: UserDirectory | null, now: () => number = Date.now): Auth {
  const sessions = new Map<string, { user: string; seen: number }>();
  // Checked against a real hash when the user does not exist, so both cases take as long.
  let dummy: string | undefined;
  const sessionOf = (req: IncomingMessage): string | undefined => cookie(req, SESSION_COOKIE);
  return {
    enabled: users !== null,
    identify(req) {
      if (!users) return OPEN;
      const bearer = /^Bearer\s+(\S+)$/i.exec(req.headers.authorization ?? '')?.[1];
      if (bearer) {
        const t = users.token(bearer);
        return t ? { user: t.name, role: t.role, via: 'token' } : null;
      }
      const sid = sessionOf(req);
      const s = sid ? sessions.get(sid) : undefined;
      if (!s) return null;
      const u = users.user(s.user);
      if (!u || now() - s.seen > SESSION_IDLE_MS) {
        sessions.delete(sid!);
        return null;
      }
      s.seen = now();
      return { user: s.user, role: u.role, via: 'session' };
    },
    async login(user, password) {
      if (!users) return null;
      const u = users.user(user);
      dummy ??= 'scrypt:32768:8:1:AAAAAAAAAAAAAAAAAAAAAA==:AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA=';
      const ok = await verifyPassword(password, u?.password ?? dummy);
      if (!u || !ok) return null;
      if (sessions.size >= MAX_SESSIONS) sessions.delete(sessions.keys().next().value!);
      const sid = randomBytes(32).toString('base64url');
      sessions.set(sid, { user, seen: now() });
      return { sid, principal: { user, role: u.role, via: 'session' } };
    },
    logout(req) {
      const sid = sessionOf(req);
      if (sid) sessions.delete(sid);
    },
  };
}

function cookie(req: IncomingMessage, name: string): string | undefined {
  for (const part of (req.headers.cookie ?? '').split(';')) {
    const eq = part.indexOf('=');
    if (eq > 0 && part.slice(0, eq).trim() === name) return part.slice(eq + 1).trim();
  }
  return undefined;
}

const principals = new WeakMap<IncomingMessage, Principal | null>();

/** The principal `identify` found for this request (set once per request by the auth middleware). */
export function authOf(req: IncomingMessage): Principal | null | undefined {
  return principals.get(req);
}

export function rememberAuth(req: IncomingMessage, p: Principal | null): void {
  principals.set(req, p);
}

/**
 * The session cookie: HttpOnly (no script reads it), SameSite=Strict (no other site sends it),
 * Secure when the browser came over TLS — directly or through a TLS proxy that says so (a forged
 * header only makes the forger's own browser drop the cookie).
 */
export function setSessionCookie(req: Request, res: Response, sid: string | null): void {
  const secure = req.secure || req.headers['x-forwarded-proto'] === 'https' ? '; Secure' : '';
  res.setHeader(
    'Set-Cookie',
    sid === null
      ? `${SESSION_COOKIE}=; Path=/; HttpOnly; SameSite=Strict; Max-Age=0${secure}`
      : `${SESSION_COOKIE}=${sid}; Path=/; HttpOnly; SameSite=Strict; Max-Age=${SESSION_IDLE_MS / 1000}${secure}`,
  );
}

export { roleAtLeast, type Role };
