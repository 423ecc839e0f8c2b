// Scoring an engine the way a worker experiences it (issue 12): each held-out request goes through
// the engine and then through the dialogue's own decisions, the confidence band (§5.2.3, with the
// clear-winner rule and the plausibility of what the utterance names) and the argument extraction with grounding (§5.2.5), so that "intent right after
// rejection" and "arguments right" are what the dialogue would do, for any engine behind `NluEngine`
// (embedded, the nearest-neighbour baseline, Rasa over HTTP).
import {
  EMPTY_MEMORY,
  requestArguments,
  requestIntent,
  type ConfidenceBand,
  type DialogueConfig,
  type DialogueContext,
  type KnowledgeBase,
  type NluParse,
  type TaskLibrary,
} from '@skillflow/core';
import type { HeldOutRequest, HeldOutRequestSet } from '@skillflow/nlu-export';
import type { NluEngine } from './engine.ts';
import { expectedCalibrationError, percentile, type ConfidenceOutcome } from './metrics.ts';

export interface RequestScores {
  readonly inScope: number;
  readonly outOfScope: number;
  /** In scope: the dialogue takes or confirms the intent (no "please rephrase") and it is the expected one. */
  readonly intentAfterRejection: number;
  /** In scope: the engine's best-ranked intent is the expected one, whatever its confidence. */
  readonly topRanked: number;
  /** Out of scope: the dialogue turns the utterance away (asks to rephrase). */
  readonly outOfScopeRejected: number;
  /** In scope: the arguments after grounding are exactly the expected ones (parsed for the expected task). */
  readonly argumentsRight: number;
  /** In scope, naming at least one object: every named object is among the parse's entity values. */
  readonly objectFound: number;
  /** Requests that name an object (the denominator of `objectFound`). */
  readonly namingObjects: number;
  /** Of the best-ranked intent's confidence against whether it is the right one (out of scope: never), over all. */
  readonly ece: number;
  /** How the dialogue would answer the in-scope requests. */
  readonly bands: {
    readonly act: number;
    readonly confirm: number;
    readonly choose: number;
    readonly rephrase: number;
  };
  /** In scope: the share the dialogue asks back between two tasks (band `choose`). */
  readonly askBack: number;
}

export interface RequestError {
  readonly text: string;
  readonly lang: string;
  readonly expected: string | null;
  readonly got: string | null;
  readonly confidence: number;
  readonly band: string;
  readonly problem: 'intent' | 'rejected' | 'accepted_out_of_scope' | 'arguments';
  readonly detail?: string;
}

export interface RequestEvaluation {
  readonly engine: string;
  readonly byLang: Readonly<Record<string, RequestScores>>;
  readonly all: RequestScores;
  readonly latencyMs: { readonly p50: number; readonly p95: number };
  readonly errors: readonly RequestError[];
}

export interface RequestScenario {
  readonly kb: KnowledgeBase;
  readonly library: TaskLibrary;
  readonly config?: Partial<DialogueConfig>;
}

interface Outcome {
  readonly lang: string;
  readonly inScope: boolean;
  readonly accepted: boolean;
  readonly band: ConfidenceBand;
  readonly intentOk: boolean;
  readonly topOk: boolean;
  readonly argsOk: boolean;
  readonly namesObject: boolean;
  readonly objectFound: boolean;
  readonly calibration: ConfidenceOutcome;
}

function sameArgs(a: Readonly<Record<string, unknown>>, b: Readonly<Record<string, string>>): boolean {
  const ka = Object.keys(a).filter((k) => a[k] !== undefined);
  return ka.length === Object.keys(b).length && ka.every((k) => String(a[k]) === b[k]);
}

function scores(list: readonly Outcome[]): RequestScores {
  const ins = list.filter((o) => o.inScope);
  const oos = list.filter((o) => !o.inScope);
  const share = (xs: readonly Outcome[], f: (o: Outcome) => boolean) =>
    xs.length === 0 ? NaN : xs.filter(f).length / xs.length;
  const naming = ins.filter((o) => o.namesObject);
  return {
    inScope: ins.length,
    outOfScope: oos.length,
    intentAfterRejection: share(ins, (o) => o.accepted && o.intentOk),
    topRanked: share(ins, (o) => o.topOk),
    outOfScopeRejected: share(oos, (o) => !o.accepted),
    argumentsRight: share(ins, (o) => o.argsOk),
    objectFound: share(naming, (o) => o.objectFound),
    namingObjects: naming.length,
    ece: expectedCalibrationError(list.map((o) => o.calibration)),
    askBack: share(ins, (o) => o.band === 'choose'),
    bands: {
      act: ins.filter((o) => o.band === 'act').length,
      confirm: ins.filter((o) => o.band === 'confirm').length,
      choose: ins.filter((o) => o.band === 'choose').length,
      rephrase: ins.filter((o) => o.band === 'rephrase').length,
    },
  };
}

/** Runs every request of `set` through `engine` (already trained) and the dialogue's decisions. */
export async function evaluateRequests(
  engine: NluEngine,
  scenario: RequestScenario,
  set: HeldOutRequestSet,
): Promise<RequestEvaluation> {
  const ctx: DialogueContext = {
    kb: scenario.kb,
    library: scenario.library,
    ...(scenario.config ? { config: scenario.config } : {}),
    ...(set.workerLocation !== undefined ? { workerLocation: set.workerLocation } : {}),
  };
  const outcomes: Outcome[] = [];
  const errors: RequestError[] = [];
  const latencies: number[] = [];
  for (const u of set.utterances) {
    const t0 = performance.now();
    const parse: NluParse = await engine.parse(u.text, u.lang);
    latencies.push(performance.now() - t0);
    outcomes.push(judge(u, parse, ctx, scenario, errors));
  }
  const langs = [...new Set(outcomes.map((o) => o.lang))].sort();
  return {
    engine: engine.kind,
    byLang: Object.fromEntries(langs.map((l) => [l, scores(outcomes.filter((o) => o.lang === l))])),
    all: scores(outcomes),
    latencyMs: { p50: percentile(latencies, 50), p95: percentile(latencies, 95) },
    errors,
  };
}

function judge(
  u: HeldOutRequest,
  parse: NluParse,
  ctx: DialogueContext,
  scenario: RequestScenario,
  errors: RequestError[],
): Outcome {
  // The dialogue's own reading: its band, and the intent it takes when what the utterance names rules
  // out the engine's best (manager.ts `understood`).
  const { intent, band, alternative } = requestIntent(ctx, parse);
  const accepted = band !== 'rephrase';
  const got = intent?.name ?? null;
  // A question between two tasks is right when the expected one is among them.
  const offered = alternative === undefined ? [got] : [got, alternative.name];
  const top = parse.intent ?? parse.ranking[0] ?? null;
  const inScope = u.intent !== null;
  const intentOk = offered.includes(u.intent);
  const base = { text: u.text, lang: u.lang, expected: u.intent, got, confidence: intent?.confidence ?? 0, band };
  let argsOk = true;
  let namesObject = false;
  let objectFound = true;
  if (inScope) {
    if (!accepted) errors.push({ ...base, problem: 'rejected' });
    else if (!intentOk) errors.push({ ...base, problem: 'intent' });
    const memory = { ...EMPTY_MEMORY, objects: [...u.memory] };
    const { args } = requestArguments(ctx, u.intent!, parse, memory);
    argsOk = sameArgs(args, u.args);
    if (!argsOk)
      errors.push({
        ...base,
        problem: 'arguments',
        detail: `got ${JSON.stringify(args)}, expected ${JSON.stringify(u.args)}`,
      });
    const named = Object.entries(u.args).filter(
      ([p, v]) =>
        !u.grounded.includes(p) && scenario.kb.getInstance(v) !== undefined && scenario.kb.getLocation(v) === undefined,
    );
    namesObject = named.length > 0;
    const values = new Set(parse.entities.map((e) => e.value));
    objectFound = named.every(([, v]) => values.has(v));
  } else if (accepted) errors.push({ ...base, problem: 'accepted_out_of_scope' });
  return {
    lang: u.lang,
    inScope,
    accepted,
    band,
    intentOk,
    topOk: (parse.ranking[0]?.name ?? null) === u.intent,
    argsOk,
    namesObject,
    objectFound,
    calibration: {
      confidence: Math.min(1, Math.max(0, top?.confidence ?? 0)),
      correct: inScope && top?.name === u.intent,
    },
  };
}
