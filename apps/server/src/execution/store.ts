import { mkdirSync } from 'node:fs';
import { dirname } from 'node:path';
import Database from 'better-sqlite3';
import type { KbChange } from '@skillflow/core';
import type { RecordedEvent, TaskRun } from './run.ts';

/**
 * What must survive a crash (issue: nothing lost on restart): every task run as it stands, the
 * live KB as the list of changes applied to the scenario's initial KB, and an append-only event
 * log. SQLite in WAL mode with synchronous=FULL: a write that returned is on disk, and a process
 * killed with SIGKILL loses nothing that was committed.
 *
 * Group commit: events, runs and KB changes recorded in one turn of the event loop — every robot
 * state that came in meanwhile, with all it set off — are committed together at its end
 * (setImmediate), in one transaction: one flush to disk instead of one per write or per action,
 * each of which blocked the event loop for most of a millisecond. A run is serialized once per
 * commit, as it stands then, however many events it had. Whoever must know a write is on disk
 * before going on (`afterCommit`, `saveRunThen`, `saveRun`, `flush`) waits for that: nothing that
 * depends on a write is sent or told before the write is committed.
 */
export class ExecutionStore {
  readonly #db: Database.Database;
  readonly #putRun: Database.Statement;
  readonly #addEvent: Database.Statement;
  readonly #addChange: Database.Statement;
  readonly #addUsage: Database.Statement;
  readonly #commit: (writes: readonly (() => void)[]) => void;
  #pending: (() => void)[] = [];
  /** Runs to write with the next commit, by id. */
  readonly #pendingRuns = new Map<string, TaskRun>();
  #afterCommit: (() => void)[] = [];
  #scheduled = false;

  constructor(path: string) {
    if (path !== ':memory:') mkdirSync(dirname(path), { recursive: true });
    this.#db = new Database(path);
    this.#db.pragma('journal_mode = WAL');
    this.#db.pragma('synchronous = FULL');
    this.#db.exec(`
      CREATE TABLE IF NOT EXISTS runs (id TEXT PRIMARY KEY, json TEXT NOT NULL, updated TEXT NOT NULL);
      CREATE TABLE IF NOT EXISTS events (seq INTEGER PRIMARY KEY AUTOINCREMENT, run TEXT NOT NULL, type TEXT NOT NULL, json TEXT NOT NULL, at TEXT NOT NULL);
      CREATE TABLE IF NOT EXISTS kb_changes (seq INTEGER PRIMARY KEY AUTOINCREMENT, json TEXT NOT NULL);
      CREATE TABLE IF NOT EXISTS approved_robots (serial TEXT PRIMARY KEY, at TEXT NOT NULL);
      CREATE TABLE IF NOT EXISTS usage (capability TEXT PRIMARY KEY, finished INTEGER NOT NULL);
      CREATE INDEX IF NOT EXISTS events_of_run ON events (run, seq);
    `);
    this.#putRun = this.#db.prepare(
      'INSERT INTO runs (id, json, updated) VALUES (?, ?, ?) ON CONFLICT(id) DO UPDATE SET json = excluded.json, updated = excluded.updated',
    );
    // `seq` is given by the executor (the event carries it before it is on disk); AUTOINCREMENT
    // keeps every number ever used, so none is given twice across restarts.
    this.#addEvent = this.#db.prepare('INSERT INTO events (seq, run, type, json, at) VALUES (?, ?, ?, ?, ?)');
    this.#addChange = this.#db.prepare('INSERT INTO kb_changes (json) VALUES (?)');
    this.#addUsage = this.#db.prepare(
      'INSERT INTO usage (capability, finished) VALUES (?, 1) ON CONFLICT(capability) DO UPDATE SET finished = finished + 1',
    );
    this.#commit = this.#db.transaction((writes: readonly (() => void)[]) => {
      for (const w of writes) w();
    });
  }

  /** Saves the run now, with everything recorded before it: on disk when this returns (before an order goes out). */
  saveRun(run: TaskRun): void {
    this.#pendingRuns.set(run.id, run);
    this.flush();
  }

  /** Saves the run with this turn's commit, and then runs `then` (e.g. sends the order whose ids it holds). */
  saveRunThen(run: TaskRun, then: () => void): void {
    this.#pendingRuns.set(run.id, run);
    this.#afterCommit.push(then);
    this.#schedule();
  }

  appendEvent(event: RecordedEvent): void {
    this.#defer(this.#eventWrite(event));
  }

  /** The event (serialized now) and the run (as it stands at the commit), committed with the rest of this turn. */
  recordEvent(event: RecordedEvent, run: TaskRun): void {
    this.#defer(this.#eventWrite(event));
    this.#pendingRuns.set(run.id, run);
  }

  /** Finished actions per skill (learned usage, see execution/usage.ts). */
  loadUsage(): Record<string, number> {
    this.flush();
    return Object.fromEntries(
      (
        this.#db.prepare('SELECT capability, finished FROM usage').all() as { capability: string; finished: number }[]
      ).map((r) => [r.capability, r.finished]),
    );
  }

  /** One more finished action of this skill, committed with the rest of this turn. */
  addUsage(capability: string): void {
    this.#defer(() => this.#addUsage.run(capability));
  }

  appendKbChange(change: KbChange): void {
    const json = JSON.stringify(change);
    this.#defer(() => this.#addChange.run(json));
  }

  /** Runs `then` once everything recorded so far is on disk (at once if nothing is pending). */
  afterCommit(then: () => void): void {
    if (this.#pending.length === 0 && this.#pendingRuns.size === 0) then();
    else this.#afterCommit.push(then);
  }

  /** Commits what is pending now, then runs what waited for it. */
  flush(): void {
    this.#scheduled = false;
    const writes = this.#pending;
    this.#pending = [];
    for (const run of this.#pendingRuns.values()) writes.push(this.#runWrite(run));
    this.#pendingRuns.clear();
    if (writes.length) this.#commit(writes);
    const waiting = this.#afterCommit;
    this.#afterCommit = [];
    for (const then of waiting) then();
  }

  #defer(write: () => void): void {
    this.#pending.push(write);
    this.#schedule();
  }

  #schedule(): void {
    if (this.#scheduled) return;
    this.#scheduled = true;
    // After this turn's I/O callbacks: the states of many robots, and what each set off, in one commit.
    setImmediate(this.#flushLater);
  }

  readonly #flushLater = (): void => {
    if (this.#scheduled) this.flush();
  };

  #runWrite(run: TaskRun): () => void {
    const { events: _events, ...rest } = run;
    const json = JSON.stringify(rest);
    const at = new Date().toISOString();
    return () => this.#putRun.run(run.id, json, at);
  }

  #eventWrite(event: RecordedEvent): () => void {
    const json = JSON.stringify(event);
    return () => this.#addEvent.run(event.seq, event.task, event.type, json, event.at);
  }

  /**
   * The highest `seq` ever given (committed): numbering goes on from there. A number given to an
   * event lost in a crash before its commit was never published (events go out after commit).
   */
  lastSeq(): number {
    const used = this.#db.prepare("SELECT seq FROM sqlite_sequence WHERE name = 'events'").get() as
      | { seq: number }
      | undefined;
    const max = this.#db.prepare('SELECT MAX(seq) AS seq FROM events').get() as { seq: number | null };
    return Math.max(used?.seq ?? 0, max.seq ?? 0);
  }

  loadRuns(): Omit<TaskRun, 'events'>[] {
    return (this.#db.prepare('SELECT json FROM runs ORDER BY rowid').all() as { json: string }[]).map(
      (r) => JSON.parse(r.json) as Omit<TaskRun, 'events'>,
    );
  }

  loadKbChanges(): KbChange[] {
    return (this.#db.prepare('SELECT json FROM kb_changes ORDER BY seq').all() as { json: string }[]).map(
      (r) => JSON.parse(r.json) as KbChange,
    );
  }

  /** Robots a planner admitted to the fleet although the scenario does not list them. */
  approvedRobots(): string[] {
    return (this.#db.prepare('SELECT serial FROM approved_robots ORDER BY at').all() as { serial: string }[]).map(
      (r) => r.serial,
    );
  }

  approveRobot(serial: string): void {
    this.flush();
    this.#db
      .prepare('INSERT OR IGNORE INTO approved_robots (serial, at) VALUES (?, ?)')
      .run(serial, new Date().toISOString());
  }

  eventsOf(run: string): RecordedEvent[] {
    return this.eventsAfter(0, { run }).events;
  }

  /** Events after `after`, in order: of one run or of all, at most `limit` (then `more`). Commits what is pending first. */
  eventsAfter(
    after: number,
    options: { readonly run?: string; readonly limit?: number } = {},
  ): { events: RecordedEvent[]; more: boolean } {
    this.flush();
    const limit = options.limit ?? -1;
    const rows = (
      options.run
        ? this.#db
            .prepare('SELECT seq, json, at FROM events WHERE run = ? AND seq > ? ORDER BY seq LIMIT ?')
            .all(options.run, after, limit < 0 ? -1 : limit + 1)
        : this.#db
            .prepare('SELECT seq, json, at FROM events WHERE seq > ? ORDER BY seq LIMIT ?')
            .all(after, limit < 0 ? -1 : limit + 1)
    ) as { seq: number; json: string; at: string }[];
    const more = limit >= 0 && rows.length > limit;
    // Events written before they carried their number get it from their row.
    const events = (more ? rows.slice(0, limit) : rows).map((r) => ({
      ...(JSON.parse(r.json) as RecordedEvent),
      seq: r.seq,
      at: r.at,
    }));
    return { events, more };
  }

  /** Whether the store has a run of that id. */
  hasRun(id: string): boolean {
    this.flush();
    return this.#db.prepare('SELECT 1 FROM runs WHERE id = ?').get(id) !== undefined;
  }

  close(): void {
    this.flush();
    this.#db.close();
  }
}
