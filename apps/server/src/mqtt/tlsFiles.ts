import { readFileSync } from 'node:fs';
import type { CoreIssue, Result } from '@skillflow/core';
import type { MqttTlsOptions } from './client.ts';

/**
 * TLS for an external broker (`--broker mqtts://…`): the CA that signed the broker's certificate
 * (else the system's CAs), and a client certificate and key where the broker asks for one.
 * Undefined when no file is given.
 */
export function readTlsFiles(files: {
  readonly ca?: string | undefined;
  readonly cert?: string | undefined;
  readonly key?: string | undefined;
}): Result<MqttTlsOptions | undefined> {
  if (!files.ca && !files.cert && !files.key) return { ok: true, value: undefined };
  if (!!files.cert !== !!files.key)
    return {
      ok: false,
      issues: [
        {
          code: 'tls_incomplete',
          message: 'a client certificate needs its key: give both --broker-cert and --broker-key',
        },
      ],
    };
  const issues: CoreIssue[] = [];
  const read = (path: string | undefined, what: string) => {
    if (!path) return undefined;
    try {
      return readFileSync(path);
    } catch (e) {
      issues.push({ code: 'tls_unreadable', file: path, message: `cannot read the ${what}: ${(e as Error).message}` });
      return undefined;
    }
  };
  const ca = read(files.ca, 'CA certificate');
  const cert = read(files.cert, 'client certificate');
  const key = read(files.key, 'client key');
  if (issues.length) return { ok: false, issues };
  return { ok: true, value: { ...(ca ? { ca } : {}), ...(cert ? { cert } : {}), ...(key ? { key } : {}) } };
}
