/**
 * The real server with its simulated fleet, for the voice and floor tests: `skillflow serve` on a
 * copy of a bundled scenario with a data folder of its own (the robots' broker logins are written
 * there), and `skillflow sim-robots --data <that folder>` joining over the server's broker, fast.
 * Resolves once every robot is ready (online with its factsheet), so the planner gives them work.
 */
import { spawn, type ChildProcess } from 'node:child_process';
import { cpSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { basename, join } from 'node:path';
import { ensureEditorBuilt, REPO } from '../harness.ts';

const CLI = join(REPO, 'apps/server/bin/skillflow.js');

export interface FleetServer {
  readonly url: string;
  readonly dir: string;
  readonly dataDir: string;
  /** GET a JSON route of the server. */
  get<T>(path: string): Promise<T>;
  stop(): Promise<void>;
}

function waitForOutput(child: ChildProcess, pattern: RegExp, what: string): Promise<RegExpExecArray> {
  return new Promise((resolve, reject) => {
    let out = '';
    const onData = (d: Buffer) => {
      out += d;
      const m = pattern.exec(out);
      if (m) resolve(m);
    };
    child.stdout!.on('data', onData);
    child.stderr!.on('data', onData);
    child.once('close', (code) => reject(new Error(`${what} exited with ${code}:\n${out}`)));
  });
}

function stopChild(child: ChildProcess): Promise<void> {
  return new Promise((done) => {
    if (child.exitCode !== null || child.signalCode !== null) return done();
    child.once('close', () => done());
    child.kill('SIGTERM');
  });
}

/** `scenario`: a bundled scenario's name (`mrk40`), or a folder relative to the repository (a test fixture). */
export async function startFleetServer(scenario: string, options: { speed?: number; env?: Readonly<Record<string, string>> } = {}): Promise<FleetServer> {
  await ensureEditorBuilt();
  const root = mkdtempSync(join(tmpdir(), 'skillflow-voice-'));
  const source = scenario.includes('/') ? join(REPO, scenario) : join(REPO, 'models', scenario);
  const dir = join(root, 'models', basename(source));
  cpSync(source, dir, { recursive: true });
  cpSync(join(REPO, 'models', 'schema'), join(root, 'models', 'schema'), { recursive: true });
  const dataDir = join(root, 'data');
  const serve = spawn(process.execPath, [CLI, 'serve', '--models', dir, '--port', '0', '--mqtt-port', '0', '--data', dataDir], { cwd: REPO, stdio: ['ignore', 'pipe', 'pipe'], env: { ...process.env, ...options.env } });
  const children: ChildProcess[] = [serve];
  const orphans = () => children.forEach((c) => { c.kill('SIGKILL'); });
  process.once('exit', orphans);
  const stop = async () => {
    for (const c of [...children].reverse()) await stopChild(c);
    process.off('exit', orphans);
    rmSync(root, { recursive: true, force: true });
  };
  try {
    const [, url, broker] = await waitForOutput(serve, /on (http:\/\/\S+)[\s\S]*robot services: (\S+)|robot services: (\S+)[\s\S]*on (http:\/\/\S+)/, 'skillflow serve').then((m) => (m[1] ? m : [m[0], m[4], m[3]]));
    const robots = spawn(process.execPath, [CLI, 'sim-robots', '--models', dir, '--broker', broker!, '--data', dataDir, '--speed', String(options.speed ?? 50)], { cwd: REPO, stdio: ['ignore', 'pipe', 'pipe'] });
    children.push(robots);
    let robotsOut = '';
    robots.stdout!.on('data', (d) => (robotsOut += d));
    robots.stderr!.on('data', (d) => (robotsOut += d));
    const get = async <T,>(path: string): Promise<T> => (await (await fetch(`${url}${path}`)).json()) as T;
    // The planner gives work to robots that are online with their factsheet.
    const deadline = Date.now() + 60_000;
    for (;;) {
      const list = await get<{ ready: boolean }[]>('/api/robots');
      if (list.length && list.every((r) => r.ready)) break;
      if (robots.exitCode !== null) throw new Error(`sim-robots exited: ${robotsOut}`);
      if (Date.now() > deadline) throw new Error(`the robots did not get ready: ${robotsOut}`);
      await new Promise((r) => setTimeout(r, 100));
    }
    return { url: url!, dir, dataDir, get, stop };
  } catch (e) {
    await stop();
    throw e;
  }
}
