/**
 * The dialogue sessions of a running server (thesis §5.2, issue 11): one conversation per voice tab,
 * fed by the worker's speech and by the executor's events. Each session hears the runs it started
 * (and the worker steps addressed to its workplace), turned into the dialogue's task events, so
 * that everything a worker hears is said by the dialogue, in the session's language, with display
 * names — the executor's own English strings never reach a worker. The dialogue's effects come back
 * here: task runs started, stopped, worker steps confirmed.
 */
import {
  dialogueExpectsAnswer,
  dialogueStep,
  displayName,
  entryOf,
  initialDialogueState,
  type DialogueContext,
  type DialogueEffect,
  type DialogueInput,
  type DialogueLang,
  type DialogueState,
  type DialogueTaskEvent,
  type KnowledgeBase,
  type NluParse,
  type Parameter,
  type Plan,
  type SpeechReply,
  type TaskCall,
  type TaskLibrary,
  type UtteranceRecord,
} from '@skillflow/core';
import type { Executor } from '../execution/executor.ts';
import type { ExecutionEvent, TaskRun } from '../execution/run.ts';
import type { NluEngine } from '../nlu/engine.ts';
import { beginTrace } from '../execution/latencyTrace.ts';

/** One line of a session's transcript: what the worker said, or what the system said and why. */
export interface TranscriptEntry {
  readonly seq: number;
  readonly at: string;
  readonly from: 'worker' | 'system';
  readonly text: string;
  readonly lang: DialogueLang;
  /** Catalogue key of a system reply. */
  readonly key?: string;
  /** The run an event was about. */
  readonly run?: string;
}

/** The answer to one turn, over HTTP and the WebSocket alike. */
export interface TurnResult {
  readonly replies: readonly SpeechReply[];
  readonly phase: DialogueState['phase'];
  readonly started: readonly {
    readonly run: string | null;
    readonly task: string;
    readonly args: Record<string, unknown>;
  }[];
  readonly parse: NluParse;
  /** Transcript position after this turn. */
  readonly seq: number;
}

/** What a listening voice tab receives between its own turns. */
export interface SpeechPush {
  readonly type: 'speech';
  readonly replies: readonly SpeechReply[];
  readonly entries: readonly TranscriptEntry[];
  readonly phase: DialogueState['phase'];
}

interface Session {
  readonly ref: SessionRef;
  state: DialogueState;
  readonly transcript: TranscriptEntry[];
  readonly listeners: Set<(push: SpeechPush) => void>;
  /** Where this tab's worker stands; worker steps addressed there reach it. */
  readonly workplace: string | undefined;
}

/** A run the dialogue knows: who started it, and what the executor said about its plan. */
interface KnownRun {
  readonly session: string | undefined;
  readonly request: number | undefined;
  readonly task: string;
  plan?: Plan;
  finished: number;
}

export interface DialogueSessionsOptions {
  readonly kb: KnowledgeBase;
  readonly library: TaskLibrary;
  readonly nlu: NluEngine;
  /** The scenario's worker location (workerLocation.ts). */
  readonly workerLocation?: string | undefined;
  readonly config?: DialogueContext['config'];
  /** Clock for transcript times (tests and replays inject one). */
  readonly now?: () => Date;
}

/** Conversations kept at once (a voice tab each); the oldest without a listening tab is forgotten first. */
export const MAX_SESSIONS = 1000;
/** Utterance records kept for learning from use; the oldest go first, so memory stays bounded. */
export const MAX_RECORDS = 5000;
/** Transcript lines kept per session. */
export const MAX_TRANSCRIPT = 500;

/** A session as its voice tab names it; with sign-in on, each user's sessions are their own. */
export interface SessionRef {
  readonly user: string | null;
  readonly session: string;
}

const keyOf = (ref: SessionRef) => (ref.user ? `${ref.user}\u0000${ref.session}` : ref.session);

/**
 * Who started a run (the runs contract: `startedBy: {kind: 'voice', session}`); an executor that
 * does not record it yet ignores it.
 */
type Submit = (
  call: TaskCall,
  origin: { readonly by?: string | null; readonly startedBy?: { readonly kind: 'voice'; readonly session: string } },
) => TaskRun;

export class DialogueSessions {
  readonly #o: DialogueSessionsOptions;
  readonly #sessions = new Map<string, Session>();
  readonly #runs = new Map<string, KnownRun>();
  readonly #records = new Map<string, UtteranceRecord>();
  #executor: Executor | undefined;
  #seq = 0;
  /** Executor events given to `hearSoon` and not heard yet, in order. */
  readonly #unheard: ExecutionEvent[] = [];
  #hearing: ReturnType<typeof setImmediate> | undefined;
  #catching = false;

  constructor(options: DialogueSessionsOptions) {
    this.#o = options;
  }

  /** The executor whose runs the sessions start and hear (set once it exists: it reports to `hear`). */
  attach(executor: Executor): void {
    this.#executor = executor;
  }

  get workerLocation(): string | undefined {
    return this.#o.workerLocation;
  }

  #ctx(): DialogueContext {
    return {
      kb: this.#o.kb,
      library: this.#o.library,
      ...(this.#o.workerLocation !== undefined ? { workerLocation: this.#o.workerLocation } : {}),
      ...(this.#o.config ? { config: this.#o.config } : {}),
    };
  }

  #session(ref: SessionRef, lang?: string): Session {
    const id = keyOf(ref);
    let s = this.#sessions.get(id);
    if (s === undefined) {
      if (this.#sessions.size >= MAX_SESSIONS) {
        // The oldest session without a listening tab goes first.
        const idle =
          [...this.#sessions].find(([, x]) => x.listeners.size === 0)?.[0] ?? this.#sessions.keys().next().value!;
        this.#sessions.delete(idle);
      }
      s = {
        ref,
        state: initialDialogueState(lang?.toLowerCase().startsWith('de') ? 'de' : 'en'),
        transcript: [],
        listeners: new Set(),
        workplace: this.#o.workerLocation,
      };
      this.#sessions.set(id, s);
    }
    return s;
  }

  /** One turn: the NLU's analysis, the dialogue's step, its effects. */
  async turn(ref: SessionRef, text: string, lang: string): Promise<TurnResult> {
    const trace = beginTrace(text);
    const parse = await this.#o.nlu.parse(text, lang);
    trace?.mark('parsed');
    // Read the state only now: task events may have changed it while the engine parsed.
    this.#catchUp();
    const s = this.#session(ref, lang);
    const id = keyOf(ref);
    const input: DialogueInput = dialogueExpectsAnswer(s.state)
      ? { kind: 'answer', text, lang, parse }
      : { kind: 'utterance', text, lang, parse };
    this.#note(s, { from: 'worker', text, lang: s.state.lang });
    const { replies, started } = this.#step(id, s, input);
    trace?.mark('turn');
    trace?.release();
    return { replies, phase: s.state.phase, started, parse, seq: this.#seq };
  }

  /**
   * Runs the dialogue once per callable task and language — the task's first sentence with the
   * first arguments that fit, through the NLU engine, then the start and the end of the run — on
   * a state of its own that is dropped afterwards: no session is kept, no run is started. The
   * first time the dialogue handles a request costs several times what it costs afterwards (the
   * runtime compiles its code), and the first worker after a start should not pay for that, as
   * `warmUpPlanner` does for the planner.
   * @returns how many sentences it went through
   */
  async warmUp(stopped: () => boolean = () => false): Promise<number> {
    const kb = this.#o.kb;
    let n = 0;
    for (const task of this.#o.library.tasks()) {
      const entry = entryOf(task);
      if (!entry?.callable) continue;
      for (const [lang, sentences] of Object.entries(entry.sentences)) {
        const template = sentences[0];
        if (template === undefined) continue;
        const text = fillSentence(kb, template, entry.parameters, lang);
        if (text === undefined) continue;
        // One sentence per turn of the event loop: a request that arrives meanwhile waits for one at most.
        await new Promise((r) => setImmediate(r));
        if (stopped()) return n;
        const parse = await this.#o.nlu.parse(text, lang);
        const ctx = this.#ctx();
        let state = initialDialogueState(lang.startsWith('de') ? 'de' : 'en');
        let result = dialogueStep(state, { kind: 'utterance', text, lang, parse }, ctx);
        state = result.state;
        // Asked back ("Shall I …?"): yes.
        if (dialogueExpectsAnswer(state) && !result.effects.some((e) => e.kind === 'start_task')) {
          const yes = lang.startsWith('de') ? 'ja' : 'yes';
          result = dialogueStep(
            state,
            { kind: 'answer', text: yes, lang, parse: await this.#o.nlu.parse(yes, lang) },
            ctx,
          );
          state = result.state;
        }
        const start = result.effects.find((e) => e.kind === 'start_task');
        if (start?.kind === 'start_task') {
          const events: DialogueTaskEvent[] = [
            { type: 'started', task: start.task, estimatedSeconds: 30 },
            { type: 'step', task: start.task, done: 0, total: 1, remainingSeconds: 30 },
            { type: 'completed', task: start.task, objects: [] },
          ];
          for (const event of events)
            state = dialogueStep(state, { kind: 'task_event', event: { ...event, request: start.request } }, ctx).state;
        }
        n++;
      }
    }
    return n;
  }

  /** The feedback button (§8.1, Fig. 92). */
  feedback(
    ref: SessionRef,
    correct: boolean,
  ): { replies: readonly SpeechReply[]; phase: DialogueState['phase'] } | undefined {
    this.#catchUp();
    const s = this.#sessions.get(keyOf(ref));
    if (!s) return undefined;
    const { replies } = this.#step(keyOf(ref), s, { kind: 'feedback', correct });
    return { replies, phase: s.state.phase };
  }

  /** Learning from use (ch. 8): what was said, how it was understood and how it ended. */
  records(onlyProblems = false): UtteranceRecord[] {
    this.#catchUp();
    return [...this.#records.values()].filter((r) => !onlyProblems || r.outcome !== 'started' || r.feedback === false);
  }

  transcript(
    ref: SessionRef,
    after = 0,
  ): { entries: TranscriptEntry[]; last: number; phase: DialogueState['phase'] } | undefined {
    this.#catchUp();
    const s = this.#sessions.get(keyOf(ref));
    if (!s) return undefined;
    return {
      entries: s.transcript.filter((e) => e.seq > after),
      last: s.transcript.at(-1)?.seq ?? after,
      phase: s.state.phase,
    };
  }

  /** A voice tab listening for speech between its turns; returns the unsubscribe. */
  listen(ref: SessionRef, lang: string | undefined, listener: (push: SpeechPush) => void): () => void {
    this.#catchUp();
    const s = this.#session(ref, lang);
    s.listeners.add(listener);
    return () => s.listeners.delete(listener);
  }

  /**
   * An executor event: to the session that started the run, as the dialogue's task event; worker
   * steps of runs no voice session started go to the sessions at the step's workplace.
   */
  hear(e: ExecutionEvent): void {
    this.#catchUp();
    this.#hearNow(e);
  }

  /**
   * `hear`, once the event loop is free — in order, and before anything reads or changes the
   * sessions (a turn, a transcript, a listener). The server's executor reports here: what the
   * worker hears about a run (the dialogue's step for each event) must not hold up the run's
   * first orders, which go out in the same stretch of work as the plan's events.
   */
  hearSoon(e: ExecutionEvent): void {
    this.#unheard.push(e);
    if (!this.#catching) this.#hearing ??= setImmediate(() => this.#catchUp());
  }

  /** Hears what `hearSoon` was given, in order (events given meanwhile included). */
  #catchUp(): void {
    if (this.#hearing !== undefined) {
      clearImmediate(this.#hearing);
      this.#hearing = undefined;
    }
    // A listener that reads the sessions while they hear must not hear later events first.
    if (this.#catching) return;
    this.#catching = true;
    try {
      for (let e = this.#unheard.shift(); e !== undefined; e = this.#unheard.shift()) this.#hearNow(e);
    } finally {
      this.#catching = false;
    }
  }

  #hearNow(e: ExecutionEvent): void {
    // Called from inside the executor: whatever goes wrong here must not stop a run.
    try {
      this.#hear(e);
    } catch (err) {
      process.stderr.write(
        `dialogue: could not hear ${e.type} of run ${e.task}: ${(err as Error).stack ?? String(err)}\n`,
      );
    }
  }

  #hear(e: ExecutionEvent): void {
    if (e.type === 'task_created') {
      if (this.#runs.has(e.task)) return;
      // A run a voice tab started through the API (the runs contract's `startedBy`, with the user's `by`).
      const origin = e as typeof e & {
        readonly by?: unknown;
        readonly startedBy?: { readonly kind?: unknown; readonly session?: unknown };
      };
      const by = origin.startedBy;
      const session =
        by?.kind === 'voice' && typeof by.session === 'string'
          ? keyOf({ user: typeof origin.by === 'string' ? origin.by : null, session: by.session })
          : undefined;
      this.#runs.set(e.task, { session, request: undefined, task: e.call.task, finished: 0 });
      return;
    }
    const run = this.#runs.get(e.task);
    if (!run) return;
    for (const t of this.#translate(e, run)) this.#deliver(run, e.task, t);
    if (e.type === 'task_state' && ['done', 'failed', 'cancelled'].includes(e.state)) this.#runs.delete(e.task);
  }

  #deliver(run: KnownRun, runId: string, event: DialogueTaskEvent): void {
    const targets: [string, Session][] = [];
    if (run.session !== undefined) {
      const s = this.#sessions.get(run.session);
      if (s) targets.push([run.session, s]);
    } else if (event.type === 'worker_step') {
      for (const [id, s] of this.#sessions)
        if (s.listeners.size > 0 && s.workplace !== undefined && s.workplace === this.#o.workerLocation)
          targets.push([id, s]);
    }
    for (const [id, s] of targets) {
      const withRequest =
        run.request !== undefined && run.session === id
          ? ({ ...event, request: run.request } as DialogueTaskEvent)
          : event;
      const { replies } = this.#step(id, s, { kind: 'task_event', event: withRequest }, runId);
      if (replies.length === 0) continue;
      const entries = s.transcript.slice(-replies.length);
      for (const l of s.listeners) l({ type: 'speech', replies, entries, phase: s.state.phase });
    }
  }

  /** The executor's event as the dialogue's task events (none for what the dialogue does not speak about). */
  #translate(e: ExecutionEvent, run: KnownRun): DialogueTaskEvent[] {
    const task = run.task;
    switch (e.type) {
      case 'task_planned': {
        run.plan = e.plan;
        run.finished = 0;
        return [
          { type: 'started', task, estimatedSeconds: e.plan.estimatedDurationS },
          { type: 'step', task, done: 0, total: e.plan.steps.length, remainingSeconds: e.plan.estimatedDurationS },
        ];
      }
      case 'action_sent': {
        const step = run.plan?.steps.find((x) => x.key === e.step);
        const object = typeof step?.inputs['object'] === 'string' ? step.inputs['object'] : undefined;
        const out: DialogueTaskEvent[] = [
          {
            type: 'step',
            task,
            done: run.finished,
            total: run.plan?.steps.length ?? 0,
            robot: e.robot,
            skill: e.skill,
            location: e.location,
            ...(object !== undefined ? { object } : {}),
            ...(run.plan && step ? { remainingSeconds: Math.max(0, run.plan.estimatedDurationS - step.startS) } : {}),
          },
        ];
        // §5.2.6: inform before a robot moves near the worker.
        if (e.skill === 'move' && this.#o.workerLocation !== undefined && e.location === this.#o.workerLocation)
          out.unshift({ type: 'approaching', robot: e.robot, location: e.location });
        return out;
      }
      case 'action_state':
        if (e.status === 'finished') run.finished++;
        return [];
      case 'speech': {
        // The model's texts (interaction nodes) are said by the dialogue in the session's language;
        // the executor's own sentences ("Starting paint part.") match no model text and stay unsaid.
        const s = e as typeof e & { readonly node?: string; readonly kind?: string; readonly lang?: string };
        if (s.kind === 'log') return [];
        return [
          {
            type: 'say',
            text: e.text,
            model: { task, text: e.text, ...(s.node !== undefined ? { node: s.node } : {}) },
          },
        ];
      }
      case 'transfer_of_control': {
        const step = run.plan?.steps.find((x) => x.key === e.step);
        return step ? [{ type: 'blocked', task, robot: step.robot, location: step.location }] : [];
      }
      case 'task_state':
        if (e.state === 'done') return [{ type: 'completed', task, objects: handledObjects(run.plan) }];
        if (e.state === 'failed')
          return [{ type: 'failed', task, reason: e.reason ?? '', model: { task, text: e.reason ?? '' } }];
        if (e.state === 'cancelled') return [{ type: 'cancelled', task }];
        return [];
      default: {
        const w = e as unknown as {
          type: string;
          step?: unknown;
          node?: unknown;
          text?: unknown;
          state?: unknown;
          expects?: unknown;
          options?: unknown;
        };
        if (w.type !== 'worker_step' || typeof w.step !== 'string' || typeof w.state !== 'string') return [];
        const text =
          typeof w.text === 'string' || (typeof w.text === 'object' && w.text !== null)
            ? (w.text as string | Record<string, string>)
            : '';
        return [
          {
            type: 'worker_step',
            task,
            run: e.task,
            step: w.step,
            state: w.state as 'waiting',
            text,
            ...(typeof w.node === 'string' ? { node: w.node } : {}),
            expects: w.expects === 'answer' ? 'answer' : 'done',
            ...(Array.isArray(w.options)
              ? { options: w.options.filter((o): o is string => typeof o === 'string') }
              : {}),
          },
        ];
      }
    }
  }

  /** Runs one input through the dialogue, keeps the transcript and carries out the effects. */
  #step(
    id: string,
    s: Session,
    input: DialogueInput,
    run?: string,
  ): { replies: readonly SpeechReply[]; started: TurnResult['started'] } {
    const result = dialogueStep(s.state, input, this.#ctx());
    s.state = result.state;
    for (const r of result.replies)
      this.#note(s, { from: 'system', text: r.text, lang: r.lang, key: r.key, ...(run !== undefined ? { run } : {}) });
    return { replies: result.replies, started: this.#effects(id, result.effects) };
  }

  #effects(id: string, effects: readonly DialogueEffect[]): TurnResult['started'] {
    const started: { run: string | null; task: string; args: Record<string, unknown> }[] = [];
    for (const effect of effects) {
      switch (effect.kind) {
        case 'start_task': {
          const submit = this.#executor?.submit.bind(this.#executor) as Submit | undefined;
          const ref = this.#sessions.get(id)?.ref;
          const run = submit?.(
            { task: effect.task, args: effect.args },
            { by: ref?.user ?? null, startedBy: { kind: 'voice', session: ref?.session ?? id } },
          );
          if (run)
            this.#runs.set(run.id, {
              ...(this.#runs.get(run.id) ?? { finished: 0 }),
              session: id,
              request: effect.request,
              task: effect.task,
            });
          started.push({ run: run?.id ?? null, task: effect.task, args: { ...effect.args } });
          break;
        }
        case 'cancel_task': {
          const run = [...this.#runs].find(([, r]) => r.session === id && r.request === effect.request)?.[0];
          if (run) this.#executor?.cancel(run);
          break;
        }
        case 'worker_step_done': {
          const done = (
            this.#executor as { workerStepDone?: (run: string, step: string, answer?: string) => boolean } | undefined
          )?.workerStepDone;
          done?.call(this.#executor, effect.run, effect.step, effect.answer);
          break;
        }
        case 'record_utterance': {
          this.#records.set(`${id}:${effect.record.request}`, effect.record);
          if (this.#records.size > MAX_RECORDS) this.#records.delete(this.#records.keys().next().value!);
          break;
        }
      }
    }
    return started;
  }

  #note(s: Session, entry: Omit<TranscriptEntry, 'seq' | 'at'>): void {
    s.transcript.push({ seq: ++this.#seq, at: (this.#o.now?.() ?? new Date()).toISOString(), ...entry });
    if (s.transcript.length > MAX_TRANSCRIPT) s.transcript.splice(0, s.transcript.length - MAX_TRANSCRIPT);
  }
}

/** Objects the robots handled, in order: the last one is what "it" means next (§5.2.5). */
function handledObjects(plan: Plan | undefined): string[] {
  return (plan?.steps ?? []).flatMap((s) => (typeof s.inputs['object'] === 'string' ? [s.inputs['object']] : []));
}

/**
 * A task's sentence with each `{parameter}` filled with the display name of the first instance,
 * location or value that fits it (objects distinct); undefined when a parameter has none.
 */
function fillSentence(
  kb: KnowledgeBase,
  template: string,
  parameters: readonly Parameter[],
  lang: string,
): string | undefined {
  const used = new Set<string>();
  let text = template;
  for (const p of parameters) {
    if (!text.includes(`{${p.name}}`)) continue;
    let word: string | undefined;
    if (p.type === 'object') {
      const fit = [...kb.getInstances()].find(
        (i) =>
          !used.has(i.id) && !kb.getLocation(i.id) && !kb.getRobot(i.id) && p.concepts.every((c) => kb.isA(i.id, c)),
      );
      if (fit) {
        used.add(fit.id);
        word = displayName(fit, lang);
      }
    } else if (p.type === 'location') {
      const [l] = kb.getLocations();
      word = l ? displayName(l, lang) : undefined;
    } else if (p.type === 'enum') word = p.values?.[0];
    else if (p.type === 'number') word = '1';
    if (word === undefined) return undefined;
    text = text.replaceAll(`{${p.name}}`, word);
  }
  return text;
}
