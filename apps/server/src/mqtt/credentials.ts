import { createHash, randomBytes, timingSafeEqual } from 'node:crypto';
import { existsSync, readFileSync, statSync } from 'node:fs';
import { basename, join } from 'node:path';
import { z } from 'zod';
import type { Result } from '@skillflow/core';
import { writeFileAtomic } from '../atomicFile.ts';

/**
 * Who may connect to the embedded broker (SECURITY.md "MQTT"): the server itself, one entry per
 * robot service (username = the robot's VDA 5050 serialNumber, as config/mosquitto/acl expects),
 * and supervisors — external software that may see blocked tasks and answer them. The file holds
 * the passwords themselves (robot services read their own from it; `skillflow sim-robots` reads
 * all of them), so it is written with mode 600 next to the execution database:
 * `.data/<scenario>.robots.json` by default.
 */
export interface MqttCredentials {
  readonly server: { readonly username: string; readonly password: string };
  readonly robots: Readonly<Record<string, string>>;
  readonly supervisors: Readonly<Record<string, string>>;
}

/** The fleet manager's user name; config/mosquitto/acl grants it the robot and task topics. */
export const SERVER_USERNAME = 'skillflow';
/** A robot's user name is its serialNumber (VDA 5050 charset); supervisors follow the same rule. */
export const CLIENT_NAME = /^[A-Za-z0-9_.:-]{1,64}$/;

const Schema = z.object({
  server: z.object({ username: z.string().regex(CLIENT_NAME), password: z.string().min(16) }),
  robots: z
    .record(
      z.string().regex(CLIENT_NAME, 'robot names are VDA 5050 serial numbers (A-Z a-z 0-9 _ . : -)'),
      z.string().min(16),
    )
    .default({}),
  supervisors: z.record(z.string().regex(CLIENT_NAME), z.string().min(16)).default({}),
});

/** Where serve keeps a scenario's broker credentials, and where sim-robots looks for them. */
export function defaultCredentialsPath(dataDir: string, scenarioDir: string): string {
  return join(dataDir, `${basename(scenarioDir)}.robots.json`);
}

export function newSecret(): string {
  return randomBytes(24).toString('base64url');
}

export function readMqttCredentials(path: string): Result<MqttCredentials | null> {
  if (!existsSync(path)) return { ok: true, value: null };
  let data: unknown;
  try {
    data = JSON.parse(readFileSync(path, 'utf8'));
  } catch (e) {
    return {
      ok: false,
      issues: [
        {
          code: 'credentials_unreadable',
          file: path,
          message: `cannot read the MQTT credentials: ${(e as Error).message}`,
        },
      ],
    };
  }
  const r = Schema.safeParse(data);
  if (!r.success) {
    const i = r.error.issues[0]!;
    return {
      ok: false,
      issues: [
        {
          code: 'credentials_invalid',
          file: path,
          path: i.path.map((p) => (typeof p === 'number' ? p : String(p))),
          message: i.message,
        },
      ],
    };
  }
  return { ok: true, value: r.data };
}

export function writeMqttCredentials(path: string, c: MqttCredentials): void {
  writeFileAtomic(
    path,
    `${JSON.stringify({ ...c, note: 'Skillflow MQTT credentials: username = robot serialNumber. Keep private. skillflow mqtt-client add NAME [--supervisor] adds one.' }, null, 2)}\n`,
    { mode: 0o600 },
  );
}

/**
 * The credentials for a scenario's robots: read from `path` and completed with a fresh password
 * for every robot that has none yet (and for the server); written back when something was added.
 * `path` null = kept in memory only.
 */
export function ensureMqttCredentials(path: string | null, robots: readonly string[]): Result<MqttCredentials> {
  const read = path ? readMqttCredentials(path) : { ok: true as const, value: null };
  if (!read.ok) return read;
  const before = read.value;
  const missing = robots.filter((r) => !before?.robots[r]);
  const bad = missing.find((r) => !CLIENT_NAME.test(r));
  if (bad)
    return {
      ok: false,
      issues: [
        {
          code: 'bad_robot_name',
          message: `robot '${bad}' cannot log in to MQTT: serial numbers use A-Z a-z 0-9 _ . : - only`,
        },
      ],
    };
  const next: MqttCredentials = {
    server: before?.server ?? { username: SERVER_USERNAME, password: newSecret() },
    robots: { ...before?.robots, ...Object.fromEntries(missing.map((r) => [r, newSecret()])) },
    supervisors: before?.supervisors ?? {},
  };
  if (path && (!before || missing.length)) writeMqttCredentials(path, next);
  return { ok: true, value: next };
}

/** Adds a robot or a supervisor to the file (created if need be); returns the new password. */
export function addMqttClient(path: string, name: string, kind: 'robot' | 'supervisor'): Result<string> {
  if (!CLIENT_NAME.test(name) || name === SERVER_USERNAME)
    return {
      ok: false,
      issues: [
        {
          code: 'bad_name',
          message: `'${name}' cannot be an MQTT user name: use A-Z a-z 0-9 _ . : - (and not '${SERVER_USERNAME}')`,
        },
      ],
    };
  const base = ensureMqttCredentials(path, []);
  if (!base.ok) return base;
  const password = newSecret();
  const c = base.value;
  const other = kind === 'robot' ? c.supervisors : c.robots;
  if (Object.hasOwn(other, name))
    return {
      ok: false,
      issues: [
        {
          code: 'name_taken',
          message: `'${name}' is already a ${kind === 'robot' ? 'supervisor' : 'robot'}: one name, one kind of client`,
        },
      ],
    };
  const next: MqttCredentials =
    kind === 'robot'
      ? { ...c, robots: { ...c.robots, [name]: password } }
      : { ...c, supervisors: { ...c.supervisors, [name]: password } };
  writeMqttCredentials(path, next);
  return { ok: true, value: password };
}

const digest = (s: string) => createHash('sha256').update(s, 'utf8').digest();

/** Constant-time password comparison (equal-length digests). */
export function samePassword(given: string, expected: string): boolean {
  return timingSafeEqual(digest(given), digest(expected));
}

export type ClientKind = 'server' | 'robot' | 'supervisor';

/**
 * The credentials as the broker checks them: the file is read again when it changes, so a robot
 * added with `skillflow mqtt-client add` can connect without a restart.
 */
export class CredentialBook {
  #c: MqttCredentials;
  readonly #path: string | null;
  #mtime = 0;
  #checked = 0;

  constructor(credentials: MqttCredentials, path: string | null) {
    this.#c = credentials;
    this.#path = path;
    this.#mtime = path ? mtime(path) : 0;
  }

  get credentials(): MqttCredentials {
    this.#refresh();
    return this.#c;
  }

  /** The kind of client `username` is if `password` is right, else null. */
  check(username: string, password: string): ClientKind | null {
    // A refusal looks at the file again first: the client may have been added a moment ago.
    return (
      this.#check(this.credentials, username, password) ??
      (this.#refresh(true) ? this.#check(this.#c, username, password) : null)
    );
  }

  #check(c: MqttCredentials, username: string, password: string): ClientKind | null {
    if (username === c.server.username) return samePassword(password, c.server.password) ? 'server' : null;
    if (Object.hasOwn(c.robots, username)) return samePassword(password, c.robots[username]!) ? 'robot' : null;
    if (Object.hasOwn(c.supervisors, username))
      return samePassword(password, c.supervisors[username]!) ? 'supervisor' : null;
    // Same work for an unknown name, so timing does not tell which names exist.
    samePassword(password, username);
    return null;
  }

  /** Reads the file again if it changed (at most once a second unless forced); whether it did. */
  #refresh(force = false): boolean {
    if (!this.#path || (!force && Date.now() - this.#checked < 1000)) return false;
    this.#checked = Date.now();
    const m = mtime(this.#path);
    if (m === this.#mtime) return false;
    const r = readMqttCredentials(this.#path);
    if (!r.ok || !r.value) return false;
    this.#c = r.value;
    this.#mtime = m;
    return true;
  }
}

function mtime(path: string): number {
  try {
    return statSync(path).mtimeMs;
  } catch {
    return 0;
  }
}
