// A scenario written only from docs/modelling.md (its worked example is this folder, and a test
// keeps the two the same) validates, plans and runs on the simulated fleet: `skillflow serve` and
// `skillflow sim-robots` as a user starts them, a task run ends done, and the KB follows.
import { spawn, type ChildProcess } from 'node:child_process';
import { cpSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { CLI, REPO, runCli, startServe } from './helpers.ts';
import { untilReady, untilRun } from './runHelpers.ts';

const FIXTURE = 'apps/server/test/fixtures/paint-cell';

describe('the paint cell of docs/modelling.md', () => {
  it('validates without a warning and is in canonical form', async () => {
    const r = await runCli(['validate', '--models', FIXTURE]);
    expect(r.stderr).toBe('');
    expect(r.stdout).toBe(`${FIXTURE}: ok — 7 concepts, 11 instances, 6 robots, 3 locations, 2 tasks\n`);
    expect((await runCli(['fmt', '--check', '--models', FIXTURE])).code).toBe(0);
  }, 90_000);

  it('plans: loaders standing at the stations load and unload (the rover is refused there), the shuttle carries, the sprayer paints', async () => {
    const r = await runCli([
      'plan',
      '--models',
      FIXTURE,
      '--task',
      'spray_panel',
      '--arg',
      'panel=front door',
      '--arg',
      'colour=blue',
      '--json',
    ]);
    expect(r.code).toBe(0);
    const { plan } = JSON.parse(r.stdout) as {
      plan: { steps: { robot: string; skill: string; location: string }[]; infeasible: { reasons: string[] }[] };
    };
    expect(plan.steps.map((s) => `${s.robot} ${s.skill} ${s.location}`)).toEqual([
      'intake_arm grab Intake',
      'shuttle move Intake',
      'shuttle store Intake',
      'shuttle move SprayBooth',
      'booth_arm grab SprayBooth',
      'sprayer paint SprayBooth',
      'booth_arm grab SprayBooth',
      'shuttle move SprayBooth',
      'shuttle store SprayBooth',
      'shuttle move DryingRack',
      'rack_arm grab DryingRack',
    ]);
    const reasons = plan.infeasible.flatMap((c) => c.reasons);
    expect(reasons).toContain('rover: grab door A7 at Intake: the task allows only LoaderArm here, and rover is none');
    expect(reasons).toContain(
      'rover: grab door A7 at SprayBooth: door A7 weighs 12 kg, more than the 5 kg rover can carry',
    );
  }, 90_000);

  it('without its turnover before the spraying, validate warns at the node and plan says which requirement no robot meets (--json too)', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'paint-cell-'));
    cpSync(join(REPO, FIXTURE), dir, { recursive: true });
    const file = join(dir, 'tasks/spray_panel.yaml');
    writeFileSync(
      file,
      readFileSync(file, 'utf8')
        .replace('    next: hand_to_sprayer\n', '    next: spray\n')
        .replace(/ {2}hand_to_sprayer:\n {4}type: turnover\n {4}next: spray\n/, ''),
    );
    const v = await runCli(['validate', '--models', dir]);
    expect(v.code).toBe(0);
    expect(v.stderr).toBe(
      `warning: ${join(dir, 'tasks/spray_panel.yaml')}:37: nodes.spray: node 'spray': no single robot can grab at SprayBooth (node 'to_booth:unload_fixed'), move at SprayBooth (node 'to_booth:unload_rover_go'), grab at SprayBooth (node 'to_booth:unload_rover') and paint at SprayBooth, and no turnover lies between them; put a turnover node between them so that another robot takes over (grab at SprayBooth: booth_arm, rover; move at SprayBooth: shuttle, rover; paint at SprayBooth: sprayer) [no_robot_for_segment]\n`,
    );
    const p = await runCli([
      'plan',
      '--models',
      dir,
      '--task',
      'spray_panel',
      '--arg',
      'panel=door A7',
      '--arg',
      'colour=red',
      '--json',
    ]);
    expect(p.code).toBe(1);
    const { issue } = JSON.parse(p.stdout) as {
      issue: {
        code: string;
        message: string;
        unmatched: {
          requirement: string;
          actions: string[];
          closest: { robot: string; meets: string[]; lacks: string[] }[];
        };
      };
    };
    expect(issue.code).toBe('no_capable_robots');
    expect(issue.unmatched.actions).toEqual(['to_booth:unload_fixed', 'spray']);
    expect(issue.unmatched.closest[0]).toEqual({
      robot: 'booth_arm',
      meets: ['grab at SprayBooth'],
      lacks: ['paint at SprayBooth'],
    });
    expect(p.stderr).toContain(
      "no robot can do {(grab, {SprayBooth}), (paint, {SprayBooth})} alone (the work of 'to_booth:unload_fixed', 'spray', with no turnover between)",
    );
  }, 90_000);

  describe('runs on the simulated fleet', () => {
    let serve: Awaited<ReturnType<typeof startServe>>;
    let robots: ChildProcess;
    let robotsOutput = '';

    beforeAll(async () => {
      serve = await startServe(['--models', FIXTURE]);
      const broker = /robot services: (\S+)/.exec(serve.output)![1]!;
      robots = spawn(
        process.execPath,
        [CLI, 'sim-robots', '--models', FIXTURE, '--broker', broker, '--data', serve.dataDir!, '--speed', '200'],
        { cwd: REPO, stdio: ['ignore', 'pipe', 'pipe'] },
      );
      robots.stdout!.on('data', (d) => (robotsOutput += d));
      robots.stderr!.on('data', (d) => (robotsOutput += d));
      // The server plans with a robot service once it is online and its factsheet has arrived.
      await untilReady(serve.url, 6, () =>
        robots.exitCode !== null ? `sim-robots exited: ${robotsOutput}` : undefined,
      );
    }, 60_000);

    afterAll(async () => {
      if (robots && robots.exitCode === null) {
        const gone = new Promise((r) => robots.once('close', r));
        robots.kill('SIGTERM');
        await gone;
      }
      await serve?.stop();
    });

    it('spray_panel ends done: the door is blue and on the drying rack', async () => {
      const res = await fetch(`${serve.url}/api/tasks`, {
        method: 'POST',
        headers: { 'content-type': 'application/json' },
        body: JSON.stringify({ task: 'spray_panel', args: { panel: 'door A7', colour: 'blue' } }),
      });
      expect(res.status).toBe(202);
      const { id } = (await res.json()) as { id: string };
      const run = await untilRun(serve.url, id, ['done', 'failed', 'blocked', 'cancelled']);
      expect(run.reason).toBeNull();
      expect(run.state).toBe('done');
      expect(run.steps.every((s) => s.status === 'finished')).toBe(true);
      expect(run.steps.find((s) => s.skill === 'paint')?.robot).toBe('sprayer');
      const door = (await (await fetch(`${serve.url}/api/kb/instances/${encodeURIComponent('door A7')}`)).json()) as {
        location: string;
        properties: Record<string, unknown>;
      };
      expect(door.location).toBe('DryingRack');
      expect(door.properties['colour']).toBe('blue');
    }, 90_000);
  });
});
