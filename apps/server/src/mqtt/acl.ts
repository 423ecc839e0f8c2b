import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import type { CoreIssue, Result } from '@skillflow/core';

/**
 * The Mosquitto ACL language (mosquitto.conf(5), "acl_file"), interpreted for the embedded broker
 * so that it enforces exactly the rules of the shipped `config/mosquitto/acl` — one file for both
 * brokers. Supported: `user NAME`, `topic [read|write|readwrite|deny] TOPIC` (for the user above,
 * or for anonymous clients before any `user` line), `pattern [read|write|readwrite|deny] TOPIC`
 * with `%u` (user name) and `%c` (client id) for every client, `#` comments. As in Mosquitto,
 * nothing is allowed unless a rule grants it, and a matching `deny` wins over any grant.
 */
export type AclAccess = 'read' | 'write';

interface Rule {
  readonly user: string | null;
  readonly pattern: boolean;
  readonly access: 'read' | 'write' | 'readwrite' | 'deny';
  readonly topic: string;
}

export const SHIPPED_ACL = fileURLToPath(new URL('../../config/mosquitto/acl', import.meta.url));

/** Decisions remembered per ACL; beyond this many (topics are the clients' to choose) it starts afresh. */
const MAX_DECISIONS = 20_000;

export class Acl {
  readonly #rules: readonly Rule[];
  /**
   * `allows` is asked twice per message (publish and forward) and always about the same few
   * topics per client: the rules never change, so each answer is worked out once.
   */
  readonly #decisions = new Map<string, boolean>();

  private constructor(rules: readonly Rule[]) {
    this.#rules = rules;
  }

  static parse(text: string, file = 'acl'): Result<Acl> {
    const rules: Rule[] = [];
    const issues: CoreIssue[] = [];
    let user: string | null = null;
    text.split(/\r?\n/).forEach((raw, i) => {
      const line = raw.trim();
      if (!line || line.startsWith('#')) return;
      const m = /^(user|topic|pattern)\s+(.*)$/.exec(line);
      if (!m) {
        issues.push({
          code: 'acl_syntax',
          file,
          line: i + 1,
          message: `expected 'user', 'topic' or 'pattern', got '${line.slice(0, 80)}'`,
        });
        return;
      }
      if (m[1] === 'user') {
        user = m[2]!.trim();
        return;
      }
      const am = /^(read|write|readwrite|deny)\s+(\S+)$/.exec(m[2]!.trim()) ?? /^()(\S+)$/.exec(m[2]!.trim());
      if (!am) {
        issues.push({
          code: 'acl_syntax',
          file,
          line: i + 1,
          message: `expected '${m[1]} [read|write|readwrite|deny] TOPIC'`,
        });
        return;
      }
      rules.push({
        user: m[1] === 'pattern' ? null : user,
        pattern: m[1] === 'pattern',
        access: (am[1] || 'readwrite') as Rule['access'],
        topic: am[2]!,
      });
    });
    return issues.length ? { ok: false, issues } : { ok: true, value: new Acl(rules) };
  }

  static load(path: string = SHIPPED_ACL): Result<Acl> {
    let text: string;
    try {
      text = readFileSync(path, 'utf8');
    } catch (e) {
      return {
        ok: false,
        issues: [{ code: 'acl_unreadable', file: path, message: `cannot read the ACL: ${(e as Error).message}` }],
      };
    }
    return Acl.parse(text, path);
  }

  /** This ACL plus more lines (e.g. one block per supervisor). */
  extend(text: string): Result<Acl> {
    const more = Acl.parse(text, 'generated');
    return more.ok ? { ok: true, value: new Acl([...this.#rules, ...more.value.#rules]) } : more;
  }

  /** May `username` (null = anonymous) publish to / receive from `topic` (no wildcards)? */
  allows(username: string | null, clientId: string, access: AclAccess, topic: string): boolean {
    // Lengths first: no user name, client id and topic can spell another's key.
    const key = `${access}${username === null ? '-' : `${username.length}:${username}`}${clientId.length}:${clientId}${topic}`;
    let granted = this.#decisions.get(key);
    if (granted !== undefined) return granted;
    granted = this.#decide(username, clientId, access, topic);
    if (this.#decisions.size >= MAX_DECISIONS) this.#decisions.clear();
    this.#decisions.set(key, granted);
    return granted;
  }

  #decide(username: string | null, clientId: string, access: AclAccess, topic: string): boolean {
    let granted = false;
    for (const r of this.#applicable(username, clientId)) {
      if (!topicMatches(r.filter, topic)) continue;
      if (r.access === 'deny') return false;
      if (r.access === 'readwrite' || r.access === access) granted = true;
    }
    return granted;
  }

  /**
   * May `username` subscribe to `filter`? Only if one read rule covers every topic the filter can
   * match — a robot may subscribe to its own orders, not to `uagv/v2/+/+/order`.
   */
  coversSubscription(username: string | null, clientId: string, filter: string): boolean {
    let granted = false;
    for (const r of this.#applicable(username, clientId)) {
      if (r.access === 'deny') {
        if (filtersOverlap(r.filter, filter)) return false;
        continue;
      }
      if ((r.access === 'read' || r.access === 'readwrite') && filterCovers(r.filter, filter)) granted = true;
    }
    return granted;
  }

  *#applicable(username: string | null, clientId: string): Generator<{ filter: string; access: Rule['access'] }> {
    for (const r of this.#rules) {
      if (r.pattern) {
        // A pattern for a client without a name, or whose name would widen the topic, grants nothing.
        if (r.topic.includes('%u') && (!username || /[/+#]/.test(username))) continue;
        if (r.topic.includes('%c') && /[/+#]/.test(clientId)) continue;
        yield { filter: r.topic.replaceAll('%u', username ?? '').replaceAll('%c', clientId), access: r.access };
      } else if (r.user === username) yield { filter: r.topic, access: r.access };
    }
  }
}

/** MQTT topic matching (no `$` topics for wildcards, as brokers do). */
export function topicMatches(filter: string, topic: string): boolean {
  const f = filter.split('/');
  const t = topic.split('/');
  if (topic.startsWith('$') && (f[0] === '+' || f[0] === '#')) return false;
  for (let i = 0; i < f.length; i++) {
    if (f[i] === '#') return true;
    if (i >= t.length) return false;
    if (f[i] !== '+' && f[i] !== t[i]) return false;
  }
  return f.length === t.length;
}

/** Does `rule` match every topic `filter` can match? */
function filterCovers(rule: string, filter: string): boolean {
  const r = rule.split('/');
  const f = filter.split('/');
  for (let i = 0; i < r.length; i++) {
    if (r[i] === '#') return true;
    if (i >= f.length) return false;
    if (f[i] === '#') return false;
    if (r[i] === '+') continue;
    if (f[i] === '+' || f[i] !== r[i]) return false;
  }
  return r.length === f.length;
}

/** Can some topic match both filters? */
function filtersOverlap(a: string, b: string): boolean {
  const x = a.split('/');
  const y = b.split('/');
  for (let i = 0; i < Math.max(x.length, y.length); i++) {
    if (x[i] === '#' || y[i] === '#') return true;
    if (x[i] === undefined || y[i] === undefined) return false;
    if (x[i] !== '+' && y[i] !== '+' && x[i] !== y[i]) return false;
  }
  return true;
}
