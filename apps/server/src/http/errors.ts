import type { NextFunction, Request, Response } from 'express';

/** An error a route raises on purpose; mapped to JSON in exactly one place (`errorHandler`). */
export class HttpError extends Error {
  constructor(
    readonly status: number,
    readonly code: string,
    message: string,
    /** More fields of the JSON body (the current `version` of a 409, the `issues` of a 422). */
    readonly details?: Readonly<Record<string, unknown>>,
  ) {
    super(message);
  }
}

/** The one place errors become responses; anything without a code is a bug and is logged. */
export function errorHandler(err: unknown, _req: Request, res: Response, _next: NextFunction): void {
  if (err instanceof HttpError) {
    res.status(err.status).json({ code: err.code, message: err.message, ...err.details });
    return;
  }
  const status = (err as { status?: number }).status;
  if (typeof status === 'number' && status >= 400 && status < 500) {
    // Body-parser errors (malformed JSON, too large) carry a status of their own.
    res.status(status).json({ code: 'bad_request', message: (err as Error).message });
    return;
  }
  console.error('unexpected_error', err);
  res.status(500).json({ code: 'unexpected_error', message: 'internal error' });
}
