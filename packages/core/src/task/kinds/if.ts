import { z } from 'zod';
import { localized } from '../../localized.ts';
import type { IfNode, NodeId } from '../model.ts';
import { asNodeId, common, COMMON_FIELDS, expression, handle, nodeRef, UNCONNECTED } from './shared.ts';
import type { NodeKind } from './types.ts';

const schema = z
  // biome-ignore lint/suspicious/noThenProperty: `then` is the if-node's branch in the task file format (thesis: if/then/else); these objects are never awaited
  .object({ type: z.literal('if'), ...common, condition: expression, then: nodeRef, else: nodeRef })
  .strict();

/**
 * A condition (§4.5.6). When it compares a location the planner has not chosen yet, both ways are
 * planned, each with its assumption.
 */
export const ifKind: NodeKind<IfNode, typeof schema> = {
  type: 'if',
  schema,
  fromFile: (n, base) => ({
    ...base,
    type: 'if',
    condition: n.condition,
    // biome-ignore lint/suspicious/noThenProperty: `then` is the if-node's branch in the task file format (thesis: if/then/else); these objects are never awaited
    then: asNodeId(n.then),
    else: asNodeId(n.else),
  }),
  // biome-ignore lint/suspicious/noThenProperty: `then` is the if-node's branch in the task file format (thesis: if/then/else); these objects are never awaited
  toFile: (n) => ({ condition: n.condition, then: n.then, else: n.else }),
  handles: (n) => [
    handle('then', localized('then', 'dann'), 'flow', ['then'], n.then || undefined, true),
    handle('else', localized('else', 'sonst'), 'flow', ['else'], n.else || undefined, true),
  ],
  connect(n, h, target) {
    // biome-ignore lint/suspicious/noThenProperty: `then` is the if-node's branch in the task file format (thesis: if/then/else); these objects are never awaited
    if (h === 'then') return { ...n, then: target ?? UNCONNECTED };
    if (h === 'else') return { ...n, else: target ?? UNCONNECTED };
    return undefined;
  },
  validate: (n, ctx) => ctx.expression(n.condition, ['condition'], 'boolean'),
  guards: (n) => [
    { handle: 'then', condition: n.condition, holds: true },
    { handle: 'else', condition: n.condition, holds: false },
  ],
  step(n, ctx) {
    const decided = ctx.decide(n.condition);
    if (typeof decided !== 'boolean') return decided;
    return ctx.goTo(decided ? n.then : n.else);
  },
  palette: {
    label: localized('If', 'Wenn'),
    help: localized(
      'Goes one way or the other depending on a condition, e.g. object.location == target.',
      'Geht je nach Bedingung den einen oder anderen Weg, z. B. object.location == target.',
    ),
    category: 'flow',
    icon: 'fork',
    colour: '#f9a825',
  },
  fields: () => [
    ...COMMON_FIELDS,
    {
      type: 'expression',
      expects: 'boolean',
      path: ['condition'],
      filePath: ['condition'],
      label: localized('Condition', 'Bedingung'),
      help: localized(
        'True or false, e.g. object is InspectableEntity',
        'Wahr oder falsch, z. B. object is InspectableEntity',
      ),
      required: true,
    },
  ],
  create: (id: NodeId, options = {}) => ({
    id,
    type: 'if',
    condition: '',
    // biome-ignore lint/suspicious/noThenProperty: `then` is the if-node's branch in the task file format (thesis: if/then/else); these objects are never awaited
    then: UNCONNECTED,
    else: UNCONNECTED,
    ...(options.position ? { position: options.position } : {}),
  }),
};
