import { z } from 'zod';
import { localized } from '../../localized.ts';
import type { EndNode, NodeId } from '../model.ts';
import { common, COMMON_FIELDS } from './shared.ts';
import type { NodeKind } from './types.ts';

const schema = z.object({ type: z.literal('end'), ...common }).strict();

/** Where a task finishes; in a subtask, the caller continues. */
export const endKind: NodeKind<EndNode, typeof schema> = {
  type: 'end',
  schema,
  fromFile: (_n, base) => ({ ...base, type: 'end' }),
  toFile: () => ({}),
  handles: () => [],
  connect: () => undefined,
  validate: () => {},
  terminates: 'end',
  step: (_n, ctx) => ctx.leaveTask(),
  palette: {
    label: localized('End', 'Ende'),
    help: localized(
      'The task is done. In a subtask, the calling task goes on.',
      'Die Aufgabe ist fertig. In einer Teilaufgabe geht die aufrufende Aufgabe weiter.',
    ),
    category: 'start-end',
    icon: 'flag',
    colour: '#455a64',
  },
  fields: () => COMMON_FIELDS,
  create: (id: NodeId, options = {}) => ({
    id,
    type: 'end',
    ...(options.position ? { position: options.position } : {}),
  }),
};
