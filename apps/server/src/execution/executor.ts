import { randomUUID } from 'node:crypto';
import {
  initializeTask,
  modelOracle,
  modelSpeech,
  planTask,
  robotActionSpec,
  simulateVariants,
  valueEquals,
  type InstanceId,
  type KbChange,
  type KnowledgeBase,
  type NodeVisit,
  type PlanIssue,
  type PlannerConfig,
  type PlanningContext,
  type TaskCall,
  type TaskLibrary,
} from '@skillflow/core';
import type { ActionOutcome, FleetGateway } from './fleetGateway.ts';
import { currentTrace, type LatencyTrace } from './latencyTrace.ts';
import { queuedWork } from './queue.ts';
import type { ExecutionStore } from './store.ts';
import { runMessageText, type RunMessage } from './runMessages.ts';
import type {
  ExecutionEvent,
  NodeRecord,
  RecordedEvent,
  Resolution,
  StartedBy,
  StepRecord,
  TaskRun,
  TaskState,
  WorkerStepRecord,
} from './run.ts';
import { UsageLedger } from './usage.ts';

export interface ExecutorOptions {
  readonly kb: KnowledgeBase;
  readonly library: TaskLibrary;
  readonly planner: PlannerConfig;
  readonly gateway: FleetGateway;
  readonly emit?: (event: RecordedEvent) => void;
  /** Where the worker is: moves there are announced before the robot starts (§5.2.6). */
  readonly workerLocation?: string;
  /** Persistence; without it a restart forgets the runs. */
  readonly store?: ExecutionStore;
  /** Injected clock (ms), for the worker steps' waiting. */
  readonly now?: () => number;
}

type PlanResult = Awaited<ReturnType<typeof planTask>>;

/** How a worker step ended for the run loop. */
type WorkerOutcome = { readonly node: NodeRecord; readonly state: 'done' | 'timed_out' | 'cancelled' };

/** Events kept for `GET /api/events` when nothing is stored. */
const MEMORY_EVENTS = 10_000;

/**
 * The central queue (thesis §6.4.1): plans a task call against the robots that are online, then
 * sends the smallest step — one action — to one robot at a time, waits for its result and
 * schedules what has become ready; parallel branches run at once on different robots. The KB is
 * changed only when an action FINISHES. The path's other nodes are reported as they are reached:
 * computation, if, log, call, selector, parallel, turnover, entry and end as instant steps once the
 * actions before them have finished; interaction nodes that expect the worker as worker steps the
 * run waits for. A failure (or a worker step nobody confirmed in time) blocks the task and asks
 * for a decision (transfer of control): retry, skip, re-plan from the current KB, or abort.
 */
export class Executor {
  #o: ExecutorOptions;
  readonly #runs = new Map<string, TaskRun>();
  /** Per run waiting for its robot to come back (a retry): aborted when the run is cancelled. */
  readonly #waits = new Map<string, AbortController>();
  readonly #decisions = new Map<
    string,
    { readonly options: readonly Resolution[]; readonly decide: (r: Resolution) => void }
  >();
  /** Robots busy with an action, so that a robot runs one action at a time across tasks. */
  readonly #busy = new Set<string>();
  /** The KB as it was when a run was planned: replaying what happened starts from there. */
  readonly #planKbs = new Map<string, KnowledgeBase>();
  /** Skill usage learned from finished actions (persisted in the store). */
  readonly usage: UsageLedger;
  /** Worker steps being waited for, by run and step: how to wake the run, and the timeout's timer. */
  readonly #waiting = new Map<
    string,
    { readonly wake: (o: WorkerOutcome) => void; readonly timer: ReturnType<typeof setTimeout> }
  >();
  /** Stored runs known again after a restart but not taken up yet (`remember`, then `restore`). */
  readonly #dormant = new Set<string>();
  /** Runs whose first order is still to go out, with the trace of the turn that started them (LATENCY_TRACE). */
  readonly #traces = new Map<string, LatencyTrace>();
  /** Events of this process when there is no store (bounded), for `eventsAfter`. */
  readonly #memory: RecordedEvent[] = [];
  #seq = 0;

  constructor(options: ExecutorOptions) {
    this.#o = options;
    this.usage = new UsageLedger(options.store);
    this.#seq = options.store?.lastSeq() ?? 0;
  }

  /**
   * What a plan rests on, the same for trying (`POST /api/plan`) and running: the live KB, the
   * planner config with the usage learned so far, the work queued on each robot by the other
   * runs, and either the robot services online asked over MQTT (`fleet`, what execution uses)
   * or the robots' models for the whole fleet (`model`).
   */
  planContext(oracle: 'fleet' | 'model', except?: string): PlanningContext {
    const base = {
      kb: this.#o.kb,
      library: this.#o.library,
      config: this.usage.config(this.#o.planner),
      queued: queuedWork(this.#runs.values(), Date.now(), except),
    };
    return oracle === 'fleet'
      ? { ...base, oracle: this.#o.gateway.oracle(), robots: this.#o.gateway.onlineRobots() }
      : { ...base, oracle: modelOracle(this.#o.kb) };
  }

  /**
   * The KB files were edited: plans and KB changes from now on use `kb` (the reloaded model with
   * the changes execution had made, see the KB files service). Runs under way keep their plans.
   */
  replaceKnowledgeBase(kb: KnowledgeBase): void {
    this.#o = { ...this.#o, kb };
  }

  get(id: string): TaskRun | undefined {
    return this.#runs.get(id);
  }

  list(): TaskRun[] {
    return [...this.#runs.values()];
  }

  /** Starts a task call; resolves with its id at once, the run continues in the background. */
  submit(call: TaskCall, origin: { readonly by?: string | null; readonly startedBy?: StartedBy } = {}): TaskRun {
    const user = origin.by ?? undefined;
    const startedBy: StartedBy = { ...(origin.startedBy ?? { kind: 'api' }), ...(user ? { user } : {}) };
    const run: TaskRun = {
      id: randomUUID(),
      call,
      startedBy,
      createdAt: this.#isoNow(),
      state: 'planning',
      steps: [],
      events: [],
    };
    this.#runs.set(run.id, run);
    const trace = currentTrace();
    if (trace) this.#traces.set(run.id, trace);
    trace?.mark('dialogue');
    try {
      this.#emit(run, { type: 'task_created', task: run.id, call, startedBy, by: user ?? null });
    } catch (e) {
      // Not recorded, so not started: no run may stay behind in "planning" that nothing drives.
      this.#runs.delete(run.id);
      throw e;
    }
    this.#forgetOldRuns();
    void this.#run(run);
    trace?.mark('started');
    // On disk before the caller answers "202, here is its id".
    this.#o.store?.flush();
    trace?.mark('committed');
    return run;
  }

  /**
   * Ended runs stay listed up to a limit; older ones are forgotten here (the store keeps them),
   * so memory stays bounded however many tasks a long-running server sees.
   */
  #forgetOldRuns(): void {
    let ended = 0;
    for (const r of this.#runs.values()) if (isEnded(r)) ended++;
    for (const [id, r] of this.#runs) {
      if (ended <= MAX_ENDED_RUNS) break;
      if (!isEnded(r)) continue;
      this.#runs.delete(id);
      ended--;
    }
  }

  /**
   * After a restart, at once: every stored run is known again (listed, its events replayable), but
   * nothing is resumed yet — `restore` does that once the robot services had a moment to report.
   */
  remember(stored: readonly Omit<TaskRun, 'events'>[] = this.#o.store?.loadRuns() ?? []): void {
    for (const r of stored) {
      if (this.#runs.has(r.id)) continue;
      const run: TaskRun = { ...upgradeStored(r), events: [] };
      this.#runs.set(run.id, run);
      if (!isEnded(run)) this.#dormant.add(run.id);
    }
    this.#forgetOldRuns();
  }

  /**
   * After a restart: takes up every run that had not ended. Runs still planning are planned again;
   * running ones go on — confirmed actions are not sent again, actions in flight are asked about
   * from the robots' states (or reported interrupted), worker steps wait again for the rest of
   * their time, blocked ones ask again for a decision.
   */
  restore(stored: readonly Omit<TaskRun, 'events'>[] = this.#o.store?.loadRuns() ?? []): number {
    this.remember(stored);
    let resumed = 0;
    for (const id of [...this.#dormant]) {
      this.#dormant.delete(id);
      const run = this.#runs.get(id);
      // Cancelled meanwhile, or forgotten: nothing to take up.
      if (!run || isEnded(run)) continue;
      resumed++;
      if (run.state === 'planning' || run.state === 'queued' || !run.plan) void this.#run(run);
      else
        void this.#execute(run).then((r2) => {
          if (r2 === 'replan') void this.#run(run);
        });
    }
    return resumed;
  }

  /** Cancels a task: robots with a running action get cancelOrder; what finished stays done. */
  cancel(id: string): boolean {
    const run = this.#runs.get(id);
    if (!run || isEnded(run)) return false;
    this.#setState(run, 'cancelled', { key: 'cancelled_on_request', params: {} });
    // Recorded before the robots hear of it and before the caller is told.
    this.#o.store?.flush();
    for (const s of run.steps) if (s.status === 'sent') this.#o.gateway.cancel(s.robot);
    for (const n of run.nodes ?? []) if (n.worker?.state === 'waiting') this.#endWait(run, n, 'cancelled');
    const pending = this.#decisions.get(id);
    this.#decisions.delete(id);
    pending?.decide('abort');
    this.#waits.get(id)?.abort();
    return true;
  }

  /** Pause: what runs finishes, nothing new is sent. */
  pause(id: string, paused: boolean): boolean {
    const run = this.#runs.get(id);
    if (!run || isEnded(run)) return false;
    run.paused = paused;
    this.#speak(run, { key: paused ? 'task_pausing' : 'task_continuing', params: { task: run.call.task } });
    this.#o.store?.saveRun(run);
    return true;
  }

  /** The answers a blocked task offers (transfer of control), or undefined when it waits for none. */
  options(id: string): readonly Resolution[] | undefined {
    return this.#decisions.get(id)?.options;
  }

  /** Answers a blocked task; false when it waits for no decision or does not offer this one. */
  resolve(id: string, resolution: Resolution): boolean {
    const pending = this.#decisions.get(id);
    if (!pending?.options.includes(resolution)) return false;
    this.#decisions.delete(id);
    pending.decide(resolution);
    this.#o.store?.flush();
    return true;
  }

  /** A worker step of a run, by its key (what `workerStepDone` checks an answer against). */
  workerStep(runId: string, stepKey: string): (WorkerStepRecord & { readonly node: string }) | undefined {
    const n = this.#runs.get(runId)?.nodes?.find((x) => x.key === stepKey && x.worker);
    return n?.worker ? { ...n.worker, node: n.key } : undefined;
  }

  /**
   * The worker has done their step (or answered, one of its options): the run goes on. False when
   * that step is not waiting (unknown, already done, timed out, or the answer is not an option).
   */
  workerStepDone(runId: string, stepKey: string, answer?: string): boolean {
    const run = this.#runs.get(runId);
    const node = run?.nodes?.find((x) => x.key === stepKey);
    const w = node?.worker;
    // A run known again after a restart but not taken up yet takes the done too.
    if (
      !run ||
      !node ||
      !w ||
      w.state !== 'waiting' ||
      !(this.#waiting.has(waitKey(run.id, node.key)) || this.#dormant.has(run.id))
    )
      return false;
    let given: string | undefined;
    if (w.expects === 'answer') {
      given = w.options?.find((o) => o.trim().toLowerCase() === answer?.trim().toLowerCase());
      if (given === undefined) return false;
    }
    if (given !== undefined) w.answer = given;
    this.#endWait(run, node, 'done');
    this.#o.store?.flush();
    return true;
  }

  /**
   * Events after `after` (a `seq`), in order: of one run, or of all runs (at most `limit`, with
   * `more` when there are further ones). From the store, so ended and forgotten runs replay too.
   */
  eventsAfter(
    after: number,
    options: { readonly run?: string; readonly limit?: number } = {},
  ): { events: RecordedEvent[]; more: boolean } {
    const limit = options.limit ?? Infinity;
    const store = this.#o.store;
    if (store) return store.eventsAfter(after, options);
    const source = options.run ? (this.#runs.get(options.run)?.events ?? []) : this.#memory;
    const all = source.filter((e) => e.seq > after);
    return { events: all.slice(0, limit), more: all.length > limit };
  }

  /** Whether a run is known here or in the store (an ended run may be forgotten in memory). */
  knows(runId: string): boolean {
    return this.#runs.has(runId) || (this.#o.store?.hasRun(runId) ?? false);
  }

  /** The last `seq` given to an event. */
  lastSeq(): number {
    return this.#seq;
  }

  async #run(run: TaskRun): Promise<void> {
    for (;;) {
      // The plan is taken and its first orders sent in one synchronous stretch, so that the plan's
      // events and the first orders' ids are committed together — one write to disk, not two,
      // before the first robot hears of its order.
      const planned = this.#adopt(run, await this.#plan(run));
      if (planned === 'cancelled') return;
      if (planned !== 'planned') {
        // Re-planning after a robot dropped out found nobody to take over: a person decides (retry
        // once it is back, re-plan, abort) instead of the task failing a second later.
        const lost = run.plan
          ? run.steps.find((s) => s.status === 'failed' && s.outcome === 'disconnected')
          : undefined;
        if (!lost) {
          const refused: RunMessage = { key: 'plan_refused', params: planned };
          this.#speak(run, { key: 'cannot_do', params: { problem: refused } });
          this.#setState(run, 'failed', refused);
          return;
        }
        const decision = await this.#block(
          run,
          lost.key,
          { key: 'robot_lost', params: { ...actionParams(lost), ...planned } },
          ['retry', 'replan', 'abort'],
        );
        if (decision === 'replan') continue;
        if (decision !== 'retry' || !(await this.#retry(run, lost))) {
          this.#abort(run);
          return;
        }
      }
      const result = await this.#execute(run);
      if (result === 'replan') continue;
      return;
    }
  }

  /** Plans the run against the online robots; `base` is the KB it was planned on. */
  async #plan(run: TaskRun): Promise<{ readonly base: KnowledgeBase; readonly result: PlanResult }> {
    this.#setState(run, 'planning');
    const base = this.#o.kb.fork();
    const trace = this.#traces.get(run.id);
    const result = await planTask(
      { ...this.planContext('fleet', run.id), ...(trace ? { trace: (phase: string) => trace.mark(phase) } : {}) },
      run.call,
    );
    return { base, result };
  }

  /** Takes a plan for the run (synchronous: see #run). */
  #adopt(
    run: TaskRun,
    { base, result }: { readonly base: KnowledgeBase; readonly result: PlanResult },
  ): 'planned' | 'cancelled' | { readonly code: PlanIssue['code']; readonly message: string } {
    if (cancelled(run)) return 'cancelled';
    if (!result.ok) return { code: result.issue.code, message: result.issue.message };
    // Only a plan that exists replaces the one before (a retry after a failed re-plan goes on with it).
    this.#planKbs.set(run.id, base);
    run.outcomes = {};
    run.plan = result.plan;
    run.writes = result.plan.writes;
    run.appliedWrites = [];
    run.steps = result.plan.steps.map((s) => ({
      key: s.key,
      robot: s.robot,
      skill: s.skill,
      location: s.location,
      inputs: s.inputs,
      dependsOn: s.dependsOn,
      status: 'waiting',
    }));
    run.nodes = result.plan.visits.map((v) => this.#nodeRecord(v));
    this.#emit(run, { type: 'task_planned', task: run.id, plan: result.plan });
    this.#traces.get(run.id)?.mark('planned');
    this.#setState(run, 'queued');
    return 'planned';
  }

  #nodeRecord(v: NodeVisit, before?: NodeRecord): NodeRecord {
    if (before) return before;
    const w = v.workerStep;
    return {
      key: v.key,
      taskId: v.task,
      nodeId: v.node,
      kind: v.kind,
      after: v.after,
      ...(v.speech ? { speech: v.speech } : {}),
      ...(w
        ? {
            worker: {
              text: w.text,
              expects: w.expects,
              ...(w.options ? { options: w.options } : {}),
              timeoutS: w.timeoutS ?? this.#o.planner.worker.timeoutS,
            },
          }
        : {}),
      state: 'pending',
    };
  }

  /**
   * "Retry" a step: sent again as soon as its robot is online — at once if it is, else once it is
   * back. False if the task was cancelled meanwhile.
   */
  async #retry(run: TaskRun, step: StepRecord): Promise<boolean> {
    if (!this.#o.gateway.onlineRobots().includes(step.robot)) {
      this.#setState(run, 'running', { key: 'waiting_for_robot', params: { robot: step.robot } });
      this.#speak(run, { key: 'robot_awaited', params: { robot: step.robot } });
      if (cancelled(run)) return false;
      const waiting = new AbortController();
      this.#waits.set(run.id, waiting);
      const back = await this.#o.gateway.whenOnline(step.robot, waiting.signal).finally(() => {
        if (this.#waits.get(run.id) === waiting) this.#waits.delete(run.id);
      });
      if (!back) return false;
    }
    step.status = 'waiting';
    return true;
  }

  async #execute(run: TaskRun): Promise<'done' | 'replan' | 'stopped'> {
    try {
      return await this.#executePlan(run);
    } finally {
      // A re-plan starts the path anew, an ended run waits for nobody.
      for (const n of run.nodes ?? []) if (n.worker?.state === 'waiting') this.#endWait(run, n, 'cancelled');
    }
  }

  async #executePlan(run: TaskRun): Promise<'done' | 'replan' | 'stopped'> {
    const resuming =
      run.steps.some((s) => s.status !== 'waiting') || (run.nodes ?? []).some((n) => n.state !== 'pending');
    this.#setState(run, 'running');
    if (!resuming) this.#speak(run, { key: 'task_starting', params: { task: run.call.task } });
    const inFlight = new Map<string, Promise<{ step: StepRecord; outcome: ActionOutcome }>>();
    const workers = new Map<string, Promise<WorkerOutcome>>();
    // Resumed after a restart: actions that were in flight are asked about, not sent again.
    for (const step of run.steps) {
      if (step.status !== 'sent') continue;
      this.#busy.add(step.robot);
      const request = { skill: step.skill, location: step.location, inputs: step.inputs };
      const outcome =
        step.orderId && step.actionId
          ? this.#o.gateway.resume(step.robot, request, step.orderId, step.actionId)
          : Promise.resolve({ outcome: 'interrupted' });
      inFlight.set(
        step.key,
        outcome.then((o) => ({ step, outcome: o })),
      );
    }
    // Worker steps that were waiting wait again, for the rest of their time.
    for (const node of run.nodes ?? [])
      if (node.worker?.state === 'waiting') workers.set(node.key, this.#wait(run, node));
    // Blocked when the server stopped: ask again (a timed-out worker step is asked about in the loop).
    const failed = run.steps.find((s) => s.status === 'failed');
    if (failed && inFlight.size === 0) {
      const decision = await this.#block(
        run,
        failed.key,
        robotProblem(failed, {
          outcome: failed.outcome ?? 'error',
          ...(failed.detail ? { detail: failed.detail } : {}),
        }),
        failed.outcome === 'disconnected' ? ['retry', 'replan', 'abort'] : undefined,
      );
      if (decision === 'replan') return 'replan';
      if (decision === 'abort' || (decision === 'retry' && !(await this.#retry(run, failed)))) {
        this.#abort(run);
        return 'stopped';
      }
      if (decision === 'skip') this.#skip(run, failed);
      this.#setState(run, 'running');
    }
    for (;;) {
      const finished = finishedKeys(run);
      this.#applyWrites(run, finished);
      if (cancelled(run)) {
        // Cancelled: wait for the robots to report (cancelOrder ends their action), and keep in
        // the KB whatever they did finish.
        for (const { step, outcome } of await Promise.all(inFlight.values())) {
          this.#busy.delete(step.robot);
          this.#settleCancelled(run, step, outcome);
        }
        return 'stopped';
      }
      if (!run.paused) {
        this.#reach(run, finished, workers);
        for (const step of run.steps) {
          if (step.status !== 'waiting' || this.#busy.has(step.robot) || !step.dependsOn.every((k) => finished.has(k)))
            continue;
          inFlight.set(step.key, this.#send(run, step));
        }
      }
      if (inFlight.size === 0 && workers.size === 0) {
        // A worker step that timed out while the run waited for another decision: its turn now.
        const late = (run.nodes ?? []).find((n) => n.worker?.state === 'timed_out' && n.state === 'failed');
        if (late) {
          const decision = await this.#block(run, late.key, workerProblem(late), WORKER_OPTIONS);
          if (decision === 'abort') {
            this.#abort(run);
            return 'stopped';
          }
          if (decision === 'retry') workers.set(late.key, this.#waitAgain(run, late));
          else this.#skipWorker(run, late);
          this.#setState(run, 'running');
          continue;
        }
        // Left, or where the run's error came from (an exception node); a worker step is never done by failing.
        const settled = (n: NodeRecord) => n.state === 'left' || (n.state === 'failed' && !n.worker);
        if (
          run.steps.every((s) => s.status === 'finished' || s.status === 'skipped') &&
          (run.nodes ?? []).every(settled)
        ) {
          this.#applyWrites(run, finishedKeys(run));
          if (run.raised !== undefined) {
            this.#setState(run, 'failed', { key: 'task_raised', params: { message: run.raised } });
            return 'stopped';
          }
          this.#speak(run, { key: 'task_done', params: { task: run.call.task } });
          this.#setState(run, 'done');
          return 'done';
        }
        // Waiting for a robot that another task holds, or paused.
        await new Promise((r) => setTimeout(r, 50));
        continue;
      }
      const next = await Promise.race<{ step: StepRecord; outcome: ActionOutcome } | WorkerOutcome>([
        ...inFlight.values(),
        ...workers.values(),
      ]);
      if ('node' in next) {
        workers.delete(next.node.key);
        if (next.state !== 'timed_out') continue;
        // Nobody confirmed the step in time: the robots finish what they do, then a person decides.
        await this.#drain(run, inFlight);
        if (cancelled(run)) return 'stopped';
        const decision = await this.#block(run, next.node.key, workerProblem(next.node), WORKER_OPTIONS);
        if (decision === 'abort') {
          this.#abort(run);
          return 'stopped';
        }
        if (decision === 'retry') workers.set(next.node.key, this.#waitAgain(run, next.node));
        else this.#skipWorker(run, next.node);
        this.#setState(run, 'running');
        continue;
      }
      const { step, outcome } = next;
      inFlight.delete(step.key);
      this.#busy.delete(step.robot);
      if (cancelled(run)) {
        this.#settleCancelled(run, step, outcome);
        continue;
      }
      if (outcome.outcome === 'success') {
        step.status = 'finished';
        this.#emit(run, {
          type: 'action_state',
          task: run.id,
          step: step.key,
          robot: step.robot,
          status: 'finished',
          outcome: 'success',
        });
        this.#applyEffect(run, step);
        this.#nodeState(run, step.key, 'left');
        continue;
      }
      step.status = 'failed';
      step.outcome = outcome.outcome;
      if (outcome.detail !== undefined) step.detail = outcome.detail;
      this.#emit(run, {
        type: 'action_state',
        task: run.id,
        step: step.key,
        robot: step.robot,
        status: 'failed',
        outcome: outcome.outcome,
        ...(outcome.detail ? { detail: outcome.detail } : {}),
      });
      // Let the other robots finish what they are doing before deciding.
      await this.#drain(run, inFlight);
      // What the robot reported may be an outcome the task model handles (inspect → defect →
      // the caller's on_error): follow the model's transition, with the robots already assigned.
      if (
        !['disconnected', 'timeout', 'cancelled', 'rejected', 'interrupted'].includes(outcome.outcome) &&
        this.#followModel(run, step, outcome.outcome)
      ) {
        this.#nodeState(run, step.key, 'left', stepOutcome({ outcome: outcome.outcome }));
        this.#setState(run, 'running');
        continue;
      }
      this.#nodeState(run, step.key, 'failed', stepOutcome(outcome));
      // A robot that dropped out or stopped answering is not coming back for this step: look for
      // another assignment from the current KB (once or twice), otherwise ask a person.
      // A robot that hangs is still online and would be chosen again: that one goes to a person.
      if (outcome.outcome === 'disconnected' && (run.replans ?? 0) < 2) {
        run.replans = (run.replans ?? 0) + 1;
        this.#speak(run, { key: 'robot_not_responding', params: { robot: step.robot } });
        return 'replan';
      }
      const decision = await this.#block(
        run,
        step.key,
        robotProblem(step, outcome),
        outcome.outcome === 'disconnected' ? ['retry', 'replan', 'abort'] : undefined,
      );
      if (decision === 'retry') {
        if (!(await this.#retry(run, step))) {
          this.#abort(run);
          return 'stopped';
        }
      } else if (decision === 'skip') this.#skip(run, step);
      else if (decision === 'replan') return 'replan';
      else {
        if (!cancelled(run))
          this.#setState(run, 'failed', {
            key: 'action_aborted',
            params: { robot: step.robot, skill: step.skill, location: step.location, outcome: outcome.outcome },
          });
        return 'stopped';
      }
      this.#setState(run, 'running');
    }
  }

  /** Waits for every action in flight and records how each ended (before a decision is asked for). */
  async #drain(
    run: TaskRun,
    inFlight: Map<string, Promise<{ step: StepRecord; outcome: ActionOutcome }>>,
  ): Promise<void> {
    for (const [, p] of inFlight) {
      const r = await p;
      this.#busy.delete(r.step.robot);
      r.step.status = r.outcome.outcome === 'success' ? 'finished' : 'failed';
      if (r.outcome.outcome === 'success') {
        this.#applyEffect(run, r.step);
        this.#nodeState(run, r.step.key, 'left');
      } else this.#nodeState(run, r.step.key, 'failed', stepOutcome(r.outcome));
    }
    inFlight.clear();
  }

  #settleCancelled(run: TaskRun, step: StepRecord, outcome: ActionOutcome): void {
    step.status = outcome.outcome === 'success' ? 'finished' : 'cancelled';
    if (outcome.outcome === 'success') this.#applyEffect(run, step);
    this.#emit(run, {
      type: 'action_state',
      task: run.id,
      step: step.key,
      robot: step.robot,
      status: step.status,
      outcome: outcome.outcome,
    });
    this.#nodeState(
      run,
      step.key,
      outcome.outcome === 'success' ? 'left' : 'failed',
      outcome.outcome === 'success' ? undefined : STEP_CANCELLED,
    );
  }

  #skip(run: TaskRun, step: StepRecord): void {
    step.status = 'skipped';
    this.#nodeState(run, step.key, 'left', STEP_SKIPPED);
  }

  /**
   * Reports the nodes that are reached now, in path order: those whose preceding actions and
   * worker steps have finished. Instant ones are entered and left at once (saying what they
   * say); a worker step starts waiting. Robot nodes are entered when their action is sent.
   */
  #reach(run: TaskRun, finished: ReadonlySet<string>, workers: Map<string, Promise<WorkerOutcome>>): void {
    for (const node of run.nodes ?? []) {
      if (node.state !== 'pending' || node.kind === 'robot' || !node.after.every((k) => finished.has(k))) continue;
      this.#nodeState(run, node.key, 'entered');
      if (node.speech)
        this.#emit(run, {
          type: 'speech',
          task: run.id,
          text: node.speech.text,
          texts: this.#modelTexts(node.taskId, node.nodeId, node.speech.text),
          node: node.key,
          taskId: node.taskId,
          nodeId: node.nodeId,
          kind: node.speech.kind,
        });
      if (node.worker) {
        workers.set(node.key, this.#wait(run, node));
        continue;
      }
      // An exception node is where the run's error comes from.
      if (node.kind === 'exception') this.#nodeState(run, node.key, 'failed', node.speech?.text ?? run.raised);
      else this.#nodeState(run, node.key, 'left');
    }
  }

  /** Starts (or, after a restart, resumes) waiting for the worker; resolves when the step ends. */
  #wait(run: TaskRun, node: NodeRecord): Promise<WorkerOutcome> {
    const w = node.worker!;
    const now = this.#now();
    const resumed = w.state === 'waiting' && w.since !== undefined;
    const elapsed = resumed ? Math.max(0, now - Date.parse(w.since!)) : 0;
    if (!resumed) {
      w.state = 'waiting';
      w.since = new Date(now).toISOString();
    }
    return new Promise<WorkerOutcome>((wake) => {
      const timer = setTimeout(() => this.#endWait(run, node, 'timed_out'), Math.max(0, w.timeoutS * 1000 - elapsed));
      this.#waiting.set(waitKey(run.id, node.key), { wake, timer });
      this.#emit(run, { type: 'worker_step', ...workerStepFields(run, node), state: 'waiting' });
    });
  }

  #endWait(run: TaskRun, node: NodeRecord, state: 'done' | 'timed_out' | 'cancelled'): void {
    const key = waitKey(run.id, node.key);
    const waiting = this.#waiting.get(key);
    if (!waiting && !(this.#dormant.has(run.id) && node.worker?.state === 'waiting')) return;
    this.#waiting.delete(key);
    if (waiting) clearTimeout(waiting.timer);
    node.worker!.state = state;
    this.#emit(run, { type: 'worker_step', ...workerStepFields(run, node), state });
    if (state === 'done') this.#nodeState(run, node.key, 'left', node.worker!.answer);
    else this.#nodeState(run, node.key, 'failed', state === 'cancelled' ? STEP_CANCELLED : STEP_TIMED_OUT);
    waiting?.wake({ node, state });
  }

  /** "Retry" a timed-out worker step: it is asked for again, with its full time. */
  #waitAgain(run: TaskRun, node: NodeRecord): Promise<WorkerOutcome> {
    this.#nodeState(run, node.key, 'entered');
    return this.#wait(run, node);
  }

  /** "Skip" a timed-out worker step: the run goes on as if it were done. */
  #skipWorker(run: TaskRun, node: NodeRecord): void {
    this.#nodeState(run, node.key, 'left', STEP_SKIPPED);
  }

  /**
   * Moves a node of the path to `state` and reports it; nothing happens if it is there already.
   * `detail` is the model's or the worker's text, or the executor's own as a message.
   */
  #nodeState(run: TaskRun, key: string, state: 'entered' | 'left' | 'failed', about?: string | RunMessage): void {
    const why = typeof about === 'object' ? about : undefined;
    const detail = why ? runMessageText(why) : (about as string | undefined);
    const node = run.nodes?.find((n) => n.key === key);
    if (!node || (node.state === state && node.detail === detail)) return;
    node.state = state;
    if (detail !== undefined) node.detail = detail;
    else delete node.detail;
    this.#emit(run, {
      type: 'node_state',
      task: run.id,
      node: node.key,
      taskId: node.taskId,
      nodeId: node.nodeId,
      kind: node.kind,
      state,
      ...(detail !== undefined ? { detail } : {}),
      ...(why ? { why } : {}),
    });
  }

  /**
   * Replays the run with the outcomes that happened, from the KB it was planned on. If that path
   * needs no robot action the plan did not already assign, the run goes on along it: steps off
   * the path are dropped, the failed step counts as done with its outcome, the path's nodes
   * replace the plan's (those reached keep their state), and an exception it raises ends the run
   * once the path's actions ran.
   */
  #followModel(run: TaskRun, step: StepRecord, outcome: string): boolean {
    const base = this.#planKbs.get(run.id);
    if (!base || !run.plan) return false;
    const outcomes = { ...(run.outcomes ?? {}), [step.key]: outcome };
    const init = initializeTask(this.#o.library, base, run.call);
    if (!init.ok) return false;
    const byKey = new Map(run.steps.map((s) => [s.key, s]));
    let n = 0;
    for (const o of simulateVariants(this.#o.library, base, init.value, {
      outcomes: new Map(Object.entries(outcomes)),
      maxTotalSteps: 200_000,
    })) {
      if (++n > 10_000) break;
      const path =
        o.kind === 'variant'
          ? o.variant.actions
          : o.problem.code === 'exception'
            ? (o.problem.actions ?? [])
            : undefined;
      if (!path?.some((a) => a.key === step.key)) continue;
      if (!path.every((a) => byKey.has(a.key))) continue;
      if (
        !run.steps.every(
          (s) => (s.status !== 'finished' && s.status !== 'skipped') || path.some((a) => a.key === s.key),
        )
      )
        continue;
      run.outcomes = outcomes;
      step.status = 'finished';
      step.outcome = outcome;
      run.steps = path.map((a) => byKey.get(a.key)!);
      const visits = (o.kind === 'variant' ? o.variant.visits : o.problem.visits) ?? [];
      // Nodes reached keep their record; those ahead are the new path's (their texts may differ).
      const reached = new Map((run.nodes ?? []).filter((x) => x.state !== 'pending').map((x) => [x.key, x]));
      run.nodes = visits.map((v) => this.#nodeRecord(v, reached.get(v.key)));
      if (o.kind === 'variant') {
        // The path changed: its writes replace the plan's (those applied stay applied).
        const applied = (run.appliedWrites ?? []).length;
        run.writes = o.variant.writes;
        run.appliedWrites = Array.from({ length: Math.min(applied, o.variant.writes.length) }, (_, i) => i);
      } else run.raised = o.problem.message;
      return true;
    }
    return false;
  }

  /** Computation writes whose preceding actions have all finished go into the live KB, in order. */
  #applyWrites(run: TaskRun, finished: ReadonlySet<string>): void {
    const writes = run.writes ?? [];
    const applied = new Set(run.appliedWrites ?? []);
    const onPath = new Set([...run.steps.map((s) => s.key), ...(run.nodes ?? []).map((x) => x.key)]);
    let changed = false;
    for (let i = 0; i < writes.length; i++) {
      if (applied.has(i)) continue;
      const w = writes[i]!;
      // Writes stay in model order: one waiting for an action blocks the ones after it.
      if (!w.after.every((k) => finished.has(k) || !onPath.has(k))) break;
      this.#recordChange(run, w.change);
      applied.add(i);
      changed = true;
    }
    if (changed) run.appliedWrites = [...applied];
  }

  #send(run: TaskRun, step: StepRecord): Promise<{ step: StepRecord; outcome: ActionOutcome }> {
    this.#busy.add(step.robot);
    step.status = 'sent';
    if (step.skill === 'move' && step.location === this.#o.workerLocation)
      this.#speak(run, { key: 'robot_coming', params: { robot: step.robot } });
    this.#emit(run, {
      type: 'action_sent',
      task: run.id,
      step: step.key,
      robot: step.robot,
      skill: step.skill,
      location: step.location,
    });
    this.#nodeState(run, step.key, 'entered');
    const planned = run.plan?.steps.find((s) => s.key === step.key);
    const timeout = planned?.timeout;
    // The order's ids are on disk before the order is on the wire: a restarted server asks the
    // robot about exactly this order. The orders of one turn of the event loop share one commit.
    step.orderId = randomUUID();
    step.actionId = randomUUID();
    step.sentAt = Date.now();
    const trace = this.#traces.get(run.id);
    this.#traces.delete(run.id);
    trace?.mark('sending');
    const request = {
      skill: step.skill,
      location: step.location,
      inputs: step.inputs,
      ...(timeout ? { timeoutS: timeout } : {}),
      ...(planned ? { estimateS: planned.endS - planned.startS } : {}),
    };
    const ids = { orderId: step.orderId, actionId: step.actionId };
    const dispatch = (): Promise<ActionOutcome> => {
      if (cancelled(run))
        return Promise.resolve({ outcome: 'cancelled', detail: 'the task was cancelled before the order went out' });
      trace?.mark('saved');
      const sent = this.#o.gateway.dispatch(step.robot, request, ids).outcome;
      trace?.end('published');
      return sent;
    };
    const store = this.#o.store;
    const outcome = store
      ? new Promise<ActionOutcome>((resolve) => store.saveRunThen(run, () => resolve(dispatch())))
      : dispatch();
    return outcome.then((o) => ({ step, outcome: o }));
  }

  /** KB effects apply when the robot reports FINISHED, with the robot that actually did it. */
  #applyEffect(run: TaskRun, step: StepRecord): void {
    this.usage.record(step.skill);
    const spec = robotActionSpec(step.skill);
    if (!spec) return;
    // The robot did it at the step's location, so that is where it is now (a mobile robot drives
    // to the node of a one-node order on its own), and what it carries is there with it.
    if (this.#o.kb.getProperty(step.robot, 'location') !== step.location) {
      this.#recordChange(run, {
        type: 'property_set',
        instance: step.robot as InstanceId,
        property: 'location',
        before: undefined,
        after: step.location,
      });
    }
    const effect = spec.effect({ kb: this.#o.kb, robot: step.robot, location: step.location, inputs: step.inputs });
    if (!effect.ok) {
      // The world and the KB disagree (someone moved the part by hand?): say so, change nothing.
      const why: RunMessage = {
        key: 'kb_conflict',
        params: { ...actionParams(step), code: effect.code, message: effect.message },
      };
      this.#emit(run, { type: 'kb_conflict', task: run.id, step: step.key, reason: runMessageText(why), why });
      return;
    }
    for (const change of effect.changes) this.#recordChange(run, change);
  }

  /**
   * Applies a KB change, stores it and tells it. One that sets a property to the value it has (a
   * drive to where the robot already is) changes nothing and is not told: the timeline would say
   * "location Storage → Storage".
   */
  #recordChange(run: TaskRun, planned: KbChange): void {
    // `before` as the live KB has it now (the plan's may be older): what is stored and undone.
    const change: KbChange =
      planned.type === 'property_set'
        ? { ...planned, before: this.#o.kb.getInstance(planned.instance)?.properties[planned.property] }
        : planned;
    if (change.type === 'property_set' && valueEquals(change.before, change.after)) return;
    this.#o.kb.applyChange(change);
    this.#o.store?.appendKbChange(change);
    this.#emit(run, { type: 'kb_change', task: run.id, change });
  }

  /** Blocks the run on one of its steps (a robot action or a worker step) until a person decides. */
  #block(
    run: TaskRun,
    step: string,
    why: RunMessage,
    options: readonly Resolution[] = ['retry', 'skip', 'replan', 'abort'],
  ): Promise<Resolution> {
    this.#setState(run, 'blocked', why);
    this.#speak(run, { key: 'decision_needed', params: { problem: why } });
    this.#emit(run, { type: 'transfer_of_control', task: run.id, step, reason: runMessageText(why), why, options });
    return new Promise((resolve) => this.#decisions.set(run.id, { options, decide: resolve }));
  }

  /** Fails an aborted run (unless it was cancelled meanwhile) with the reason it was blocked for. */
  #abort(run: TaskRun): void {
    if (cancelled(run)) return;
    // A run stored before there were messages has its reason as text only.
    if (!run.why && run.reason !== undefined) this.#setState(run, 'failed', undefined, run.reason);
    else this.#setState(run, 'failed', run.why ?? { key: 'aborted', params: {} });
  }

  /** `why` is the reason as a message; `reason`, its English text (given alone only for an old stored run's). */
  #setState(run: TaskRun, state: TaskState, why?: RunMessage, reason = why && runMessageText(why)): void {
    run.state = state;
    if (isEnded(run)) {
      this.#planKbs.delete(run.id);
      this.#traces.delete(run.id);
      run.endedAt ??= this.#isoNow();
    }
    if (reason !== undefined) {
      run.reason = reason;
      if (why) run.why = why;
      else delete run.why;
    }
    this.#emit(run, {
      type: 'task_state',
      task: run.id,
      state,
      ...(reason !== undefined ? { reason } : {}),
      ...(why ? { why } : {}),
    });
  }

  /** The executor's own sentence: its message, and its English text. */
  /**
   * A node's text as the planner reads it in each language: the model writes it in English; the
   * vocabulary's text for the node, with the values read back out of the rendered one, gives the
   * others (the same as the voice says, core's modelSpeech). A language without words is left out.
   */
  #modelTexts(task: string, node: string, text: string): Readonly<Record<string, string>> {
    const out: Record<string, string> = { en: text };
    for (const lang of ['de'] as const) {
      const said = modelSpeech(this.#o.library, this.#o.kb, { task, node, text }, lang);
      if (said !== null) out[lang] = said;
    }
    return out;
  }

  #speak(run: TaskRun, message: RunMessage): void {
    this.#emit(run, { type: 'speech', task: run.id, text: runMessageText(message), message });
  }

  #emit(run: TaskRun, payload: ExecutionEvent): void {
    const event = { ...payload, seq: ++this.#seq, at: this.#isoNow() } as RecordedEvent;
    run.events.push(event);
    // The run as it now stands and the event are written before anyone hears of it.
    const store = this.#o.store;
    if (!store) {
      this.#memory.push(event);
      if (this.#memory.length > MEMORY_EVENTS) this.#memory.splice(0, this.#memory.length - MEMORY_EVENTS);
      return void this.#o.emit?.(event);
    }
    store.recordEvent(event, run);
    store.afterCommit(() => this.#o.emit?.(event));
  }

  #now(): number {
    return this.#o.now?.() ?? Date.now();
  }

  #isoNow(): string {
    return new Date(this.#now()).toISOString();
  }
}

/** Ended runs (done, failed, cancelled) kept in memory and listed by GET /api/tasks. */
export const MAX_ENDED_RUNS = 1000;

/** What a person may decide when a worker step timed out (no robot to re-plan for). */
const WORKER_OPTIONS: readonly Resolution[] = ['retry', 'skip', 'abort'];

function isEnded(run: TaskRun): boolean {
  return run.state === 'done' || run.state === 'failed' || run.state === 'cancelled';
}

/** Read through a function so the compiler does not narrow a state another callback may change. */
function cancelled(run: TaskRun): boolean {
  return run.state === 'cancelled';
}

function waitKey(run: string, step: string): string {
  return `${run}\u0000${step}`;
}

/** Keys whose work is done: actions finished or skipped, worker steps done or skipped. */
function finishedKeys(run: TaskRun): Set<string> {
  const out = new Set<string>();
  for (const s of run.steps) if (s.status === 'finished' || s.status === 'skipped') out.add(s.key);
  for (const n of run.nodes ?? []) if (n.worker && n.state === 'left') out.add(n.key);
  return out;
}

const STEP_SKIPPED: RunMessage = { key: 'step_skipped', params: {} };
const STEP_CANCELLED: RunMessage = { key: 'step_cancelled', params: {} };
const STEP_TIMED_OUT: RunMessage = { key: 'step_timed_out', params: {} };

function stepOutcome(o: ActionOutcome): RunMessage {
  return { key: 'step_outcome', params: { outcome: o.outcome, ...(o.detail ? { detail: o.detail } : {}) } };
}

/** The robot, skill, object (when the step names one) and location of a step, as messages name them. */
function actionParams(step: StepRecord): { robot: string; skill: string; object?: string; location: string } {
  const object = step.inputs['object'];
  return {
    robot: step.robot,
    skill: step.skill,
    ...(typeof object === 'string' ? { object } : {}),
    location: step.location,
  };
}

function robotProblem(step: StepRecord, outcome: ActionOutcome): RunMessage {
  return {
    key: 'robot_failed',
    params: { ...actionParams(step), outcome: outcome.outcome, ...(outcome.detail ? { detail: outcome.detail } : {}) },
  };
}

function workerProblem(node: NodeRecord): RunMessage {
  const w = node.worker!;
  return { key: 'worker_unconfirmed', params: { node: node.key, text: w.text, timeoutS: w.timeoutS } };
}

function workerStepFields(run: TaskRun, node: NodeRecord) {
  const w = node.worker!;
  return {
    task: run.id,
    step: node.key,
    node: node.key,
    taskId: node.taskId,
    nodeId: node.nodeId,
    text: w.text,
    timeoutSeconds: w.timeoutS,
    ...(w.since !== undefined ? { since: w.since } : {}),
    expects: w.expects,
    ...(w.options ? { options: w.options } : {}),
    ...(w.answer !== undefined ? { answer: w.answer } : {}),
  };
}

/** A run stored by an older server: `startedBy` was the user's name, and there were no times. */
function upgradeStored(r: Omit<TaskRun, 'events'>): Omit<TaskRun, 'events'> {
  const by = (r as { startedBy?: unknown }).startedBy;
  const startedBy: StartedBy =
    typeof by === 'object' && by !== null
      ? (by as StartedBy)
      : { kind: 'api', ...(typeof by === 'string' ? { user: by } : {}) };
  return { ...r, startedBy, createdAt: r.createdAt ?? new Date(0).toISOString() };
}
