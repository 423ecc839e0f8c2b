// How robot services get their broker logins, with the real commands: the README's two terminals
// (serve writes the credentials into its data folder, sim-robots finds them there), and an external
// Mosquitto over TLS (mqtts://) with a CA, passwords and the shipped ACL.
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { ensureMqttCredentials } from '../src/mqtt/credentials.ts';
import { startMosquitto, writePasswordFile } from '../src/mqtt/mosquitto.ts';
import { SHIPPED_ACL } from '../src/mqtt/acl.ts';
import { selfSignedCert } from '../src/mqtt/testHelpers.ts';
import { loadScenarioDir } from '../src/scenario.ts';
import { REPO, runCli, startCli, startServe } from './helpers.ts';
import { untilReady, untilRun } from './runHelpers.ts';

const MODELS = join(REPO, 'models/mrk40');

const allOnline = (url: string) => untilReady(url, 7);

async function shipTheWatch(url: string): Promise<string> {
  const res = await fetch(`${url}/api/tasks`, {
    method: 'POST',
    headers: { 'content-type': 'application/json' },
    body: JSON.stringify({ task: 'ship_object', args: { x: 'Watch 0815' } }),
  });
  const { id } = (await res.json()) as { id: string };
  const run = await untilRun(url, id, ['done', 'failed', 'blocked']);
  return `${run.state}${run.reason ? `: ${run.reason}` : ''}`;
}

describe('robot logins', () => {
  it("the README's second terminal works as documented: sim-robots finds the credentials serve wrote", async () => {
    // Both commands run in the same folder with their defaults (.data/mrk40.robots.json there).
    const cwd = mkdtempSync(join(tmpdir(), 'skillflow-readme-'));
    const server = await startServe(['--models', MODELS], cwd);
    try {
      expect(server.output).toContain(`${join(cwd, '.data', 'mrk40.robots.json')}`);
      const broker = /MQTT broker for robot services: (mqtt:\/\/\S+)/.exec(server.output)![1]!;
      const sims = await startCli(
        ['sim-robots', '--models', MODELS, '--broker', broker, '--speed', '100'],
        /Baxter: online/,
        cwd,
      );
      try {
        await allOnline(server.url);
        expect(await shipTheWatch(server.url)).toBe('done');
      } finally {
        await sims.stop();
      }
      // Elsewhere (no credentials file) sim-robots says where they are expected and what to do.
      const elsewhere = await runCli(['sim-robots', '--models', MODELS, '--broker', broker, '--robot', 'Kuka'], 20_000);
      expect(elsewhere.code).toBe(1);
      expect(elsewhere.stderr).toMatch(
        /the broker wants passwords: skillflow serve writes them to .*mrk40\.robots\.json; start it first, or pass --robot-credentials FILE/,
      );
    } finally {
      await server.stop();
    }
  }, 90_000);

  it('an external Mosquitto over TLS: serve and sim-robots with --broker mqtts://… --broker-ca, passwords and the ACL', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skillflow-mqtts-'));
    const { certFile, keyFile } = selfSignedCert(dir);
    const scenario = loadScenarioDir(MODELS);
    if (!scenario.ok) throw new Error('scenario');
    const file = join(dir, 'mrk40.robots.json');
    const c = ensureMqttCredentials(
      file,
      [...scenario.value.kb.getRobots()].map((r) => r.id as string),
    );
    if (!c.ok) throw new Error(JSON.stringify(c.issues));
    writePasswordFile(join(dir, 'passwd'), { [c.value.server.username]: c.value.server.password, ...c.value.robots });
    const mosquitto = await startMosquitto({
      passwordFile: join(dir, 'passwd'),
      aclFile: SHIPPED_ACL,
      tls: { certFile: certFile, keyFile: keyFile },
    });
    try {
      expect(mosquitto.url).toMatch(/^mqtts:/);
      // Without the CA the broker's certificate is not trusted: serve says so and stops.
      const untrusted = await runCli([
        'serve',
        '--port',
        '0',
        '--data',
        '',
        '--broker',
        mosquitto.url,
        '--robot-credentials',
        file,
      ]);
      expect(untrusted.code).toBe(1);
      expect(untrusted.stderr).toMatch(/cannot connect to the MQTT broker mqtts:.*TLS/);
      const tls = ['--broker', mosquitto.url, '--broker-ca', certFile, '--robot-credentials', file];
      const server = await startServe(['--models', MODELS, ...tls]);
      try {
        const sims = await startCli(['sim-robots', '--models', MODELS, '--speed', '100', ...tls], /Baxter: online/);
        try {
          await allOnline(server.url);
          expect(await shipTheWatch(server.url)).toBe('done');
        } finally {
          await sims.stop();
        }
      } finally {
        await server.stop();
      }
    } finally {
      await mosquitto.stop();
    }
  }, 90_000);
});
