// mqtt.js client factory that sets TCP_NODELAY on the client socket.
//
// Why not plain `mqtt.connectAsync(url)`: its TCP transport (node_modules/mqtt/build/lib/connect/tcp.js)
// calls `net.createConnection({ port, host, path })` with no noDelay and keeps its protocol table
// private, so there is no option to reach the socket before CONNECT is written or on reconnect.
// mqtt.js documents the lower-level `new MqttClient(streamBuilder, options)` for custom transports
// (README "mqtt.Client(streamBuilder, options)"); the builder runs for the first connection *and*
// every reconnect, so NODELAY is never lost. We add the URL parsing and the connect promise that
// connectAsync would have given us.
import net from 'node:net';
import tls from 'node:tls';
import { MqttClient, type IClientOptions } from 'mqtt';

export type { MqttClient } from 'mqtt';

export interface MqttTlsOptions {
  readonly ca?: string | Buffer | ReadonlyArray<string | Buffer>;
  readonly cert?: string | Buffer;
  readonly key?: string | Buffer;
  readonly passphrase?: string;
  /** SNI / certificate host name; defaults to the URL host when it is a name, not an IP. */
  readonly servername?: string;
  /** Default true. Only set false for throwaway local certificates. */
  readonly rejectUnauthorized?: boolean;
}

export interface ConnectMqttOptions {
  readonly clientId?: string;
  /** Overrides user:password given in the URL. Robots use their serialNumber (see config/mosquitto/acl). */
  readonly username?: string;
  readonly password?: string | Buffer;
  /** Used for mqtts:// (or tls://, ssl://) URLs. */
  readonly tls?: MqttTlsOptions;
  /** Last will, e.g. the VDA 5050 CONNECTIONBROKEN message (QoS 1, retained). */
  readonly will?: {
    readonly topic: string;
    readonly payload: string | Buffer;
    readonly qos?: 0 | 1 | 2;
    readonly retain?: boolean;
  };
  /** Seconds; default 30. */
  readonly keepalive?: number;
  /** Default true. */
  readonly clean?: boolean;
  /** ms between reconnect attempts after a connection was established; 0 = never reconnect. Default 1000. */
  readonly reconnectPeriod?: number;
  /** ms until the first CONNACK must arrive; default 10 000. */
  readonly connectTimeout?: number;
  /** TCP_NODELAY; default true. false only for the Nagle comparison in the bench. */
  readonly noDelay?: boolean;
  /**
   * Instead of a TCP (or TLS) connection to the URL, a stream to the broker made by this function
   * for each (re)connect — the embedded broker's in-process connection.
   */
  readonly stream?: () => import('node:stream').Duplex;
}

export type MqttConnectErrorCode =
  | 'bad_url'
  | 'unsupported_protocol'
  | 'connection_refused'
  | 'bad_credentials'
  | 'not_authorized'
  | 'tls_error'
  | 'connect_timeout'
  | 'connect_failed';

/** Rejection value of connectMqtt: a normal Error carrying a snake_case code. */
export class MqttConnectError extends Error {
  readonly code: MqttConnectErrorCode;
  constructor(code: MqttConnectErrorCode, message: string, cause?: unknown) {
    super(message, cause === undefined ? undefined : { cause });
    this.name = 'MqttConnectError';
    this.code = code;
  }
}

interface BrokerTarget {
  readonly secure: boolean;
  readonly host: string;
  readonly port: number;
  readonly username?: string;
  readonly password?: string;
}

export function parseBrokerUrl(url: string): BrokerTarget {
  let u: URL;
  try {
    u = new URL(url);
  } catch (cause) {
    throw new MqttConnectError('bad_url', `not a URL: ${url}`, cause);
  }
  const scheme = u.protocol.replace(/:$/, '');
  const secure = scheme === 'mqtts' || scheme === 'tls' || scheme === 'ssl';
  if (!secure && scheme !== 'mqtt' && scheme !== 'tcp') {
    throw new MqttConnectError('unsupported_protocol', `unsupported scheme "${scheme}:" (use mqtt:// or mqtts://)`);
  }
  const host = u.hostname.replace(/^\[(.*)\]$/, '$1'); // strip IPv6 brackets for net.connect
  if (!host) throw new MqttConnectError('bad_url', `missing host in ${url}`);
  const port = u.port ? Number(u.port) : secure ? 8883 : 1883;
  return {
    secure,
    host,
    port,
    ...(u.username ? { username: decodeURIComponent(u.username) } : {}),
    ...(u.password ? { password: decodeURIComponent(u.password) } : {}),
  };
}

/**
 * Connects with MQTT 3.1.1 (protocolVersion 4: Aedes has no MQTT 5, VDA 5050 needs none) and resolves
 * once the broker has sent CONNACK. Rejects with MqttConnectError; never leaves a client behind on failure.
 */
export async function connectMqtt(url: string, options: ConnectMqttOptions = {}): Promise<MqttClient> {
  const target = parseBrokerUrl(url);
  const noDelay = options.noDelay ?? true;
  const connectTimeout = options.connectTimeout ?? 10_000;
  const username = options.username ?? target.username;
  const password = options.password ?? target.password;

  const streamBuilder = () => {
    if (options.stream) return options.stream();
    // noDelay in the constructor options is applied as soon as the socket connects, i.e. before
    // the CONNECT packet goes out.
    const socket = net.connect({ host: target.host, port: target.port, noDelay });
    if (!target.secure) return socket;
    // TLS on top of our own TCP socket, so NODELAY is set on the socket that actually carries bytes.
    const t = options.tls ?? {};
    return tls.connect({
      socket,
      host: target.host, // with `socket` given, host is used only to check the server certificate
      ...(net.isIP(target.host) === 0 ? { servername: target.host } : {}),
      ...(t.servername !== undefined ? { servername: t.servername } : {}),
      ...(t.ca !== undefined ? { ca: t.ca as Array<string | Buffer> } : {}),
      ...(t.cert !== undefined ? { cert: t.cert } : {}),
      ...(t.key !== undefined ? { key: t.key } : {}),
      ...(t.passphrase !== undefined ? { passphrase: t.passphrase } : {}),
      rejectUnauthorized: t.rejectUnauthorized ?? true,
    });
  };

  const clientOptions: IClientOptions = {
    protocolVersion: 4,
    protocolId: 'MQTT',
    keepalive: options.keepalive ?? 30,
    clean: options.clean ?? true,
    reconnectPeriod: options.reconnectPeriod ?? 1000,
    connectTimeout,
    ...(options.clientId !== undefined ? { clientId: options.clientId } : {}),
    ...(username !== undefined ? { username } : {}),
    ...(password !== undefined ? { password } : {}),
    ...(options.will !== undefined ? { will: { ...options.will } } : {}),
  };

  const client = new MqttClient(streamBuilder, clientOptions);
  // mqtt.connect() installs the same no-op: without any 'error' listener a later transient error
  // (e.g. ECONNREFUSED while reconnecting to a restarted broker) would crash the process.
  client.on('error', () => {});

  return new Promise<MqttClient>((resolve, reject) => {
    const cleanup = () => {
      clearTimeout(timer);
      client.off('connect', onConnect);
      client.off('error', onError);
    };
    const fail = (err: MqttConnectError) => {
      cleanup();
      client.end(true);
      reject(err);
    };
    const onConnect = () => {
      cleanup();
      resolve(client);
    };
    const onError = (err: Error) => fail(classify(err, url));
    const timer = setTimeout(
      () => fail(new MqttConnectError('connect_timeout', `no CONNACK from ${url} within ${connectTimeout} ms`)),
      connectTimeout,
    );
    client.on('connect', onConnect);
    client.on('error', onError);
  });
}

function classify(err: Error & { code?: unknown }, url: string): MqttConnectError {
  const code = err.code;
  // CONNACK return codes (MQTT 3.1.1 §3.2.2.3) arrive as numeric codes.
  if (code === 4) return new MqttConnectError('bad_credentials', `${url}: bad user name or password`, err);
  if (code === 5) return new MqttConnectError('not_authorized', `${url}: not authorized`, err);
  if (code === 'ECONNREFUSED') return new MqttConnectError('connection_refused', `${url}: connection refused`, err);
  if (typeof code === 'string' && /CERT|TLS|SSL|SELF_SIGNED|UNABLE_TO_VERIFY|ALTNAME/.test(code)) {
    return new MqttConnectError('tls_error', `${url}: TLS: ${err.message}`, err);
  }
  return new MqttConnectError('connect_failed', `${url}: ${err.message}`, err);
}
