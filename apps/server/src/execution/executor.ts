import { randomUUID } from 'node:crypto';
import { initializeTask, planTask, robotActionSpec, simulateVariants, type KbChange, type KnowledgeBase, type Plan, type PlannerConfig, type TaskCall, type TaskLibrary } from '@skillflow/core';
import type { ActionOutcome, FleetGateway } from './fleetGateway.ts';
import type { ExecutionStore } from './store.ts';

export type TaskState = 'planning' | 'queued' | 'running' | 'blocked' | 'done' | 'failed' | 'cancelled';
export type StepStatus = 'waiting' | 'sent' | 'finished' | 'failed' | 'skipped' | 'cancelled';

export interface StepRecord {
  readonly key: string;
  readonly robot: string;
  readonly skill: string;
  readonly location: string;
  readonly inputs: Plan['steps'][number]['inputs'];
  readonly dependsOn: readonly string[];
  status: StepStatus;
  outcome?: string;
  detail?: string;
  /** Ids of the VDA 5050 order and action that carry it, kept so a restarted server can ask. */
  orderId?: string;
  actionId?: string;
}

/** Every state change, for the WebSocket stream and the log (typed union keyed by `type`). */
export type ExecutionEvent =
  | { readonly type: 'task_created'; readonly task: string; readonly call: TaskCall }
  | { readonly type: 'task_state'; readonly task: string; readonly state: TaskState; readonly reason?: string }
  | { readonly type: 'task_planned'; readonly task: string; readonly plan: Plan }
  | { readonly type: 'action_sent'; readonly task: string; readonly step: string; readonly robot: string; readonly skill: string; readonly location: string }
  | { readonly type: 'action_state'; readonly task: string; readonly step: string; readonly robot: string; readonly status: StepStatus; readonly outcome?: string; readonly detail?: string }
  | { readonly type: 'kb_change'; readonly task: string; readonly change: KbChange }
  | { readonly type: 'kb_conflict'; readonly task: string; readonly step: string; readonly reason: string }
  | { readonly type: 'speech'; readonly task: string; readonly text: string }
  | { readonly type: 'transfer_of_control'; readonly task: string; readonly step: string; readonly reason: string; readonly options: readonly Resolution[] };

/** What a person or external software may answer when a task is blocked (thesis §4.5.7, §6.4.3). */
export type Resolution = 'retry' | 'skip' | 'replan' | 'abort';

export interface TaskRun {
  readonly id: string;
  readonly call: TaskCall;
  /** The signed-in user who started it (null: sign-in off, or robot software); a worker may steer only their own runs. */
  readonly startedBy?: string | null;
  state: TaskState;
  /** Paused: actions in flight finish, no new ones are sent until resumed. */
  paused?: boolean;
  /** Automatic re-plans after a robot dropped out, so that a flapping fleet cannot loop forever. */
  replans?: number;
  /** Outcomes other than success that robots reported, by step key: the path the task took. */
  outcomes?: Record<string, string>;
  /** The exception the model raised on that path: the task fails with it once its actions are done. */
  raised?: string;
  /** KB writes of the path's computation nodes, and which of them were applied already. */
  writes?: Plan['writes'];
  appliedWrites?: number[];
  plan?: Plan;
  steps: StepRecord[];
  reason?: string;
  readonly events: ExecutionEvent[];
}

export interface ExecutorOptions {
  readonly kb: KnowledgeBase;
  readonly library: TaskLibrary;
  readonly planner: PlannerConfig;
  readonly gateway: FleetGateway;
  readonly emit?: (event: ExecutionEvent) => void;
  /** Where the worker is: moves there are announced before the robot starts (§5.2.6). */
  readonly workerLocation?: string;
  /** Persistence; without it a restart forgets the runs. */
  readonly store?: ExecutionStore;
}

/**
 * The central queue (thesis §6.4.1): plans a task call against the robots that are online, then
 * sends the smallest step — one action — to one robot at a time, waits for its result and
 * schedules what has become ready; parallel branches run at once on different robots. The KB is
 * changed only when an action FINISHES. A failure blocks the task and asks for a decision
 * (transfer of control): retry, skip, re-plan from the current KB, or abort.
 */
export class Executor {
  readonly #o: ExecutorOptions;
  readonly #runs = new Map<string, TaskRun>();
  readonly #decisions = new Map<string, { readonly options: readonly Resolution[]; readonly decide: (r: Resolution) => void }>();
  /** Robots busy with an action, so that a robot runs one action at a time across tasks. */
  readonly #busy = new Set<string>();
  /** The KB as it was when a run was planned: replaying what happened starts from there. */
  readonly #planKbs = new Map<string, KnowledgeBase>();

  constructor(options: ExecutorOptions) {
    this.#o = options;
  }

  get(id: string): TaskRun | undefined {
    return this.#runs.get(id);
  }

  list(): TaskRun[] {
    return [...this.#runs.values()];
  }

  /** Starts a task call; resolves with its id at once, the run continues in the background. */
  submit(call: TaskCall, origin: { readonly by?: string | null } = {}): TaskRun {
    const run: TaskRun = { id: randomUUID(), call, ...(origin.by ? { startedBy: origin.by } : {}), state: 'planning', steps: [], events: [] };
    this.#runs.set(run.id, run);
    try {
      this.#emit(run, { type: 'task_created', task: run.id, call });
    } catch (e) {
      // Not recorded, so not started: no run may stay behind in "planning" that nothing drives.
      this.#runs.delete(run.id);
      throw e;
    }
    this.#forgetOldRuns();
    void this.#run(run);
    // On disk before the caller answers "202, here is its id".
    this.#o.store?.flush();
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
   * After a restart: takes up every run that had not ended. Runs still planning are planned again;
   * running ones go on — confirmed actions are not sent again, actions in flight are asked about
   * from the robots' states (or reported interrupted), blocked ones ask again for a decision.
   */
  restore(stored: readonly Omit<TaskRun, 'events'>[] = this.#o.store?.loadRuns() ?? []): number {
    let resumed = 0;
    for (const r of stored) {
      // Only runs of the previous process: one submitted since is already running here.
      if (this.#runs.has(r.id)) continue;
      const run: TaskRun = { ...r, events: [] };
      this.#runs.set(run.id, run);
      if (isEnded(run)) continue;
      resumed++;
      if (run.state === 'planning' || run.state === 'queued' || !run.plan) void this.#run(run);
      else
        void this.#execute(run).then((r2) => {
          if (r2 === 'replan') void this.#run(run);
        });
    }
    this.#forgetOldRuns();
    return resumed;
  }

  /** Cancels a task: robots with a running action get cancelOrder; what finished stays done. */
  cancel(id: string): boolean {
    const run = this.#runs.get(id);
    if (!run || ['done', 'failed', 'cancelled'].includes(run.state)) return false;
    this.#setState(run, 'cancelled', 'cancelled on request');
    // Recorded before the robots hear of it and before the caller is told.
    this.#o.store?.flush();
    for (const s of run.steps) if (s.status === 'sent') this.#o.gateway.cancel(s.robot);
    const pending = this.#decisions.get(id);
    this.#decisions.delete(id);
    pending?.decide('abort');
    return true;
  }

  /** Pause: what runs finishes, nothing new is sent. */
  pause(id: string, paused: boolean): boolean {
    const run = this.#runs.get(id);
    if (!run || ['done', 'failed', 'cancelled'].includes(run.state)) return false;
    run.paused = paused;
    this.#speak(run, paused ? `Pausing ${run.call.task.replaceAll('_', ' ')}.` : `Continuing ${run.call.task.replaceAll('_', ' ')}.`);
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
    if (!pending || !pending.options.includes(resolution)) return false;
    this.#decisions.delete(id);
    pending.decide(resolution);
    this.#o.store?.flush();
    return true;
  }

  async #run(run: TaskRun): Promise<void> {
    for (;;) {
      const planned = await this.#plan(run);
      if (planned === 'cancelled') return;
      if (planned !== 'planned') {
        // Re-planning after a robot dropped out found nobody to take over: a person decides (retry
        // once it is back, re-plan, abort) instead of the task failing a second later.
        const lost = run.plan ? run.steps.find((s) => s.status === 'failed' && s.outcome === 'disconnected') : undefined;
        if (!lost) {
          this.#speak(run, `I cannot do that: ${planned.message}.`);
          this.#setState(run, 'failed', planned.message);
          return;
        }
        const decision = await this.#block(run, lost, { outcome: 'disconnected', detail: `no other robot can take over: ${planned.message}` });
        if (decision === 'replan') continue;
        if (decision !== 'retry' || !(await this.#retry(run, lost))) {
          if (!cancelled(run)) this.#setState(run, 'failed', run.reason ?? 'aborted');
          return;
        }
      }
      const result = await this.#execute(run);
      if (result === 'replan') continue;
      return;
    }
  }

  async #plan(run: TaskRun): Promise<'planned' | 'cancelled' | { readonly message: string }> {
    this.#setState(run, 'planning');
    const base = this.#o.kb.fork();
    const robots = this.#o.gateway.onlineRobots();
    const result = await planTask({ kb: this.#o.kb, library: this.#o.library, config: this.#o.planner, oracle: this.#o.gateway.oracle(), robots }, run.call);
    if (cancelled(run)) return 'cancelled';
    if (!result.ok) return { message: result.issue.message };
    // Only a plan that exists replaces the one before (a retry after a failed re-plan goes on with it).
    this.#planKbs.set(run.id, base);
    run.outcomes = {};
    run.plan = result.plan;
    run.writes = result.plan.writes;
    run.appliedWrites = [];
    run.steps = result.plan.steps.map((s) => ({ key: s.key, robot: s.robot, skill: s.skill, location: s.location, inputs: s.inputs, dependsOn: s.dependsOn, status: 'waiting' }));
    this.#emit(run, { type: 'task_planned', task: run.id, plan: result.plan });
    this.#setState(run, 'queued');
    return 'planned';
  }

  /**
   * "Retry" a step: sent again as soon as its robot is online — at once if it is, else once it is
   * back. False if the task was cancelled meanwhile.
   */
  async #retry(run: TaskRun, step: StepRecord): Promise<boolean> {
    if (!this.#o.gateway.onlineRobots().includes(step.robot)) {
      this.#setState(run, 'running', `waiting for ${step.robot} to come back`);
      this.#speak(run, `Waiting for ${step.robot} to come back.`);
      if (!(await this.#o.gateway.whenOnline(step.robot, () => cancelled(run)))) return false;
    }
    step.status = 'waiting';
    return true;
  }

  async #execute(run: TaskRun): Promise<'done' | 'replan' | 'stopped'> {
    const resuming = run.steps.some((s) => s.status !== 'waiting');
    this.#setState(run, 'running');
    if (!resuming) this.#speak(run, `Starting ${run.call.task.replaceAll('_', ' ')}.`);
    const inFlight = new Map<string, Promise<{ step: StepRecord; outcome: ActionOutcome }>>();
    // Resumed after a restart: actions that were in flight are asked about, not sent again.
    for (const step of run.steps) {
      if (step.status !== 'sent') continue;
      this.#busy.add(step.robot);
      const request = { skill: step.skill, location: step.location, inputs: step.inputs };
      const outcome = step.orderId && step.actionId ? this.#o.gateway.resume(step.robot, request, step.orderId, step.actionId) : Promise.resolve({ outcome: 'interrupted' });
      inFlight.set(step.key, outcome.then((o) => ({ step, outcome: o })));
    }
    const failed = run.steps.find((s) => s.status === 'failed');
    if (failed && inFlight.size === 0) {
      const decision = await this.#block(run, failed, { outcome: failed.outcome ?? 'error', ...(failed.detail ? { detail: failed.detail } : {}) });
      if (decision === 'replan') return 'replan';
      if (decision === 'abort' || (decision === 'retry' && !(await this.#retry(run, failed)))) {
        if (!cancelled(run)) this.#setState(run, 'failed', run.reason ?? 'aborted');
        return 'stopped';
      }
      if (decision === 'skip') failed.status = 'skipped';
      this.#setState(run, 'running');
    }
    for (;;) {
      this.#applyWrites(run);
      if (cancelled(run)) {
        // Cancelled: wait for the robots to report (cancelOrder ends their action), and keep in
        // the KB whatever they did finish.
        for (const { step, outcome } of await Promise.all(inFlight.values())) {
          this.#busy.delete(step.robot);
          step.status = outcome.outcome === 'success' ? 'finished' : 'cancelled';
          if (outcome.outcome === 'success') this.#applyEffect(run, step);
          this.#emit(run, { type: 'action_state', task: run.id, step: step.key, robot: step.robot, status: step.status, outcome: outcome.outcome });
        }
        return 'stopped';
      }
      const done = (k: string) => run.steps.find((s) => s.key === k)?.status === 'finished' || run.steps.find((s) => s.key === k)?.status === 'skipped';
      for (const step of run.paused ? [] : run.steps) {
        if (step.status !== 'waiting' || this.#busy.has(step.robot) || !step.dependsOn.every(done)) continue;
        inFlight.set(step.key, this.#send(run, step));
      }
      if (inFlight.size === 0) {
        if (run.steps.every((s) => s.status === 'finished' || s.status === 'skipped')) {
          this.#applyWrites(run);
          if (run.raised !== undefined) {
            this.#setState(run, 'failed', run.raised);
            return 'stopped';
          }
          this.#speak(run, `Done: ${run.call.task.replaceAll('_', ' ')}.`);
          this.#setState(run, 'done');
          return 'done';
        }
        // Waiting for a robot that another task holds.
        await new Promise((r) => setTimeout(r, 50));
        continue;
      }
      const { step, outcome } = await Promise.race(inFlight.values());
      inFlight.delete(step.key);
      this.#busy.delete(step.robot);
      if (cancelled(run)) {
        step.status = outcome.outcome === 'success' ? 'finished' : 'cancelled';
        if (outcome.outcome === 'success') this.#applyEffect(run, step);
        this.#emit(run, { type: 'action_state', task: run.id, step: step.key, robot: step.robot, status: step.status, outcome: outcome.outcome });
        continue;
      }
      if (outcome.outcome === 'success') {
        step.status = 'finished';
        this.#emit(run, { type: 'action_state', task: run.id, step: step.key, robot: step.robot, status: 'finished', outcome: 'success' });
        this.#applyEffect(run, step);
        continue;
      }
      step.status = 'failed';
      step.outcome = outcome.outcome;
      if (outcome.detail !== undefined) step.detail = outcome.detail;
      this.#emit(run, { type: 'action_state', task: run.id, step: step.key, robot: step.robot, status: 'failed', outcome: outcome.outcome, ...(outcome.detail ? { detail: outcome.detail } : {}) });
      // Let the other robots finish what they are doing before deciding.
      for (const [, p] of inFlight) {
        const r = await p;
        this.#busy.delete(r.step.robot);
        r.step.status = r.outcome.outcome === 'success' ? 'finished' : 'failed';
        if (r.outcome.outcome === 'success') this.#applyEffect(run, r.step);
      }
      inFlight.clear();
      // What the robot reported may be an outcome the task model handles (inspect → defect →
      // the caller's on_error): follow the model's transition, with the robots already assigned.
      if (!['disconnected', 'timeout', 'cancelled', 'rejected', 'interrupted'].includes(outcome.outcome) && this.#followModel(run, step, outcome.outcome)) {
        this.#setState(run, 'running');
        continue;
      }
      // A robot that dropped out or stopped answering is not coming back for this step: look for
      // another assignment from the current KB (once or twice), otherwise ask a person.
      // A robot that hangs is still online and would be chosen again: that one goes to a person.
      if (outcome.outcome === 'disconnected' && (run.replans ?? 0) < 2) {
        run.replans = (run.replans ?? 0) + 1;
        this.#speak(run, `${step.robot} is not responding; looking for another way.`);
        return 'replan';
      }
      const decision = await this.#block(run, step, outcome);
      if (decision === 'retry') {
        if (!(await this.#retry(run, step))) {
          if (!cancelled(run)) this.#setState(run, 'failed', run.reason ?? 'aborted');
          return 'stopped';
        }
      } else if (decision === 'skip') step.status = 'skipped';
      else if (decision === 'replan') return 'replan';
      else {
        if (!cancelled(run)) this.#setState(run, 'failed', `${step.robot}: ${step.skill} at ${step.location}: ${outcome.outcome}`);
        return 'stopped';
      }
      this.#setState(run, 'running');
    }
  }

  /**
   * Replays the run with the outcomes that happened, from the KB it was planned on. If that path
   * needs no robot action the plan did not already assign, the run goes on along it: steps off
   * the path are dropped, the failed step counts as done with its outcome, what the model says
   * on the way is spoken, and an exception it raises ends the run once the path's actions ran.
   */
  #followModel(run: TaskRun, step: StepRecord, outcome: string): boolean {
    const base = this.#planKbs.get(run.id);
    if (!base || !run.plan) return false;
    const outcomes = { ...(run.outcomes ?? {}), [step.key]: outcome };
    const init = initializeTask(this.#o.library, base, run.call);
    if (!init.ok) return false;
    const byKey = new Map(run.steps.map((s) => [s.key, s]));
    const spoken = new Set(run.plan.messages.map((m) => `${m.node}\u0000${m.text}`));
    let n = 0;
    for (const o of simulateVariants(this.#o.library, base, init.value, { outcomes: new Map(Object.entries(outcomes)), maxTotalSteps: 200_000 })) {
      if (++n > 10_000) break;
      const path = o.kind === 'variant' ? o.variant.actions : o.problem.code === 'exception' ? (o.problem.actions ?? []) : undefined;
      if (!path || !path.some((a) => a.key === step.key)) continue;
      if (!path.every((a) => byKey.has(a.key))) continue;
      if (!run.steps.every((s) => (s.status !== 'finished' && s.status !== 'skipped') || path.some((a) => a.key === s.key))) continue;
      run.outcomes = outcomes;
      step.status = 'finished';
      step.outcome = outcome;
      run.steps = path.map((a) => byKey.get(a.key)!);
      if (o.kind === 'variant') {
        // The path changed: its writes replace the plan's (those applied stay applied).
        const applied = (run.appliedWrites ?? []).length;
        run.writes = o.variant.writes;
        run.appliedWrites = Array.from({ length: Math.min(applied, o.variant.writes.length) }, (_, i) => i);
      }
      const messages = o.kind === 'variant' ? o.variant.messages : [];
      for (const m of messages) if (!spoken.has(`${m.node}\u0000${m.text}`)) this.#speak(run, m.text);
      if (o.kind === 'problem') {
        run.raised = o.problem.message;
        this.#speak(run, o.problem.message);
      }
      return true;
    }
    return false;
  }

  /** Computation writes whose preceding actions have all finished go into the live KB, in order. */
  #applyWrites(run: TaskRun): void {
    const writes = run.writes ?? [];
    const applied = new Set(run.appliedWrites ?? []);
    const done = new Set(run.steps.filter((s) => s.status === 'finished' || s.status === 'skipped').map((s) => s.key));
    const onPath = new Set(run.steps.map((s) => s.key));
    let changed = false;
    for (let i = 0; i < writes.length; i++) {
      if (applied.has(i)) continue;
      const w = writes[i]!;
      // Writes stay in model order: one waiting for an action blocks the ones after it.
      if (!w.after.every((k) => done.has(k) || !onPath.has(k))) break;
      this.#o.kb.applyChange(w.change);
      this.#o.store?.appendKbChange(w.change);
      applied.add(i);
      changed = true;
      this.#emit(run, { type: 'kb_change', task: run.id, change: w.change });
    }
    if (changed) run.appliedWrites = [...applied];
  }

  #send(run: TaskRun, step: StepRecord): Promise<{ step: StepRecord; outcome: ActionOutcome }> {
    this.#busy.add(step.robot);
    step.status = 'sent';
    if (step.skill === 'move' && step.location === this.#o.workerLocation) this.#speak(run, `${step.robot} is coming to your workplace.`);
    this.#emit(run, { type: 'action_sent', task: run.id, step: step.key, robot: step.robot, skill: step.skill, location: step.location });
    const planned = run.plan?.steps.find((s) => s.key === step.key);
    const timeout = planned?.timeout;
    const sent = this.#o.gateway.dispatch(step.robot, { skill: step.skill, location: step.location, inputs: step.inputs, ...(timeout ? { timeoutS: timeout } : {}), ...(planned ? { estimateS: planned.endS - planned.startS } : {}) });
    step.orderId = sent.orderId;
    step.actionId = sent.actionId;
    this.#o.store?.saveRun(run);
    return sent.outcome.then((outcome) => ({ step, outcome }));
  }

  /** KB effects apply when the robot reports FINISHED, with the robot that actually did it. */
  #applyEffect(run: TaskRun, step: StepRecord): void {
    const spec = robotActionSpec(step.skill);
    if (!spec) return;
    // The robot did it at the step's location, so that is where it is now (a mobile robot drives
    // to the node of a one-node order on its own), and what it carries is there with it.
    if (this.#o.kb.getProperty(step.robot, 'location') !== step.location) {
      const moved = this.#o.kb.setProperty(step.robot, 'location', step.location);
      this.#o.store?.appendKbChange(moved);
      this.#emit(run, { type: 'kb_change', task: run.id, change: moved });
    }
    const effect = spec.effect({ kb: this.#o.kb, robot: step.robot, location: step.location, inputs: step.inputs });
    if (!effect.ok) {
      // The world and the KB disagree (someone moved the part by hand?): say so, change nothing.
      this.#emit(run, { type: 'kb_conflict', task: run.id, step: step.key, reason: effect.message });
      return;
    }
    for (const change of effect.changes) {
      this.#o.kb.applyChange(change);
      this.#o.store?.appendKbChange(change);
      this.#emit(run, { type: 'kb_change', task: run.id, change });
    }
  }

  #block(run: TaskRun, step: StepRecord, outcome: ActionOutcome): Promise<Resolution> {
    const reason = `${step.robot} could not ${step.skill}${typeof step.inputs['object'] === 'string' ? ` ${step.inputs['object']}` : ''} at ${step.location}: ${outcome.outcome}${outcome.detail ? ` (${outcome.detail})` : ''}`;
    // A robot that is gone cannot be skipped past: its step is retried once it is back, re-planned, or the task ends.
    const options: readonly Resolution[] = outcome.outcome === 'disconnected' ? ['retry', 'replan', 'abort'] : ['retry', 'skip', 'replan', 'abort'];
    this.#setState(run, 'blocked', reason);
    this.#speak(run, `Problem: ${reason}. The task waits for a decision.`);
    this.#emit(run, { type: 'transfer_of_control', task: run.id, step: step.key, reason, options });
    return new Promise((resolve) => this.#decisions.set(run.id, { options, decide: resolve }));
  }

  #setState(run: TaskRun, state: TaskState, reason?: string): void {
    run.state = state;
    if (isEnded(run)) this.#planKbs.delete(run.id);
    if (reason !== undefined) run.reason = reason;
    this.#emit(run, { type: 'task_state', task: run.id, state, ...(reason !== undefined ? { reason } : {}) });
  }

  #speak(run: TaskRun, text: string): void {
    this.#emit(run, { type: 'speech', task: run.id, text });
  }

  #emit(run: TaskRun, event: ExecutionEvent): void {
    run.events.push(event);
    // The run as it now stands and the event are written before anyone hears of it.
    const store = this.#o.store;
    if (!store) return void this.#o.emit?.(event);
    store.recordEvent(event, run);
    store.afterCommit(() => this.#o.emit?.(event));
  }
}

/** Ended runs (done, failed, cancelled) kept in memory and listed by GET /api/tasks. */
export const MAX_ENDED_RUNS = 1000;

function isEnded(run: TaskRun): boolean {
  return run.state === 'done' || run.state === 'failed' || run.state === 'cancelled';
}

/** Read through a function so the compiler does not narrow a state another callback may change. */
function cancelled(run: TaskRun): boolean {
  return run.state === 'cancelled';
}
