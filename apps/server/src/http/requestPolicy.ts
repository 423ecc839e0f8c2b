import type { IncomingMessage } from 'node:http';

/**
 * Who may talk to the server from a browser. One policy for HTTP routes and WebSocket upgrades:
 *
 * - `Host` must name this server (a loopback name when it listens on loopback, the listen address
 *   or a configured name otherwise), so a DNS-rebinding page cannot reach it under its own name;
 * - a request that carries an `Origin` (every browser request that changes state, and every
 *   browser WebSocket) must come from this server's own origin or a configured one, so a page on
 *   another site can neither send commands (CSRF) nor read the event stream.
 *
 * Requests without `Origin` (curl, robot software, tests) are not from a browser page and pass;
 * authentication, not this policy, decides what they may do.
 */
export interface RequestPolicy {
  /** `null` when allowed, else the reason in words (sent back with a 403). */
  check(req: IncomingMessage, stateChanging: boolean): string | null;
}

const LOOPBACK_NAMES = ['127.0.0.1', 'localhost', '[::1]', '::1'];

export function isLoopbackHost(host: string): boolean {
  return LOOPBACK_NAMES.includes(host) || /^127\./.test(host);
}

export interface RequestPolicyOptions {
  /** The address the server listens on (`127.0.0.1`, `0.0.0.0`, a name). */
  readonly listenHost: string;
  /** Extra host names (with or without port) the server may be reached under. */
  readonly allowedHosts?: readonly string[];
  /** Extra origins (`http://localhost:5173`) allowed to call the API from a browser. */
  readonly allowedOrigins?: readonly string[];
}

export function createRequestPolicy(options: RequestPolicyOptions): RequestPolicy {
  const names = new Set<string>((options.allowedHosts ?? []).map((h) => h.toLowerCase()));
  if (isLoopbackHost(options.listenHost) || options.listenHost === '0.0.0.0' || options.listenHost === '::')
    LOOPBACK_NAMES.forEach((n) => {
      names.add(n);
    });
  if (options.listenHost !== '0.0.0.0' && options.listenHost !== '::')
    names.add(options.listenHost.includes(':') ? `[${options.listenHost}]` : options.listenHost.toLowerCase());
  const extraOrigins = new Set((options.allowedOrigins ?? []).map((o) => o.toLowerCase().replace(/\/$/, '')));

  /** A `Host` header value is ours if its name is one of ours and its port the one it arrived on. */
  const ownHost = (host: string | undefined, port: number | undefined): boolean => {
    if (!host) return false;
    const h = host.toLowerCase();
    const m = /^(\[[^\]]+\]|[^:]+)(?::(\d+))?$/.exec(h);
    if (!m) return false;
    const [, name, p] = m;
    if (!names.has(name!) && !names.has(h)) return false;
    return p === undefined ? port === 80 : Number(p) === port;
  };

  return {
    check(req, stateChanging) {
      const port = req.socket.localPort;
      if (!ownHost(req.headers.host, port))
        return `requests must address this server by one of its own names (got Host '${req.headers.host ?? ''}')`;
      const origin = req.headers.origin;
      if (origin !== undefined) {
        const o = origin.toLowerCase();
        let ok = extraOrigins.has(o);
        if (!ok) {
          try {
            const u = new URL(o);
            ok = (u.protocol === 'http:' || u.protocol === 'https:') && ownHost(u.host, port);
          } catch {
            ok = false;
          }
        }
        if (!ok) return `requests from the page '${origin}' are not allowed; open Skillflow from its own address`;
      } else if (stateChanging && req.headers['sec-fetch-site'] === 'cross-site') {
        return 'cross-site requests are not allowed';
      }
      return null;
    },
  };
}
