// The server's own gateway reaches the embedded broker through memory: the same MQTT, the same
// login and authorization, and messages flow both ways with clients on TCP.
import { describe, expect, it } from 'vitest';
import { startEmbeddedBroker } from './broker.ts';
import { connectMqtt, MqttConnectError } from './client.ts';

describe('in-process connection to the embedded broker', () => {
  it('logs in like any client: a wrong password is refused, the right one connects', async () => {
    const broker = await startEmbeddedBroker({
      aedes: {
        authenticate: (_client, username, password, done) => {
          const ok = username === 'master' && password?.toString() === 's3cret';
          done(ok ? null : Object.assign(new Error('bad login'), { returnCode: 4 }), ok);
        },
      },
    });
    try {
      const err = await connectMqtt(broker.url, {
        stream: broker.connectInProcess,
        username: 'master',
        password: 'nope',
        reconnectPeriod: 0,
      }).catch((e: unknown) => e);
      expect(err).toBeInstanceOf(MqttConnectError);
      expect(err).toMatchObject({ code: 'bad_credentials' });
      const ok = await connectMqtt(broker.url, {
        stream: broker.connectInProcess,
        username: 'master',
        password: 's3cret',
        reconnectPeriod: 0,
      });
      expect(ok.connected).toBe(true);
      await ok.endAsync();
    } finally {
      await broker.close();
    }
  });

  it('carries messages both ways between it and a TCP client, and closes with the broker', async () => {
    const broker = await startEmbeddedBroker();
    const inside = await connectMqtt(broker.url, {
      stream: broker.connectInProcess,
      clientId: 'inside',
      reconnectPeriod: 0,
    });
    const outside = await connectMqtt(broker.url, { clientId: 'outside', reconnectPeriod: 0 });
    const heard = (c: typeof inside, topic: string) =>
      new Promise<string>((resolve) => c.on('message', (t, p) => t === topic && resolve(String(p))));
    await inside.subscribeAsync('to/inside', { qos: 1 });
    await outside.subscribeAsync('to/outside', { qos: 1 });
    const a = heard(inside, 'to/inside');
    const b = heard(outside, 'to/outside');
    await outside.publishAsync('to/inside', 'hello from TCP', { qos: 1 });
    await inside.publishAsync('to/outside', 'hello from memory', { qos: 1 });
    expect(await a).toBe('hello from TCP');
    expect(await b).toBe('hello from memory');
    await outside.endAsync();
    const closed = new Promise<void>((resolve) => inside.once('close', () => resolve()));
    await broker.close();
    await closed;
    await inside.endAsync(true);
  });
});
