import { existsSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import express, { type Express } from 'express';

/** Where `vite build` of `apps/editor` puts the bundle (run by the root `prepare` script on `npm ci`). */
export const EDITOR_DIST = resolve(dirname(fileURLToPath(import.meta.url)), '../../../editor/dist');

/**
 * Serves the browser editor at `/`: the built files of `apps/editor/dist`, and `index.html` for
 * every other GET outside `/api`, so that deep links (`/tasks/inspect_object`, `/scenario`) and
 * reloads land in the single-page app, which routes them itself.
 *
 * Hashed files under `assets/` never change under their name and are cached for a year;
 * `index.html` is revalidated on every load, so a rebuilt editor is picked up by a reload.
 */
export function mountEditorAssets(app: Express, dir: string = EDITOR_DIST): void {
  const indexFile = join(dir, 'index.html');
  app.use(
    express.static(dir, {
      index: false,
      fallthrough: true,
      setHeaders(res, path) {
        res.setHeader(
          'cache-control',
          /[\\/]assets[\\/]/.test(path) ? 'public, max-age=31536000, immutable' : 'no-cache',
        );
      },
    }),
  );
  // The index is read per request (small, and cached by the OS): a rebuild needs no server restart.
  app.get(/^(?!\/api(?:\/|$)).*/, (req, res, next) => {
    // A missing asset is a 404, not the app: a stale page asking for an old chunk must fail visibly.
    if (/^\/assets\//.test(req.path) || /\.[a-z0-9]+$/i.test(req.path)) return next();
    if (!existsSync(indexFile) || !statSync(indexFile).isFile()) {
      res.status(503).type('html').set('cache-control', 'no-store').send(notBuiltPage(dir));
      return;
    }
    res.type('html').set('cache-control', 'no-cache').send(readFileSync(indexFile, 'utf8'));
  });
}

const esc = (s: string) =>
  s.replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' })[c]!);

/** Shown instead of the editor when its bundle is missing (an install with `--ignore-scripts`). */
function notBuiltPage(dir: string): string {
  return `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Skillflow: editor not built</title></head>
<body><h1>The editor is not built</h1>
<p>No bundle in <code>${esc(dir)}</code>. It is built by <code>npm ci</code>; after an install with
<code>--ignore-scripts</code> run <code>npm run build:editor</code> and reload. The API under <code>/api</code> works meanwhile.</p>
</body></html>`;
}
