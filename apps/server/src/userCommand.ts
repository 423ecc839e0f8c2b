import { parseArgs } from 'node:util';
import { resolve } from 'node:path';
import { createInterface } from 'node:readline';
import { formatIssue } from '@skillflow/core';
import {
  hashPassword,
  isValidName,
  newToken,
  readUserFile,
  ROLES,
  tokenDigest,
  writeUserFile,
  type Role,
} from './http/users.ts';
import { addMqttClient, defaultCredentialsPath } from './mqtt/credentials.ts';

export const DEFAULT_USERS_FILE = 'users.yaml';

export interface CommandIo {
  readonly stdout: (text: string) => void;
  readonly stderr: (text: string) => void;
  /** The password, read from the terminal (hidden) or from stdin when it is not one. */
  readonly readPassword?: (prompt: string) => Promise<string>;
}

const processIo: CommandIo = {
  stdout: (t) => void process.stdout.write(t),
  stderr: (t) => void process.stderr.write(t),
};

/**
 * `skillflow user add NAME --role R` (password from the terminal, or the first line of stdin),
 * `user remove NAME`, `user list`; `skillflow token add NAME --role R` (prints the token once),
 * `token remove NAME`. All take `--auth FILE` (default `<data>/users.yaml`, data default `.data`).
 */
export async function userCommand(
  kind: 'user' | 'token',
  args: readonly string[],
  defaultDataDir: string,
  io: CommandIo = processIo,
): Promise<number> {
  const { values, positionals } = parseArgs({
    args: [...args],
    options: { role: { type: 'string' }, auth: { type: 'string' }, data: { type: 'string' } },
    allowPositionals: true,
    strict: true,
  });
  const [verb, name] = positionals;
  const file = resolve(values.auth ?? `${values.data ?? defaultDataDir}/${DEFAULT_USERS_FILE}`);
  const usage = `usage: skillflow ${kind} add NAME --role ${ROLES.join('|')} [--auth FILE] | ${kind} remove NAME | ${kind} list`;
  const read = readUserFile(file);
  if (!read.ok) {
    for (const i of read.issues) io.stderr(`${formatIssue(i)}\n`);
    return 1;
  }
  const users = read.value;
  const group = kind === 'user' ? users.users : users.tokens;
  if (verb === 'list') {
    for (const [n, e] of Object.entries(group)) io.stdout(`${n}\t${e.role}\n`);
    return 0;
  }
  if ((verb !== 'add' && verb !== 'remove') || !name) {
    io.stderr(`${usage}\n`);
    return 2;
  }
  if (!isValidName(name)) {
    io.stderr(`skillflow ${kind}: '${name}' is not a usable name (letters, digits, _ . @ -; at most 64)\n`);
    return 2;
  }
  if (verb === 'remove') {
    if (!Object.hasOwn(group, name)) {
      io.stderr(`skillflow ${kind}: no ${kind} '${name}' in ${file}\n`);
      return 1;
    }
    delete group[name];
    writeUserFile(file, users);
    io.stdout(`removed ${kind} ${name} from ${file}\n`);
    return 0;
  }
  const role = values.role as Role | undefined;
  if (!role || !ROLES.includes(role)) {
    io.stderr(`skillflow ${kind} add: --role must be one of ${ROLES.join(', ')}\n`);
    return 2;
  }
  if (kind === 'user') {
    const password = await (io.readPassword ?? readPassword)(`password for ${name}: `);
    if (password.length < 8) {
      io.stderr('skillflow user add: the password must have at least 8 characters\n');
      return 2;
    }
    users.users[name] = { role, password: await hashPassword(password) };
    writeUserFile(file, users);
    io.stdout(`${Object.hasOwn(read.value.users, name) ? 'updated' : 'added'} ${role} ${name} in ${file}\n`);
  } else {
    const token = newToken();
    users.tokens[name] = { role, sha256: tokenDigest(token) };
    writeUserFile(file, users);
    io.stdout(`${token}\n`);
    io.stderr(
      `token '${name}' (${role}) added to ${file}; send it as 'Authorization: Bearer <token>'. It is shown only now.\n`,
    );
  }
  return 0;
}

/** `skillflow mqtt-client add NAME [--supervisor]`: broker credentials for one more robot service or supervisor. */
export function mqttClientCommand(
  args: readonly string[],
  defaultDataDir: string,
  defaultModels: string,
  io: CommandIo = processIo,
): number {
  const { values, positionals } = parseArgs({
    args: [...args],
    options: {
      supervisor: { type: 'boolean' },
      'robot-credentials': { type: 'string' },
      data: { type: 'string' },
      models: { type: 'string' },
    },
    allowPositionals: true,
    strict: true,
  });
  const [verb, name] = positionals;
  if (verb !== 'add' || !name) {
    io.stderr(
      'usage: skillflow mqtt-client add NAME [--supervisor] [--robot-credentials FILE | --data DIR --models DIR]\n',
    );
    return 2;
  }
  const file = resolve(
    values['robot-credentials'] ??
      defaultCredentialsPath(values.data ?? defaultDataDir, values.models ?? defaultModels),
  );
  const r = addMqttClient(file, name, values.supervisor ? 'supervisor' : 'robot');
  if (!r.ok) {
    for (const i of r.issues) io.stderr(`${formatIssue(i)}\n`);
    return 1;
  }
  io.stdout(`${r.value}\n`);
  io.stderr(
    `${values.supervisor ? 'supervisor' : 'robot'} '${name}' added to ${file}; it logs in with user name '${name}' and the password above.\n`,
  );
  return 0;
}

/** Hidden input on a terminal; the first line of stdin otherwise (scripts, tests). */
function readPassword(prompt: string): Promise<string> {
  const input = process.stdin;
  if (!input.isTTY) {
    return new Promise((done) => {
      const rl = createInterface({ input });
      let answered = false;
      rl.once('line', (line) => {
        answered = true;
        rl.close();
        done(line);
      });
      rl.once('close', () => {
        if (!answered) done('');
      });
    });
  }
  return new Promise((done) => {
    process.stderr.write(prompt);
    input.setRawMode(true);
    input.resume();
    let text = '';
    const onData = (d: Buffer) => {
      for (const ch of d.toString('utf8')) {
        if (ch === '\r' || ch === '\n' || ch === '\u0004') {
          input.setRawMode(false);
          input.pause();
          input.off('data', onData);
          process.stderr.write('\n');
          return done(text);
        }
        if (ch === '\u0003') process.exit(130);
        if (ch === '\u007f') text = text.slice(0, -1);
        else text += ch;
      }
    };
    input.on('data', onData);
  });
}
