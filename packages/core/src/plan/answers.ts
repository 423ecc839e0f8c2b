import type { KbReadLog, KnowledgeBase } from '../kb/knowledgeBase.ts';
import type { PlannedAction } from '../task/simulate.ts';
import {
  assessFromModel,
  robotConceptRefusal,
  type ActionAssessment,
  type ActionQuery,
  type FeasibilityOracle,
} from './feasibility.ts';

/** One question to a robot service: this robot, this action, at this place. */
export interface Question {
  readonly robot: string;
  readonly action: PlannedAction;
  readonly location: string;
}

const inputKeys = new WeakMap<PlannedAction, string>();

/** Skill, inputs and allowed robot concepts of an action as a key (actions of different variants that ask the same share it). */
export function actionKey(a: PlannedAction): string {
  let k = inputKeys.get(a);
  if (k === undefined) {
    k = `${a.skill}\u0000${JSON.stringify(a.inputs)}\u0000${a.robots?.join(',') ?? ''}`;
    inputKeys.set(a, k);
  }
  return k;
}

/**
 * The robots' answers during one planning: every (robot, action, place) is asked once. An oracle
 * that answers at once (the model) is asked exactly when the search looks; any other is asked up
 * front, everything the search may look at in one batch ({@link prefetch}), so that the search
 * itself never waits and a round trip over MQTT is paid once per plan, not once per question.
 */
/** What a set of answers rested on: the questions and answers, and for a model oracle the KB reads. */
export interface AnswersThen {
  readonly answers: readonly { readonly question: Question; readonly answer: ActionAssessment }[];
  readonly reads?: KbReadLog;
  readonly model?: KnowledgeBase;
}

export class AnswerBook {
  readonly #oracle: FeasibilityOracle;
  readonly #known = new Map<string, ActionAssessment>();
  readonly #questions = new Map<string, Question>();
  /** For a model oracle: the fork the answers are read from, and what they read. */
  readonly #recording: { kb: KnowledgeBase; log: KbReadLog } | undefined;
  #asked = 0;

  /** The KB that says which concepts a robot is (a robot node's `robots`); none: no restriction is checked. */
  readonly #kb: KnowledgeBase | undefined;

  constructor(oracle: FeasibilityOracle, kb?: KnowledgeBase) {
    this.#oracle = oracle;
    this.#kb = kb;
    this.#recording = oracle.model?.recordReads();
  }

  /** A robot node's `robots` is the task model's word: a robot of none of them is refused without asking. */
  #refusal(q: ActionQuery): ActionAssessment | undefined {
    return this.#kb ? robotConceptRefusal(this.#kb, q) : undefined;
  }

  /** Questions put to the oracle so far. */
  get asked(): number {
    return this.#asked;
  }

  /** Whether the search must {@link prefetch} before it looks. */
  get needsPrefetch(): boolean {
    return !this.#recording && this.#oracle.assessNow === undefined;
  }

  /** The answer, if known (or, from an oracle that answers at once, asked now). */
  get(robot: string, action: PlannedAction, location: string): ActionAssessment | undefined {
    const key = `${robot}\u0000${location}\u0000${actionKey(action)}`;
    let a = this.#known.get(key);
    if (a === undefined && (this.#recording || this.#oracle.assessNow)) {
      this.#asked++;
      const q = query(robot, action, location);
      a = this.#refusal(q) ?? (this.#recording ? assessFromModel(this.#recording.kb, q) : this.#oracle.assessNow!(q));
      this.#known.set(key, a);
      this.#questions.set(key, { robot, action, location });
    }
    return a;
  }

  /** The oracle's word on interchangeable robots, if it has one. */
  get interchangeable(): ((a: string, b: string) => boolean) | undefined {
    const o = this.#oracle;
    return o.interchangeable ? (a, b) => o.interchangeable!(a, b) : undefined;
  }

  /** Every question answered so far, with its answer (and for a model oracle what they read). */
  snapshot(): AnswersThen {
    const answers = [...this.#questions].map(([key, question]) => ({ question, answer: this.#known.get(key)! }));
    return this.#recording ? { answers, reads: this.#recording.log, model: this.#oracle.model! } : { answers };
  }

  /**
   * Whether the robots answer now as they did then: for a model oracle on the same KB, whether
   * the KB still answers the reads the answers made alike; otherwise by asking again.
   */
  async confirms(then: AnswersThen): Promise<boolean> {
    const model = this.#oracle.model;
    if (then.reads && model && then.model === model && this.#recording) return then.reads.unchanged(model);
    if (this.needsPrefetch) await this.prefetch(then.answers.map((t) => t.question));
    for (const { question: q, answer } of then.answers) {
      const now = this.get(q.robot, q.action, q.location);
      if (
        !now ||
        now.feasible !== answer.feasible ||
        now.durationS !== answer.durationS ||
        now.reason !== answer.reason
      )
        return false;
    }
    return true;
  }

  /** Asks every question not answered yet, all at once. */
  async prefetch(questions: Iterable<Question>): Promise<void> {
    const todo = new Map<string, Question>();
    for (const q of questions) {
      const key = `${q.robot}\u0000${q.location}\u0000${actionKey(q.action)}`;
      if (!this.#known.has(key) && !todo.has(key)) todo.set(key, q);
    }
    if (todo.size === 0) return;
    const refused = new Map<string, ActionAssessment>();
    const ask: [string, Question][] = [];
    for (const [key, q] of todo) {
      const r = this.#refusal(query(q.robot, q.action, q.location));
      if (r) refused.set(key, r);
      else ask.push([key, q]);
    }
    const list = ask.map(([, q]) => query(q.robot, q.action, q.location));
    this.#asked += list.length;
    const answers =
      list.length === 0
        ? []
        : this.#oracle.assessAll
          ? await this.#oracle.assessAll(list)
          : await Promise.all(list.map((q) => this.#oracle.assess(q)));
    ask.forEach(([key, q], i) => {
      this.#known.set(key, answers[i] ?? { feasible: false, reason: 'no answer' });
      this.#questions.set(key, q);
    });
    for (const [key, r] of refused) {
      this.#known.set(key, r);
      this.#questions.set(key, todo.get(key)!);
    }
  }

  /** "Mavic2: store EdelGold B- at Workplace: … too heavy" */
  static reason(robot: string, a: PlannedAction, location: string, answer: ActionAssessment | undefined): string {
    return `${robot}: ${a.skill}${typeof a.inputs['object'] === 'string' ? ` ${a.inputs['object']}` : ''} at ${location}: ${answer ? (answer.reason ?? 'refused') : 'no answer'}`;
  }
}

function query(robot: string, a: PlannedAction, location: string): ActionQuery {
  return { robot, skill: a.skill, location, inputs: a.inputs, ...(a.robots ? { robots: a.robots } : {}) };
}
