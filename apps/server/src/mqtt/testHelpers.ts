// Helpers shared by the MQTT tests and the bench: bounded waits on real brokers, no mocks.
import { execFileSync } from 'node:child_process';
import { join } from 'node:path';
import type { IPublishPacket } from 'mqtt';
import type { MqttClient } from './client.ts';

export interface Received {
  readonly topic: string;
  readonly payload: Buffer;
  readonly packet: IPublishPacket;
}

/**
 * Resolves with the first message on `client` that satisfies `match`, rejects after `timeoutMs`.
 * Install it *before* subscribing: retained messages arrive right after SUBACK.
 */
export function waitForMessage(
  client: MqttClient,
  match: (m: Received) => boolean,
  timeoutMs = 5000,
): Promise<Received> {
  return new Promise((resolve, reject) => {
    const onMessage = (topic: string, payload: Buffer, packet: IPublishPacket) => {
      const m = { topic, payload, packet };
      if (!match(m)) return;
      clearTimeout(timer);
      client.off('message', onMessage);
      resolve(m);
    };
    const timer = setTimeout(() => {
      client.off('message', onMessage);
      reject(new Error(`no matching message within ${timeoutMs} ms`));
    }, timeoutMs);
    client.on('message', onMessage);
  });
}

/** Records every message the client receives, for "never received" assertions. */
export function recordMessages(client: MqttClient): Received[] {
  const seen: Received[] = [];
  client.on('message', (topic, payload, packet) => seen.push({ topic, payload, packet }));
  return seen;
}

export function waitForEvent(
  emitter: MqttClient,
  event: 'connect' | 'close' | 'offline' | 'packetreceive',
  timeoutMs = 5000,
  /** For events with an argument (a packet): which one is waited for. */
  accept: (arg: { readonly cmd?: string }) => boolean = () => true,
): Promise<void> {
  return new Promise((resolve, reject) => {
    const on = (arg: { readonly cmd?: string }) => {
      if (!accept(arg)) return;
      clearTimeout(timer);
      emitter.off(event, on);
      resolve();
    };
    const timer = setTimeout(() => {
      emitter.off(event, on);
      reject(new Error(`no '${event}' within ${timeoutMs} ms`));
    }, timeoutMs);
    emitter.on(event, on);
  });
}

/**
 * A self-signed certificate for 127.0.0.1 (server certificate, client certificate and CA at once),
 * written as `cert.pem` and `key.pem` into `dir`; their paths.
 */
export function selfSignedCert(dir: string): { readonly certFile: string; readonly keyFile: string } {
  const certFile = join(dir, 'cert.pem');
  const keyFile = join(dir, 'key.pem');
  const args = ['req', '-x509', '-newkey', 'rsa:2048', '-nodes', '-days', '1', '-subj', '/CN=127.0.0.1'];
  try {
    execFileSync('openssl', [...args, '-addext', 'subjectAltName=IP:127.0.0.1', '-keyout', keyFile, '-out', certFile], {
      stdio: 'pipe',
      timeout: 20_000,
    });
  } catch (err) {
    throw new Error(
      `openssl is needed to create a test certificate (apt-get install openssl): ${(err as Error).message}`,
    );
  }
  return { certFile, keyFile };
}
