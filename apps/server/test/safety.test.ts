import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import net from 'node:net';
import { randomBytes } from 'node:crypto';
import WebSocket from 'ws';
import { startServe } from './helpers.ts';

/** Opens a raw WebSocket handshake to `path` and resolves with the socket once upgraded. */
function rawUpgrade(
  url: string,
  path: string,
  headers: Record<string, string> = {},
): Promise<{ socket: net.Socket; status: number }> {
  const u = new URL(url);
  return new Promise((resolve, reject) => {
    const socket = net.connect({ host: u.hostname, port: Number(u.port) });
    let head = '';
    socket.once('error', reject);
    socket.on('connect', () => {
      const extra = Object.entries({ Host: u.host, ...headers })
        .map(([k, v]) => `${k}: ${v}\r\n`)
        .join('');
      socket.write(
        `GET ${path} HTTP/1.1\r\n${extra}Upgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Version: 13\r\nSec-WebSocket-Key: ${randomBytes(16).toString('base64')}\r\n\r\n`,
      );
    });
    const onData = (d: Buffer) => {
      head += d.toString('latin1');
      const end = head.indexOf('\r\n\r\n');
      if (end < 0) return;
      socket.off('data', onData);
      resolve({ socket, status: Number(/^HTTP\/1\.1 (\d+)/.exec(head)?.[1] ?? 0) });
    };
    socket.on('data', onData);
  });
}

/** A client frame: FIN/RSV/opcode byte, payload, masked unless told otherwise. */
function frame(first: number, payload: Buffer, masked = true): Buffer {
  const len = payload.length;
  const lenBytes =
    len < 126
      ? Buffer.from([len | (masked ? 0x80 : 0)])
      : len < 65536
        ? Buffer.from([126 | (masked ? 0x80 : 0), len >> 8, len & 255])
        : (() => {
            const b = Buffer.alloc(9);
            b[0] = 127 | (masked ? 0x80 : 0);
            b.writeBigUInt64BE(BigInt(len), 1);
            return b;
          })();
  if (!masked) return Buffer.concat([Buffer.from([first]), lenBytes, payload]);
  const mask = randomBytes(4);
  const body = Buffer.from(payload.map((x, i) => x ^ mask[i % 4]!));
  return Buffer.concat([Buffer.from([first]), lenBytes, mask, body]);
}

const closeFrame = (code: number) => {
  const b = Buffer.alloc(2);
  b.writeUInt16BE(code);
  return b;
};

const MALFORMED: Record<string, Buffer> = {
  'too large': frame(0x81, Buffer.alloc(200 * 1024, 0x61)),
  'bad opcode': frame(0x83, Buffer.from('hi')),
  unmasked: frame(0x81, Buffer.from('{"text":"hi"}'), false),
  'bad UTF-8': frame(0x81, Buffer.from([0xff, 0xfe, 0xfd])),
  'RSV bits': frame(0xc1, Buffer.from('hi')),
  'bad close code': frame(0x88, closeFrame(1004)),
  'fragmented control': frame(0x09, Buffer.from('ping')),
};

describe('one bad frame or foreign page must not stop the factory', () => {
  let server: Awaited<ReturnType<typeof startServe>>;
  beforeAll(async () => {
    server = await startServe(['--models', 'models/mrk40']);
  });
  afterAll(async () => {
    await server?.stop();
  });

  const healthy = async () => (await fetch(`${server.url}/api/health`)).status;

  for (const path of ['/api/events', '/api/dialogue/ws?session=s1']) {
    for (const [kind, bytes] of Object.entries(MALFORMED)) {
      it(`${path}: a ${kind} frame closes that one connection, the server keeps serving`, async () => {
        const { socket, status } = await rawUpgrade(server.url, path);
        expect(status).toBe(101);
        const closed = new Promise<void>((done) => socket.once('close', () => done()));
        socket.on('error', () => {});
        socket.write(bytes);
        await closed;
        expect(server.child.exitCode).toBeNull();
        expect(await healthy()).toBe(200);
        // A well-behaved client still gets through afterwards.
        const ws = new WebSocket(`${server.url.replace('http', 'ws')}${path}`);
        await new Promise<void>((done, fail) => {
          ws.once('open', () => done());
          ws.once('error', fail);
        });
        ws.close();
      });
    }
  }

  it('a WebSocket from a page on another origin is refused with 403', async () => {
    for (const path of ['/api/events', '/api/dialogue/ws?session=evil']) {
      const { socket, status } = await rawUpgrade(server.url, path, { Origin: 'https://evil.example' });
      expect(status).toBe(403);
      socket.destroy();
    }
    const own = await rawUpgrade(server.url, '/api/events', { Origin: server.url });
    expect(own.status).toBe(101);
    own.socket.destroy();
  });

  it('cross-site form posts are refused: the run is not cancelled', async () => {
    const started = await fetch(`${server.url}/api/tasks`, {
      method: 'POST',
      headers: { 'content-type': 'application/json' },
      body: JSON.stringify({ task: 'bring_object', args: { object: 'EdelGold B-' } }),
    });
    const { id } = (await started.json()) as { id: string };
    for (const action of ['cancel', 'pause', 'resume']) {
      const res = await fetch(`${server.url}/api/tasks/${id}/${action}`, {
        method: 'POST',
        headers: { 'content-type': 'text/plain', origin: 'https://evil.example' },
        body: 'x',
      });
      expect(res.status).toBe(403);
      expect(((await res.json()) as { code: string }).code).toBe('forbidden_origin');
    }
    const run = (await (await fetch(`${server.url}/api/tasks/${id}`)).json()) as { state: string };
    expect(run.state).not.toBe('cancelled');
  });

  it('a request under a foreign host name (DNS rebinding) is refused', async () => {
    const u = new URL(server.url);
    const status = await new Promise<number>((done, fail) => {
      const socket = net.connect({ host: u.hostname, port: Number(u.port) }, () =>
        socket.write(`GET /api/robots HTTP/1.1\r\nHost: attacker.example:${u.port}\r\nConnection: close\r\n\r\n`),
      );
      let text = '';
      socket.on('data', (d) => (text += d));
      socket.on('end', () => done(Number(/^HTTP\/1\.1 (\d+)/.exec(text)?.[1] ?? 0)));
      socket.on('error', fail);
    });
    expect(status).toBe(403);
    expect(await healthy()).toBe(200);
  });
});
