import { createHash, randomBytes, scrypt as scryptCallback, timingSafeEqual, type ScryptOptions } from 'node:crypto';
import { existsSync, readFileSync, statSync } from 'node:fs';
import { parse, stringify } from 'yaml';
import { z } from 'zod';
import type { Result } from '@skillflow/core';
import { writeFileAtomic } from '../atomicFile.ts';

/**
 * Who may use the server when sign-in is on (SECURITY.md): a file of users with salted scrypt
 * password hashes and bearer tokens (stored as SHA-256 of the token), each with one role.
 *
 * ```yaml
 * users:
 *   alice: { role: planner, password: "scrypt:32768:8:1:<salt>:<hash>" }
 * tokens:
 *   line-3-tablet: { role: worker, sha256: "<hex>" }
 * ```
 *
 * Written by `skillflow user add` / `skillflow token add`; YAML or JSON (by extension).
 */
export type Role = 'viewer' | 'worker' | 'planner';
export const ROLES: readonly Role[] = ['viewer', 'worker', 'planner'];

/** A planner may do what a worker may, a worker what a viewer may. */
export function roleAtLeast(role: Role, needed: Role): boolean {
  return ROLES.indexOf(role) >= ROLES.indexOf(needed);
}

const NAME = /^[A-Za-z0-9][A-Za-z0-9_.@-]{0,63}$/;
const RoleSchema = z.enum(ROLES as [Role, ...Role[]]);
const FileSchema = z.object({
  users: z
    .record(
      z.string().regex(NAME),
      z.object({
        role: RoleSchema,
        password: z.string().regex(/^scrypt:\d+:\d+:\d+:[A-Za-z0-9+/=]+:[A-Za-z0-9+/=]+$/),
      }),
    )
    .default({}),
  tokens: z
    .record(z.string().regex(NAME), z.object({ role: RoleSchema, sha256: z.string().regex(/^[0-9a-f]{64}$/) }))
    .default({}),
});
export type UserFile = z.output<typeof FileSchema>;

export function isValidName(name: string): boolean {
  return NAME.test(name);
}

/** Reads a users file; a missing file is an empty one, a malformed one an issue naming the field. */
export function readUserFile(path: string): Result<UserFile> {
  if (!existsSync(path)) return { ok: true, value: { users: {}, tokens: {} } };
  let data: unknown;
  try {
    data = parse(readFileSync(path, 'utf8')) ?? {};
  } catch (e) {
    return {
      ok: false,
      issues: [
        { code: 'users_file_unreadable', file: path, message: `cannot read the users file: ${(e as Error).message}` },
      ],
    };
  }
  const r = FileSchema.safeParse(data);
  if (!r.success) {
    const i = r.error.issues[0]!;
    return {
      ok: false,
      issues: [
        {
          code: 'users_file_invalid',
          file: path,
          path: i.path.map((p) => (typeof p === 'number' ? p : String(p))),
          message: i.message,
        },
      ],
    };
  }
  return { ok: true, value: r.data };
}

export function writeUserFile(path: string, file: UserFile): void {
  const header =
    '# Skillflow users and tokens: skillflow user add NAME --role planner|worker|viewer, skillflow token add NAME --role …\n# Password hashes are salted scrypt; tokens are stored as SHA-256. Keep this file private (mode 600).\n';
  const text = /\.json$/i.test(path) ? `${JSON.stringify(file, null, 2)}\n` : header + stringify(file);
  writeFileAtomic(path, text, { mode: 0o600 });
}

const SCRYPT = { N: 32768, r: 8, p: 1 };

function scrypt(password: string, salt: Buffer, keylen: number, options: ScryptOptions): Promise<Buffer> {
  return new Promise((resolve, reject) =>
    scryptCallback(password, salt, keylen, options, (e, key) => (e ? reject(e) : resolve(key))),
  );
}

/** `scrypt:N:r:p:salt:hash`, the cost kept with the hash so it can be raised later. Runs on libuv's pool, not the event loop. */
export async function hashPassword(password: string): Promise<string> {
  const salt = randomBytes(16);
  const hash = await scrypt(password, salt, 32, { ...SCRYPT, maxmem: 128 * SCRYPT.N * SCRYPT.r * 2 });
  return `scrypt:${SCRYPT.N}:${SCRYPT.r}:${SCRYPT.p}:${salt.toString('base64')}:${hash.toString('base64')}`;
}

export async function verifyPassword(password: string, stored: string): Promise<boolean> {
  const [, n, r, p, salt, hash] = stored.split(':');
  const N = Number(n);
  const expected = Buffer.from(hash ?? '', 'base64');
  if (!(N > 1) || N > 2 ** 20 || expected.length === 0) return false;
  const got = await scrypt(password, Buffer.from(salt ?? '', 'base64'), expected.length, {
    N,
    r: Number(r),
    p: Number(p),
    maxmem: 256 * N * Number(r),
  });
  return timingSafeEqual(got, expected);
}

export function tokenDigest(token: string): string {
  return createHash('sha256').update(token, 'utf8').digest('hex');
}

/** A new bearer token: shown once, only its digest is kept. */
export function newToken(): string {
  return `sft_${randomBytes(32).toString('base64url')}`;
}

/**
 * The users file as the running server sees it: read again when it changes on disk (a user added
 * with the CLI works without a restart; a removed one is signed out on its next request).
 */
export class UserDirectory {
  readonly path: string;
  #file: UserFile;
  #mtimeMs: number;
  #checked = 0;
  #tokens = new Map<string, { name: string; role: Role }>();

  private constructor(path: string, file: UserFile) {
    this.path = path;
    this.#file = file;
    this.#mtimeMs = mtime(path);
    this.#index();
  }

  static open(path: string): Result<UserDirectory> {
    const r = readUserFile(path);
    return r.ok ? { ok: true, value: new UserDirectory(path, r.value) } : r;
  }

  /** Whether anyone can sign in at all. */
  get configured(): boolean {
    this.#refresh();
    return Object.keys(this.#file.users).length + Object.keys(this.#file.tokens).length > 0;
  }

  user(name: string): { role: Role; password: string } | undefined {
    this.#refresh();
    return Object.hasOwn(this.#file.users, name) ? this.#file.users[name] : undefined;
  }

  token(token: string): { name: string; role: Role } | undefined {
    this.#refresh();
    return this.#tokens.get(tokenDigest(token));
  }

  #refresh(): void {
    const now = Date.now();
    if (now - this.#checked < 1000) return;
    this.#checked = now;
    const m = mtime(this.path);
    if (m === this.#mtimeMs) return;
    const r = readUserFile(this.path);
    // A half-edited file keeps the last good one in force rather than locking everyone out.
    if (!r.ok)
      return void process.stderr.write(`users file ${this.path}: ${r.issues[0]!.message}; keeping the previous one\n`);
    this.#file = r.value;
    this.#mtimeMs = m;
    this.#index();
  }

  #index(): void {
    this.#tokens = new Map(Object.entries(this.#file.tokens).map(([name, t]) => [t.sha256, { name, role: t.role }]));
  }
}

function mtime(path: string): number {
  try {
    return statSync(path).mtimeMs;
  } catch {
    return 0;
  }
}
