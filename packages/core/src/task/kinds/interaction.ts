import { z } from 'zod';
import { localized } from '../../localized.ts';
import type { InteractionNode, NodeId } from '../model.ts';
import { asNodeId, common, COMMON_FIELDS, nextHandle, nodeRef, template, UNCONNECTED } from './shared.ts';
import type { NodeKind } from './types.ts';

const schema = z.object({ type: z.literal('interaction'), ...common, say: template, next: nodeRef }).strict();

/** Speaks to the worker (§5.2.6), e.g. "Please take the watch." */
export const interactionKind: NodeKind<InteractionNode, typeof schema> = {
  type: 'interaction',
  schema,
  fromFile: (n, base) => ({ ...base, type: 'interaction', say: n.say, next: asNodeId(n.next) }),
  toFile: (n) => ({ say: n.say, next: n.next }),
  handles: (n) => [nextHandle(n.next)],
  connect: (n, handle, target) => (handle === 'next' ? { ...n, next: target ?? UNCONNECTED } : undefined),
  validate: (n, ctx) => ctx.template(n.say, ['say']),
  step(n, ctx) {
    ctx.emit(ctx.render(n.say) ?? '', 'say');
    return ctx.goTo(n.next);
  },
  palette: {
    label: localized('Say', 'Sagen'),
    help: localized('Tells the worker something, e.g. "Your watch is ready." {expression} inserts a value.', 'Sagt dem Werker etwas, z. B. „Ihre Uhr ist fertig.“ {Ausdruck} setzt einen Wert ein.'),
    category: 'people',
    icon: 'speech',
    colour: '#ef6c00',
  },
  fields: () => [
    ...COMMON_FIELDS,
    { type: 'template', path: ['say'], filePath: ['say'], label: localized('Text', 'Text'), help: localized('What is said; {expression} inserts a value', 'Was gesagt wird; {Ausdruck} setzt einen Wert ein'), required: true },
  ],
  create: (id: NodeId, options = {}) => ({ id, type: 'interaction', say: '', next: UNCONNECTED, ...(options.position ? { position: options.position } : {}) }),
};
