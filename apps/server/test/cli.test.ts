import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { runCli, startServe } from './helpers.ts';
import { connectMqtt } from '../src/mqtt/client.ts';

describe('skillflow validate', () => {
  it('accepts the bundled MRK4.0 scenario', async () => {
    const r = await runCli(['validate', '--models', 'models/mrk40']);
    expect(r.stderr).toBe('');
    expect(r.code).toBe(0);
    expect(r.stdout).toMatch(/models\/mrk40: ok — \d+ concepts, \d+ instances, 7 robots, 5 locations/);
  });

  it('lists every error with file and line and exits 1', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skillflow-bad-'));
    writeFileSync(join(dir, 'concepts.yaml'), 'Housing:\n  parents: [Objekt]\nLoop: { parents: [Loop] }\n');
    writeFileSync(join(dir, 'instances.yaml'), 'h1:\n  concepts: [Housing]\n  properties:\n    location: Nowhere\n');
    const r = await runCli(['validate', '--models', dir]);
    expect(r.code).toBe(1);
    const lines = r.stderr.trim().split('\n');
    expect(lines).toEqual([
      expect.stringMatching(
        /concepts\.yaml:2: .*unknown parent concept 'Objekt' \(did you mean 'Object'\?\) \[unknown_parent\]$/,
      ),
      expect.stringMatching(/concepts\.yaml:3: .*'Loop' inherits from itself \[inheritance_cycle\]$/),
      expect.stringMatching(/instances\.yaml:4: .*unknown location 'Nowhere' \[unknown_location\]$/),
      expect.stringMatching(/^3 errors in /),
    ]);
  });

  it('reports a missing folder and missing arguments without a stack trace', async () => {
    const missing = await runCli(['validate', '--models', 'models/does-not-exist']);
    expect(missing.code).toBe(1);
    expect(missing.stderr).toMatch(/scenario folder .* does not exist \[scenario_not_found\]/);
    const noArg = await runCli(['validate']);
    expect(noArg.code).toBe(2);
    expect(noArg.stderr).toContain('--models DIR is required');
    const badOpt = await runCli(['validate', '--model', 'x']);
    expect(badOpt.code).toBe(2);
    expect(badOpt.stderr).not.toMatch(/\n\s+at /);
  });

  it('rejects an unknown command with usage', async () => {
    const r = await runCli(['frobnicate']);
    expect(r.code).toBe(2);
    expect(r.stderr).toContain("unknown command 'frobnicate'");
    expect(r.stderr).toContain('Usage: skillflow');
  });
});

describe('skillflow serve', () => {
  let server: Awaited<ReturnType<typeof startServe>>;
  beforeAll(async () => {
    server = await startServe(['--models', 'models/mrk40']);
  });
  afterAll(async () => {
    await server?.stop();
  });

  it('starts an embedded MQTT broker that robot services can use with the credentials it wrote', async () => {
    const broker = /MQTT broker for robot services: (mqtt:\/\/\S+) \(embedded\)/.exec(server.output)?.[1];
    expect(broker).toMatch(/^mqtt:\/\/127\.0\.0\.1:\d+$/);
    const file = /log in with the credentials in (\S+) /.exec(server.output)?.[1];
    expect(file).toMatch(/mrk40\.robots\.json$/);
    const { robots } = JSON.parse(readFileSync(file!, 'utf8')) as { robots: Record<string, string> };
    expect(Object.keys(robots).sort()).toEqual([
      'Baxter',
      'Kuka',
      'Mavic2',
      'MiR_Toolbox',
      'MobiPick',
      'Sawyer',
      'YuMi',
    ]);
    const client = await connectMqtt(broker!, {
      clientId: 'cli-test',
      username: 'MobiPick',
      password: robots['MobiPick']!,
      reconnectPeriod: 0,
    });
    await client.endAsync();
    await expect(connectMqtt(broker!, { clientId: 'cli-anon', reconnectPeriod: 0 })).rejects.toMatchObject({
      code: 'bad_credentials',
    });
  });

  it('serves the editor at / and at every deep link, its hashed assets cached for good', async () => {
    for (const path of ['/', '/tasks/inspect_object', '/scenario']) {
      const res = await fetch(server.url + path);
      expect(res.status).toBe(200);
      expect(res.headers.get('content-type')).toMatch(/^text\/html/);
      expect(res.headers.get('cache-control')).toBe('no-cache');
      const html = await res.text();
      expect(html).toContain('<div id="root"></div>');
      const script = /<script type="module" crossorigin src="(\/assets\/[^"]+\.js)"/.exec(html)?.[1];
      expect(script).toBeDefined();
      const asset = await fetch(server.url + script);
      expect(asset.status).toBe(200);
      expect(asset.headers.get('cache-control')).toBe('public, max-age=31536000, immutable');
    }
    // A missing asset is a 404, not the app; an unknown API route stays a JSON 404.
    expect((await fetch(`${server.url}/assets/gone-123.js`)).status).toBe(404);
    const api = await fetch(`${server.url}/api/nope`);
    expect(api.status).toBe(404);
    expect(((await api.json()) as { code: string }).code).toBe('not_found');
  });

  it('answers the KB API from the live knowledge base', async () => {
    const inst = (await (
      await fetch(`${server.url}/api/kb/instances/${encodeURIComponent('EdelGold B-')}`)
    ).json()) as { properties: Record<string, unknown>; concepts: string[] };
    expect(inst.properties.location).toBe('Storage');
    expect(inst.properties.manufacturer).toBe('Edelmeier');
    expect(inst.concepts).toEqual(['Edelmeier_Housing', 'GoldFinish']);
    const missing = await fetch(`${server.url}/api/kb/instances/nope`);
    expect(missing.status).toBe(404);
    expect(await missing.json()).toEqual({ code: 'unknown_instance', message: "no instance 'nope'" });
  });

  it('refuses to start on a broken scenario and says why', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skillflow-bad-'));
    writeFileSync(join(dir, 'concepts.yaml'), 'A: { parents: [B] }\nB: { parents: [A] }\n');
    const r = await runCli(['serve', '--port', '0', '--mqtt-port', '0', '--data', '', '--models', dir]);
    expect(r.code).toBe(1);
    expect(r.stderr).toContain('inheritance cycle: A → B → A');
  });

  it('says so when the port is taken', async () => {
    const port = new URL(server.url).port;
    const r = await runCli(['serve', '--port', port, '--mqtt-port', '0', '--data', '']);
    expect(r.code).toBe(1);
    expect(r.stderr).toContain('port already in use');
  });
});

describe('skillflow export', () => {
  it('writes Rasa and Mix training data for models/mrk40 that pass their validators', async () => {
    const out = mkdtempSync(join(tmpdir(), 'skillflow-export-'));
    const rasa = await runCli(['export', 'rasa', '--models', 'models/mrk40', '--out', join(out, 'rasa')]);
    expect(rasa.code).toBe(0);
    expect(rasa.stderr).not.toContain('invalid:');
    expect(
      rasa.stdout
        .trim()
        .split('\n')
        .map((l) => l.slice(out.length + 1))
        .sort(),
    ).toEqual([
      'rasa/de/config.yml',
      'rasa/de/data/nlu.yml',
      'rasa/de/domain.yml',
      'rasa/en/config.yml',
      'rasa/en/data/nlu.yml',
      'rasa/en/domain.yml',
    ]);
    const mix = await runCli(['export', 'mix', '--models', 'models/mrk40', '--out', join(out, 'mix')]);
    expect(mix.code).toBe(0);
    expect(mix.stdout).toContain('mrk40.eng-USA.trsx');
    expect(mix.stdout).toContain('mrk40.deu-DEU.trsx');
    const bad = await runCli(['export', 'csv', '--out', out]);
    expect(bad.code).toBe(2);
  });

  it('exports the workshop scenario in both formats, valid', async () => {
    const out = mkdtempSync(join(tmpdir(), 'skillflow-export-ws-'));
    for (const format of ['rasa', 'mix']) {
      const r = await runCli(['export', format, '--models', 'models/workshop', '--out', join(out, format)]);
      expect(r.code, r.stderr).toBe(0);
      expect(r.stderr).not.toContain('invalid:');
    }
  });
});
