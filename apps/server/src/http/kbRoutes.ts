import type { Express } from 'express';
import { z } from 'zod';
import type { KnowledgeFiles } from '../library/kbFiles.ts';
import { authOf } from './auth.ts';
import { ifMatch, parse, withVersion } from './libraryRoutes.ts';

// A KB file's content is checked by core's loader (with the messages and lines a file would get);
// here only that it is an object, within the JSON body limit of the app.
const saveBody = z.object({ data: z.record(z.string(), z.unknown()) }).strict();

/**
 * The KB files in the browser (issue 16): `GET /api/kb/files/:kind` (concepts, instances,
 * locations, robots, vocabulary) with its version as ETag; `POST …/check` says what a change
 * would break without saving; `PUT` (If-Match) validates the whole scenario, writes the file
 * keeping its comments and swaps the live KB, keeping what execution changed.
 */
export function mountKnowledgeFiles(app: Express, files: KnowledgeFiles): void {
  app.get('/api/kb/files/:kind', (req, res) => {
    const snapshot = files.get(req.params['kind']!);
    withVersion(res, snapshot.version).json(snapshot);
  });

  app.post('/api/kb/files/:kind/check', async (req, res) => {
    const { data } = parse(saveBody, req);
    res.json(await files.check(req.params['kind']!, data));
  });

  app.put('/api/kb/files/:kind', async (req, res) => {
    const { data } = parse(saveBody, req);
    const saved = await files.save(req.params['kind']!, ifMatch(req), data, authOf(req)?.user ?? undefined);
    withVersion(res, saved.version).json(saved);
  });
}
