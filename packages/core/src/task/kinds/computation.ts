import { z } from 'zod';
import { instanceRef, isRef, locationRef } from '../../expr/index.ts';
import { exhaustiveSwitchError } from '../../issues.ts';
import type { Instance } from '../../kb/knowledgeBase.ts';
import type { PropertyValue } from '../../kb/values.ts';
import { localized } from '../../localized.ts';
import type { ComputationNode, ComputationStep, NodeId } from '../model.ts';
import { asNodeId, common, COMMON_FIELDS, expression, handle, nextHandle, nodeRef, UNCONNECTED } from './shared.ts';
import type { NodeKind, VariableDeclaration } from './types.ts';

const step = z.union([
  z.object({ set: z.string().min(1), value: expression }).strict(),
  z.object({ increment: z.string().min(1), by: expression.optional() }).strict(),
  z
    .object({
      find: z.string().min(1).describe('Variable that receives the instance'),
      concepts: z.array(z.string().min(1)).min(1),
      where: z.record(z.string(), expression).optional(),
      nearest_to: expression.optional(),
    })
    .strict(),
  z.object({ write: z.string().min(1).describe('Property name'), of: expression, value: expression }).strict(),
]);

const schema = z
  .object({
    type: z.literal('computation'),
    ...common,
    steps: z.array(step).min(1),
    next: nodeRef,
    not_found: nodeRef.optional().describe('Where to go when a find step finds nothing'),
  })
  .strict();

function stepToFile(s: ComputationStep): Record<string, unknown> {
  switch (s.op) {
    case 'set':
      return { set: s.variable, value: s.value };
    case 'increment':
      return { increment: s.variable, ...(s.by !== '1' ? { by: s.by } : {}) };
    case 'find':
      return {
        find: s.variable,
        concepts: [...s.concepts],
        ...(Object.keys(s.where).length ? { where: { ...s.where } } : {}),
        ...(s.nearestTo ? { nearest_to: s.nearestTo } : {}),
      };
    case 'write':
      return { write: s.property, of: s.instance, value: s.value };
    default:
      return exhaustiveSwitchError(s, 'computation step');
  }
}

/** Computes variables and writes the KB (§4.5.4): set, increment, find an instance, write a property. */
export const computationKind: NodeKind<ComputationNode, typeof schema> = {
  type: 'computation',
  schema,
  fromFile: (n, base) => ({
    ...base,
    type: 'computation',
    steps: n.steps.map((s): ComputationStep => {
      if ('set' in s) return { op: 'set', variable: s.set, value: s.value };
      if ('increment' in s) return { op: 'increment', variable: s.increment, by: s.by ?? '1' };
      if ('find' in s)
        return {
          op: 'find',
          variable: s.find,
          concepts: s.concepts,
          where: s.where ?? {},
          ...(s.nearest_to ? { nearestTo: s.nearest_to } : {}),
        };
      return { op: 'write', property: s.write, instance: s.of, value: s.value };
    }),
    next: asNodeId(n.next),
    ...(n.not_found ? { notFound: asNodeId(n.not_found) } : {}),
  }),
  toFile: (n) => ({ steps: n.steps.map(stepToFile), next: n.next, ...(n.notFound ? { not_found: n.notFound } : {}) }),
  handles: (n) => [
    nextHandle(n.next),
    handle('not_found', localized('not found', 'nicht gefunden'), 'error', ['not_found'], n.notFound, false),
  ],
  connect(n, h, target) {
    if (h === 'next') return { ...n, next: target ?? UNCONNECTED };
    if (h !== 'not_found') return undefined;
    const { notFound: _old, ...rest } = n;
    return target ? { ...rest, notFound: target } : rest;
  },
  declares: (n) =>
    n.steps.flatMap((s): VariableDeclaration[] => {
      switch (s.op) {
        case 'set':
          return [{ name: s.variable, inferFrom: s.value }];
        case 'increment':
          return [{ name: s.variable, type: 'number' }];
        case 'find':
          return [{ name: s.variable, type: 'instance', concepts: s.concepts }];
        case 'write':
          return [];
        default:
          return exhaustiveSwitchError(s, 'computation step');
      }
    }),
  validate(n, ctx) {
    n.steps.forEach((s, i) => {
      switch (s.op) {
        case 'set':
          ctx.expression(s.value, ['steps', i, 'value']);
          break;
        case 'increment':
          ctx.expression(s.by, ['steps', i, 'by'], 'number');
          break;
        case 'find':
          for (const c of s.concepts)
            if (ctx.kb.tbox.resolve(c) === undefined)
              ctx.report('unknown_concept', `find: unknown concept '${c}'`, ['steps', i, 'concepts']);
          for (const [p, e] of Object.entries(s.where)) ctx.expression(e, ['steps', i, 'where', p]);
          if (s.nearestTo) ctx.expression(s.nearestTo, ['steps', i, 'nearest_to']);
          break;
        case 'write':
          ctx.expression(s.instance, ['steps', i, 'of'], 'instance');
          ctx.expression(s.value, ['steps', i, 'value']);
          break;
        default:
          exhaustiveSwitchError(s, 'computation step');
      }
    });
  },
  step(n, ctx) {
    for (const st of n.steps) {
      switch (st.op) {
        case 'set':
          ctx.setVariable(st.variable, ctx.value(st.value, `set ${st.variable}`));
          break;
        case 'increment': {
          const cur = ctx.getVariable(st.variable) ?? 0;
          const by = ctx.value(st.by, `increment ${st.variable}`);
          if (typeof cur !== 'number' || typeof by !== 'number')
            return ctx.abort(
              'type_mismatch',
              `cannot increment '${st.variable}' (${JSON.stringify(cur)}) by ${JSON.stringify(by)}`,
            );
          ctx.setVariable(st.variable, cur + by);
          break;
        }
        case 'find': {
          const where: Record<string, PropertyValue> = {};
          for (const [p, e] of Object.entries(st.where)) where[p] = ctx.property(e, `find ${st.variable} where ${p}`);
          let found: Instance | undefined;
          if (st.nearestTo) {
            const near = ctx.value(st.nearestTo, `find ${st.variable} nearest to`);
            const from = isRef(near) ? (near.ref === 'location' ? near.id : ctx.kb.locationOf(near.id)) : undefined;
            if (!from)
              return ctx.abort('evaluation_failed', `find ${st.variable}: '${st.nearestTo}' is not a location`);
            found = ctx.kb.nearestInstance({ concepts: st.concepts, properties: where }, from);
          } else found = ctx.kb.findInstances({ concepts: st.concepts, properties: where })[0];
          if (!found) {
            if (n.notFound) return ctx.goTo(n.notFound);
            const props = Object.entries(where).map(([k, v]) => `${k} = ${JSON.stringify(v)}`);
            return ctx.abort(
              'not_found',
              `no ${st.concepts.join(' and ')}${props.length ? ` with ${props.join(', ')}` : ''} in the knowledge base`,
            );
          }
          ctx.setVariable(st.variable, ctx.kb.getLocation(found.id) ? locationRef(found.id) : instanceRef(found.id));
          break;
        }
        case 'write': {
          const target = ctx.value(st.instance, `write ${st.property}`);
          if (!isRef(target))
            return ctx.abort('type_mismatch', `write ${st.property}: '${st.instance}' is not an instance`);
          ctx.recordWrite(ctx.kb.setProperty(target.id, st.property, ctx.property(st.value, `write ${st.property}`)));
          break;
        }
        default:
          return exhaustiveSwitchError(st, 'computation step');
      }
    }
    return ctx.goTo(n.next);
  },
  palette: {
    label: localized('Compute', 'Berechnen'),
    help: localized(
      'Sets and counts variables, finds an instance in the knowledge base, or writes a property.',
      'Setzt und zählt Variablen, sucht eine Instanz in der Wissensbasis oder schreibt eine Eigenschaft.',
    ),
    category: 'data',
    icon: 'calculator',
    colour: '#00838f',
  },
  fields: () => [
    ...COMMON_FIELDS,
    {
      type: 'computation-steps',
      path: ['steps'],
      filePath: ['steps'],
      label: localized('Steps', 'Schritte'),
      help: localized(
        'Done in order: set, increment, find, write',
        'Der Reihe nach: setzen, erhöhen, suchen, schreiben',
      ),
      required: true,
    },
  ],
  create: (id: NodeId, options = {}) => ({
    id,
    type: 'computation',
    steps: [],
    next: UNCONNECTED,
    ...(options.position ? { position: options.position } : {}),
  }),
};
