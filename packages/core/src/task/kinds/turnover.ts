import { z } from 'zod';
import { localized } from '../../localized.ts';
import type { NodeId, TurnoverNode } from '../model.ts';
import { asNodeId, common, COMMON_FIELDS, nextHandle, nodeRef, UNCONNECTED } from './shared.ts';
import type { NodeKind } from './types.ts';

const schema = z.object({ type: z.literal('turnover'), ...common, next: nodeRef }).strict();

/** Robot turnover (§4.5.2): the robot actions after it may be done by another robot. */
export const turnoverKind: NodeKind<TurnoverNode, typeof schema> = {
  type: 'turnover',
  schema,
  fromFile: (n, base) => ({ ...base, type: 'turnover', next: asNodeId(n.next) }),
  toFile: (n) => ({ next: n.next }),
  handles: (n) => [nextHandle(n.next)],
  connect: (n, handle, target) => (handle === 'next' ? { ...n, next: target ?? UNCONNECTED } : undefined),
  validate: () => {},
  step(n, ctx) {
    ctx.handOver();
    return ctx.goTo(n.next);
  },
  itax: 'XD',
  segment: 'hands-over',
  palette: {
    label: localized('Hand over', 'Übergabe'),
    help: localized(
      'The robot actions after this point may be done by another robot; the planner decides.',
      'Die Roboteraktionen danach darf ein anderer Roboter ausführen; die Planung entscheidet.',
    ),
    category: 'robot',
    icon: 'handover',
    colour: '#6a1b9a',
  },
  fields: () => COMMON_FIELDS,
  create: (id: NodeId, options = {}) => ({
    id,
    type: 'turnover',
    next: UNCONNECTED,
    ...(options.position ? { position: options.position } : {}),
  }),
};
