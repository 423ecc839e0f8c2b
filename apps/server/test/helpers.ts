import { spawn, type ChildProcess } from 'node:child_process';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

export const REPO = fileURLToPath(new URL('../../../', import.meta.url));
export const CLI = fileURLToPath(new URL('../bin/skillflow.js', import.meta.url));

export interface CliResult {
  readonly code: number | null;
  readonly stdout: string;
  readonly stderr: string;
}

/** Runs the real `skillflow` command as a user would, with a hard time limit; `input` goes to its stdin. */
export function runCli(args: readonly string[], timeoutMs = 20_000, input?: string): Promise<CliResult> {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, [CLI, ...args], {
      cwd: REPO,
      stdio: [input === undefined ? 'ignore' : 'pipe', 'pipe', 'pipe'],
    });
    if (input !== undefined) child.stdin!.end(input);
    let stdout = '';
    let stderr = '';
    child.stdout!.on('data', (d) => (stdout += d));
    child.stderr!.on('data', (d) => (stderr += d));
    const timer = setTimeout(() => {
      child.kill('SIGKILL');
      reject(new Error(`skillflow ${args.join(' ')} did not finish in ${timeoutMs} ms`));
    }, timeoutMs);
    child.on('close', (code) => {
      clearTimeout(timer);
      resolve({ code, stdout, stderr });
    });
  });
}

/** A long-running `skillflow` command (e.g. sim-robots): resolves once its output matches `ready`. */
export function startCli(
  args: readonly string[],
  ready: RegExp,
  cwd = REPO,
): Promise<{ output: () => string; child: ChildProcess; stop(): Promise<void> }> {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, [CLI, ...args], { cwd, stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    const timer = setTimeout(() => {
      child.kill('SIGKILL');
      reject(new Error(`skillflow ${args.join(' ')} did not get ready: ${out}`));
    }, 30_000);
    const onData = (d: Buffer) => {
      out += d;
      if (!ready.test(out)) return;
      clearTimeout(timer);
      resolve({
        output: () => out,
        child,
        stop: () =>
          new Promise<void>((done) => {
            if (child.exitCode !== null) return done();
            child.once('close', () => done());
            child.kill('SIGTERM');
          }),
      });
    };
    child.stdout!.on('data', onData);
    child.stderr!.on('data', onData);
    child.on('close', (code) => {
      clearTimeout(timer);
      reject(new Error(`skillflow ${args.join(' ')} exited with ${code}: ${out}`));
    });
  });
}

/** Starts `skillflow serve` on a free port and resolves once it prints its URL (`--data` a fresh folder unless `cwd` is given: then its default). */
export function startServe(
  args: readonly string[] = [],
  cwd?: string,
): Promise<{ url: string; output: string; child: ChildProcess; dataDir: string | undefined; stop(): Promise<void> }> {
  return new Promise((resolve, reject) => {
    const dataDir = cwd ? undefined : mkdtempSync(join(tmpdir(), 'skillflow-data-'));
    const data = dataDir ? ['--data', dataDir] : [];
    const child = spawn(process.execPath, [CLI, 'serve', '--port', '0', '--mqtt-port', '0', ...data, ...args], {
      cwd: cwd ?? REPO,
      stdio: ['ignore', 'pipe', 'pipe'],
    });
    let out = '';
    let err = '';
    const timer = setTimeout(() => {
      child.kill('SIGKILL');
      reject(new Error(`serve did not start: ${out}${err}`));
    }, 20_000);
    child.stderr.on('data', (d) => (err += d));
    child.stdout.on('data', (d) => {
      out += d;
      const m = /on (http:\/\/\S+)/.exec(out);
      if (m) {
        clearTimeout(timer);
        resolve({
          url: m[1]!,
          output: out,
          child,
          // Where serve wrote its database and the robots' broker logins (sim-robots reads them there).
          dataDir,
          stop: () =>
            new Promise<void>((done) => {
              child.once('close', () => done());
              child.kill('SIGTERM');
            }),
        });
      }
    });
    child.on('close', (code) => {
      clearTimeout(timer);
      reject(new Error(`serve exited with ${code}: ${out}${err}`));
    });
  });
}
