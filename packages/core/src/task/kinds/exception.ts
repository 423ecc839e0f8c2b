import { z } from 'zod';
import { localized } from '../../localized.ts';
import type { ExceptionNode, NodeId } from '../model.ts';
import { common, COMMON_FIELDS, template } from './shared.ts';
import type { NodeKind } from './types.ts';

const schema = z.object({ type: z.literal('exception'), ...common, message: template }).strict();

/** Ends the task in error with a message the worker hears; a calling task may handle it (§7.3.3). */
export const exceptionKind: NodeKind<ExceptionNode, typeof schema> = {
  type: 'exception',
  schema,
  fromFile: (n, base) => ({ ...base, type: 'exception', message: n.message }),
  toFile: (n) => ({ message: n.message }),
  handles: () => [],
  connect: () => undefined,
  validate: (n, ctx) => ctx.template(n.message, ['message']),
  terminates: 'exception',
  step(n, ctx) {
    const text = ctx.render(n.message) ?? n.message;
    ctx.emit(text, 'say');
    return ctx.raise(text);
  },
  spoken: (n) => n.message,
  palette: {
    label: localized('Exception', 'Ausnahme'),
    help: localized(
      'Stops the task with a message the worker hears. A task that called this one can catch it with its error transition.',
      'Bricht die Aufgabe mit einer Meldung an den Werker ab. Eine aufrufende Aufgabe kann sie über ihren Fehlerübergang abfangen.',
    ),
    category: 'start-end',
    icon: 'alert',
    colour: '#c62828',
  },
  fields: () => [
    ...COMMON_FIELDS,
    {
      type: 'template',
      path: ['message'],
      filePath: ['message'],
      label: localized('Message', 'Meldung'),
      help: localized(
        'What the worker hears; {expression} inserts a value',
        'Was der Werker hört; {Ausdruck} setzt einen Wert ein',
      ),
      required: true,
    },
  ],
  create: (id: NodeId, options = {}) => ({
    id,
    type: 'exception',
    message: '',
    ...(options.position ? { position: options.position } : {}),
  }),
};
