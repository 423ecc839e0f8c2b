/**
 * Data of the dialogue manager (thesis §5.2). Everything here is plain, JSON-serialisable data: a
 * server can persist a `DialogueState` per session between two button presses and hand it back to
 * `step` later. Functions live only in the context (`DialogueContext`), never in the state.
 */
import type { KnowledgeBase } from '../kb/knowledgeBase.ts';
import type { NluParse } from '../nlu.ts';
import type { ArgumentValue } from '../task/initialize.ts';
import type { TaskLibrary } from '../task/library.ts';
import type { SimulationOptions } from '../task/simulate.ts';

/** Languages the message catalogue speaks. Any other tag is answered in English. */
export type DialogueLang = 'en' | 'de';

// ── Context ──────────────────────────────────────────────────────────────────────────────────────

/** A square of the virtually divided workspace (§5.2.5). `x` grows to the right, `y` upwards. */
export interface GridCell {
  readonly x: number;
  readonly y: number;
}

/**
 * The workspace grid, as the scenario defines it. Each object fills one square; a relative
 * specification ("to the left of it") moves one square from the last placed object's square.
 */
export interface WorkspaceGrid {
  /** Square of a location, or of an object (the server may resolve objects itself); undefined when off the grid. */
  cellOf(id: string): GridCell | undefined;
  /** Location id of a square; undefined when the square is not a place of the KB. */
  locationAt(cell: GridCell): string | undefined;
}

export interface DialogueConfig {
  /** At or above: the intent is taken over without a question (§5.2.3: 80 %). */
  readonly actThreshold: number;
  /** At or above (and below `actThreshold`): say what was understood and ask yes/no (50 %). Below: ask to rephrase. */
  readonly confirmThreshold: number;
  /**
   * A clear winner below `confirmThreshold` is confirmed rather than refused: when the best intent
   * has at least `clearWinnerFloor` and `clearWinnerRatio` times the runner-up's confidence (thesis
   * §7.5's "Glue a Crystalclear 45mm cover glass …": glue_objects 0.45, runner-up 0.005). Applies only
   * when the engine ranks at least two intents; 0 switches it off.
   */
  readonly clearWinnerRatio: number;
  readonly clearWinnerFloor: number;
  /**
   * Margin-aware: a best intent with at least `clearWinnerFloor` that leads the runner-up by this
   * much is confirmed too (0.496 against 0.1 is one plausible intent, not a guess). 0 switches it off.
   */
  readonly clearWinnerMargin: number;
  /**
   * A near tie is asked back between the two tasks ("Soll ich Kugel 3 bringen oder lackieren?")
   * instead of confirming one or refusing both: the best intent is below `actThreshold`, the
   * runner-up has at least this share of its confidence, and the two together reach
   * `confirmThreshold`. 0 switches it off.
   */
  readonly nearTieRatio: number;
  /**
   * An utterance that describes an object the best plausible intent's task takes ("paint a
   * rectangle green") is confirmed from this confidence on, however unsure the engine is: engines
   * learn their sentences with names and doubt descriptions. 1 switches it off.
   */
  readonly descriptionFloor: number;
  /** Answers tried per question (enquiry or yes/no) before the request is given up. */
  readonly maxAttempts: number;
  /** Objects and locations the discourse memory keeps, each. */
  readonly memorySize: number;
  /** Finished requests kept in `history`. */
  readonly historySize: number;
  /** Simulate the initialized task before starting it, and speak the reason when no variant exists. */
  readonly simulate: boolean;
  /** Limits for that simulation (no clock: the dialogue stays deterministic). */
  readonly simulation: Omit<SimulationOptions, 'now' | 'timeBudgetMs'>;
  /** An enquiry lists the possible answers when there are at most this many (0: never). */
  readonly suggestUpTo: number;
  /** A started task's estimated duration is spoken from this many seconds on. */
  readonly announceDurationFrom: number;
  /** Spoken names of parameter labels per language (`{ de: { 'finished watch': 'fertige Uhr' } }`). */
  readonly labels: Readonly<Partial<Record<DialogueLang, Readonly<Record<string, string>>>>>;
}

export interface DialogueContext {
  readonly kb: KnowledgeBase;
  readonly library: TaskLibrary;
  readonly config?: Partial<DialogueConfig>;
  readonly grid?: WorkspaceGrid;
  /** The worker's location (a location id): "this housing", "it" refer to what is there when the discourse memory has nothing. */
  readonly workerLocation?: string;
}

/**
 * Text the task model says (an interaction or exception node's text, rendered by the executor or the
 * simulation): the dialogue speaks it in the session's language from the vocabulary's `say` texts,
 * with display names. `node` is the qualified node key (`paint_part/move_part:go` or `tell`) when known.
 */
export interface ModelText {
  readonly task: string;
  readonly node?: string;
  /** As rendered, or per language. */
  readonly text: string | Readonly<Record<string, string>>;
}

/** How far a running task is (from the executor's events), for "is it there yet?". */
export interface RunProgress {
  readonly done: number;
  readonly total: number;
  /** The action being done now. */
  readonly robot?: string;
  readonly skill?: string;
  readonly location?: string;
  readonly object?: string;
  readonly remainingSeconds?: number;
}

/** A step of the worker's own (an interaction node) that a run waits for (§5.2.6, issue 11). */
export interface WorkerStep {
  /** Run and step key of the executor; the dialogue hands them back in `worker_step_done`. */
  readonly run: string;
  readonly step: string;
  /** The request that started the run, when this session did. */
  readonly request?: number;
  readonly task: string;
  /** The interaction node's qualified key, to find its text in other languages. */
  readonly node?: string;
  readonly text: ModelText['text'];
  readonly expects: 'done' | 'answer';
  readonly options?: readonly string[];
}

/**
 * What the dialogue does with an intent (§5.2.3): take it, ask yes/no, ask which of two close
 * intents is meant ("Soll ich … oder …?"), or ask to rephrase.
 */
export type ConfidenceBand = 'act' | 'confirm' | 'choose' | 'rephrase';

// ── Input ────────────────────────────────────────────────────────────────────────────────────────

/** Speech that opens a request: the NLU engine's analysis (§5.2.2, Cerence Mix in the thesis). */
export interface UtteranceInput {
  readonly kind: 'utterance';
  readonly text: string;
  readonly lang: string;
  readonly parse: NluParse;
}

/** Speech that answers an enquiry: plain transcription, optionally analysed as well. */
export interface AnswerInput {
  readonly kind: 'answer';
  readonly text: string;
  readonly lang: string;
  readonly parse?: NluParse;
}

/** The feedback button (§8.1, Fig. 92): was the last action the desired one? */
export interface FeedbackInput {
  readonly kind: 'feedback';
  readonly correct: boolean;
  /** The request it is about; default the last started one. */
  readonly request?: number;
}

export interface TaskEventInput {
  readonly kind: 'task_event';
  readonly event: DialogueTaskEvent;
}

/** The worker aborts the open question (a button, or the server's own reasons). */
export interface CancelInput {
  readonly kind: 'cancel';
}

export type DialogueInput = UtteranceInput | AnswerInput | FeedbackInput | TaskEventInput | CancelInput;

/**
 * What the executor reports about a started task (§5.2.6: inform before unexpected robot movements,
 * status of longer tasks). `request` is the one of the `start_task` effect.
 */
export type DialogueTaskEvent =
  | { readonly type: 'started'; readonly request?: number; readonly task: string; readonly estimatedSeconds?: number }
  | { readonly type: 'approaching'; readonly request?: number; readonly robot: string; readonly location?: string }
  | { readonly type: 'progress'; readonly request?: number; readonly task: string; readonly remainingSeconds: number }
  /** An interaction node's speech, already rendered by the executor; `model` lets the dialogue say it in the session's language. */
  | {
      readonly type: 'say';
      readonly request?: number;
      readonly text: string;
      readonly lang?: string;
      readonly model?: ModelText;
    }
  | {
      readonly type: 'completed';
      readonly request?: number;
      readonly task: string;
      /** Objects the robots handled, most recent last (they become the discourse's last objects). */
      readonly objects?: readonly string[];
      /** Where an object was put down, for relative positions. */
      readonly placed?: { readonly object: string; readonly location: string };
    }
  | {
      readonly type: 'failed';
      readonly request?: number;
      readonly task: string;
      readonly reason: string;
      readonly model?: ModelText;
    }
  /** Silent: how far the run is (steps done, the action now); kept for "is it there yet?". */
  | ({ readonly type: 'step'; readonly request?: number; readonly task: string } & RunProgress)
  /** A robot could not finish its step; the run waits for a decision (transfer of control). */
  | {
      readonly type: 'blocked';
      readonly request?: number;
      readonly task: string;
      readonly robot: string;
      readonly location: string;
    }
  | { readonly type: 'cancelled'; readonly request?: number; readonly task: string }
  | {
      readonly type: 'worker_step';
      readonly request?: number;
      readonly task: string;
      readonly run: string;
      readonly step: string;
      readonly state: 'waiting' | 'done' | 'timed_out' | 'cancelled';
      readonly text: ModelText['text'];
      readonly node?: string;
      readonly expects: 'done' | 'answer';
      readonly options?: readonly string[];
    };

// ── Output ───────────────────────────────────────────────────────────────────────────────────────

export interface SpeechReply {
  readonly text: string;
  readonly lang: DialogueLang;
  /** Catalogue key the text was made from (`say` for pass-through speech). */
  readonly key: string;
}

export type DialogueEffect =
  | {
      readonly kind: 'start_task';
      readonly request: number;
      readonly task: string;
      readonly args: Readonly<Record<string, ArgumentValue>>;
    }
  /** Learning from use (chapter 8): sent when a request ends and again when feedback arrives; upsert by `record.request`. */
  | { readonly kind: 'record_utterance'; readonly record: UtteranceRecord }
  /** The worker confirmed stopping a task the session started. */
  | { readonly kind: 'cancel_task'; readonly request: number }
  /** The worker finished their own step ("done", or the answer it asked for). */
  | { readonly kind: 'worker_step_done'; readonly run: string; readonly step: string; readonly answer?: string };

export interface DialogueStepResult {
  readonly state: DialogueState;
  readonly replies: readonly SpeechReply[];
  readonly effects: readonly DialogueEffect[];
}

// ── State ────────────────────────────────────────────────────────────────────────────────────────

export type DialoguePhase = 'idle' | 'confirming_intent' | 'choosing_intent' | 'asking_parameter' | 'confirming_stop';

/** How a request ended. */
export type RequestOutcome =
  | 'started'
  /** Simulation found no way; the reason was spoken. */
  | 'not_possible'
  /** Arguments refused without a parameter to ask for again. */
  | 'invalid'
  /** The worker said no to the understood intent. */
  | 'denied'
  /** Confidence too low, or nothing recognised: asked to rephrase. */
  | 'rephrase'
  /** The intent is no task a worker may ask for. */
  | 'unknown_task'
  | 'cancelled'
  /** Too many unusable answers. */
  | 'gave_up'
  /** A new request came while this one still waited for an answer. */
  | 'superseded';

/** How an argument was found without the worker naming it. */
/** `chosen`: an indefinite reference ("a ball") the dialogue picked a free object for. */
export type GroundingKind = 'pronoun' | 'context' | 'concept' | 'relative' | 'chosen';

export interface GroundedArgument {
  readonly parameter: string;
  readonly value: string;
  readonly via: GroundingKind;
}

/** One answer given during a request, accepted or not. */
export interface EnquiryAnswer {
  readonly turn: number;
  readonly text: string;
  /** The parameter asked for, or `confirmation` for a yes/no question. */
  readonly question: string;
  readonly accepted: boolean;
  /** Issue or refusal code when not accepted. */
  readonly refusal?: string;
}

/** A request from its utterance to its end: the unit the system learns from. */
export interface UtteranceRecord {
  /** Turn of the utterance; the request's id. */
  readonly request: number;
  readonly text: string;
  readonly lang: DialogueLang;
  readonly parse: NluParse | null;
  readonly outcome: RequestOutcome;
  /** Task the request was understood as, once known. */
  readonly task: string | null;
  /** Arguments as they stood at the end. */
  readonly args: Readonly<Record<string, ArgumentValue>>;
  readonly grounded: readonly GroundedArgument[];
  readonly answers: readonly EnquiryAnswer[];
  /** The feedback button: true = desired action, false = not, null = none given. */
  readonly feedback: boolean | null;
}

/** The request being worked on while the dialogue waits for an answer. */
export interface PendingRequest {
  readonly request: number;
  readonly text: string;
  readonly lang: DialogueLang;
  readonly parse: NluParse | null;
  readonly task: string;
  readonly confidence: number;
  readonly args: Readonly<Record<string, ArgumentValue>>;
  readonly grounded: readonly GroundedArgument[];
  readonly answers: readonly EnquiryAnswer[];
  /** Parameter being asked for (phase `asking_parameter`). */
  readonly asking: string | null;
  /** The only values that work for it, when the simulation said so (an optional parameter the task needs). */
  readonly options?: readonly string[];
  /** Unusable answers to the current question. */
  readonly attempts: number;
  /**
   * Phase `choosing_intent`: the two tasks the worker is asked between, in the order asked (`task`
   * is the first until one is chosen).
   */
  readonly choices?: readonly string[];
}

/** Discourse memory (§5.2.5): what the last interactions happened with, most recent first. */
export interface DiscourseMemory {
  readonly objects: readonly string[];
  readonly locations: readonly string[];
  /** The object put down last and where; relative positions start from its square. */
  readonly lastPlaced: { readonly object: string; readonly location: string } | null;
}

/** A task the dialogue started and has not heard the end of. */
export interface RunningRequest {
  readonly request: number;
  readonly task: string;
  readonly args: Readonly<Record<string, ArgumentValue>>;
  readonly progress?: RunProgress;
}

export interface DialogueState {
  readonly phase: DialoguePhase;
  /** Language of the last speech; replies to buttons and task events use it. */
  readonly lang: DialogueLang;
  /** Inputs seen so far; the turn of an utterance is its request's id. */
  readonly turn: number;
  readonly pending: PendingRequest | null;
  readonly memory: DiscourseMemory;
  readonly active: readonly RunningRequest[];
  /** Finished requests, oldest first, at most `historySize`. */
  readonly history: readonly UtteranceRecord[];
  /** Steps of the worker that runs wait for, oldest first. */
  readonly workerSteps: readonly WorkerStep[];
  /** The task that finished last, for "is it there yet?" after the fact. */
  readonly lastDone: {
    readonly request?: number;
    readonly task: string;
    readonly args: Readonly<Record<string, ArgumentValue>>;
  } | null;
  /** The running request a "stop" asks to cancel (phase `confirming_stop`). */
  readonly stopping: { readonly request: number; readonly attempts: number } | null;
}
