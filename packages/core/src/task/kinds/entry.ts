import { z } from 'zod';
import type { ExprType } from '../../expr/index.ts';
import { localized } from '../../localized.ts';
import type { EntryNode, NodeId, Parameter, ParameterType, TaskDefinition, TaskNode } from '../model.ts';
import { asNodeId, common, COMMON_FIELDS, nextHandle, nodeRef, UNCONNECTED } from './shared.ts';
import type { NodeKind } from './types.ts';

/** Shape of one start parameter in a task file. */
export const parameterSchema = z
  .object({
    label: z
      .string()
      .min(1)
      .optional()
      .describe('How the dialogue asks for it ("Which object?"); defaults to the name'),
    type: z.enum(['object', 'location', 'enum', 'number', 'string']),
    concepts: z.array(z.string().min(1)).optional().describe('Concepts an object argument must all be'),
    values: z.array(z.string().min(1)).optional().describe('Allowed values of an enum parameter'),
    optional: z.boolean().optional(),
  })
  .strict();

const schema = z
  .object({
    type: z.literal('entry'),
    ...common,
    callable: z.boolean().optional().describe('Whether workers can ask for it by voice'),
    parameters: z.record(z.string().regex(/^[A-Za-z_][A-Za-z0-9_]*$/), parameterSchema).optional(),
    sentences: z
      .record(z.string().min(2), z.array(z.string().min(1)))
      .optional()
      .describe('Annotated NLU sentences per language; {parameter} placeholders'),
    next: nodeRef,
  })
  .strict();

/** Static type of a parameter inside expressions. */
export function parameterExprType(t: ParameterType): ExprType {
  switch (t) {
    case 'object':
      return 'instance';
    case 'location':
      return 'location';
    case 'number':
      return 'number';
    case 'enum':
    case 'string':
      return 'string';
  }
}

/** Whether a node is an entry node. */
export function isEntry(node: TaskNode): node is EntryNode {
  return node.type === 'entry';
}

/** The task's entry node (the first, if a faulty task has several). */
export function entryOf(task: TaskDefinition): EntryNode | undefined {
  return task.nodes.find(isEntry);
}

/** Every entry node of a task (validation reports all but one). */
export function entriesOf(task: TaskDefinition): EntryNode[] {
  return task.nodes.filter(isEntry);
}

/** Where a task starts, with its parameters and the sentences workers say to ask for it (§5.2.4, §6.2.1). */
export const entryKind: NodeKind<EntryNode, typeof schema> = {
  type: 'entry',
  schema,
  fromFile: (n, base) => ({
    ...base,
    type: 'entry',
    callable: n.callable ?? false,
    parameters: Object.entries(n.parameters ?? {}).map(
      ([name, p]): Parameter => ({
        name,
        label: p.label ?? name,
        type: p.type,
        concepts: p.concepts ?? [],
        ...(p.values ? { values: p.values } : {}),
        ...(p.optional ? { optional: true } : {}),
      }),
    ),
    sentences: n.sentences ?? {},
    next: asNodeId(n.next),
  }),
  toFile(n) {
    const body: Record<string, unknown> = {};
    if (n.callable) body['callable'] = true;
    if (n.parameters.length) {
      body['parameters'] = Object.fromEntries(
        n.parameters.map((p) => [
          p.name,
          {
            ...(p.label !== p.name ? { label: p.label } : {}),
            type: p.type,
            ...(p.concepts.length ? { concepts: [...p.concepts] } : {}),
            ...(p.values ? { values: [...p.values] } : {}),
            ...(p.optional ? { optional: true } : {}),
          },
        ]),
      );
    }
    if (Object.keys(n.sentences).length)
      body['sentences'] = Object.fromEntries(Object.entries(n.sentences).map(([l, s]) => [l, [...s]]));
    return { ...body, next: n.next };
  },
  handles: (n) => [nextHandle(n.next)],
  connect: (n, handle, target) => (handle === 'next' ? { ...n, next: target ?? UNCONNECTED } : undefined),
  validate(n, ctx) {
    n.parameters.forEach((p) => {
      for (const c of p.concepts)
        if (ctx.kb.tbox.resolve(c) === undefined)
          ctx.report('unknown_concept', `parameter '${p.name}': unknown concept '${c}'`, ['parameters', p.name]);
      if (p.type === 'enum' && !p.values?.length)
        ctx.report('enum_without_values', `parameter '${p.name}' is an enum without values`, ['parameters', p.name]);
      if (p.concepts.length && p.type !== 'object')
        ctx.report('type_mismatch', `parameter '${p.name}' has concept constraints but is a ${p.type}`, [
          'parameters',
          p.name,
        ]);
    });
    for (const [lang, sentences] of Object.entries(n.sentences)) {
      sentences.forEach((s, i) => {
        for (const m of s.matchAll(/\{([^}]*)\}/g)) {
          if (!ctx.parameters.some((p) => p.name === m[1]))
            ctx.report('unknown_placeholder', `sentence '${s}' names '{${m[1]}}', which is not a parameter`, [
              'sentences',
              lang,
              i,
            ]);
        }
      });
    }
    if (n.callable && Object.values(n.sentences).every((s) => s.length === 0))
      ctx.report('callable_without_sentences', 'a callable task needs sentences for the NLU', [], 'warning');
  },
  step: (n, ctx) => ctx.goTo(n.next),
  palette: {
    label: localized('Start', 'Start'),
    help: localized(
      'Where the task begins: its parameters, and the sentences workers say to ask for it.',
      'Hier beginnt die Aufgabe: ihre Parameter und die Sätze, mit denen Werker sie anfordern.',
    ),
    category: 'start-end',
    icon: 'play',
    colour: '#2e7d32',
  },
  fields: () => [
    ...COMMON_FIELDS,
    {
      type: 'boolean',
      path: ['callable'],
      filePath: ['callable'],
      label: localized('Callable by voice', 'Per Sprache aufrufbar'),
      help: localized(
        'Workers can ask for this task; it then needs sentences',
        'Werker können die Aufgabe anfordern; sie braucht dann Sätze',
      ),
      required: false,
    },
    {
      type: 'parameters',
      path: ['parameters'],
      filePath: ['parameters'],
      label: localized('Parameters', 'Parameter'),
      help: localized(
        'What the task needs to know when it starts, e.g. the object',
        'Was die Aufgabe beim Start wissen muss, z. B. das Objekt',
      ),
      required: false,
    },
    {
      type: 'sentences',
      path: ['sentences'],
      filePath: ['sentences'],
      label: localized('Sentences', 'Sätze'),
      help: localized(
        'What workers say, per language; {parameter} marks a parameter',
        'Was Werker sagen, je Sprache; {parameter} markiert einen Parameter',
      ),
      required: false,
    },
  ],
  create: (id: NodeId, options = {}) => ({
    id,
    type: 'entry',
    callable: false,
    parameters: [],
    sentences: {},
    next: UNCONNECTED,
    ...(options.position ? { position: options.position } : {}),
  }),
};
