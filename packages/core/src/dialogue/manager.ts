/**
 * The dialogue manager (thesis §5.2) as a pure state machine: `step(state, input, ctx)` returns
 * the next state, what to say and what the server should do. No I/O, no clock, no randomness; the
 * KB and the task library are only read.
 *
 *   idle ──utterance──▶ confidence ≥ act ──────────────┐
 *                        confirm ≤ c < act ─▶ confirming_intent ─yes─┤   ─no─▶ idle
 *                        c < confirm ─▶ "please rephrase" (idle)     ▼
 *                              asking_parameter ◀── a parameter is missing (enquiry, §5.2.4)
 *                                     │ all given
 *                                     ▼
 *              initialize (§6.2.1) ─ refused ─▶ say why, ask that parameter again
 *              simulate (§6.2.2) ─ no variant ─▶ say the reason (before any robot moves), idle
 *              start_task effect, idle
 */
import { exhaustiveSwitchError, fail, ok, type CoreIssue, type Result } from '../issues.ts';
import { entryOf, type EntryNode, type Parameter } from '../task/model.ts';
import { initializeTask, type ArgumentIssue, type ArgumentValue, type InitializedTask } from '../task/initialize.ts';
import { simulateVariants, type SimulationProblem } from '../task/simulate.ts';
import type { NluParse } from '../nlu.ts';
import { argumentsFromUtterance, describeRequest, question, readAnswer, spokenLabel, taskTitle, type Env } from './arguments.ts';
import { EMPTY_MEMORY, nameOf, remember } from './grounding.ts';
import { listOf, message, minutesOf, reply, toLang } from './messages.ts';
import { isCancel, onlyNo, yesOrNo, type YesNo } from './text.ts';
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
  UtteranceRecord,
  SpeechReply,
  DialogueStepResult,
  DialogueTaskEvent,
} from './types.ts';

export const DEFAULT_DIALOGUE_CONFIG: DialogueConfig = {
  actThreshold: 0.8,
  confirmThreshold: 0.5,
  clearWinnerRatio: 10,
  clearWinnerFloor: 0.3,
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
  if (!unit(c.actThreshold) || !unit(c.confirmThreshold)) issues.push({ code: 'bad_threshold', message: 'confidence thresholds must lie in [0, 1]' });
  else if (c.confirmThreshold > c.actThreshold) issues.push({ code: 'bad_threshold', message: `confirmThreshold (${c.confirmThreshold}) must not exceed actThreshold (${c.actThreshold})` });
  for (const k of ['maxAttempts', 'memorySize', 'historySize'] as const) {
    if (!Number.isInteger(c[k]) || c[k] < 1) issues.push({ code: 'bad_limit', message: `${k} must be a positive whole number, not ${c[k]}` });
  }
  if (!unit(c.clearWinnerFloor) || !Number.isFinite(c.clearWinnerRatio) || c.clearWinnerRatio < 0) issues.push({ code: 'bad_threshold', message: 'clearWinnerFloor must lie in [0, 1] and clearWinnerRatio be ≥ 0' });
  if (!Number.isInteger(c.suggestUpTo) || c.suggestUpTo < 0) issues.push({ code: 'bad_limit', message: `suggestUpTo must be a whole number ≥ 0, not ${c.suggestUpTo}` });
  return issues.length ? fail(issues) : ok(c);
}

/**
 * The band of §5.2.3 for a parse: at or above `actThreshold` the intent is taken, at or above
 * `confirmThreshold` it is confirmed with a yes/no question, below it the worker is asked to
 * rephrase, except for a clear winner (see `clearWinnerRatio`), which is confirmed.
 */
export function confidenceBand(parse: NluParse | null | undefined, config: Partial<DialogueConfig> = {}): ConfidenceBand {
  const c = { ...DEFAULT_DIALOGUE_CONFIG, ...config };
  const intent = parse?.intent;
  if (!intent || !Number.isFinite(intent.confidence)) return 'rephrase';
  if (intent.confidence >= c.actThreshold) return 'act';
  if (intent.confidence >= c.confirmThreshold) return 'confirm';
  const others = parse!.ranking.filter((r) => r.name !== intent.name);
  if (c.clearWinnerRatio > 0 && others.length > 0 && intent.confidence >= c.clearWinnerFloor && intent.confidence >= c.clearWinnerRatio * others[0]!.confidence) return 'confirm';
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
  const ex = argumentsFromUtterance(entry, parse.text, parse, { kb: ctx.kb, grid: ctx.grid, config, workerLocation: ctx.workerLocation }, memory, toLang(parse.lang));
  return { args: ex.args, grounded: ex.grounded };
}

export function initialDialogueState(lang: DialogueLang = 'en'): DialogueState {
  return { phase: 'idle', lang, turn: 0, pending: null, memory: EMPTY_MEMORY, active: [], history: [] };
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
}

export function step(state: DialogueState, input: DialogueInput, ctx: DialogueContext): DialogueStepResult {
  const config: DialogueConfig = { ...DEFAULT_DIALOGUE_CONFIG, ...ctx.config };
  const env: Ctx = { kb: ctx.kb, library: ctx.library, grid: ctx.grid, config, workerLocation: ctx.workerLocation };
  const out: Out = { replies: [], effects: [] };
  const turn = state.turn + 1;
  const s: DialogueState = { ...state, turn };
  let next: DialogueState;
  switch (input.kind) {
    case 'utterance': {
      const lang = toLang(input.lang || input.parse.lang, state.lang);
      const t = { ...s, lang };
      next = t.pending ? onAnswer(t, turn, input.text, lang, input.parse, env, out) : onRequest(t, turn, input.text, lang, input.parse, env, out);
      break;
    }
    case 'answer': {
      const lang = toLang(input.lang || input.parse?.lang, state.lang);
      const t = { ...s, lang };
      if (t.pending) next = onAnswer(t, turn, input.text, lang, input.parse, env, out);
      else if (input.parse) next = onRequest(t, turn, input.text, lang, input.parse, env, out);
      else {
        // Nothing was asked: take it as an unanalysed request.
        out.replies.push(reply('rephrase', lang));
        next = close(t, { request: turn, text: input.text, lang, parse: null, task: null, args: {}, grounded: [], answers: [] }, 'rephrase', env, out);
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
      } else next = s;
      break;
    default:
      return exhaustiveSwitchError(input, 'dialogue input');
  }
  return { state: next, replies: out.replies, effects: out.effects };
}

// ── Requests ─────────────────────────────────────────────────────────────────────────────────────

function onRequest(s: DialogueState, turn: number, text: string, lang: DialogueLang, parse: NluParse, env: Ctx, out: Out): DialogueState {
  const { config, library, kb } = env;
  const intent = parse.intent;
  const base = { request: turn, text, lang, parse, args: {}, grounded: [], answers: [] };
  // §5.2.3: below 50 % the intent is discarded and the worker asked to put it differently, unless
  // it is a clear winner over every other intent (then it is confirmed).
  const band = confidenceBand(parse, config);
  if (!intent || band === 'rephrase') {
    out.replies.push(reply('rephrase', lang));
    return close(s, { ...base, task: intent?.name ?? null }, 'rephrase', env, out);
  }
  const task = library.get(intent.name);
  const entry = task ? entryOf(task) : undefined;
  if (!task || !entry || !entry.callable) {
    out.replies.push(reply('unknown_task', lang));
    return close(s, { ...base, task: intent.name }, 'unknown_task', env, out);
  }
  const ex = argumentsFromUtterance(entry, text, parse, env, s.memory, lang);
  out.replies.push(...ex.notes);
  const pending: PendingRequest = { ...base, task: task.id, confidence: intent.confidence, args: ex.args, grounded: ex.grounded, asking: null, attempts: 0 };
  if (band === 'confirm') {
    // Tell what was understood (grounded values included) and ask yes or no.
    out.replies.push(reply('confirm_intent', lang, { request: describeRequest(entry, task.id, ex.args, lang, kb) }));
    return { ...s, phase: 'confirming_intent', pending };
  }
  const g = groundingReply(ex.grounded, entry, lang, env);
  if (g) out.replies.push(g);
  return proceed(s, pending, entry, env, out);
}

/** Ask for the first missing parameter, or initialize, simulate and start. */
function proceed(s: DialogueState, p: PendingRequest, entry: EntryNode, env: Ctx, out: Out): DialogueState {
  const missing = entry.parameters.find((x) => !x.optional && p.args[x.name] === undefined);
  if (missing) return ask(s, { ...p, attempts: 0 }, missing, env, out);
  return finalize(s, p, entry, env, out);
}

function ask(s: DialogueState, p: PendingRequest, param: Parameter, env: Ctx, out: Out): DialogueState {
  out.replies.push(question(param, s.lang, env, usedValues(p.args, param.name)));
  return { ...s, phase: 'asking_parameter', pending: { ...p, asking: param.name } };
}

function finalize(s: DialogueState, p: PendingRequest, entry: EntryNode, env: Ctx, out: Out): DialogueState {
  const { library, kb, config } = env;
  const init = initializeTask(library, kb, { task: p.task, args: p.args }, { requireCallable: true });
  if (!init.ok) {
    // An argument the utterance gave does not fit (e.g. a housing to be shipped): say why, ask again.
    const issue = init.issues.find((i) => i.code !== 'missing_argument' && entry.parameters.some((x) => x.name === i.parameter));
    const param = issue && entry.parameters.find((x) => x.name === issue.parameter);
    if (issue && param) {
      out.replies.push(issueReply(issue, param, s.lang, env));
      const { [param.name]: _dropped, ...args } = p.args;
      void _dropped;
      return ask(s, { ...p, args, grounded: p.grounded.filter((g) => g.parameter !== param.name), attempts: 0 }, param, env, out);
    }
    out.replies.push(reply('invalid', s.lang, { reason: sentence(init.issues[0]?.message ?? '') }));
    return finish(s, p, 'invalid', env, out);
  }
  if (config.simulate) {
    // §5.2.3: an object asked for at x but only available at y is caught before it is executed.
    const problem = impossibility(env, init.value);
    if (problem !== null) {
      out.replies.push(problem ? reply('not_possible', s.lang, { reason: sentence(problem.message) }) : reply('no_way', s.lang));
      return finish(s, p, 'not_possible', env, out);
    }
  }
  out.effects.push({ kind: 'start_task', request: p.request, task: p.task, args: p.args });
  const values = entry.parameters.map((x) => p.args[x.name]).filter((v): v is string => typeof v === 'string');
  const memory = remember(s.memory, kb, values, config.memorySize);
  return finish({ ...s, memory, active: [...s.active, { request: p.request, task: p.task, args: p.args }] }, p, 'started', env, out);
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

// ── Answers ──────────────────────────────────────────────────────────────────────────────────────

function onAnswer(s: DialogueState, turn: number, text: string, lang: DialogueLang, parse: NluParse | undefined, env: Ctx, out: Out): DialogueState {
  const p = s.pending!;
  const task = env.library.get(p.task);
  const entry = task ? entryOf(task) : undefined;
  const answered = (question: string, accepted: boolean, refusal?: string): EnquiryAnswer[] => [...p.answers, { turn, text, question, accepted, ...(refusal !== undefined ? { refusal } : {}) }];
  const param = p.asking === null ? undefined : entry?.parameters.find((x) => x.name === p.asking);
  if (!entry || (s.phase !== 'confirming_intent' && !param)) {
    // The library was reloaded under a persisted state and the task or parameter is gone.
    out.replies.push(reply('unknown_task', lang));
    return finish(s, { ...p, answers: answered(p.asking ?? 'confirmation', false, 'unknown_task') }, 'unknown_task', env, out);
  }
  if (isCancel(text)) {
    out.replies.push(reply('cancelled', lang));
    return finish(s, { ...p, answers: answered(p.asking ?? 'confirmation', false, 'cancelled') }, 'cancelled', env, out);
  }

  if (s.phase === 'confirming_intent') {
    const yn = yesOrNo(text, lang) ?? yesNoIntent(parse, env);
    if (yn === 'yes') return proceed(s, { ...p, answers: answered('confirmation', true) }, entry, env, out);
    if (yn === 'no') {
      out.replies.push(reply('denied', lang));
      return finish(s, { ...p, answers: answered('confirmation', true) }, 'denied', env, out);
    }
    if (supersedes(parse, env)) return supersede(s, p, turn, text, lang, parse!, env, out);
    const attempts = p.attempts + 1;
    const q = { ...p, attempts, answers: answered('confirmation', false, 'not_yes_no') };
    if (attempts >= env.config.maxAttempts) {
      out.replies.push(reply('gave_up_confirm', lang));
      return finish(s, q, 'gave_up', env, out);
    }
    out.replies.push(reply('confirm_again', lang, { request: describeRequest(entry, p.task, p.args, lang, env.kb) }));
    return { ...s, pending: q };
  }

  if (!param) return s; // unreachable: checked above
  if (onlyNo(text)) {
    out.replies.push(reply('cancelled', lang));
    return finish(s, { ...p, answers: answered(param.name, false, 'cancelled') }, 'cancelled', env, out);
  }
  const reading = readAnswer(param, text, parse, env, s.memory, p.args, lang);
  // Speech that gives nothing to the question but is a request is one; so is speech whose value does
  // not fit when it is confidently a request for another task ("bring me the EdelGold B-" while a watch is asked for).
  const newRequest = reading.kind === 'none' ? supersedes(parse, env) : supersedes(parse, env, env.config.actThreshold) && parse!.intent!.name !== p.task;
  if (reading.kind === 'none' && newRequest) return supersede(s, p, turn, text, lang, parse!, env, out);

  let refusal: { code: string; reply: SpeechReply };
  if (reading.kind === 'value') {
    // §5.2.3 / §6.2.1: the value must pass initialize's type and concept checks.
    const check = initializeTask(env.library, env.kb, { task: p.task, args: { ...p.args, [param.name]: reading.value } }, { requireCallable: true });
    const issue = check.ok ? undefined : check.issues.find((i) => i.parameter === param.name);
    if (!issue) {
      const grounded: readonly GroundedArgument[] = reading.via ? [...p.grounded, { parameter: param.name, value: String(reading.value), via: reading.via }] : p.grounded;
      if (reading.via) {
        const g = groundingReply([{ parameter: param.name, value: String(reading.value), via: reading.via }], entry, lang, env);
        if (g) out.replies.push(g);
      }
      const q: PendingRequest = { ...p, args: { ...p.args, [param.name]: reading.value }, grounded, answers: answered(param.name, true), asking: null, attempts: 0 };
      return proceed(s, q, entry, env, out);
    }
    if (newRequest) return supersede(s, p, turn, text, lang, parse!, env, out);
    refusal = { code: issue.code, reply: issueReply(issue, param, lang, env) };
  } else if (reading.kind === 'refused') {
    if (newRequest) return supersede(s, p, turn, text, lang, parse!, env, out);
    refusal = reading;
  } else refusal = { code: 'not_understood', reply: reply('not_understood', lang, { label: spokenLabel(param, lang, env.config, env.kb) }) };

  const attempts = p.attempts + 1;
  const q: PendingRequest = { ...p, attempts, answers: answered(param.name, false, refusal.code) };
  out.replies.push(refusal.reply);
  if (attempts >= env.config.maxAttempts) {
    out.replies.push(reply('gave_up', lang, { label: spokenLabel(param, lang, env.config, env.kb) }));
    return finish(s, q, 'gave_up', env, out);
  }
  out.replies.push(question(param, lang, env, usedValues(p.args, param.name)));
  return { ...s, pending: q };
}

/** An analysed answer that is really a new request ("no, bring me the clockwork instead"). */
function supersedes(parse: NluParse | undefined, env: Ctx, threshold?: number): boolean {
  const intent = parse?.intent;
  if (!intent || (threshold === undefined ? confidenceBand(parse, env.config) === 'rephrase' : !(intent.confidence >= threshold))) return false;
  const task = env.library.get(intent.name);
  return !!task && entryOf(task)?.callable === true;
}

function supersede(s: DialogueState, p: PendingRequest, turn: number, text: string, lang: DialogueLang, parse: NluParse, env: Ctx, out: Out): DialogueState {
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
  const index = request !== undefined ? s.history.findIndex((r) => r.request === request) : findLastIndex(s.history, (r) => r.outcome === 'started');
  if (index < 0) {
    out.replies.push(reply('feedback_nothing', s.lang));
    return s;
  }
  const record: UtteranceRecord = { ...s.history[index]!, feedback: correct };
  out.effects.push({ kind: 'record_utterance', record });
  out.replies.push(reply(correct ? 'feedback_thanks' : 'feedback_sorry', s.lang));
  return { ...s, history: s.history.map((r, i) => (i === index ? record : r)) };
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
  const active = activeIndex >= 0 ? s.active[activeIndex] : undefined;
  const title = (task: string) => taskTitle(task, active?.task === task ? active.args : {}, kb, lang);
  const withoutActive = () => (activeIndex >= 0 ? s.active.filter((_, i) => i !== activeIndex) : s.active);
  switch (event.type) {
    case 'started':
      out.replies.push(
        event.estimatedSeconds !== undefined && event.estimatedSeconds >= config.announceDurationFrom
          ? reply('task_duration', lang, { minutes: minutesOf(event.estimatedSeconds, lang) })
          : reply('task_started', lang),
      );
      return s;
    case 'approaching':
      out.replies.push(
        event.location !== undefined
          ? reply('task_approaching_at', lang, { robot: event.robot, location: nameOf(kb, event.location, lang) })
          : reply('task_approaching', lang, { robot: event.robot }),
      );
      return s;
    case 'progress':
      out.replies.push(reply('task_progress', lang, { task: title(event.task), minutes: minutesOf(event.remainingSeconds, lang) }));
      return s;
    case 'say':
      out.replies.push({ key: 'say', text: event.text, lang: toLang(event.lang, lang) });
      return s;
    case 'completed': {
      out.replies.push(reply('task_completed', lang, { task: title(event.task) }));
      let memory = remember(s.memory, kb, event.objects ?? [], config.memorySize);
      const placed = event.placed ?? placedBy(active, env);
      if (placed) memory = { ...remember(memory, kb, [placed.location, placed.object], config.memorySize), lastPlaced: placed };
      return { ...s, memory, active: withoutActive() };
    }
    case 'failed':
      out.replies.push(reply('task_failed', lang, { task: title(event.task), reason: sentence(event.reason) }));
      return { ...s, active: withoutActive() };
    default:
      return exhaustiveSwitchError(event, 'task event');
  }
}

/** A finished task with an object and a location parameter has put the object there. */
function placedBy(active: DialogueState['active'][number] | undefined, env: Ctx): { object: string; location: string } | undefined {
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

function groundingReply(grounded: readonly GroundedArgument[], entry: EntryNode, lang: DialogueLang, env: Ctx): SpeechReply | null {
  if (!grounded.length) return null;
  const items = grounded.map((g) => {
    const param = entry.parameters.find((x) => x.name === g.parameter);
    return message('grounded_item', lang, { name: nameOf(env.kb, g.value, lang), label: param ? spokenLabel(param, lang, env.config, env.kb) : g.parameter });
  });
  return reply('grounded', lang, { list: listOf(items, lang, 'and') });
}

/** initialize's issue as speech: its own message in English, the catalogue's in German. */
function issueReply(issue: ArgumentIssue, param: Parameter, lang: DialogueLang, env: Ctx): SpeechReply {
  const label = spokenLabel(param, lang, env.config, env.kb);
  const given = issue.given ?? '';
  const msg = sentence(issue.message);
  switch (issue.code) {
    case 'constraint_violated': {
      const missing = param.concepts.filter((c) => !env.kb.isA(given, c));
      return reply('issue_constraint', lang, { message: msg, name: nameOf(env.kb, given, lang), label, missing: missing.join(lang === 'de' ? ' und kein ' : ' and not ') });
    }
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
