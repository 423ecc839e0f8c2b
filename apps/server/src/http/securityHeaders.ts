import type { IncomingMessage } from 'node:http';
import helmet from 'helmet';
import type { RequestHandler } from 'express';

/** A Host header fit to be written into a header value (the request policy has already checked whose it is). */
const HOST = /^[A-Za-z0-9.-]+(?::\d{1,5})?$|^\[[0-9A-Fa-f:.]+\](?::\d{1,5})?$/;

/**
 * Security headers for every response (helmet). The CSP is what a Vite-built single-page app served
 * from this origin needs and nothing more: scripts and style sheets from here only (no inline
 * script, no eval), the API and the WebSockets of this same host, images from here or made in the
 * page (data:, blob: — canvas exports), no plugins, no framing by other pages (clickjacking).
 * `ws:`/`wss:` of the host are spelled out because older browsers do not count them as 'self'.
 */
export function securityHeaders(): RequestHandler {
  const sockets = (req: IncomingMessage) => {
    const host = req.headers.host ?? '';
    return HOST.test(host) ? `ws://${host} wss://${host}` : '';
  };
  return helmet({
    contentSecurityPolicy: {
      useDefaults: false,
      directives: {
        defaultSrc: ["'self'"],
        scriptSrc: ["'self'"],
        styleSrc: ["'self'"],
        imgSrc: ["'self'", 'data:', 'blob:'],
        fontSrc: ["'self'"],
        connectSrc: ["'self'", sockets],
        workerSrc: ["'self'", 'blob:'],
        objectSrc: ["'none'"],
        baseUri: ["'self'"],
        formAction: ["'self'"],
        frameAncestors: ["'none'"],
      },
    },
    // Served over plain HTTP on a factory LAN by default; HSTS belongs to the TLS proxy in front.
    strictTransportSecurity: false,
    xFrameOptions: { action: 'deny' },
    referrerPolicy: { policy: 'no-referrer' },
    crossOriginResourcePolicy: { policy: 'same-origin' },
  }) as RequestHandler;
}
