/**
 * The dialogue manager (thesis §5.2) as a pure state machine: `step(state, input, ctx)` returns
 * the next state, what to say and what the server should do. No I/O, no clock, no randomness; the
 * KB and the task library are only read.
 *
 *   idle ──utterance──▶ small talk ("hello", "thanks", "that's wrong", "is it there yet?", "stop", "done")
 *                        confidence ≥ act ──────────────┐
 *                        confirm ≤ c < act, or a clear winner ─▶ confirming_intent ─yes─┤   ─no─▶ idle
 *                        c < confirm ─▶ "please rephrase" (idle)                        ▼
 *              initialize (§6.2.1): a given value of the wrong type ─▶ say why first, ask it again
 *              asking_parameter ◀── a parameter is missing (enquiry, §5.2.4)
 *                                     │ all given
 *                                     ▼
 *              simulate (§6.2.2) ─ no variant ─▶ an optional parameter would make one: ask it (only
 *                                                the values that work); else say the reason, idle
 *              start_task effect, "I'll paint Ball 1 red", idle
 *
 *   "stop" while a task runs ─▶ confirming_stop ─yes─▶ cancel_task effect
 *   task events (the executor's, via the server) ─▶ status speech (§5.2.6), the worker's own steps
 */
import type { KnowledgeBase } from '../kb/knowledgeBase.ts';
import { taskPhrases } from '../kb/vocabulary.ts';
import { exhaustiveSwitchError, fail, ok, type CoreIssue, type Result } from '../issues.ts';
import { entryOf } from '../task/kinds/index.ts';
import type { EntryNode, Parameter } from '../task/model.ts';
import type { ArgumentIssue } from '../task/argumentIssue.ts';
import { initializeTask, type ArgumentValue, type InitializedTask } from '../task/initialize.ts';
import { simulateVariants, type SimulationProblem } from '../task/simulate.ts';
import type { IntentScore, NluParse } from '../nlu.ts';
import {
  argumentsFromUtterance,
  describeRequest,
  question,
  readAnswer,
  spokenLabel,
  spokenValue,
  taskSummary,
  type Env,
} from './arguments.ts';
import { describableValues, objectMentions } from './descriptions.ts';
import { EMPTY_MEMORY, fits, nameOf, objectNames, remember } from './grounding.ts';
import { ACTIVITIES, DIALOGUE_LEXICON, listOf, message, minutesOf, reply, toLang } from './messages.ts';
import { modelSpeech, MODEL_LANG } from './modelText.ts';
import { smallTalkOf, type SmallTalk } from './smallTalk.ts';
import { containsAny, distinctIds, isCancel, matchNames, onlyNo, words, yesOrNo, type YesNo } from './text.ts';
import { stem } from '../text/stem.ts';
import type {
  ConfidenceBand,
  DiscourseMemory,
  EnquiryAnswer,
  DialogueConfig,
  DialogueContext,
  DialogueEffect,
  DialogueInput,
  DialogueState,
  GroundedArgument,
  DialogueLang,
  PendingRequest,
  RequestOutcome,
  RunningRequest,
  UtteranceRecord,
  SpeechReply,
  DialogueStepResult,
  DialogueTaskEvent,
  WorkerStep,
} from './types.ts';

export const DEFAULT_DIALOGUE_CONFIG: DialogueConfig = {
  actThreshold: 0.8,
  confirmThreshold: 0.5,
  clearWinnerRatio: 10,
  clearWinnerFloor: 0.3,
  clearWinnerMargin: 0.3,
  nearTieRatio: 0.5,
  descriptionFloor: 0.01,
  maxAttempts: 3,
  memorySize: 8,
  historySize: 200,
  simulate: true,
  simulation: {},
  suggestUpTo: 3,
  announceDurationFrom: 60,
  labels: {},
};

/** Defaults completed and checked, for a server that reads the dialogue settings from a file. */
export function checkDialogueConfig(partial: Partial<DialogueConfig> = {}): Result<DialogueConfig, CoreIssue[]> {
  const c: DialogueConfig = { ...DEFAULT_DIALOGUE_CONFIG, ...partial };
  const issues: CoreIssue[] = [];
  const unit = (v: number) => Number.isFinite(v) && v >= 0 && v <= 1;
  if (!unit(c.actThreshold) || !unit(c.confirmThreshold))
    issues.push({ code: 'bad_threshold', message: 'confidence thresholds must lie in [0, 1]' });
  else if (c.confirmThreshold > c.actThreshold)
    issues.push({
      code: 'bad_threshold',
      message: `confirmThreshold (${c.confirmThreshold}) must not exceed actThreshold (${c.actThreshold})`,
    });
  for (const k of ['maxAttempts', 'memorySize', 'historySize'] as const) {
    if (!Number.isInteger(c[k]) || c[k] < 1)
      issues.push({ code: 'bad_limit', message: `${k} must be a positive whole number, not ${c[k]}` });
  }
  if (
    !unit(c.clearWinnerFloor) ||
    !unit(c.clearWinnerMargin) ||
    !Number.isFinite(c.clearWinnerRatio) ||
    c.clearWinnerRatio < 0
  )
    issues.push({
      code: 'bad_threshold',
      message: 'clearWinnerFloor and clearWinnerMargin must lie in [0, 1] and clearWinnerRatio be ≥ 0',
    });
  if (!Number.isInteger(c.suggestUpTo) || c.suggestUpTo < 0)
    issues.push({ code: 'bad_limit', message: `suggestUpTo must be a whole number ≥ 0, not ${c.suggestUpTo}` });
  return issues.length ? fail(issues) : ok(c);
}

/**
 * The band of §5.2.3 for a parse: at or above `actThreshold` the intent is taken, at or above
 * `confirmThreshold` it is confirmed with a yes/no question, below it the worker is asked to
 * rephrase, except for a clear winner, which is confirmed: at least `clearWinnerFloor`, and either
 * `clearWinnerRatio` times the runner-up's confidence or `clearWinnerMargin` ahead of it. Runner-ups
 * that `plausible` rules out (their task cannot take what the utterance names) do not count.
 */
export function confidenceBand(
  parse: NluParse | null | undefined,
  config: Partial<DialogueConfig> = {},
  plausible?: (intent: string) => boolean,
): ConfidenceBand {
  const c = { ...DEFAULT_DIALOGUE_CONFIG, ...config };
  const intent = parse?.intent;
  if (!intent || !Number.isFinite(intent.confidence)) return 'rephrase';
  if (intent.confidence >= c.actThreshold) return 'act';
  if (intent.confidence >= c.confirmThreshold) return 'confirm';
  if (intent.confidence < c.clearWinnerFloor) return 'rephrase';
  const others = parse!.ranking.filter((r) => r.name !== intent.name && (plausible?.(r.name) ?? true));
  // Only an engine that ranks several intents says how far ahead the best one is.
  if (parse!.ranking.length < 2) return 'rephrase';
  const runnerUp = others[0]?.confidence ?? 0;
  if (c.clearWinnerRatio > 0 && intent.confidence >= c.clearWinnerRatio * runnerUp) return 'confirm';
  if (c.clearWinnerMargin > 0 && intent.confidence - runnerUp >= c.clearWinnerMargin) return 'confirm';
  return 'rephrase';
}

/**
 * The arguments an utterance gives a task, after grounding (§5.2.5), without running the dialogue:
 * for evaluation and for tools that show what a sentence would do. Unknown or non-callable tasks give none.
 */
export function requestArguments(
  ctx: DialogueContext,
  task: string,
  parse: NluParse,
  memory: DiscourseMemory = EMPTY_MEMORY,
): { args: Readonly<Record<string, ArgumentValue>>; grounded: readonly GroundedArgument[] } {
  const def = ctx.library.get(task);
  const entry = def ? entryOf(def) : undefined;
  if (!entry) return { args: {}, grounded: [] };
  const config: DialogueConfig = { ...DEFAULT_DIALOGUE_CONFIG, ...ctx.config };
  const ex = argumentsFromUtterance(
    entry,
    parse.text,
    parse,
    {
      kb: ctx.kb,
      grid: ctx.grid,
      config,
      workerLocation: ctx.workerLocation,
      describable: describableValues(ctx.kb, ctx.library),
    },
    memory,
    toLang(parse.lang),
  );
  return { args: ex.args, grounded: ex.grounded };
}

export function initialDialogueState(lang: DialogueLang = 'en'): DialogueState {
  return {
    phase: 'idle',
    lang,
    turn: 0,
    pending: null,
    memory: EMPTY_MEMORY,
    active: [],
    history: [],
    workerSteps: [],
    lastDone: null,
    stopping: null,
  };
}

/**
 * Whether the next speech answers a question (transcribe it, §5.2.2: the Microsoft recognizer) or
 * opens a request (send it to the NLU engine).
 */
export function expectsAnswer(state: DialogueState): boolean {
  return state.phase !== 'idle';
}

interface Out {
  readonly replies: SpeechReply[];
  readonly effects: DialogueEffect[];
}

interface Ctx extends Env {
  readonly library: DialogueContext['library'];
  /** Feasibility per task call within one step (the KB does not change during a step). */
  readonly feasible: Map<string, Feasibility>;
}

export function step(state: DialogueState, input: DialogueInput, ctx: DialogueContext): DialogueStepResult {
  const config: DialogueConfig = { ...DEFAULT_DIALOGUE_CONFIG, ...ctx.config };
  // A state persisted before workers' steps and stop questions existed gets their empty defaults.
  const s0: DialogueState = { ...initialDialogueState(state.lang), ...state };
  const busy = s0.active.flatMap((a) => Object.values(a.args).filter((v): v is string => typeof v === 'string'));
  // What the worker has had done with in this session: "a ball" is one not touched yet, if any.
  const touched = [
    ...s0.memory.objects,
    ...s0.history
      .filter((r) => r.outcome === 'started')
      .flatMap((r) => Object.values(r.args).filter((v): v is string => typeof v === 'string')),
  ];
  const env: Ctx = {
    kb: ctx.kb,
    library: ctx.library,
    grid: ctx.grid,
    config,
    workerLocation: ctx.workerLocation,
    busy,
    touched,
    feasible: new Map(),
    describable: describableValues(ctx.kb, ctx.library),
  };
  const out: Out = { replies: [], effects: [] };
  const turn = s0.turn + 1;
  const s: DialogueState = { ...s0, turn };
  let next: DialogueState;
  switch (input.kind) {
    case 'utterance': {
      const lang = toLang(input.lang || input.parse.lang, s0.lang);
      const t = { ...s, lang };
      next =
        t.phase !== 'idle'
          ? onAnswer(t, turn, input.text, lang, input.parse, env, out)
          : onRequest(t, turn, input.text, lang, input.parse, env, out);
      break;
    }
    case 'answer': {
      const lang = toLang(input.lang || input.parse?.lang, s0.lang);
      const t = { ...s, lang };
      if (t.phase !== 'idle') next = onAnswer(t, turn, input.text, lang, input.parse, env, out);
      else if (input.parse) next = onRequest(t, turn, input.text, lang, input.parse, env, out);
      else {
        const talk = smallTalkOf(input.text, lang);
        if (talk) next = onSmallTalk(t, talk, lang, env, out);
        else {
          // Nothing was asked: take it as an unanalysed request.
          out.replies.push(reply('rephrase', lang));
          next = close(
            t,
            { request: turn, text: input.text, lang, parse: null, task: null, args: {}, grounded: [], answers: [] },
            'rephrase',
            env,
            out,
          );
        }
      }
      break;
    }
    case 'feedback':
      next = onFeedback(s, input.correct, input.request, out);
      break;
    case 'task_event':
      next = onTaskEvent(s, input.event, env, out);
      break;
    case 'cancel':
      if (s.pending) {
        out.replies.push(reply('cancelled', s.lang));
        next = finish(s, s.pending, 'cancelled', env, out);
      } else if (s.stopping) {
        out.replies.push(reply('stop_kept', s.lang));
        next = { ...s, phase: 'idle', stopping: null };
      } else next = s;
      break;
    default:
      return exhaustiveSwitchError(input, 'dialogue input');
  }
  return { state: next, replies: out.replies, effects: out.effects };
}

// ── Requests ─────────────────────────────────────────────────────────────────────────────────────

function onRequest(
  s: DialogueState,
  turn: number,
  text: string,
  lang: DialogueLang,
  parse: NluParse,
  env: Ctx,
  out: Out,
): DialogueState {
  const { library, kb } = env;
  // The worker answers a step of theirs that asked for one of a few answers.
  const asked = s.workerSteps.find((w) => w.expects === 'answer' && w.options?.length);
  if (asked) {
    const hits = distinctIds(
      matchNames(
        text,
        asked.options!.map((o) => ({ id: o, surfaces: [o] })),
        lang,
      ),
    );
    if (hits.length === 1) return workerStepDone(s, asked, hits[0], lang, out);
  }
  const talk = smallTalkOf(text, lang);
  if (talk) return onSmallTalk(s, talk, lang, env, out);
  const base = { request: turn, text, lang, parse, args: {}, grounded: [], answers: [] };
  const { intent, band, alternative } = understood(parse, text, lang, env);
  if (band === 'choose' && intent && alternative) {
    const asked = askChoice(s, base, [intent, alternative], env, out);
    if (asked) return asked;
  }
  if (!intent || band === 'rephrase') {
    out.replies.push(reply('rephrase', lang));
    return close(s, { ...base, task: intent?.name ?? null }, 'rephrase', env, out);
  }
  const task = library.get(intent.name);
  const entry = task ? entryOf(task) : undefined;
  if (!task || !entry?.callable) {
    out.replies.push(reply('unknown_task', lang));
    return close(s, { ...base, task: intent.name }, 'unknown_task', env, out);
  }
  const ex = argumentsFromUtterance(entry, text, parse, requestEnv(env, task.id, entry), s.memory, lang);
  out.replies.push(...ex.notes);
  const pending: PendingRequest = {
    ...base,
    task: task.id,
    confidence: intent.confidence,
    args: ex.args,
    grounded: ex.grounded,
    asking: null,
    attempts: 0,
  };
  if (band === 'confirm' || band === 'choose') {
    // Tell what was understood (grounded values included) and ask yes or no; an argument the task
    // would not use is not read back, as it is not when the task starts.
    const told = withoutIgnored(env, entry, task.id, ex.args);
    const summary = taskSummary(kb, task.id, 'will', told, lang, entry);
    out.replies.push(
      summary
        ? reply('confirm_will', lang, { summary })
        : reply('confirm_intent', lang, { request: describeRequest(entry, task.id, told, lang, kb) }),
    );
    return { ...s, phase: 'confirming_intent', pending };
  }
  return proceed(s, pending, entry, env, out, ex.grounded);
}

/**
 * The intent taken and its band (§5.2.3): at or above 50 % the engine's best, confirmed below 80 %;
 * below, a clear winner over the plausible other intents is confirmed. Two things the engine cannot
 * see count as well (issue 17). An intent whose task cannot take what the utterance names (a
 * method and a direction for a painting task) is passed over for the best
 * one that can, which is confirmed. And an utterance that describes an object the task takes ("a
 * rectangle", "die blaue Kugel") is a request for it even when the engine, which learnt its
 * sentences with names, is unsure: the best plausible intent is confirmed from `descriptionFloor` on.
 *
 * What the utterance names is evidence the engine's sentence classifier does not weigh (issue 12):
 * an intent that cannot take it is ruled out, so the confidences are conditioned on the plausible
 * intents. The mass the engine put on in-scope intents (its P(in scope)) is shared among the
 * plausible ones in the engine's own proportions: "Kugel 9 ist oben anzuschrauben" with 0.88 on
 * shipping, which takes no direction, and 0.08 on attaching is an attaching request of about 0.8.
 */
function understood(parse: NluParse, text: string, lang: DialogueLang, env: Ctx): Understood {
  const mentions = objectMentions(text, lang, env.kb, parse.entities, env.describable).filter((m) => !m.anchor);
  const described = mentions.flatMap((m) => m.values);
  const plausible = (name: string) => plausibleFor(name, parse, env, described);
  const top = parse.intent;
  if (!top) return { intent: null, band: 'rephrase' };
  const ranking = parse.ranking.length ? parse.ranking : [top];
  const conditioned = conditionedOn(parse, ranking, plausible);
  const band = confidenceBand(conditioned, env.config);
  const best = conditioned.intent;
  if (!best) return { intent: top, band: confidenceBand(parse, env.config, plausible) };
  const describes = mentions.some((m) => !m.contextual && m.named === undefined && describedFits(m, best.name, env));
  const lifted = band === 'rephrase' && describes && best.confidence >= env.config.descriptionFloor ? 'confirm' : band;
  // Taken unasked only on the engine's own word: what is named may be misheard, so the evidence
  // lifts a request to a question (confirm, choose), never past it.
  const engineSure = (ranking.find((r) => r.name === best.name)?.confidence ?? 0) >= env.config.actThreshold;
  // Two tasks about as likely: the worker is asked which one is meant.
  const alternative = parse.entities.length > 0 ? nearTie(conditioned.ranking, env.config) : undefined;
  if (alternative !== undefined) return { intent: best, band: 'choose', alternative };
  // The engine's best cannot be meant: the best that can is asked about, never taken unasked.
  if (best.name !== top.name) return { intent: best, band: lifted === 'act' ? 'confirm' : lifted };
  return { intent: best, band: lifted === 'act' && !engineSure ? 'confirm' : lifted };
}

/** The phrase matcher's score of a match with one edit (text/phraseMatcher.ts: 1 − 0.1 per edit); inflections score 0.95. */
const TYPO_MATCH = 0.9;

interface Understood {
  readonly intent: NluParse['intent'];
  readonly band: ConfidenceBand;
  /** With band `choose`: the runner-up the worker is asked about beside `intent`. */
  readonly alternative?: IntentScore;
}

/**
 * The runner-up when the best two intents are close and together likely (§5.2.3 asks back when
 * unsure; between two tasks the worker is asked which one): the best is below `actThreshold`, the
 * runner-up has at least `nearTieRatio` of its confidence, and the two together reach
 * `confirmThreshold`. Otherwise undefined.
 */
function nearTie(ranking: readonly IntentScore[], config: DialogueConfig): IntentScore | undefined {
  const [first, second] = ranking;
  if (first === undefined || second === undefined || config.nearTieRatio <= 0) return undefined;
  if (!(first.confidence < config.actThreshold)) return undefined;
  if (!(second.confidence >= config.nearTieRatio * first.confidence)) return undefined;
  return first.confidence + second.confidence >= config.confirmThreshold ? second : undefined;
}

/**
 * The parse with only the plausible intents ranked, their confidences scaled so that together they
 * keep the in-scope mass of the whole ranking (P(intent | in scope, plausible) · P(in scope)).
 * Without a plausible intent, none is ranked.
 */
function conditionedOn(
  parse: NluParse,
  ranking: readonly IntentScore[],
  plausible: (name: string) => boolean,
): NluParse {
  const kept = ranking.filter((r) => plausible(r.name));
  const total = ranking.reduce((sum, r) => sum + (Number.isFinite(r.confidence) ? r.confidence : 0), 0);
  const share = kept.reduce((sum, r) => sum + (Number.isFinite(r.confidence) ? r.confidence : 0), 0);
  const scale = kept.length === ranking.length || share <= 0 ? 1 : Math.min(1, total) / share;
  const scaled = kept.map((r) => ({ name: r.name, confidence: r.confidence * scale }));
  return { ...parse, intent: scaled[0] ?? null, ranking: scaled };
}

/**
 * The dialogue's reading of a request as it would take it up in the idle state, without running it:
 * the intent it would act on or confirm and its band (§5.2.3, with the plausibility of what the
 * utterance names). For evaluation, so that a score counts what the worker would experience.
 */
export function requestIntent(ctx: DialogueContext, parse: NluParse): Understood {
  const config: DialogueConfig = { ...DEFAULT_DIALOGUE_CONFIG, ...ctx.config };
  const env: Ctx = {
    kb: ctx.kb,
    library: ctx.library,
    grid: ctx.grid,
    config,
    workerLocation: ctx.workerLocation,
    busy: [],
    touched: [],
    feasible: new Map(),
    describable: describableValues(ctx.kb, ctx.library),
  };
  return understood(parse, parse.text, toLang(parse.lang), env);
}

/**
 * Asks which of two tasks is meant ("Soll ich Kugel 3 zur Werkbank bringen oder Kugel 3 lackieren?"),
 * each read back with what the utterance gives it. Undefined when one of them is no callable task.
 */
function askChoice(
  s: DialogueState,
  base: Pick<PendingRequest, 'request' | 'text' | 'lang' | 'parse' | 'answers'>,
  intents: readonly IntentScore[],
  env: Ctx,
  out: Out,
): DialogueState | undefined {
  const tasks = intents.map((i) => env.library.get(i.name));
  if (tasks.some((t) => !t || !entryOf(t)?.callable)) return undefined;
  // Only tasks that can take what the utterance names are offered: "Kugel 3 an den Kunden
  // verschicken" is no choice when shipping takes a workpiece, not a ball.
  const takesWhatIsNamed = tasks.every((t) => {
    const e = entryOf(t!)!;
    const { args } = argumentsFromUtterance(e, base.text, base.parse!, requestEnv(env, t!.id, e), s.memory, base.lang);
    return e.parameters.every((p) => {
      const v = args[p.name];
      return p.type !== 'object' || typeof v !== 'string' || fits(env.kb, p, v);
    });
  });
  if (!takesWhatIsNamed) return undefined;
  const first = tasks[0]!;
  const entry = entryOf(first)!;
  const ex = argumentsFromUtterance(
    entry,
    base.text,
    base.parse!,
    requestEnv(env, first.id, entry),
    s.memory,
    base.lang,
  );
  const pending: PendingRequest = {
    ...base,
    task: first.id,
    confidence: intents[0]!.confidence,
    args: ex.args,
    grounded: ex.grounded,
    asking: null,
    attempts: 0,
    choices: tasks.map((t) => t!.id),
  };
  out.replies.push(choiceQuestion('choose_intent', pending, s.memory, base.lang, env));
  return { ...s, phase: 'choosing_intent', pending };
}

/** What each choice would do, in the worker's words: the task's "will" phrase with the utterance's values. */
function choiceSummaries(p: PendingRequest, memory: DiscourseMemory, lang: DialogueLang, env: Ctx): string[] {
  return (p.choices ?? [p.task]).map((id) => {
    const def = env.library.get(id);
    const entry = def ? entryOf(def) : undefined;
    if (!entry || !p.parse) return id.replace(/_/g, ' ');
    const ex = argumentsFromUtterance(entry, p.text, p.parse, requestEnv(env, id, entry), memory, p.lang);
    const told = withoutIgnored(env, entry, id, ex.args);
    return taskSummary(env.kb, id, 'will', told, lang, entry) ?? describeRequest(entry, id, told, lang, env.kb);
  });
}

function choiceQuestion(
  key: 'choose_intent' | 'choose_again',
  p: PendingRequest,
  memory: DiscourseMemory,
  lang: DialogueLang,
  env: Ctx,
): SpeechReply {
  const [first = '', second = ''] = choiceSummaries(p, memory, lang, env);
  return reply(key, lang, { first, second });
}

/**
 * The task an answer to "Shall I … or …?" picks: "the first" / "the second" (or "die erste",
 * "Letzteres"), words of one choice's phrase that the other's lacks ("lackieren"), a plain yes for
 * the first, or an analysed answer whose intent is one of the two. Undefined when it picks none.
 */
function chosenTask(
  text: string,
  lang: DialogueLang,
  parse: NluParse | undefined,
  choices: readonly string[],
  requestLang: DialogueLang,
  memory: DiscourseMemory,
  p: PendingRequest,
  env: Ctx,
): string | undefined {
  const tokens = words(text);
  const lexicons =
    lang === 'de' ? [DIALOGUE_LEXICON.de, DIALOGUE_LEXICON.en] : [DIALOGUE_LEXICON.en, DIALOGUE_LEXICON.de];
  const firstWord = lexicons.some((l) => containsAny(tokens, l.first));
  const secondWord = lexicons.some((l) => containsAny(tokens, l.second));
  if (firstWord !== secondWord) return firstWord ? choices[0] : choices[1];
  const stems = new Set(tokens.map((t) => stem(t, lang)));
  const phraseStems = [lang, requestLang].map((l) =>
    choiceSummaries(p, memory, l, env).map(
      (summary, i) => new Set([...words(summary), ...choices[i]!.split('_')].map((w) => stem(w, l))),
    ),
  );
  const hits = choices.map((_, i) =>
    phraseStems.some((bySummary) =>
      [...bySummary[i]!].some(
        (w) => w.length >= 3 && stems.has(w) && bySummary.every((other, j) => j === i || !other.has(w)),
      ),
    ),
  );
  if (hits.filter(Boolean).length === 1) return choices[hits.indexOf(true)];
  if (yesOrNo(text, lang) === 'yes') return choices[0];
  const intent = parse?.intent;
  if (intent && choices.includes(intent.name) && confidenceBand(parse, env.config) !== 'rephrase') return intent.name;
  return undefined;
}

/** Whether a description may be meant for one of the task's object parameters. */
function describedFits(m: ReturnType<typeof objectMentions>[number], task: string, env: Ctx): boolean {
  const def = env.library.get(task);
  const entry = def ? entryOf(def) : undefined;
  return (entry?.parameters ?? []).some(
    (p) =>
      p.type === 'object' &&
      objectNames(env.kb).some(
        (o) =>
          fits(env.kb, p, o.id) && (m.among ? m.among.includes(o.id) : m.concepts.every((c) => env.kb.isA(o.id, c))),
      ),
  );
}

/**
 * Whether a ranked intent could mean this utterance at all: its task takes every kind of thing the
 * utterance names (a colour needs a task with a colour, an object one with an object parameter);
 * property words of a description (`described`) describe an object and need nothing of their own.
 */
function plausibleFor(
  name: string,
  parse: NluParse,
  env: Ctx,
  described: readonly { readonly start: number; readonly end: number }[] = [],
): boolean {
  const task = env.library.get(name);
  const entry = task ? entryOf(task) : undefined;
  if (!entry?.callable) return false;
  // The objects the utterance names for sure (no typo, no description, no place): when there are
  // some and the task takes objects, one of them at least must fit one of its object parameters
  // (§5.2.3, type checks first). "Kugel 3 holen" is no request to ship a workpiece; one object
  // that does not fit may still be where the task works ("kleb Kugel 3 auf das Werkstück").
  const named = parse.entities.filter(
    (e) =>
      e.confidence > TYPO_MATCH &&
      !described.some((v) => v.start < e.end && e.start < v.end) &&
      !env.kb.getLocation(e.value) &&
      env.kb.getInstance(e.value),
  );
  const objectParams = entry.parameters.filter((p) => p.type === 'object');
  if (
    named.length &&
    objectParams.length &&
    !named.some((e) => objectParams.some((p) => fits(env.kb, p, e.value))) &&
    // A task the worker names by its own words ("… kleben") stays meant: the dialogue then says
    // why the object does not fit, rather than taking the request for another task.
    !namesTask(parse.text, toLang(parse.lang), name, env.kb)
  )
    return false;
  return parse.entities.every((e) => {
    if (described.some((v) => v.start < e.end && e.start < v.end)) return true;
    // A word only like a name, with a typo ("baue" for "blau"), may be meant otherwise, and a place
    // may be where the task works (bring to the workbench): neither rules a task out.
    if (!(e.confidence > TYPO_MATCH) || env.kb.getLocation(e.value)) return true;
    // Any object: one the task has no parameter for may be where it works ("kleb … auf das Werkstück").
    if (env.kb.getInstance(e.value)) return entry.parameters.some((p) => p.type === 'object');
    if (e.entity === 'number') return entry.parameters.some((p) => p.type === 'number');
    const enumFor = (params: readonly Parameter[]) =>
      params.some((p) => p.type === 'enum' && (p.values?.includes(e.value) || p.name === e.entity));
    if (enumFor(entry.parameters)) return true;
    // A value some task's enum has (a method, a direction) needs a task with it; other words may be free text or a name.
    const someTask = env.library.tasks().some((t) => enumFor(entryOf(t)?.parameters ?? []));
    return !someTask && entry.parameters.some((p) => p.type === 'string' || p.type === 'object');
  });
}

/**
 * Whether the utterance says a word of the task's own phrases (`tasks.<task>.will` in the
 * vocabulary, its placeholders left out), stem for stem: "kleb" in "… aufs Gehäuse kleben".
 */
function namesTask(text: string, lang: DialogueLang, task: string, kb: KnowledgeBase): boolean {
  const said = new Set(words(text).map((w) => stem(w, lang)));
  return taskPhrases(kb.vocabulary, task, 'will', lang).some((phrase) =>
    words(phrase.replace(/\{[^}]*\}/g, ' ')).some((w) => w.length >= 4 && said.has(stem(w, lang))),
  );
}

/** The environment of one request: objects are usable for it when initialize and the simulation agree. */
function requestEnv(env: Ctx, task: string, entry: EntryNode): Ctx {
  return {
    ...env,
    usable: (p, id, args) => {
      const withIt = { ...args, [p.name]: id };
      const missing = entry.parameters.some((x) => !x.optional && withIt[x.name] === undefined);
      if (missing) {
        const init = initializeTask(env.library, env.kb, { task, args: withIt }, { requireCallable: true });
        return init.ok || !init.issues.some((i) => i.parameter === p.name && i.code !== 'missing_argument');
      }
      return feasibility(env, entry, task, withIt).kind !== 'impossible';
    },
  };
}

type Feasibility =
  | { readonly kind: 'ok' }
  /** An optional parameter the task cannot do without here, with the values that work. */
  | { readonly kind: 'needs'; readonly param: Parameter; readonly values: readonly string[] }
  | { readonly kind: 'impossible'; readonly problem: SimulationProblem | undefined };

/** §5.2.3: can the task be done with these arguments, and if not, would an optional parameter help? */
function feasibility(
  env: Ctx,
  entry: EntryNode,
  task: string,
  args: Readonly<Record<string, ArgumentValue>>,
): Feasibility {
  const key = `${task}\u0000${JSON.stringify(Object.entries(args).sort(([a], [b]) => a.localeCompare(b)))}`;
  const known = env.feasible.get(key);
  if (known) return known;
  const works = (
    a: Readonly<Record<string, ArgumentValue>>,
  ): { ok: true } | { ok: false; problem: SimulationProblem | undefined } => {
    const init = initializeTask(env.library, env.kb, { task, args: a }, { requireCallable: true });
    if (!init.ok) return { ok: false, problem: undefined };
    if (!env.config.simulate) return { ok: true };
    const problem = impossibility(env, init.value);
    return problem === null ? { ok: true } : { ok: false, problem };
  };
  let result: Feasibility;
  const first = works(args);
  if (first.ok) result = { kind: 'ok' };
  else {
    result = { kind: 'impossible', problem: first.problem };
    for (const q of entry.parameters) {
      if (!q.optional || args[q.name] !== undefined) continue;
      const candidates =
        q.type === 'enum'
          ? (q.values ?? [])
          : q.type === 'object'
            ? objectNames(env.kb)
                .map((o) => o.id)
                .filter((id) => fits(env.kb, q, id))
                .slice(0, 24)
            : [];
      const values = candidates.filter((v) => works({ ...args, [q.name]: v }).ok);
      if (values.length) {
        result = { kind: 'needs', param: q, values };
        break;
      }
    }
  }
  env.feasible.set(key, result);
  return result;
}

/**
 * Type checks first (a value of the wrong kind is refused before anything else is asked), then the
 * first missing parameter is asked for, then the simulation decides: start, ask for an optional
 * parameter the task needs here, or say why it cannot be done. `found` are the arguments grounded
 * on the way, spoken when the dialogue still has a question (a started task's summary says them).
 */
function proceed(
  s: DialogueState,
  p: PendingRequest,
  entry: EntryNode,
  env: Ctx,
  out: Out,
  found: readonly GroundedArgument[] = [],
): DialogueState {
  const { library, kb } = env;
  const init = initializeTask(library, kb, { task: p.task, args: p.args }, { requireCallable: true });
  if (!init.ok) {
    // A value the utterance gave does not fit (e.g. the workpiece as the part): say why, ask again.
    const issue = init.issues.find(
      (i) => i.code !== 'missing_argument' && entry.parameters.some((x) => x.name === i.parameter),
    );
    const param = issue && entry.parameters.find((x) => x.name === issue.parameter);
    if (issue && param) {
      out.replies.push(issueReply(issue, param, s.lang, env));
      const { [param.name]: _dropped, ...args } = p.args;
      void _dropped;
      return ask(
        s,
        { ...p, args, grounded: p.grounded.filter((g) => g.parameter !== param.name), attempts: 0 },
        param,
        env,
        out,
        found,
      );
    }
    const missing = entry.parameters.find((x) => !x.optional && p.args[x.name] === undefined);
    if (missing) return ask(s, { ...p, attempts: 0 }, missing, env, out, found);
    out.replies.push(reply('invalid', s.lang, { reason: sentence(init.issues[0]?.message ?? '') }));
    return finish(s, p, 'invalid', env, out);
  }
  const f = feasibility(env, entry, p.task, p.args);
  if (f.kind === 'needs') return ask(s, { ...p, attempts: 0 }, f.param, env, out, found, f.values);
  if (f.kind === 'impossible') {
    // §5.2.3: an object asked for at x but only available at y is caught before it is executed.
    const reason = f.problem ? problemText(f.problem, env, s.lang) : null;
    out.replies.push(reason ? reply('not_possible', s.lang, { reason: sentence(reason) }) : reply('no_way', s.lang));
    return finish(s, p, 'not_possible', env, out);
  }
  return start(s, { ...p, args: withoutIgnored(env, entry, p.task, p.args) }, entry, env, out, found);
}

/**
 * The arguments without optional ones the task does not use here: a direction said for the
 * workshop's first part changes nothing the task does, so it is neither passed on nor said back
 * ("I'll glue Ball 1 to the top of the last part" when there is no last part).
 */
function withoutIgnored(
  env: Ctx,
  entry: EntryNode,
  task: string,
  args: Readonly<Record<string, ArgumentValue>>,
): Readonly<Record<string, ArgumentValue>> {
  if (!env.config.simulate) return args;
  let out = args;
  for (const q of entry.parameters) {
    if (!q.optional || out[q.name] === undefined) continue;
    const { [q.name]: _dropped, ...without } = out;
    void _dropped;
    const a = firstVariant(env, task, out);
    const b = firstVariant(env, task, without);
    if (a !== undefined && a === b) out = without;
  }
  return out;
}

/** What the first way of doing the task does (actions, KB writes, speech), as a comparable text. */
function firstVariant(env: Ctx, task: string, args: Readonly<Record<string, ArgumentValue>>): string | undefined {
  const init = initializeTask(env.library, env.kb, { task, args }, { requireCallable: true });
  if (!init.ok) return undefined;
  for (const o of simulateVariants(env.library, env.kb, init.value, env.config.simulation)) {
    if (o.kind !== 'variant') continue;
    const v = o.variant;
    return JSON.stringify([
      v.actions.map((x) => [x.key, x.skill, x.location, x.inputs]),
      v.writes.map((w) => [w.change, w.after]),
      v.messages.map((m) => m.text),
    ]);
  }
  return undefined;
}

function ask(
  s: DialogueState,
  p: PendingRequest,
  param: Parameter,
  env: Ctx,
  out: Out,
  found: readonly GroundedArgument[] = [],
  options?: readonly string[],
): DialogueState {
  const g = groundingReply(
    found,
    env.library.get(p.task) ? entryOf(env.library.get(p.task)!)! : undefined,
    s.lang,
    env,
  );
  if (g) out.replies.push(g);
  out.replies.push(question(param, s.lang, env, usedValues(p.args, param.name), options));
  const { options: _old, ...rest } = p;
  void _old;
  return { ...s, phase: 'asking_parameter', pending: { ...rest, asking: param.name, ...(options ? { options } : {}) } };
}

/** Starts the task and says what will be done ("I'll paint Ball 1 red"). */
function start(
  s: DialogueState,
  p: PendingRequest,
  entry: EntryNode,
  env: Ctx,
  out: Out,
  found: readonly GroundedArgument[],
): DialogueState {
  const { kb, config } = env;
  // Grounded objects the summary does not name are said before it.
  const summary = taskSummary(kb, p.task, 'will', p.args, s.lang);
  const unnamed = summary
    ? found.filter((g) => g.via !== 'chosen' && !summary.includes(nameOf(kb, g.value, s.lang)))
    : found;
  const g = groundingReply(unnamed, entry, s.lang, env);
  if (g) out.replies.push(g);
  out.effects.push({ kind: 'start_task', request: p.request, task: p.task, args: p.args });
  out.replies.push(
    summary
      ? reply('task_will', s.lang, { summary })
      : reply('task_will_request', s.lang, { request: describeRequest(entry, p.task, p.args, s.lang, kb) }),
  );
  const values = entry.parameters.map((x) => p.args[x.name]).filter((v): v is string => typeof v === 'string');
  const memory = remember(s.memory, kb, values, config.memorySize);
  return finish(
    { ...s, memory, active: [...s.active, { request: p.request, task: p.task, args: p.args }] },
    p,
    'started',
    env,
    out,
  );
}

/**
 * Null when the task can be done in at least one way; else the first reason it cannot (undefined
 * when the simulation gave none). Stops at the first variant: a lazy `simulateAll`.
 */
function impossibility(env: Ctx, init: InitializedTask): SimulationProblem | undefined | null {
  let first: SimulationProblem | undefined;
  for (const o of simulateVariants(env.library, env.kb, init, env.config.simulation)) {
    if (o.kind === 'variant') return null;
    first ??= o.problem;
  }
  return first;
}

/** A simulation problem in the worker's language: the model's own message (an exception node) as the vocabulary says it, else null. */
function problemText(problem: SimulationProblem, env: Ctx, lang: DialogueLang): string | null {
  const said = modelSpeech(
    env.library,
    env.kb,
    { task: problem.task, node: `${problem.task}:${problem.node}`, text: problem.message },
    lang,
  );
  if (said !== null) return said;
  return lang === MODEL_LANG ? problem.message : null;
}

// ── Small talk and follow-ups ────────────────────────────────────────────────────────────────────

function onSmallTalk(s: DialogueState, talk: SmallTalk, lang: DialogueLang, env: Ctx, out: Out): DialogueState {
  switch (talk) {
    case 'greeting':
      out.replies.push(reply('greeting', lang));
      return s;
    case 'thanks':
      out.replies.push(reply('thanks_reply', lang));
      return s;
    case 'never_mind':
      out.replies.push(reply('okay', lang));
      return s;
    case 'progress':
      out.replies.push(progressReply(s, env, lang));
      return s;
    case 'done': {
      const waiting = s.workerSteps[0];
      if (!waiting) {
        out.replies.push(reply('worker_step_nothing', lang));
        return s;
      }
      if (waiting.expects === 'answer' && waiting.options?.length) {
        out.replies.push(reply('worker_step_options', lang, { options: listOf([...waiting.options], lang) }));
        return s;
      }
      return workerStepDone(s, waiting, undefined, lang, out);
    }
    case 'correction': {
      // The last thing done was not what was meant: record it (learning, ch. 8) and offer to stop it.
      const index = findLastIndex(s.history, (r) => r.outcome === 'started');
      if (index < 0) {
        out.replies.push(reply('correction_nothing', lang));
        return s;
      }
      const record: UtteranceRecord = { ...s.history[index]!, feedback: false };
      out.effects.push({ kind: 'record_utterance', record });
      const history = s.history.map((r, i) => (i === index ? record : r));
      const running = s.active.find((a) => a.request === record.request);
      if (running) {
        out.replies.push(reply('correction_stop', lang, { summary: summaryOf(running, env, lang) }));
        return { ...s, history, phase: 'confirming_stop', stopping: { request: running.request, attempts: 0 } };
      }
      out.replies.push(reply('feedback_sorry', lang));
      return { ...s, history };
    }
    case 'stop': {
      const running = s.active.at(-1);
      if (!running) {
        out.replies.push(reply('stop_nothing', lang));
        return s;
      }
      out.replies.push(reply('stop_confirm', lang, { summary: summaryOf(running, env, lang) }));
      return { ...s, phase: 'confirming_stop', stopping: { request: running.request, attempts: 0 } };
    }
    default:
      return exhaustiveSwitchError(talk, 'small talk');
  }
}

/** "Is it there yet?": the latest running task's steps, its robot's action now and the time left. */
function progressReply(s: DialogueState, env: Ctx, lang: DialogueLang): SpeechReply {
  const { kb } = env;
  const running = s.active.at(-1);
  if (!running) {
    if (s.lastDone)
      return reply('progress_done', lang, {
        summary: taskSummary(kb, s.lastDone.task, 'done', s.lastDone.args, lang) ?? summaryOf(s.lastDone, env, lang),
      });
    return reply('progress_none', lang);
  }
  const summary = summaryOf(running, env, lang);
  const mine = s.workerSteps.find((w) => w.request === running.request);
  if (mine) return reply('progress_worker', lang, { summary, text: workerStepText(mine, env, lang, running) });
  const pr = running.progress;
  if (!pr || pr.robot === undefined) return reply('progress_waiting', lang, { summary });
  const object = pr.object !== undefined ? nameOf(kb, pr.object, lang) : undefined;
  const template =
    (object !== undefined || pr.skill === 'move' ? ACTIVITIES[lang][pr.skill ?? ''] : undefined) ??
    ACTIVITIES[lang]['at']!;
  const activity = template
    .replace('{object}', object ?? '')
    .replace('{location}', pr.location !== undefined ? nameOf(kb, pr.location, lang) : '');
  return reply('progress', lang, {
    summary,
    done: pr.done,
    total: pr.total,
    robot: nameOf(kb, pr.robot, lang),
    activity,
    minutes: minutesOf(pr.remainingSeconds ?? 0, lang),
  });
}

function workerStepDone(
  s: DialogueState,
  w: WorkerStep,
  answer: string | undefined,
  lang: DialogueLang,
  out: Out,
): DialogueState {
  out.effects.push({ kind: 'worker_step_done', run: w.run, step: w.step, ...(answer !== undefined ? { answer } : {}) });
  out.replies.push(reply('worker_step_thanks', lang));
  return { ...s, workerSteps: s.workerSteps.filter((x) => x !== w) };
}

/** A worker step's text in the session's language; without one in it, what the step is for. */
function workerStepText(w: WorkerStep, env: Ctx, lang: DialogueLang, running?: RunningRequest): string {
  const said = modelSpeech(
    env.library,
    env.kb,
    { task: w.task, text: w.text, ...(w.node !== undefined ? { node: w.node } : {}) },
    lang,
  );
  if (said !== null) return said;
  if (typeof w.text === 'string' && lang === MODEL_LANG) return w.text;
  return message('worker_step_generic', lang, { summary: summaryOf(running ?? { task: w.task, args: {} }, env, lang) });
}

// ── Answers ──────────────────────────────────────────────────────────────────────────────────────

function onAnswer(
  s: DialogueState,
  turn: number,
  text: string,
  lang: DialogueLang,
  parse: NluParse | undefined,
  env: Ctx,
  out: Out,
): DialogueState {
  if (s.phase === 'confirming_stop') return onStopAnswer(s, text, lang, parse, env, out);
  const p = s.pending!;
  const task = env.library.get(p.task);
  const entry = task ? entryOf(task) : undefined;
  const answered = (question: string, accepted: boolean, refusal?: string): EnquiryAnswer[] => [
    ...p.answers,
    { turn, text, question, accepted, ...(refusal !== undefined ? { refusal } : {}) },
  ];
  /**
   * An answer that settles neither "which one?" nor "shall I?": a new request takes the old one's
   * place; anything else is asked `again`, until `maxAttempts`, then the request is dropped.
   */
  const notAnswered = (
    question: 'choice' | 'confirmation',
    refusal: string,
    gaveUp: 'gave_up_choice' | 'gave_up_confirm',
    again: (q: PendingRequest) => SpeechReply,
  ): DialogueState => {
    if (supersedes(parse, env)) return supersede(s, p, turn, text, lang, parse!, env, out);
    const attempts = p.attempts + 1;
    const q = { ...p, attempts, answers: answered(question, false, refusal) };
    if (attempts >= env.config.maxAttempts) {
      out.replies.push(reply(gaveUp, lang));
      return finish(s, q, 'gave_up', env, out);
    }
    out.replies.push(again(q));
    return { ...s, pending: q };
  };
  const param = p.asking === null ? undefined : entry?.parameters.find((x) => x.name === p.asking);
  const yesNoPhase = s.phase === 'confirming_intent' || s.phase === 'choosing_intent';
  if (!entry || (!yesNoPhase && !param)) {
    // The library was reloaded under a persisted state and the task or parameter is gone.
    out.replies.push(reply('unknown_task', lang));
    return finish(
      s,
      { ...p, answers: answered(p.asking ?? 'confirmation', false, 'unknown_task') },
      'unknown_task',
      env,
      out,
    );
  }
  const talk = smallTalkOf(text, lang);
  if (talk === 'never_mind' || talk === 'correction') {
    out.replies.push(reply(talk === 'never_mind' ? 'never_mind' : 'correction_dropped', lang));
    return finish(
      s,
      { ...p, answers: answered(p.asking ?? 'confirmation', false, 'cancelled') },
      'cancelled',
      env,
      out,
    );
  }
  if (isCancel(text)) {
    out.replies.push(reply('cancelled', lang));
    return finish(
      s,
      { ...p, answers: answered(p.asking ?? 'confirmation', false, 'cancelled') },
      'cancelled',
      env,
      out,
    );
  }
  const renv = requestEnv(env, p.task, entry);
  // Follow-ups in between ("is it there yet?", "done") are answered, and the question asked again.
  if (talk === 'progress' || talk === 'done' || talk === 'thanks' || talk === 'greeting') {
    const after = onSmallTalk(s, talk, lang, env, out);
    out.replies.push(
      s.phase === 'choosing_intent'
        ? choiceQuestion('choose_again', p, s.memory, lang, env)
        : s.phase === 'confirming_intent'
          ? reply('confirm_again', lang, { request: describeRequest(entry, p.task, p.args, lang, env.kb) })
          : question(param!, lang, renv, usedValues(p.args, param!.name), p.options),
    );
    return after;
  }

  if (s.phase === 'choosing_intent') {
    const choices = p.choices ?? [p.task];
    const chosen = chosenTask(text, lang, parse, choices, p.lang, s.memory, p, env);
    if (chosen !== undefined) {
      const def = env.library.get(chosen);
      const chosenEntry = def ? entryOf(def) : undefined;
      if (chosenEntry) {
        const cenv = requestEnv(env, chosen, chosenEntry);
        const ex = argumentsFromUtterance(chosenEntry, p.text, p.parse ?? parse!, cenv, s.memory, p.lang);
        out.replies.push(...ex.notes);
        const { choices: _c, ...rest } = p;
        void _c;
        const q: PendingRequest = {
          ...rest,
          task: chosen,
          args: ex.args,
          grounded: ex.grounded,
          answers: answered('choice', true),
        };
        return proceed(s, q, chosenEntry, cenv, out, ex.grounded);
      }
    }
    if (onlyNo(text)) {
      out.replies.push(reply('denied', lang));
      return finish(s, { ...p, answers: answered('choice', true) }, 'denied', env, out);
    }
    return notAnswered('choice', 'no_choice', 'gave_up_choice', (q) =>
      choiceQuestion('choose_again', q, s.memory, lang, env),
    );
  }

  if (s.phase === 'confirming_intent') {
    const yn = yesOrNo(text, lang) ?? yesNoIntent(parse, env);
    if (yn === 'yes')
      return proceed(s, { ...p, answers: answered('confirmation', true) }, entry, renv, out, p.grounded);
    if (yn === 'no') {
      out.replies.push(reply('denied', lang));
      return finish(s, { ...p, answers: answered('confirmation', true) }, 'denied', env, out);
    }
    return notAnswered('confirmation', 'not_yes_no', 'gave_up_confirm', (q) =>
      reply('confirm_again', lang, { request: describeRequest(entry, q.task, q.args, lang, env.kb) }),
    );
  }

  if (!param) return s; // unreachable: checked above
  if (onlyNo(text)) {
    out.replies.push(reply('cancelled', lang));
    return finish(s, { ...p, answers: answered(param.name, false, 'cancelled') }, 'cancelled', env, out);
  }
  const reading = readAnswer(param, text, parse, renv, s.memory, p.args, lang);
  // Speech that gives nothing to the question but is a request is one; so is speech whose value does
  // not fit when it is confidently a request for another task ("bring me the EdelGold B-" while a watch
  // is asked for), and speech that is confidently another task and says more than an answer would
  // ("paint a ball green" while a part to attach is asked for).
  const newRequest =
    reading.kind === 'none'
      ? supersedes(parse, env)
      : supersedes(parse, env, env.config.actThreshold) && parse!.intent!.name !== p.task;
  if (reading.kind === 'none' && newRequest) return supersede(s, p, turn, text, lang, parse!, env, out);
  if (reading.kind === 'value' && newRequest && saysMoreThan(param, text, parse!, env, lang))
    return supersede(s, p, turn, text, lang, parse!, env, out);

  let refusal: { code: string; reply: SpeechReply };
  if (reading.kind === 'value') {
    // §5.2.3 / §6.2.1: the value must pass initialize's type and concept checks, and be one of the
    // values the simulation found to work when it named them.
    const check = initializeTask(
      env.library,
      env.kb,
      { task: p.task, args: { ...p.args, [param.name]: reading.value } },
      { requireCallable: true },
    );
    const issue = check.ok ? undefined : check.issues.find((i) => i.parameter === param.name);
    const offOptions = p.options !== undefined && !p.options.includes(String(reading.value));
    if (!issue && !offOptions) {
      const found: GroundedArgument[] = reading.via
        ? [{ parameter: param.name, value: String(reading.value), via: reading.via }]
        : [];
      const { options: _o, ...rest } = p;
      void _o;
      const q: PendingRequest = {
        ...rest,
        args: { ...p.args, [param.name]: reading.value },
        grounded: [...p.grounded, ...found],
        answers: answered(param.name, true),
        asking: null,
        attempts: 0,
      };
      return proceed(s, q, entry, renv, out, found);
    }
    if (newRequest) return supersede(s, p, turn, text, lang, parse!, env, out);
    refusal = issue
      ? { code: issue.code, reply: issueReply(issue, param, lang, env) }
      : {
          code: 'not_possible',
          reply: reply('option_refused', lang, { value: spokenValue(env.kb, reading.value, lang) }),
        };
  } else if (reading.kind === 'refused') {
    if (newRequest) return supersede(s, p, turn, text, lang, parse!, env, out);
    refusal = reading;
  } else
    refusal = {
      code: 'not_understood',
      reply: reply('not_understood', lang, { label: spokenLabel(param, lang, env.config, env.kb) }),
    };

  const attempts = p.attempts + 1;
  const q: PendingRequest = { ...p, attempts, answers: answered(param.name, false, refusal.code) };
  out.replies.push(refusal.reply);
  if (attempts >= env.config.maxAttempts) {
    out.replies.push(reply('gave_up', lang, { label: spokenLabel(param, lang, env.config, env.kb) }));
    return finish(s, q, 'gave_up', env, out);
  }
  out.replies.push(question(param, lang, renv, usedValues(p.args, param.name), p.options));
  return { ...s, pending: q };
}

/** The answer to "Shall I cancel …?". */
function onStopAnswer(
  s: DialogueState,
  text: string,
  lang: DialogueLang,
  parse: NluParse | undefined,
  env: Ctx,
  out: Out,
): DialogueState {
  const stopping = s.stopping;
  const running = stopping ? s.active.find((a) => a.request === stopping.request) : undefined;
  const idle = { ...s, phase: 'idle' as const, stopping: null };
  if (!stopping || !running) {
    // It ended meanwhile: nothing to stop any more; the speech may be a new request.
    return parse ? onRequest(idle, s.turn, text, lang, parse, env, out) : idle;
  }
  const talk = smallTalkOf(text, lang);
  const yn = talk === 'never_mind' ? 'no' : talk === 'stop' ? 'yes' : (yesOrNo(text, lang) ?? yesNoIntent(parse, env));
  if (yn === 'yes') {
    out.effects.push({ kind: 'cancel_task', request: running.request });
    out.replies.push(reply('stop_done', lang, { summary: summaryOf(running, env, lang) }));
    return idle;
  }
  if (yn === 'no') {
    out.replies.push(reply('stop_kept', lang));
    return idle;
  }
  if (supersedes(parse, env)) return onRequest(idle, s.turn, text, lang, parse!, env, out);
  if (stopping.attempts + 1 >= env.config.maxAttempts) {
    out.replies.push(reply('stop_kept', lang));
    return idle;
  }
  out.replies.push(reply('stop_again', lang, { summary: summaryOf(running, env, lang) }));
  return { ...s, stopping: { ...stopping, attempts: stopping.attempts + 1 } };
}

/** Whether the speech names something besides an answer for `param`: a value of another kind, not part of a description. */
function saysMoreThan(param: Parameter, text: string, parse: NluParse, env: Ctx, lang: DialogueLang): boolean {
  const described = objectMentions(text, lang, env.kb, parse.entities, env.describable).flatMap((m) => m.values);
  return parse.entities.some((e) => {
    if (described.some((v) => v.start < e.end && e.start < v.end)) return false;
    const kind = env.kb.getLocation(e.value)
      ? 'location'
      : env.kb.getInstance(e.value)
        ? 'object'
        : e.entity === 'number'
          ? 'number'
          : 'enum';
    return kind !== param.type || (kind === 'enum' && !(param.values ?? []).includes(e.value));
  });
}

/** An analysed answer that is really a new request ("no, bring me the clockwork instead"). */
function supersedes(parse: NluParse | undefined, env: Ctx, threshold?: number): boolean {
  const intent = parse?.intent;
  if (
    !intent ||
    (threshold === undefined ? confidenceBand(parse, env.config) === 'rephrase' : !(intent.confidence >= threshold))
  )
    return false;
  const task = env.library.get(intent.name);
  return !!task && entryOf(task)?.callable === true;
}

function supersede(
  s: DialogueState,
  p: PendingRequest,
  turn: number,
  text: string,
  lang: DialogueLang,
  parse: NluParse,
  env: Ctx,
  out: Out,
): DialogueState {
  const closed = finish(s, p, 'superseded', env, out);
  return onRequest(closed, turn, text, lang, parse, env, out);
}

/** Engines with yes/no intents (`affirm`/`deny`) answer a confirmation as well. */
function yesNoIntent(parse: NluParse | undefined, env: Ctx): YesNo {
  const intent = parse?.intent;
  if (!intent || !(intent.confidence >= env.config.confirmThreshold)) return null;
  if (['affirm', 'yes', 'confirm'].includes(intent.name)) return 'yes';
  if (['deny', 'no', 'reject'].includes(intent.name)) return 'no';
  return null;
}

// ── Feedback and task events ─────────────────────────────────────────────────────────────────────

function onFeedback(s: DialogueState, correct: boolean, request: number | undefined, out: Out): DialogueState {
  const index =
    request !== undefined
      ? s.history.findIndex((r) => r.request === request)
      : findLastIndex(s.history, (r) => r.outcome === 'started');
  if (index < 0) {
    out.replies.push(reply('feedback_nothing', s.lang));
    return s;
  }
  const record: UtteranceRecord = { ...s.history[index]!, feedback: correct };
  out.effects.push({ kind: 'record_utterance', record });
  out.replies.push(reply(correct ? 'feedback_thanks' : 'feedback_sorry', s.lang));
  return { ...s, history: s.history.map((r, i) => (i === index ? record : r)) };
}

/** A running task in the worker's words: the vocabulary's phrase ("paint Ball 1 red"), else its own sentence. */
function summaryOf(
  r: { readonly task: string; readonly args: Readonly<Record<string, ArgumentValue>> },
  env: Ctx,
  lang: DialogueLang,
): string {
  const phrase = taskSummary(env.kb, r.task, 'will', r.args, lang);
  if (phrase) return phrase;
  const task = env.library.get(r.task);
  const entry = task ? entryOf(task) : undefined;
  return entry ? describeRequest(entry, r.task, r.args, lang, env.kb) : r.task.replace(/_/g, ' ');
}

function onTaskEvent(s: DialogueState, event: DialogueTaskEvent, env: Ctx, out: Out): DialogueState {
  const { kb, config } = env;
  const lang = s.lang;
  const activeIndex =
    event.request !== undefined
      ? s.active.findIndex((a) => a.request === event.request)
      : 'task' in event
        ? findLastIndex(s.active, (a) => a.task === event.task)
        : s.active.length - 1;
  const active: RunningRequest | undefined = activeIndex >= 0 ? s.active[activeIndex] : undefined;
  const summary = (task: string) => summaryOf(active?.task === task ? active : { task, args: {} }, env, lang);
  const withoutActive = () => (activeIndex >= 0 ? s.active.filter((_, i) => i !== activeIndex) : s.active);
  const ended = (): DialogueState => ({
    ...s,
    active: withoutActive(),
    workerSteps: active ? s.workerSteps.filter((w) => w.request !== active.request) : s.workerSteps,
    ...(s.stopping && active && s.stopping.request === active.request
      ? { phase: 'idle' as const, stopping: null }
      : {}),
  });
  switch (event.type) {
    case 'started':
      if (event.estimatedSeconds !== undefined && event.estimatedSeconds >= config.announceDurationFrom)
        out.replies.push(reply('task_duration', lang, { minutes: minutesOf(event.estimatedSeconds, lang) }));
      return s;
    case 'approaching':
      out.replies.push(
        event.location !== undefined && event.location === env.workerLocation
          ? reply('task_coming', lang, { robot: nameOf(kb, event.robot, lang) })
          : event.location !== undefined
            ? reply('task_approaching_at', lang, {
                robot: nameOf(kb, event.robot, lang),
                location: nameOf(kb, event.location, lang),
              })
            : reply('task_approaching', lang, { robot: nameOf(kb, event.robot, lang) }),
      );
      return s;
    case 'progress':
      out.replies.push(
        reply('task_progress', lang, { task: summary(event.task), minutes: minutesOf(event.remainingSeconds, lang) }),
      );
      return s;
    case 'step': {
      if (!active) return s;
      const { type: _t, request: _r, task: _k, ...progress } = event;
      return { ...s, active: s.active.map((a, i) => (i === activeIndex ? { ...a, progress } : a)) };
    }
    case 'say': {
      const text = event.model
        ? modelSpeech(env.library, kb, event.model, lang)
        : toLang(event.lang, MODEL_LANG) === lang
          ? event.text
          : null;
      if (text) out.replies.push({ key: 'say', text, lang });
      return s;
    }
    case 'completed': {
      const done = active ? taskSummary(kb, active.task, 'done', active.args, lang) : undefined;
      out.replies.push(
        done
          ? reply('task_done', lang, { summary: done })
          : reply('task_completed', lang, { task: summary(event.task) }),
      );
      let memory = remember(s.memory, kb, event.objects ?? [], config.memorySize);
      const placed = event.placed ?? placedBy(active, env);
      if (placed)
        memory = { ...remember(memory, kb, [placed.location, placed.object], config.memorySize), lastPlaced: placed };
      return {
        ...ended(),
        memory,
        lastDone: active
          ? { request: active.request, task: active.task, args: active.args }
          : { task: event.task, args: {} },
      };
    }
    case 'failed': {
      const reason = event.model ? modelSpeech(env.library, kb, event.model, lang) : null;
      out.replies.push(
        reason
          ? reply('task_failed', lang, { task: summary(event.task), reason: sentence(reason) })
          : reply('task_failed_plain', lang, { summary: summary(event.task) }),
      );
      return ended();
    }
    case 'blocked':
      out.replies.push(
        reply('task_blocked', lang, {
          summary: summary(event.task),
          robot: nameOf(kb, event.robot, lang),
          location: nameOf(kb, event.location, lang),
        }),
      );
      return s;
    case 'cancelled':
      if (!active) return s;
      out.replies.push(reply('task_cancelled', lang, { summary: summary(event.task) }));
      return ended();
    case 'worker_step': {
      const known = s.workerSteps.find((w) => w.run === event.run && w.step === event.step);
      const rest = s.workerSteps.filter((w) => w !== known);
      if (event.state === 'waiting') {
        if (known) return s;
        const w: WorkerStep = {
          run: event.run,
          step: event.step,
          task: event.task,
          text: event.text,
          expects: event.expects,
          ...(event.node !== undefined ? { node: event.node } : {}),
          ...(active ? { request: active.request } : {}),
          ...(event.options?.length ? { options: event.options } : {}),
        };
        const text = workerStepText(w, env, lang, active);
        out.replies.push(
          w.options
            ? reply('worker_step_answer', lang, { text, options: listOf([...w.options], lang) })
            : reply('worker_step', lang, { text }),
        );
        return { ...s, workerSteps: [...s.workerSteps, w] };
      }
      if (!known) return s;
      if (event.state === 'done') out.replies.push(reply('worker_step_thanks', lang));
      else if (event.state === 'timed_out')
        out.replies.push(reply('worker_step_timed_out', lang, { summary: summary(event.task) }));
      return { ...s, workerSteps: rest };
    }
    default:
      return exhaustiveSwitchError(event, 'task event');
  }
}

/** A finished task with an object and a location parameter has put the object there. */
function placedBy(
  active: DialogueState['active'][number] | undefined,
  env: Ctx,
): { object: string; location: string } | undefined {
  if (!active) return undefined;
  const task = env.library.get(active.task);
  const entry = task ? entryOf(task) : undefined;
  if (!entry) return undefined;
  const object = entry.parameters.find((x) => x.type === 'object' && typeof active.args[x.name] === 'string');
  const location = entry.parameters.find((x) => x.type === 'location' && typeof active.args[x.name] === 'string');
  if (!object || !location) return undefined;
  return { object: active.args[object.name] as string, location: active.args[location.name] as string };
}

// ── Helpers ──────────────────────────────────────────────────────────────────────────────────────

type RecordFields = Omit<UtteranceRecord, 'outcome' | 'feedback'>;

/** Ends a request: into the history, and out as a learning record. */
function close(s: DialogueState, fields: RecordFields, outcome: RequestOutcome, env: Ctx, out: Out): DialogueState {
  const record: UtteranceRecord = { ...fields, outcome, feedback: null };
  out.effects.push({ kind: 'record_utterance', record });
  return { ...s, phase: 'idle', pending: null, history: [...s.history, record].slice(-env.config.historySize) };
}

function finish(s: DialogueState, p: PendingRequest, outcome: RequestOutcome, env: Ctx, out: Out): DialogueState {
  const { request, text, lang, parse, task, args, grounded, answers } = p;
  return close(s, { request, text, lang, parse, task, args, grounded, answers }, outcome, env, out);
}

function groundingReply(
  grounded: readonly GroundedArgument[],
  entry: EntryNode | undefined,
  lang: DialogueLang,
  env: Ctx,
): SpeechReply | null {
  if (!grounded.length) return null;
  const label = (g: GroundedArgument) => {
    const param = entry?.parameters.find((x) => x.name === g.parameter);
    return param ? spokenLabel(param, lang, env.config, env.kb) : g.parameter;
  };
  const chosen = grounded.filter((g) => g.via === 'chosen');
  const others = grounded.filter((g) => g.via !== 'chosen');
  if (!others.length)
    return reply('grounded_chosen', lang, {
      name: listOf(
        chosen.map((g) => nameOf(env.kb, g.value, lang)),
        lang,
        'and',
      ),
      label: label(chosen[0]!),
    });
  const items = grounded.map((g) =>
    message('grounded_item', lang, { name: nameOf(env.kb, g.value, lang), label: label(g) }),
  );
  return reply('grounded', lang, { list: listOf(items, lang, 'and') });
}

/** initialize's issue as speech: its own message in English, the catalogue's in German. */
function issueReply(issue: ArgumentIssue, param: Parameter, lang: DialogueLang, env: Ctx): SpeechReply {
  const label = spokenLabel(param, lang, env.config, env.kb);
  const given = issue.given ?? '';
  const msg = sentence(issue.message);
  switch (issue.code) {
    case 'constraint_violated':
      // The label says what is wanted in the worker's words; the concepts it lacks are model ids
      // ("FinishedWristwatch"), which a worker is never told.
      return reply('issue_constraint', lang, { message: msg, name: nameOf(env.kb, given, lang), label });
    case 'unknown_instance':
      return reply('issue_unknown', lang, { message: msg, given, label });
    case 'wrong_type':
    case 'not_allowed_value':
      return reply('issue_value', lang, { message: msg, given, label });
    default:
      return reply('issue', lang, { message: msg });
  }
}

/** Capitalised, with a full stop: model messages are written as clauses. */
function sentence(text: string): string {
  const t = text.trim();
  if (!t) return t;
  const cap = t[0]!.toUpperCase() + t.slice(1);
  return /[.!?]$/.test(cap) ? cap : `${cap}.`;
}

function usedValues(args: Readonly<Record<string, ArgumentValue>>, except: string): string[] {
  return Object.entries(args)
    .filter(([k, v]) => k !== except && typeof v === 'string')
    .map(([, v]) => v as string);
}

function findLastIndex<T>(list: readonly T[], pred: (t: T) => boolean): number {
  for (let i = list.length - 1; i >= 0; i--) if (pred(list[i]!)) return i;
  return -1;
}
