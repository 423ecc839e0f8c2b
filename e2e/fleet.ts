/**
 * The simulated fleet for browser tests: `skillflow sim-robots` as a user starts it, against the
 * test's own server (its broker, and the broker logins serve wrote into its data folder).
 */
import { spawn, type ChildProcess } from 'node:child_process';
import { join } from 'node:path';
import { REPO, type ScenarioServer } from './harness.ts';

const CLI = join(REPO, 'apps/server/bin/skillflow.js');

export interface SimFleet {
  output(): string;
  stop(): Promise<void>;
}

/**
 * Starts one simulated robot service per robot of the server's scenario and resolves once the
 * server reports `count` of them ready (online with their factsheet: the planner gives them work).
 */
export async function startSimRobots(
  server: ScenarioServer,
  count: number,
  args: readonly string[] = [],
): Promise<SimFleet> {
  if (!server.dataDir || !server.brokerUrl)
    throw new Error('start the server with { data: true } so that sim-robots finds its broker and logins');
  const child: ChildProcess = spawn(
    process.execPath,
    [CLI, 'sim-robots', '--models', server.dir, '--broker', server.brokerUrl, '--data', server.dataDir, ...args],
    { cwd: REPO, stdio: ['ignore', 'pipe', 'pipe'] },
  );
  const orphan = () => child.kill('SIGKILL');
  process.once('exit', orphan);
  let out = '';
  child.stdout!.on('data', (d) => (out += d));
  child.stderr!.on('data', (d) => (out += d));
  const stop = () =>
    new Promise<void>((done) => {
      process.off('exit', orphan);
      if (child.exitCode !== null) return done();
      child.once('close', () => done());
      child.kill('SIGTERM');
    });
  // The robots join over MQTT; the server says when each is ready (asked until it does, as the
  // server tests do: the condition is awaited, not a time).
  for (;;) {
    if (child.exitCode !== null) throw new Error(`sim-robots exited with ${child.exitCode}:\n${out}`);
    const robots = (await (await fetch(`${server.url}/api/robots`)).json()) as { ready?: boolean }[];
    if (robots.filter((r) => r.ready).length >= count) break;
    await new Promise((r) => setTimeout(r, 100));
  }
  return { output: () => out, stop };
}
