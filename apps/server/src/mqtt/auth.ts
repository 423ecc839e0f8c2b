import type { AedesOptions, AuthenticateError, Client, PublishPacket } from 'aedes';
import type { Acl } from './acl.ts';
import type { CredentialBook, ClientKind } from './credentials.ts';
import { parseTopic } from './topics.ts';
import { validateIncoming } from './validate.ts';

/**
 * Authentication and authorization for the embedded broker (SECURITY.md "MQTT"): every client logs
 * in with a name and password from the credentials file (the server, each robot, supervisors);
 * what it may publish, subscribe to and receive is decided by the Mosquitto ACL (`acl.ts`), plus a
 * generated block per supervisor. A publish the ACL does not allow closes that client's
 * connection (MQTT-3.3.5-2); a subscription it does not cover is refused (SUBACK 0x80).
 * A robot's own retained factsheet or connection that is not valid VDA 5050 is passed on live but
 * not retained, so garbage never replaces the last good copy.
 */
export interface BrokerAccess {
  readonly hooks: Pick<AedesOptions, 'authenticate' | 'authorizePublish' | 'authorizeSubscribe' | 'authorizeForward'>;
}

const SUPERVISOR_RULES = (name: string) =>
  `user ${name}\ntopic read skillflow/v1/tasks/+/blocked\ntopic write skillflow/v1/tasks/+/resolve\n`;

export function brokerAccess(book: CredentialBook, acl: Acl): BrokerAccess {
  const who = new WeakMap<Client, { name: string; kind: ClientKind }>();
  // The supervisors' block follows the credentials file as it changes.
  let supervisors = '';
  let effective = acl;
  const rules = (): Acl => {
    const names = Object.keys(book.credentials.supervisors).sort().join('\n');
    if (names !== supervisors) {
      const extended = acl.extend(Object.keys(book.credentials.supervisors).map(SUPERVISOR_RULES).join(''));
      supervisors = names;
      effective = extended.ok ? extended.value : acl;
    }
    return effective;
  };
  const refused = (code: 4 | 5 | 2, message: string): AuthenticateError =>
    Object.assign(new Error(message), { returnCode: code }) as AuthenticateError;

  const hooks: BrokerAccess['hooks'] = {
    authenticate(client, username, password, done) {
      const kind = username ? book.check(username, password ? password.toString('utf8') : '') : null;
      if (!kind || !username)
        return done(refused(4, `MQTT client '${client.id}' refused: bad user name or password`), false);
      // A client id in use by someone else is not taken over (that would disconnect a robot and
      // publish its last will): only the same user may reconnect under it.
      // (Client.broker is there at run time, not in aedes' types.)
      const current = (client as unknown as { broker: { clients: Record<string, Client> } }).broker.clients[client.id];
      if (current && current !== client && who.get(current)?.name !== username)
        return done(refused(2, `client id '${client.id}' is in use by another user`), false);
      who.set(client, { name: username, kind });
      done(null, true);
    },
    authorizePublish(client, packet, done) {
      // null: the broker publishing a will of a client that is gone; wills were checked at connect.
      if (!client) return done(null);
      const id = who.get(client);
      if (!id || !rules().allows(id.name, client.id, 'write', packet.topic))
        return done(new Error(`${id?.name ?? client.id} may not publish to ${packet.topic.slice(0, 200)}`));
      keepRetainedValid(packet);
      done(null);
    },
    authorizeSubscribe(client, sub, done) {
      const id = client ? who.get(client) : undefined;
      if (!client || !id || !rules().coversSubscription(id.name, client.id, sub.topic)) return done(null, null);
      done(null, sub);
    },
    authorizeForward(client, packet) {
      const id = who.get(client);
      return id && rules().allows(id.name, client.id, 'read', packet.topic) ? packet : null;
    },
  };
  return { hooks };
}

/** A retained factsheet or connection that does not validate is not kept as the topic's last word. */
function keepRetainedValid(packet: PublishPacket): void {
  if (!packet.retain || packet.payload.length === 0) return;
  const t = parseTopic(packet.topic);
  if (!t.ok || (t.topic !== 'factsheet' && t.topic !== 'connection')) return;
  const payload = typeof packet.payload === 'string' ? Buffer.from(packet.payload) : packet.payload;
  if (!validateIncoming(packet.topic, payload).ok) packet.retain = false;
}
