import { mkdirSync } from 'node:fs';
import { dirname } from 'node:path';
import Database from 'better-sqlite3';
import type { KbChange } from '@skillflow/core';
import type { ExecutionEvent, TaskRun } from './executor.ts';

/**
 * What must survive a crash (issue: nothing lost on restart): every task run as it stands, the
 * live KB as the list of changes applied to the scenario's initial KB, and an append-only event
 * log. SQLite in WAL mode with synchronous=FULL: a write that returned is on disk, and a process
 * killed with SIGKILL loses nothing that was committed.
 *
 * Group commit: events and KB changes recorded in one synchronous stretch of work are committed
 * together when it ends (a microtask), in one transaction — one flush to disk instead of one per
 * write, which kept the event loop blocked for milliseconds per event under load. Whoever must
 * know a write is on disk before going on (`afterCommit`, `saveRun`, `flush`) waits for that.
 */
export class ExecutionStore {
  readonly #db: Database.Database;
  readonly #putRun: Database.Statement;
  readonly #addEvent: Database.Statement;
  readonly #addChange: Database.Statement;
  readonly #commit: (writes: readonly (() => void)[]) => void;
  #pending: (() => void)[] = [];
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
    `);
    this.#putRun = this.#db.prepare('INSERT INTO runs (id, json, updated) VALUES (?, ?, ?) ON CONFLICT(id) DO UPDATE SET json = excluded.json, updated = excluded.updated');
    this.#addEvent = this.#db.prepare('INSERT INTO events (run, type, json, at) VALUES (?, ?, ?, ?)');
    this.#addChange = this.#db.prepare('INSERT INTO kb_changes (json) VALUES (?)');
    this.#commit = this.#db.transaction((writes: readonly (() => void)[]) => {
      for (const w of writes) w();
    });
  }

  /** Saves the run now, with everything recorded before it: on disk when this returns (before an order goes out). */
  saveRun(run: TaskRun): void {
    this.#defer(this.#runWrite(run));
    this.flush();
  }

  appendEvent(event: ExecutionEvent): void {
    this.#defer(this.#eventWrite(event));
  }

  /** The event and the run as it now stands (both serialized now), committed with the rest of this stretch. */
  recordEvent(event: ExecutionEvent, run: TaskRun): void {
    this.#defer(this.#eventWrite(event));
    this.#defer(this.#runWrite(run));
  }

  appendKbChange(change: KbChange): void {
    const json = JSON.stringify(change);
    this.#defer(() => this.#addChange.run(json));
  }

  /** Runs `then` once everything recorded so far is on disk (at once if nothing is pending). */
  afterCommit(then: () => void): void {
    if (this.#pending.length === 0) then();
    else this.#afterCommit.push(then);
  }

  /** Commits what is pending now, then runs what waited for it. */
  flush(): void {
    this.#scheduled = false;
    const writes = this.#pending;
    this.#pending = [];
    if (writes.length) this.#commit(writes);
    const waiting = this.#afterCommit;
    this.#afterCommit = [];
    for (const then of waiting) then();
  }

  #defer(write: () => void): void {
    this.#pending.push(write);
    if (this.#scheduled) return;
    this.#scheduled = true;
    queueMicrotask(() => {
      if (this.#scheduled) this.flush();
    });
  }

  #runWrite(run: TaskRun): () => void {
    const { events: _events, ...rest } = run;
    const json = JSON.stringify(rest);
    const at = new Date().toISOString();
    return () => this.#putRun.run(run.id, json, at);
  }

  #eventWrite(event: ExecutionEvent): () => void {
    const json = JSON.stringify(event);
    const at = new Date().toISOString();
    return () => this.#addEvent.run(event.task, event.type, json, at);
  }

  loadRuns(): Omit<TaskRun, 'events'>[] {
    return (this.#db.prepare('SELECT json FROM runs ORDER BY rowid').all() as { json: string }[]).map((r) => JSON.parse(r.json) as Omit<TaskRun, 'events'>);
  }

  loadKbChanges(): KbChange[] {
    return (this.#db.prepare('SELECT json FROM kb_changes ORDER BY seq').all() as { json: string }[]).map((r) => JSON.parse(r.json) as KbChange);
  }

  /** Robots a planner admitted to the fleet although the scenario does not list them. */
  approvedRobots(): string[] {
    return (this.#db.prepare('SELECT serial FROM approved_robots ORDER BY at').all() as { serial: string }[]).map((r) => r.serial);
  }

  approveRobot(serial: string): void {
    this.flush();
    this.#db.prepare('INSERT OR IGNORE INTO approved_robots (serial, at) VALUES (?, ?)').run(serial, new Date().toISOString());
  }

  eventsOf(run: string): ExecutionEvent[] {
    return (this.#db.prepare('SELECT json FROM events WHERE run = ? ORDER BY seq').all(run) as { json: string }[]).map((r) => JSON.parse(r.json) as ExecutionEvent);
  }

  close(): void {
    this.flush();
    this.#db.close();
  }
}
