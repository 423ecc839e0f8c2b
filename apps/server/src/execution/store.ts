import { mkdirSync } from 'node:fs';
import { dirname } from 'node:path';
import Database from 'better-sqlite3';
import type { KbChange } from '@skillflow/core';
import type { ExecutionEvent, TaskRun } from './executor.ts';

/**
 * What must survive a crash (issue: nothing lost on restart): every task run as it stands, the
 * live KB as the list of changes applied to the scenario's initial KB, and an append-only event
 * log. SQLite in WAL mode with synchronous=FULL: a committed write is on disk, and a process
 * killed with SIGKILL loses nothing that was committed.
 *
 * Writes are grouped (group commit): everything written in one turn of the event loop is one
 * transaction, committed at the end of the turn — or at once by {@link commit}, which the executor
 * calls before an order goes to a robot. A run written several times in a turn is written once,
 * as it then stands. Who wants to hear of a write only once it is on disk waits for
 * {@link afterCommit}. One fsync per turn instead of two per event: ~3.5 ms each on this
 * machine's disk, and a task's first order used to wait for sixteen of them.
 */
export class ExecutionStore {
  readonly #db: Database.Database;
  readonly #putRun: Database.Statement;
  readonly #addEvent: Database.Statement;
  readonly #addChange: Database.Statement;
  readonly #addUsage: Database.Statement;
  /** Runs written in the open transaction, by id: written once, as they stand, at commit. */
  readonly #pendingRuns = new Map<string, Omit<TaskRun, 'events'> & { events?: unknown }>();
  #open = false;
  #closed = false;
  #afterCommit: (() => void)[] = [];

  constructor(path: string) {
    if (path !== ':memory:') mkdirSync(dirname(path), { recursive: true });
    this.#db = new Database(path);
    this.#db.pragma('journal_mode = WAL');
    this.#db.pragma('synchronous = FULL');
    this.#db.exec(`
      CREATE TABLE IF NOT EXISTS runs (id TEXT PRIMARY KEY, json TEXT NOT NULL, updated TEXT NOT NULL);
      CREATE TABLE IF NOT EXISTS events (seq INTEGER PRIMARY KEY AUTOINCREMENT, run TEXT NOT NULL, type TEXT NOT NULL, json TEXT NOT NULL, at TEXT NOT NULL);
      CREATE TABLE IF NOT EXISTS kb_changes (seq INTEGER PRIMARY KEY AUTOINCREMENT, json TEXT NOT NULL);
      CREATE TABLE IF NOT EXISTS usage (capability TEXT PRIMARY KEY, finished INTEGER NOT NULL);
    `);
    this.#putRun = this.#db.prepare('INSERT INTO runs (id, json, updated) VALUES (?, ?, ?) ON CONFLICT(id) DO UPDATE SET json = excluded.json, updated = excluded.updated');
    this.#addEvent = this.#db.prepare('INSERT INTO events (run, type, json, at) VALUES (?, ?, ?, ?)');
    this.#addChange = this.#db.prepare('INSERT INTO kb_changes (json) VALUES (?)');
    this.#addUsage = this.#db.prepare('INSERT INTO usage (capability, finished) VALUES (?, 1) ON CONFLICT(capability) DO UPDATE SET finished = finished + 1');
  }

  /** Commits what was written since the last commit (one fsync), then tells who waited for it. */
  commit(): void {
    if (this.#open) {
      const now = new Date().toISOString();
      for (const run of this.#pendingRuns.values()) {
        const { events: _events, ...rest } = run;
        this.#putRun.run(run.id, JSON.stringify(rest), now);
      }
      this.#pendingRuns.clear();
      this.#db.exec('COMMIT');
      this.#open = false;
    }
    const waiting = this.#afterCommit;
    this.#afterCommit = [];
    for (const f of waiting) f();
  }

  /** Runs `f` once what was written so far is on disk (at once if nothing is pending). */
  afterCommit(f: () => void): void {
    if (this.#open) this.#afterCommit.push(f);
    else f();
  }

  #begin(): void {
    if (this.#open || this.#closed) return;
    this.#db.exec('BEGIN');
    this.#open = true;
    setImmediate(() => {
      if (!this.#closed) this.commit();
    });
  }

  /** Finished actions per skill (learned usage, see execution/usage.ts). */
  loadUsage(): Record<string, number> {
    this.commit();
    return Object.fromEntries((this.#db.prepare('SELECT capability, finished FROM usage').all() as { capability: string; finished: number }[]).map((r) => [r.capability, r.finished]));
  }

  addUsage(capability: string): void {
    this.#begin();
    this.#addUsage.run(capability);
  }

  saveRun(run: TaskRun): void {
    this.#begin();
    this.#pendingRuns.set(run.id, run);
  }

  appendEvent(event: ExecutionEvent): void {
    this.#begin();
    this.#addEvent.run(event.task, event.type, JSON.stringify(event), new Date().toISOString());
  }

  appendKbChange(change: KbChange): void {
    this.#begin();
    this.#addChange.run(JSON.stringify(change));
  }

  loadRuns(): Omit<TaskRun, 'events'>[] {
    this.commit();
    return (this.#db.prepare('SELECT json FROM runs ORDER BY rowid').all() as { json: string }[]).map((r) => JSON.parse(r.json) as Omit<TaskRun, 'events'>);
  }

  loadKbChanges(): KbChange[] {
    this.commit();
    return (this.#db.prepare('SELECT json FROM kb_changes ORDER BY seq').all() as { json: string }[]).map((r) => JSON.parse(r.json) as KbChange);
  }

  eventsOf(run: string): ExecutionEvent[] {
    this.commit();
    return (this.#db.prepare('SELECT json FROM events WHERE run = ? ORDER BY seq').all(run) as { json: string }[]).map((r) => JSON.parse(r.json) as ExecutionEvent);
  }

  close(): void {
    if (this.#closed) return;
    this.commit();
    this.#closed = true;
    this.#db.close();
  }
}
