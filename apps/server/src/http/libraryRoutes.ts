import type { Express, Request, Response } from 'express';
import { z } from 'zod';
import { buildCatalogue } from '../library/catalogue.ts';
import { authOf } from './auth.ts';
import type { AppContext, LibraryServices } from './context.ts';
import { HttpError } from './errors.ts';

const taskId = z.string().min(1).max(200);
// A task graph's shape is checked by the store (with the messages and lines a file would get);
// here only that it is an object, within the JSON body limit of the app.
const graph = z.record(z.string(), z.unknown());
const saveBody = z.object({ data: graph }).strict();
/** A save names the nodes it renamed since the version it was made from, so that their words follow them. */
const nodeRenames = z.array(z.object({ from: taskId, to: taskId }).strict()).max(1000);
const putBody = z.object({ data: graph, renames: nodeRenames.optional() }).strict();
const createBody = z.object({ id: taskId, copyOf: taskId.optional() }).strict();
const renameBody = z.object({ to: taskId }).strict();

export function parse<T>(schema: z.ZodType<T>, req: Request): T {
  const r = schema.safeParse(req.body);
  if (r.success) return r.data;
  const i = r.error.issues[0]!;
  const where = i.path.length ? `'${i.path.join('.')}': ` : '';
  throw new HttpError(
    400,
    'bad_request',
    `${where}${i.code === 'unrecognized_keys' ? `unknown field ${i.keys.map((k) => `'${k}'`).join(', ')}` : i.message}`,
  );
}

/** The version an `If-Match: "<version>"` header names; `*` and weak tags name none. */
export function ifMatch(req: Request): string | undefined {
  const h = req.get('if-match')?.trim();
  if (!h || h === '*' || h.startsWith('W/')) return undefined;
  const m = /^"([^"]*)"$/.exec(h);
  return m ? m[1]! : h;
}

export function withVersion(res: Response, version: string): Response {
  return res.set('ETag', `"${version}"`);
}

/**
 * The editor's side of the task library (issue 10): read, save (If-Match, 409 on a stale
 * version), create, delete, rename, validate drafts; the skill catalogue and the scenario's files.
 * Mounted after the app's Host/Origin policy and JSON body parser.
 */
export function mountLibrary(app: Express, ctx: AppContext, services: LibraryServices): void {
  const { store } = services;

  app.get('/api/library/:id', (req, res) => {
    const snapshot = store.get(req.params['id']!);
    withVersion(res, snapshot.version).json(snapshot);
  });

  app.put('/api/library/:id', async (req, res) => {
    const { data, renames } = parse(putBody, req);
    const id = req.params['id']!;
    const saved = await store.save(id, ifMatch(req), data);
    // After the save: the words are checked against the library with the renamed nodes in it.
    const words =
      renames?.length && services.kbFiles
        ? await services.kbFiles.followRenames({ task: id, nodes: renames }, authOf(req)?.user ?? undefined)
        : undefined;
    withVersion(res, saved.version).json(words ? { ...saved, words } : saved);
  });

  app.post('/api/library', async (req, res) => {
    const { id, copyOf } = parse(createBody, req);
    const created = await store.create(id, copyOf);
    withVersion(res, created.version)
      .status(201)
      .json({ id: created.id, file: created.file, version: created.version, data: created.data });
  });

  app.delete('/api/library/:id', async (req, res) => {
    await store.remove(req.params['id']!, ifMatch(req));
    res.status(204).end();
  });

  app.post('/api/library/:id/rename', async (req, res) => {
    const { to } = parse(renameBody, req);
    const from = req.params['id']!;
    const renamed = await store.rename(from, ifMatch(req), to);
    const words = services.kbFiles
      ? await services.kbFiles.followRenames({ task: from, to }, authOf(req)?.user ?? undefined)
      : undefined;
    withVersion(res, renamed.version).json(words?.moved.length || words?.refused ? { ...renamed, words } : renamed);
  });

  app.post('/api/validate', (req, res) => {
    const { data } = parse(saveBody, req);
    res.json({ issues: store.validate(data) });
  });

  app.get('/api/catalogue', (_req, res) => {
    res.json(buildCatalogue(ctx.kb));
  });

  app.get('/api/scenario/sources', (_req, res) => {
    res.json({ ...services.scenarioFiles, tasks: store.sources() });
  });
}
