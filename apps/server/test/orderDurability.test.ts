// With grouped commits the order's promise still holds: a robot can only see an order whose ids
// are already on disk, so a server that crashes the next moment asks the robot about it on restart.
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import Database from 'better-sqlite3';
import { describe, expect, it } from 'vitest';
import { startServer } from '../src/server.ts';
import { startSimFleet } from '../src/fleet/simFleet.ts';
import { connectMqtt } from '../src/mqtt/client.ts';
import { REPO } from './helpers.ts';
import { untilReady, untilRun } from './runHelpers.ts';

const MODELS = join(REPO, 'models/mrk40');

describe('every order is on disk before it is on the wire', () => {
  it('for each order a robot receives, another reader of the database already finds it in its run', async () => {
    const data = mkdtempSync(join(tmpdir(), 'skillflow-orders-'));
    const r = await startServer({ modelsDir: MODELS, host: '127.0.0.1', port: 0, mqtt: { port: 0 }, dataDir: data });
    if (!r.ok) throw new Error(JSON.stringify(r.issues));
    const server = r.value;
    const fleet = await startSimFleet({
      scenarioDir: MODELS,
      brokerUrl: server.brokerUrl,
      speed: 400,
      log: () => {},
      ...(server.mqttCredentials ? { credentials: server.mqttCredentials } : {}),
    });
    // Only the fleet manager may read every robot's orders (config/mosquitto/acl): listen as it.
    const login = server.mqttCredentials?.server;
    const wire = await connectMqtt(server.brokerUrl, {
      clientId: 'wire',
      ...(login ? { username: login.username, password: login.password } : {}),
    });
    const db = new Database(join(data, 'mrk40.db'), { readonly: true });
    const checked: { orderId: string; onDisk: boolean }[] = [];
    wire.on('message', (_t, payload) => {
      const { orderId } = JSON.parse(String(payload)) as { orderId: string };
      const runs = (db.prepare('SELECT json FROM runs').all() as { json: string }[]).map(
        (x) => JSON.parse(x.json) as { steps: { orderId?: string }[] },
      );
      checked.push({ orderId, onDisk: runs.some((run) => run.steps.some((s) => s.orderId === orderId)) });
    });
    try {
      await wire.subscribeAsync('uagv/v2/+/+/order');
      await untilReady(server.url, 7);
      const res = await fetch(`${server.url}/api/tasks`, {
        method: 'POST',
        headers: { 'content-type': 'application/json' },
        body: JSON.stringify({ task: 'bring_object', args: { object: 'Precise Clock A3' } }),
      });
      const { id } = (await res.json()) as { id: string };
      expect((await untilRun(server.url, id, ['done', 'failed', 'blocked'])).state).toBe('done');
      expect(checked.length).toBeGreaterThan(0);
      expect(checked.filter((c) => !c.onDisk)).toEqual([]);
    } finally {
      db.close();
      await wire.endAsync();
      await fleet.stop();
      await server.close();
    }
  }, 60_000);
});
