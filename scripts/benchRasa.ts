// `npm run bench:rasa` (not part of `npm test`): the peer, side by side (issue 12). Installs Rasa
// 3.6.21 into a local venv made from Python 3.10 (Rasa 3.6 needs Python < 3.11), trains it on our
// own Rasa export per scenario and language (`rasa train nlu`), serves each model on loopback
// (`rasa run --enable-api`), and scores Rasa and the embedded engine on the same held-out request
// sets (models/<scenario>/nlu/paraphrases.yaml) through the same dialogue decisions.
//
// Environment: RASA_VENV (default .venv-rasa), PYTHON310 (default: pyenv's 3.10.13), RASA_PORT (5905).
//
// Measured once (shared 2-core machine): intent right after rejection embedded / Rasa — mrk40 en
// 0.981 / 0.963, de 0.942 / 0.962, workshop en 0.947 / 0.947, de 0.973 / 1.00; out-of-scope rejected
// 1.00 / 0.00–0.07; arguments right 1.00 / 0.78–0.92; object found 1.00 / 0.93–1.00 (0.41–0.55
// before the export carried per-language names, lookup-table extraction and German declensions);
// ECE 0.04–0.07 / 0.27–0.30; training 0.3–0.7 s / 137–263 s per language.
import { spawn, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { exportRasa } from '@skillflow/nlu-export';
import { EmbeddedNluEngine } from '../apps/server/src/nlu/embedded/index.ts';
import { bundledHeldOutScenarios, pooledChecks } from '../apps/server/src/nlu/heldOutSets.ts';
import { RasaHttpEngine } from '../apps/server/src/nlu/remote.ts';
import { evaluateRequests, type RequestScores } from '../apps/server/src/nlu/requests.ts';

const root = new URL('..', import.meta.url).pathname;
const venv = process.env['RASA_VENV'] ?? join(root, '.venv-rasa');
const rasa = join(venv, 'bin', 'rasa');
const port = Number(process.env['RASA_PORT'] ?? 5905);

function run(cmd: string, args: string[], cwd = root): void {
  const r = spawnSync(cmd, args, { cwd, stdio: 'inherit' });
  if (r.status !== 0) throw new Error(`${cmd} ${args.join(' ')} exited with ${r.status}`);
}

function ensureRasa(): void {
  if (existsSync(rasa)) return;
  const pyenvRoot = spawnSync('pyenv', ['root'], { encoding: 'utf8' }).stdout?.trim();
  const python =
    process.env['PYTHON310'] ?? (pyenvRoot ? join(pyenvRoot, 'versions', '3.10.13', 'bin', 'python') : 'python3.10');
  console.log(`installing Rasa 3.6.21 into ${venv} (a few minutes, about 2.7 GB)`);
  run(python, ['-m', 'venv', venv]);
  run(join(venv, 'bin', 'pip'), ['install', '-q', '--upgrade', 'pip', 'setuptools<70', 'wheel']);
  run(join(venv, 'bin', 'pip'), ['install', '-q', 'rasa==3.6.21']);
}

async function waitForServer(url: string, child: ReturnType<typeof spawn>): Promise<void> {
  for (let i = 0; i < 600; i++) {
    if (child.exitCode !== null) throw new Error(`rasa run exited with ${child.exitCode}`);
    try {
      const r = await fetch(`${url}/status`);
      if (r.ok && ((await r.json()) as { model_file?: string }).model_file) return;
    } catch {
      /* not up yet */
    }
    await new Promise((r) => setTimeout(r, 1000));
  }
  throw new Error('rasa run did not come up within 10 minutes');
}

const fmt = (x: number) => (Number.isFinite(x) ? x.toFixed(3) : '  –  ');
const rows: string[] = [];
function row(label: string, ours: RequestScores, peer: RequestScores, trainOurs: number, trainPeer: number): void {
  rows.push(
    [
      label.padEnd(22),
      fmt(ours.intentAfterRejection),
      fmt(peer.intentAfterRejection),
      fmt(ours.topRanked),
      fmt(peer.topRanked),
      fmt(ours.outOfScopeRejected),
      fmt(peer.outOfScopeRejected),
      fmt(ours.argumentsRight),
      fmt(peer.argumentsRight),
      fmt(ours.objectFound),
      fmt(peer.objectFound),
      fmt(ours.ece),
      fmt(peer.ece),
      `${(trainOurs / 1000).toFixed(2)} s`.padStart(8),
      `${(trainPeer / 1000).toFixed(0)} s`.padStart(6),
    ].join(' | '),
  );
}

ensureRasa();
const work = mkdtempSync(join(tmpdir(), 'skillflow-rasa-'));
try {
  for (const scenario of bundledHeldOutScenarios()) {
    const ours = new EmbeddedNluEngine();
    const t0 = performance.now();
    await ours.train(scenario.corpora);
    const oursTrainMs = performance.now() - t0;
    for (const corpus of scenario.corpora) {
      const lang = corpus.lang;
      const set = { ...scenario.set, utterances: scenario.set.utterances.filter((u) => u.lang === lang) };
      const dir = join(work, scenario.name, lang);
      for (const [path, text] of Object.entries(exportRasa(corpus, { dir: () => '' }).files)) {
        mkdirSync(dirname(join(dir, path)), { recursive: true });
        writeFileSync(join(dir, path), text);
      }
      console.log(`\n== ${scenario.name} ${lang}: rasa train nlu`);
      const t1 = performance.now();
      run(
        rasa,
        [
          'train',
          'nlu',
          '--config',
          'config.yml',
          '--nlu',
          'data/nlu.yml',
          '--out',
          'models',
          '--fixed-model-name',
          'model',
          '--quiet',
        ],
        dir,
      );
      const rasaTrainMs = performance.now() - t1;
      const model = readdirSync(join(dir, 'models')).find((f) => f.endsWith('.tar.gz'))!;
      const server = spawn(
        rasa,
        ['run', '--enable-api', '-m', join(dir, 'models', model), '-i', '127.0.0.1', '-p', String(port)],
        { cwd: dir, stdio: 'ignore' },
      );
      try {
        const url = `http://127.0.0.1:${port}`;
        await waitForServer(url, server);
        const rasaEngine = new RasaHttpEngine({ [lang]: url });
        const peer = await evaluateRequests(rasaEngine, scenario, set);
        const mine = await evaluateRequests(ours, scenario, set);
        row(`${scenario.name} ${lang}`, mine.all, peer.all, oursTrainMs, rasaTrainMs);
        console.log(rows.at(-1));
        for (const e of peer.errors)
          console.log(`   rasa ${e.problem}: "${e.text}" → ${e.got} ${e.confidence.toFixed(2)} ${e.detail ?? ''}`);
        // The overfitting checks (unseen*.yaml, pooled): phrasings neither engine was tuned on, so the
        // fairest side-by-side of how each carries over to what workers say.
        const pooled = pooledChecks(scenario);
        const checks = { ...pooled, utterances: pooled.utterances.filter((u) => u.lang === lang) };
        const peerChecks = await evaluateRequests(rasaEngine, scenario, checks);
        const mineChecks = await evaluateRequests(ours, scenario, checks);
        row(`${scenario.name} ${lang} unseen`, mineChecks.all, peerChecks.all, oursTrainMs, rasaTrainMs);
        console.log(rows.at(-1));
        for (const e of peerChecks.errors)
          console.log(`   rasa ${e.problem}: "${e.text}" → ${e.got} ${e.confidence.toFixed(2)} ${e.detail ?? ''}`);
      } finally {
        server.kill('SIGTERM');
        await new Promise((r) => server.once('exit', r));
      }
    }
  }
} finally {
  rmSync(work, { recursive: true, force: true });
}
console.log(
  '\nembedded vs Rasa 3.6.21 DIET (trained on our Rasa export), same held-out requests, same dialogue decisions',
);
console.log(
  'scenario lang    | intent after rejection | top-ranked | out-of-scope rejected | arguments right | object found | ECE | train ours | train Rasa',
);
console.log('                 |   ours  |  Rasa        | ours | Rasa');
for (const r of rows) console.log(r);
