import { z } from 'zod';
import { localized } from '../../localized.ts';
import type { LogNode, NodeId } from '../model.ts';
import { asNodeId, common, COMMON_FIELDS, nextHandle, nodeRef, template, UNCONNECTED } from './shared.ts';
import type { NodeKind } from './types.ts';

const schema = z
  .object({
    type: z.literal('log'),
    ...common,
    message: template,
    level: z.enum(['info', 'warn', 'error']).optional(),
    next: nodeRef,
  })
  .strict();

/** Writes a line to the task's log; nobody hears it. */
export const logKind: NodeKind<LogNode, typeof schema> = {
  type: 'log',
  schema,
  fromFile: (n, base) => ({
    ...base,
    type: 'log',
    message: n.message,
    level: n.level ?? 'info',
    next: asNodeId(n.next),
  }),
  toFile: (n) => ({ message: n.message, ...(n.level !== 'info' ? { level: n.level } : {}), next: n.next }),
  handles: (n) => [nextHandle(n.next)],
  connect: (n, handle, target) => (handle === 'next' ? { ...n, next: target ?? UNCONNECTED } : undefined),
  validate: (n, ctx) => ctx.template(n.message, ['message']),
  step(n, ctx) {
    ctx.emit(ctx.render(n.message) ?? '', 'log');
    return ctx.goTo(n.next);
  },
  palette: {
    label: localized('Log', 'Protokoll'),
    help: localized(
      'Writes a line to the task log, for whoever looks into a run later.',
      'Schreibt eine Zeile ins Aufgabenprotokoll, für spätere Auswertung.',
    ),
    category: 'data',
    icon: 'note',
    colour: '#757575',
  },
  fields: () => [
    ...COMMON_FIELDS,
    {
      type: 'template',
      path: ['message'],
      filePath: ['message'],
      label: localized('Message', 'Meldung'),
      help: localized('The line; {expression} inserts a value', 'Die Zeile; {Ausdruck} setzt einen Wert ein'),
      required: true,
    },
    {
      type: 'enum',
      options: [
        { value: 'info', label: localized('information', 'Information') },
        { value: 'warn', label: localized('warning', 'Warnung') },
        { value: 'error', label: localized('error', 'Fehler') },
      ],
      path: ['level'],
      filePath: ['level'],
      label: localized('Level', 'Stufe'),
      help: localized('How serious the line is', 'Wie ernst die Zeile ist'),
      required: false,
    },
  ],
  create: (id: NodeId, options = {}) => ({
    id,
    type: 'log',
    message: '',
    level: 'info',
    next: UNCONNECTED,
    ...(options.position ? { position: options.position } : {}),
  }),
};
