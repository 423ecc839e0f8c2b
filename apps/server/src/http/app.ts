import express, { type NextFunction, type Request, type Response } from 'express';
import type { KnowledgeBase } from '@skillflow/core';
import { renderHomePage } from './homePage.ts';

/** An error a route raises on purpose; mapped to JSON in exactly one place (`errorHandler`). */
export class HttpError extends Error {
  constructor(
    readonly status: number,
    readonly code: string,
    message: string,
  ) {
    super(message);
  }
}

export interface AppContext {
  readonly scenarioDir: string;
  readonly kb: KnowledgeBase;
}

export function createApp(ctx: AppContext): express.Express {
  const app = express();
  app.disable('x-powered-by');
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
    res.json(
      [...ctx.kb.getRobots()].map((r) => ({
        id: r.id,
        location: ctx.kb.getProperty(r.id, 'location'),
        skills: Object.fromEntries([...r.skillset.values()].map((s) => [s.capability, [...s.locations]])),
      })),
    );
  });

  app.get('/api/locations', (_req, res) => {
    res.json([...ctx.kb.getLocations()]);
  });

  app.use('/api', (req) => {
    throw new HttpError(404, 'not_found', `no route ${req.method} ${req.originalUrl}`);
  });
  app.use(errorHandler);
  return app;
}

/** The one place errors become responses; anything without a code is a bug and is logged. */
function errorHandler(err: unknown, _req: Request, res: Response, _next: NextFunction): void {
  if (err instanceof HttpError) {
    res.status(err.status).json({ code: err.code, message: err.message });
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
