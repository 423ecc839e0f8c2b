// The reference's robot side: a bare mqtt.js client that answers every command on its topic with
// fixed replies, neither validating nor deciding anything. Runs in the bench's own process or, as
// a robot service runs next to `skillflow serve`, as a process of its own (`startBareRobotProcess`),
// so that the reference and the product put their robot in the same place.
import { spawn } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { connectMqtt, type MqttClient } from '../src/mqtt/client.ts';
import { buildTopic, type RobotId } from '../src/mqtt/vda5050.ts';

export interface BareRobotSpec {
  readonly url: string;
  readonly robot: RobotId;
  readonly login?: { readonly username: string; readonly password: string };
  readonly commandTopic: 'order' | 'instantActions';
  readonly replies: readonly Buffer[];
  readonly qos: 0 | 1;
  readonly noDelay: boolean;
}

/** Connects and subscribes; resolves once commands are answered. */
export async function startBareRobot(spec: BareRobotSpec): Promise<MqttClient> {
  const agv = await connectMqtt(spec.url, {
    noDelay: spec.noDelay,
    reconnectPeriod: 0,
    ...spec.login,
    clientId: `bench-agv-${spec.robot.serialNumber}`,
  });
  const replyTopic = buildTopic(spec.robot, 'state');
  // Errors only when the connection is ended after the last round; nothing to report then.
  // The replies go out in the same tick, as a robot publishes the states of one event.
  agv.on('message', () => {
    for (const reply of spec.replies) agv.publishAsync(replyTopic, reply, { qos: spec.qos }).catch(() => {});
  });
  await agv.subscribeAsync(buildTopic(spec.robot, spec.commandTopic), { qos: spec.qos });
  return agv;
}

export interface BareRobotProcess {
  stop(): Promise<void>;
}

const SELF = fileURLToPath(import.meta.url);

/** The bare robot as a process of its own (node with tsx, as the bench runs); resolves once it answers. */
export function startBareRobotProcess(spec: BareRobotSpec): Promise<BareRobotProcess> {
  const file = join(mkdtempSync(join(tmpdir(), 'skillflow-bare-robot-')), 'spec.json');
  writeFileSync(file, JSON.stringify({ ...spec, replies: spec.replies.map((r) => r.toString('base64')) }));
  const child = spawn(process.execPath, ['--import', 'tsx', SELF, file], { stdio: ['ignore', 'pipe', 'pipe'] });
  return new Promise((resolve, reject) => {
    let err = '';
    child.stderr!.on('data', (d) => (err += d));
    child.stdout!.on('data', (d) => {
      if (!String(d).includes('ready')) return;
      resolve({
        stop: () =>
          new Promise<void>((done) => {
            if (child.exitCode !== null) return done();
            child.once('close', () => done());
            child.kill('SIGTERM');
          }),
      });
    });
    child.once('exit', (code) => reject(new Error(`bare robot exited with ${code}: ${err.slice(-2000)}`)));
  });
}

if (process.argv[1] === SELF) {
  const raw = JSON.parse(readFileSync(process.argv[2]!, 'utf8')) as Omit<BareRobotSpec, 'replies'> & {
    replies: string[];
  };
  const agv = await startBareRobot({ ...raw, replies: raw.replies.map((r) => Buffer.from(r, 'base64')) });
  process.once('SIGTERM', () => void agv.endAsync(true).then(() => process.exit(0)));
  process.stdout.write('ready\n');
}
