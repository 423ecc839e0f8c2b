// Embedded MQTT 3.1.1 broker (Aedes) for dev, tests and single-site deployments.
// Aedes speaks MQTT 3.1/3.1.1 only; VDA 5050 needs nothing more (PROTOCOL-NOTES §0.2).
import net from 'node:net';
import { Duplex } from 'node:stream';
import { Aedes, type AedesOptions } from 'aedes';
import type { BrokerAccess } from './auth.ts';
import { isLoopbackHost } from '../http/requestPolicy.ts';

export interface EmbeddedBrokerOptions {
  /** Bind address. Loopback by default so a dev broker is never exposed by accident. */
  readonly host?: string;
  /** 0 = pick a free port (read it back from the result). */
  readonly port?: number;
  /**
   * TCP_NODELAY on accepted sockets. Leave true: with Nagle + delayed ACK a QoS 1 round trip
   * stalls ~88 ms on loopback (PROTOCOL-NOTES §2.4). false exists only for the bench comparison.
   */
  readonly noDelay?: boolean;
  /** Passed to Aedes (limits and the like). */
  readonly aedes?: AedesOptions;
  /**
   * Who may connect and use which topics (auth.ts). Without it anyone may, which is allowed on a
   * loopback address only (tests, benches); the server always passes one.
   */
  readonly access?: BrokerAccess;
}

export interface EmbeddedBroker {
  readonly url: string;
  readonly port: number;
  readonly aedes: Aedes;
  /**
   * A connection to this broker through memory, for a client in the same process (the server's
   * own fleet gateway): the same MQTT, the same authentication and authorization hooks, without
   * a socket — two system calls less per message each way.
   */
  connectInProcess(): Duplex;
  /** Ends every client, frees the port. Idempotent. */
  close(): Promise<void>;
}

export async function startEmbeddedBroker(options: EmbeddedBrokerOptions = {}): Promise<EmbeddedBroker> {
  const { host = '127.0.0.1', port = 0, noDelay = true } = options;
  if (!options.access && !isLoopbackHost(host))
    throw new Error(`an embedded MQTT broker on ${host} needs client authentication`);
  const aedes = await Aedes.createBroker({ maxClientsIdLength: 128, ...options.aedes, ...options.access?.hooks });
  // Track raw sockets: aedes.close() only ends sockets that completed CONNECT, and server.close()
  // waits for every socket, so a half-open connection would otherwise keep the port busy.
  const sockets = new Set<net.Socket>();
  const server = net.createServer((socket) => {
    socket.setNoDelay(noDelay);
    sockets.add(socket);
    socket.once('close', () => sockets.delete(socket));
    aedes.handle(socket);
  });
  try {
    await new Promise<void>((resolve, reject) => {
      server.once('error', reject);
      server.listen(port, host, () => {
        server.off('error', reject);
        resolve();
      });
    });
  } catch (err) {
    await new Promise<void>((resolve) => aedes.close(() => resolve()));
    throw err;
  }
  const bound = (server.address() as net.AddressInfo).port;

  let closing: Promise<void> | undefined;
  const close = (): Promise<void> =>
    (closing ??= (async () => {
      const serverClosed = new Promise<void>((resolve) => server.close(() => resolve()));
      await new Promise<void>((resolve) => aedes.close(() => resolve()));
      for (const s of sockets) s.destroy();
      await serverClosed;
    })());

  const streams = new Set<Duplex>();
  const connectInProcess = (): Duplex => {
    const [client, server] = duplexPair();
    streams.add(server);
    server.once('close', () => streams.delete(server));
    aedes.handle(server as unknown as net.Socket);
    return client;
  };
  const closeAll = close;
  return {
    url: `mqtt://${formatHost(host)}:${bound}`,
    port: bound,
    aedes,
    connectInProcess,
    close: async () => {
      await closeAll();
      for (const s of streams) s.destroy();
    },
  };
}

/** Two duplex streams wired to each other: what one writes, the other reads. */
function duplexPair(): [Duplex, Duplex] {
  const sides: Duplex[] = [];
  const make = (other: () => Duplex) =>
    new Duplex({
      read() {},
      write(chunk: Buffer, _encoding, done) {
        other().push(chunk);
        done();
      },
      writev(chunks, done) {
        other().push(chunks.length === 1 ? chunks[0]!.chunk : Buffer.concat(chunks.map((c) => c.chunk as Buffer)));
        done();
      },
      final(done) {
        other().push(null);
        done();
      },
      destroy(err, done) {
        const o = other();
        if (!o.destroyed) o.destroy();
        done(err);
      },
    });
  sides.push(
    make(() => sides[1]!),
    make(() => sides[0]!),
  );
  return [sides[0]!, sides[1]!];
}

/** IPv6 literals need brackets in URLs. */
export function formatHost(host: string): string {
  return net.isIPv6(host) ? `[${host}]` : host;
}
