import { existsSync, mkdtempSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { exportTargets } from '../src/exportCommand.ts';
import { runCli } from './helpers.ts';

describe('skillflow plan takes names and synonyms, as the dialogue does', () => {
  it('says which instance a synonym meant, for --arg and --at', async () => {
    const r = await runCli([
      'plan',
      '--task',
      'inspect_object',
      '--arg',
      'object=gold housing',
      '--at',
      'Edelgold housing=my workplace',
    ]);
    expect(r.code).toBe(0);
    expect(r.stderr).toBe("object: 'gold housing' is EdelGold B-, by its synonym\n");
    expect(r.stdout).toMatch(/^Plan for inspect_object\(object = EdelGold B-\)/);
    // --at put the housing at the workplace: the first grab happens there.
    expect(r.stdout).toMatch(/grab EdelGold B- +Workplace/);
  }, 90_000);

  it('--json lists how each argument was read; a typo is forgiven, an unknown name gets a did-you-mean, an id stays an id', async () => {
    const json = await runCli(['plan', '--task', 'inspect_object', '--arg', 'object=EdelGold', '--json']);
    expect(json.code).toBe(0);
    expect(JSON.parse(json.stdout).arguments).toEqual([
      { parameter: 'object', given: 'EdelGold', id: 'EdelGold B-', name: 'EdelGold B-', via: 'synonym' },
    ]);
    // A typo the dialogue forgives is forgiven here too, and said so.
    const typo = await runCli(['plan', '--task', 'inspect_object', '--arg', 'object=gold housnig']);
    expect(typo.code).toBe(0);
    expect(typo.stderr).toBe("object: 'gold housnig' is EdelGold B-, by its similar name\n");
    const unknown = await runCli(['plan', '--task', 'inspect_object', '--arg', 'object=Precise Clock A4']);
    expect(unknown.code).toBe(2);
    expect(unknown.stderr).toBe(
      "skillflow plan: --arg object: I do not know any object called 'Precise Clock A4' (did you mean 'Precise Clock A3'?)\n",
    );
    const id = await runCli(['plan', '--task', 'inspect_object', '--arg', 'object=EdelGold B-']);
    expect(id.code).toBe(0);
    expect(id.stderr).toBe('');
  }, 90_000);
});

describe('skillflow export names files as asked', () => {
  it('mix --out mix.trsx: one file per language named after it, and says so; rasa --out x.yml is refused with the reason', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'skillflow-export-'));
    const r = await runCli(['export', 'mix', '--out', join(dir, 'mix.trsx')]);
    expect(r.code).toBe(0);
    expect(readdirSync(dir).sort()).toEqual(['mix.deu-DEU.trsx', 'mix.eng-USA.trsx']);
    expect(r.stderr).toContain(
      `a TRSX file holds one language and the scenario has 2: writing ${join(dir, 'mix.deu-DEU.trsx')} and ${join(dir, 'mix.eng-USA.trsx')} instead of ${join(dir, 'mix.trsx')}`,
    );
    const rasa = await runCli(['export', 'rasa', '--out', join(dir, 'rasa.yml')]);
    expect(rasa.code).toBe(2);
    expect(rasa.stderr).toMatch(
      /^skillflow export: a Rasa project is several files \(de\/config\.yml, .*\); --out names the folder to write them to, not '.*rasa\.yml'\n$/,
    );
    expect(existsSync(join(dir, 'rasa.yml'))).toBe(false);
  }, 90_000);

  it('a single language goes to exactly the file named; a folder stays a folder', () => {
    expect(exportTargets('mix', '/x/mix.trsx', ['s.eng-USA.trsx'])).toEqual({
      ok: true,
      paths: new Map([['s.eng-USA.trsx', '/x/mix.trsx']]),
    });
    expect(exportTargets('mix', '/x/out', ['s.eng-USA.trsx'])).toEqual({
      ok: true,
      paths: new Map([['s.eng-USA.trsx', '/x/out/s.eng-USA.trsx']]),
    });
  });
});
