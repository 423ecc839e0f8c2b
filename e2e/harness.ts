/**
 * The e2e harness: the real server (`skillflow serve`) on a copy of a bundled scenario in a temp
 * folder, and Debian's Chromium driven by playwright-core. Nothing is mocked: the page talks to
 * the server over HTTP and WebSocket, and the server reads and writes real files.
 */
import { spawn, spawnSync, type ChildProcess } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, mkdtempSync, readdirSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { basename, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { watch } from 'node:fs';
import { chromium, type Browser, type BrowserContext, type Page } from 'playwright-core';

export const REPO = fileURLToPath(new URL('../', import.meta.url));
const CLI = join(REPO, 'apps/server/bin/skillflow.js');
const EDITOR = join(REPO, 'apps/editor');
export const CHROMIUM = '/usr/bin/chromium';

/**
 * The flags of the house rules. playwright-core adds `--headless` itself and gives every launch a
 * fresh temporary `--user-data-dir` (it refuses one passed in `args`), removed when the browser closes.
 */
const CHROMIUM_FLAGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

export function launchBrowser(): Promise<Browser> {
  if (!existsSync(CHROMIUM))
    throw new Error(
      `${CHROMIUM} is missing: run 'npm test' (installs Debian's chromium) or 'apt-get install chromium'`,
    );
  return chromium.launch({ executablePath: CHROMIUM, headless: true, args: CHROMIUM_FLAGS });
}

/** Newest modification time of any file under `dir`. */
function newest(dir: string): number {
  let t = 0;
  for (const name of readdirSync(dir)) {
    if (name === 'node_modules' || name === 'dist') continue;
    const p = join(dir, name);
    const s = statSync(p);
    t = Math.max(t, s.isDirectory() ? newest(p) : s.mtimeMs);
  }
  return t;
}

/**
 * Builds the editor bundle when it is missing or older than its sources (the editor's and core's),
 * so the tests never run against a stale bundle. Parallel test files share one build: the first
 * takes a lock directory, the others wait for it to go away.
 */
export async function ensureEditorBuilt(): Promise<void> {
  const index = join(EDITOR, 'dist/index.html');
  const fresh = () =>
    existsSync(index) &&
    statSync(index).mtimeMs >=
      Math.max(
        newest(join(EDITOR, 'src')),
        newest(join(REPO, 'packages/core/src')),
        statSync(join(EDITOR, 'index.html')).mtimeMs,
      );
  if (fresh()) return;
  const lock = join(EDITOR, '.build-lock');
  try {
    mkdirSync(lock);
  } catch {
    await new Promise<void>((done) => {
      const w = watch(EDITOR, () => {
        if (!existsSync(lock)) {
          w.close();
          done();
        }
      });
      if (!existsSync(lock)) {
        w.close();
        done();
      }
    });
    return;
  }
  try {
    const r = spawnSync('npm', ['run', '--silent', 'build', '-w', '@skillflow/editor'], {
      cwd: REPO,
      encoding: 'utf8',
    });
    if (r.status !== 0) throw new Error(`building the editor failed:\n${r.stdout}\n${r.stderr}`);
  } finally {
    rmSync(lock, { recursive: true, force: true });
  }
}

export interface ScenarioServer {
  readonly url: string;
  /** The scenario folder the server works on (a copy; tests may read and change its files). */
  readonly dir: string;
  /** The server's data folder (database, the robots' broker logins), when started with `data`. */
  readonly dataDir?: string;
  /** Where robot services connect (the embedded MQTT broker). */
  readonly brokerUrl?: string;
  stop(): Promise<void>;
}

/**
 * Copies `models/<scenario>` or a fixture folder (and the schemas its files point to) into a temp folder, lets
 * `prepare` add or change files there, and starts `skillflow serve` on it with free ports and no
 * database.
 */
export async function startScenarioServer(
  scenario = 'mrk40',
  prepare?: (dir: string) => void,
  options: { readonly data?: boolean } = {},
): Promise<ScenarioServer> {
  await ensureEditorBuilt();
  const root = mkdtempSync(join(tmpdir(), 'skillflow-e2e-'));
  // A data folder when the test needs what serve keeps there (runs' events, the robots' broker logins for sim-robots).
  const dataDir = options.data ? join(root, 'data') : '';
  // A bundled scenario by name, or a fixture by its path in the repo (`apps/server/test/fixtures/worker-step`).
  const name = basename(scenario);
  cpSync(scenario.includes('/') ? join(REPO, scenario) : join(REPO, 'models', scenario), join(root, 'models', name), {
    recursive: true,
  });
  cpSync(join(REPO, 'models', 'schema'), join(root, 'models', 'schema'), { recursive: true });
  const dir = join(root, 'models', name);
  prepare?.(dir);
  const child: ChildProcess = spawn(
    process.execPath,
    [CLI, 'serve', '--models', dir, '--port', '0', '--mqtt-port', '0', '--data', dataDir],
    { cwd: REPO, stdio: ['ignore', 'pipe', 'pipe'] },
  );
  // A test run that ends early (a timeout, Ctrl+C) takes its server with it.
  const orphan = () => child.kill('SIGKILL');
  process.once('exit', orphan);
  let out = '';
  let err = '';
  const url = await new Promise<string>((resolve, reject) => {
    child.stderr!.on('data', (d) => (err += d));
    child.stdout!.on('data', (d) => {
      out += d;
      const m = /on (http:\/\/\S+)/.exec(out);
      if (m) resolve(m[1]!);
    });
    child.once('close', (code) => reject(new Error(`skillflow serve exited with ${code}:\n${out}\n${err}`)));
  });
  const broker = /robot services: (\S+)/.exec(out)?.[1];
  return {
    url,
    dir,
    ...(dataDir ? { dataDir } : {}),
    ...(broker ? { brokerUrl: broker } : {}),
    stop: () =>
      new Promise<void>((done) => {
        if (child.exitCode !== null) {
          rmSync(root, { recursive: true, force: true });
          return done();
        }
        child.once('close', () => {
          process.off('exit', orphan);
          rmSync(root, { recursive: true, force: true });
          done();
        });
        child.kill('SIGTERM');
      }),
  };
}

/** Runs the real `skillflow` command (e.g. `validate`) to its end. */
export function runCli(args: readonly string[]): { code: number | null; stdout: string; stderr: string } {
  const r = spawnSync(process.execPath, [CLI, ...args], { cwd: REPO, encoding: 'utf8', timeout: 60_000 });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

/**
 * A browser context of its own (storage, cookies) per test, with the page's console errors and
 * failed requests collected, so a test can assert the app ran cleanly.
 */
export async function openContext(
  browser: Browser,
  viewport = { width: 1440, height: 900 },
): Promise<{ context: BrowserContext; page: Page; errors: string[] }> {
  const context = await browser.newContext({ viewport, locale: 'en-US' });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  // Failed requests are collected with their URL from the responses; Chromium's own console line
  // for them ("Failed to load resource") names no URL and is left out. A server without
  // authentication has no /api/session: its 404 is how the app learns that.
  page.on('console', (m) => {
    if (m.type() === 'error' && !m.text().startsWith('Failed to load resource')) errors.push(`console: ${m.text()}`);
  });
  page.on('response', (r) => {
    const path = new URL(r.url()).pathname;
    if (r.status() >= 400 && !(path === '/api/session' && r.status() === 404))
      errors.push(`${r.request().method()} ${path}: ${r.status()}`);
  });
  return { context, page, errors };
}
