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
 */
export class ExecutionStore {
  readonly #db: Database.Database;
  readonly #putRun: Database.Statement;
  readonly #addEvent: Database.Statement;
  readonly #addChange: Database.Statement;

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
  }

  saveRun(run: TaskRun): void {
    const { events: _events, ...rest } = run;
    this.#putRun.run(run.id, JSON.stringify(rest), new Date().toISOString());
  }

  appendEvent(event: ExecutionEvent): void {
    this.#addEvent.run(event.task, event.type, JSON.stringify(event), new Date().toISOString());
  }

  appendKbChange(change: KbChange): void {
    this.#addChange.run(JSON.stringify(change));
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
    this.#db.prepare('INSERT OR IGNORE INTO approved_robots (serial, at) VALUES (?, ?)').run(serial, new Date().toISOString());
  }

  eventsOf(run: string): ExecutionEvent[] {
    return (this.#db.prepare('SELECT json FROM events WHERE run = ? ORDER BY seq').all(run) as { json: string }[]).map((r) => JSON.parse(r.json) as ExecutionEvent);
  }

  close(): void {
    this.#db.close();
  }
}
