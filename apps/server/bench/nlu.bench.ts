// NLU engine bench: training time, parse latency, held-out intent accuracy, entity F1 and
// calibration of the embedded engine, each against the trivial nearest-neighbour (Jaccard) engine
// measured in the same run. `nluBenchRows` takes any corpus and held-out list, so the scenarios'
// own sets can be plugged in next to the robot-factory fixture.
import { medianMs, type BenchRow, type BenchSuite } from '../../../scripts/benchKit.ts';
import { NearestNeighbourEngine } from '../src/nlu/baseline.ts';
import { EmbeddedNluEngine } from '../src/nlu/embedded/index.ts';
import type { NluEngine } from '../src/nlu/engine.ts';
import { evaluateEngine, type HeldOutExample } from '../src/nlu/evaluate.ts';
import type { TrainingCorpus } from '@skillflow/core';
import {
  robotFactoryCorpora,
  robotFactoryHeldOut,
  robotFactoryOutOfScope,
} from '../src/nlu/test/robotFactory.fixture.ts';
import { syntheticCorpus } from '../src/nlu/test/synthetic.fixture.ts';
import { readFileSync } from 'node:fs';
import { buildCorpora, parseHeldOut } from '@skillflow/nlu-export';
import { loadScenarioDir } from '../src/scenario.ts';
import { bundledHeldOutScenarios, pooledChecks, type HeldOutScenario } from '../src/nlu/heldOutSets.ts';
import { evaluateRequests, type RequestScores } from '../src/nlu/requests.ts';

/**
 * Issue 12's figures on a scenario's second held-out set (paraphrases.yaml), per language, for the
 * embedded engine beside the nearest-neighbour baseline: intent right after the dialogue's
 * rejection, top-ranked intent, out-of-scope rejected, arguments right after grounding, object
 * found, ECE; training time and parse latency (p95 over 10 passes).
 */
async function requestRows(s: HeldOutScenario): Promise<BenchRow[]> {
  const trainMs = await medianMs(() => new EmbeddedNluEngine().train(s.corpora), 5, 1);
  const refTrainMs = await medianMs(() => new NearestNeighbourEngine().train(s.corpora), 5, 1);
  const engine = new EmbeddedNluEngine();
  const reference = new NearestNeighbourEngine();
  await engine.train(s.corpora);
  await reference.train(s.corpora);
  const ours = await evaluateRequests(engine, s, s.set);
  const ref = await evaluateRequests(reference, s, s.set);
  const checks = [];
  for (const c of s.checks)
    checks.push({
      name: c.name,
      ours: await evaluateRequests(engine, s, c.set),
      ref: await evaluateRequests(reference, s, c.set),
    });
  const latency = async (e: NluEngine) => {
    const times: number[] = [];
    for (let pass = 0; pass < 11; pass++) {
      for (const u of s.set.utterances) {
        const t0 = performance.now();
        await e.parse(u.text, u.lang);
        if (pass > 0) times.push(performance.now() - t0);
      }
    }
    times.sort((a, b) => a - b);
    return times[Math.min(times.length - 1, Math.ceil(0.95 * times.length) - 1)]!;
  };
  const p95 = await latency(engine);
  const refP95 = await latency(reference);
  const name = `${s.name} paraphrases`;
  const rows: BenchRow[] = [
    row(`${name}: train`, trainMs, 'ms', { name: 'nearest-neighbour train', value: refTrainMs }),
    row(`${name}: parse p95`, p95, 'ms', { name: 'nearest-neighbour parse p95', value: refP95 }),
  ];
  for (const [lang, o] of Object.entries(ours.byLang))
    rows.push(...scoreRows(`${name} ${lang} (n=${o.inScope}+${o.outOfScope})`, o, ref.byLang[lang]!, true));
  // The overfitting checks (unseen*.yaml): written before an engine change, never tuned on.
  for (const c of checks)
    for (const [lang, o] of Object.entries(c.ours.byLang))
      rows.push(
        ...scoreRows(`${s.name} ${c.name} ${lang} (n=${o.inScope}+${o.outOfScope})`, o, c.ref.byLang[lang]!, false),
      );
  const pooled = await evaluateRequests(engine, s, pooledChecks(s));
  const pooledRef = await evaluateRequests(reference, s, pooledChecks(s));
  for (const [lang, o] of Object.entries(pooled.byLang))
    rows.push(
      ...scoreRows(
        `${s.name} unseen pooled ${lang} (n=${o.inScope}+${o.outOfScope})`,
        o,
        pooledRef.byLang[lang]!,
        false,
      ),
    );
  return rows;
}

/** The MRK4.0 corpus generated from its task models, and its held-out paraphrases (models/mrk40/nlu). */
function mrk40Set(): NluBenchSet {
  const dir = new URL('../../../models/mrk40/', import.meta.url).pathname;
  const scenario = loadScenarioDir(dir);
  if (!scenario.ok) throw new Error('models/mrk40 does not load');
  const { utterances, problems } = parseHeldOut(readFileSync(`${dir}nlu/heldout.yaml`, 'utf8'));
  if (problems.length) throw new Error(problems.join('\n'));
  const examples = utterances as unknown as HeldOutExample[];
  return {
    name: 'mrk40 en+de',
    corpora: buildCorpora(scenario.value.kb, scenario.value.library),
    heldOut: examples.filter((u) => u.intent !== null),
    outOfScope: examples.filter((u) => u.intent === null),
  };
}

export interface NluBenchSet {
  readonly name: string;
  readonly corpora: readonly TrainingCorpus[];
  /** In-scope held-out utterances (accuracy, entity F1). */
  readonly heldOut: readonly HeldOutExample[];
  /** Utterances that should be rejected (intent null); they count for ECE and rejection rate. */
  readonly outOfScope?: readonly HeldOutExample[];
}

const ratio = (value: number, reference: number): number | undefined =>
  Number.isFinite(value / reference) ? value / reference : undefined;

function row(name: string, value: number, unit: string, reference?: { name: string; value: number }): BenchRow {
  if (reference === undefined) return { name, value, unit };
  const r = ratio(value, reference.value);
  return r === undefined
    ? { name, value, unit, reference: reference.name }
    : { name, value, unit, reference: reference.name, ratio: r };
}

export async function nluBenchRows(
  set: NluBenchSet,
  makeEngine: () => NluEngine = () => new EmbeddedNluEngine(),
  makeReference: () => NluEngine = () => new NearestNeighbourEngine(),
): Promise<BenchRow[]> {
  const engine = makeEngine();
  const reference = makeReference();
  const trainMs = await medianMs(() => makeEngine().train(set.corpora), 5, 1);
  const refTrainMs = await medianMs(() => makeReference().train(set.corpora), 5, 1);
  const all = [...set.heldOut, ...(set.outOfScope ?? [])];
  const options = { extraLatencyPasses: 10 };
  const inScope = await evaluateEngine(engine, set.corpora, set.heldOut, options);
  const refInScope = await evaluateEngine(reference, set.corpora, set.heldOut, options);
  const withRejects = await evaluateEngine(engine, set.corpora, all, { train: false });
  const refName = `${reference.kind}`;
  const rows: BenchRow[] = [
    row(`${set.name}: train`, trainMs, 'ms', { name: `${refName} train`, value: refTrainMs }),
    row(`${set.name}: parse p50`, inScope.latencyMs.p50, 'ms', {
      name: `${refName} parse p50`,
      value: refInScope.latencyMs.p50,
    }),
    row(`${set.name}: parse p95`, inScope.latencyMs.p95, 'ms', {
      name: `${refName} parse p95`,
      value: refInScope.latencyMs.p95,
    }),
    row(`${set.name}: held-out accuracy (n=${set.heldOut.length})`, inScope.accuracy, 'ratio', {
      name: `${refName} accuracy`,
      value: refInScope.accuracy,
    }),
  ];
  for (const [lang, acc] of Object.entries(inScope.accuracyByLang)) {
    rows.push(
      row(`${set.name}: held-out accuracy ${lang}`, acc, 'ratio', {
        name: `${refName} accuracy ${lang}`,
        value: refInScope.accuracyByLang[lang] ?? NaN,
      }),
    );
  }
  rows.push(
    row(`${set.name}: entity F1`, inScope.entities.f1, 'ratio'),
    row(`${set.name}: entity precision`, inScope.entities.precision, 'ratio'),
    row(`${set.name}: entity recall`, inScope.entities.recall, 'ratio'),
    row(`${set.name}: ECE (held-out + out-of-scope, n=${all.length})`, withRejects.ece, 'ratio'),
  );
  if ((set.outOfScope ?? []).length > 0) {
    const rejected = all.length * withRejects.accuracy - set.heldOut.length * inScope.accuracy;
    rows.push(row(`${set.name}: out-of-scope rejected`, rejected / set.outOfScope!.length, 'ratio'));
  }
  return rows;
}

/** One set's figures for one language, each beside the nearest-neighbour baseline's. */
function scoreRows(n: string, o: RequestScores, r: RequestScores, withObjects: boolean): BenchRow[] {
  const beside = (value: number) => ({ name: 'baseline', value });
  return [
    row(`${n}: intent after rejection`, o.intentAfterRejection, 'ratio', beside(r.intentAfterRejection)),
    row(`${n}: top-ranked intent`, o.topRanked, 'ratio', beside(r.topRanked)),
    row(`${n}: out-of-scope rejected`, o.outOfScopeRejected, 'ratio', beside(r.outOfScopeRejected)),
    row(`${n}: arguments right`, o.argumentsRight, 'ratio', beside(r.argumentsRight)),
    ...(withObjects
      ? [row(`${n}: object found (n=${o.namingObjects})`, o.objectFound, 'ratio', beside(r.objectFound))]
      : []),
    row(`${n}: ECE`, o.ece, 'ratio', beside(r.ece)),
    // Two-way questions ("Soll ich … oder …?") among the in-scope requests; kept at most 0.10.
    row(`${n}: asked back between two tasks`, o.askBack, 'ratio', beside(r.askBack)),
  ];
}

const suite: BenchSuite = {
  name: 'NLU (embedded engine vs nearest-neighbour baseline)',
  async run() {
    const rows: BenchRow[] = [];
    for (const scenario of bundledHeldOutScenarios()) rows.push(...(await requestRows(scenario)));
    rows.push(...(await nluBenchRows(mrk40Set())));
    rows.push(
      ...(await nluBenchRows({
        name: 'robot-factory en+de',
        corpora: robotFactoryCorpora,
        heldOut: robotFactoryHeldOut,
        outOfScope: robotFactoryOutOfScope,
      })),
    );
    // Training cost at scenario scale: ~20 intents × 200 examples, 100 entity values.
    const large = [syntheticCorpus()];
    const largeMs = await medianMs(() => new EmbeddedNluEngine().train(large), 3, 1);
    const largeRefMs = await medianMs(() => new NearestNeighbourEngine().train(large), 3, 1);
    rows.push(
      row('synthetic 20×200: train', largeMs, 'ms', { name: 'nearest-neighbour-jaccard train', value: largeRefMs }),
    );
    return rows;
  },
};

export default suite;
