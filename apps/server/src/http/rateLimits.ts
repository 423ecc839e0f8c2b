import { ipKeyGenerator, rateLimit } from 'express-rate-limit';
import type { Request, RequestHandler } from 'express';
import { HttpError } from './errors.ts';
import { authOf } from './auth.ts';

/**
 * Requests per minute per client on the routes that cost CPU (NLU parse, dialogue turns), write
 * files and retrain (adopt), or guess passwords (login). A client is its signed-in user, else its
 * address. Generous enough for a hall full of voice tabs on one address (a proxy), low enough that
 * one misbehaving client cannot take the NLU engine from everyone else.
 */
export interface RateLimits {
  readonly parsePerMinute: number;
  readonly dialoguePerMinute: number;
  readonly adoptPerMinute: number;
  readonly loginPerMinute: number;
  /** Plans and pre-flights tried from the editor (each simulates every path of a task). */
  readonly planPerMinute: number;
  /** Automatic layouts (every opening of a task without positions, Arrange, the run view). */
  readonly layoutPerMinute: number;
}

export const DEFAULT_RATE_LIMITS: RateLimits = {
  parsePerMinute: 600,
  dialoguePerMinute: 1200,
  adoptPerMinute: 30,
  loginPerMinute: 10,
  planPerMinute: 240,
  layoutPerMinute: 600,
};

export function limiter(perMinute: number, what: string): RequestHandler {
  return rateLimit({
    windowMs: 60_000,
    limit: perMinute,
    standardHeaders: 'draft-8',
    legacyHeaders: false,
    keyGenerator: (req: Request) => {
      const user = authOf(req)?.user;
      return user ? `user:${user}` : ipKeyGenerator(req.ip ?? req.socket.remoteAddress ?? '');
    },
    handler: (_req, _res, next) =>
      next(
        new HttpError(
          429,
          'rate_limited',
          `too many ${what} requests; at most ${perMinute} a minute, try again shortly`,
        ),
      ),
  });
}

/**
 * The same budget for a WebSocket: `take()` says whether one more message fits in the last minute.
 * A sliding window of timestamps, bounded by the limit itself.
 */
export function messageBudget(perMinute: number, now: () => number = Date.now): { take(): boolean } {
  const times: number[] = [];
  return {
    take() {
      const t = now();
      while (times.length && times[0]! <= t - 60_000) times.shift();
      if (times.length >= perMinute) return false;
      times.push(t);
      return true;
    },
  };
}
