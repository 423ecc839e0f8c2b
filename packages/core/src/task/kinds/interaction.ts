import { z } from 'zod';
import { localized } from '../../localized.ts';
import type { InteractionNode, NodeId } from '../model.ts';
import { asNodeId, common, COMMON_FIELDS, locationTerm, nextHandle, nodeRef, template, UNCONNECTED } from './shared.ts';
import type { NodeKind } from './types.ts';

const schema = z
  .object({
    type: z.literal('interaction'),
    ...common,
    say: template,
    expects: z
      .enum(['done', 'answer'])
      .optional()
      .describe(
        'Makes it a step of the worker that the run waits for: done (they say when they have done it) or answer (one of options); absent: a status message',
      ),
    options: z.array(z.string().min(1)).min(2).optional().describe('The answers the worker may give (expects: answer)'),
    timeout: z
      .number()
      .positive()
      .optional()
      .describe(
        'Seconds the run waits for the worker before a person decides what to do; default: the planner’s worker.timeoutS',
      ),
    duration: z
      .number()
      .positive()
      .optional()
      .describe('Seconds the step takes the worker, for the planner; default: the planner’s worker.stepS'),
    location: locationTerm
      .optional()
      .describe('Where the worker does the step (they walk there from where they stand)'),
    next: nodeRef,
  })
  .strict();

/** What only a worker step (`expects`) uses. */
const STEP_ONLY = ['timeout', 'duration', 'location'] as const;

/**
 * Speaks to the worker (§4.5.3, §5.2.6): a status message ("Your watch is ready."), or with
 * `expects` a step of the worker's own that the run waits for ("Please fetch the screws.").
 */
export const interactionKind: NodeKind<InteractionNode, typeof schema> = {
  type: 'interaction',
  schema,
  fromFile: (n, base) => ({
    ...base,
    type: 'interaction',
    say: n.say,
    ...(n.expects ? { expects: n.expects } : {}),
    ...(n.options ? { options: n.options } : {}),
    ...(n.timeout !== undefined ? { timeout: n.timeout } : {}),
    ...(n.duration !== undefined ? { duration: n.duration } : {}),
    ...(n.location !== undefined ? { location: n.location } : {}),
    next: asNodeId(n.next),
  }),
  toFile: (n) => ({
    say: n.say,
    ...(n.expects ? { expects: n.expects } : {}),
    ...(n.options ? { options: [...n.options] } : {}),
    ...(n.timeout !== undefined ? { timeout: n.timeout } : {}),
    ...(n.duration !== undefined ? { duration: n.duration } : {}),
    ...(n.location !== undefined ? { location: n.location } : {}),
    next: n.next,
  }),
  handles: (n) => [nextHandle(n.next)],
  connect: (n, handle, target) => (handle === 'next' ? { ...n, next: target ?? UNCONNECTED } : undefined),
  validate(n, ctx) {
    ctx.template(n.say, ['say']);
    if (n.expects === 'answer' && !n.options?.length)
      ctx.report('missing_options', 'a step that expects an answer needs the options the worker may answer with', [
        'options',
      ]);
    if (n.options && n.expects !== 'answer')
      ctx.report(
        'options_without_answer',
        'options are only asked for when the node expects an answer (expects: answer)',
        ['options'],
        'warning',
      );
    if (n.options && new Set(n.options.map((o) => o.toLowerCase())).size < n.options.length)
      ctx.report('duplicate_option', 'two options are the same', ['options']);
    if (!n.expects) {
      for (const f of STEP_ONLY)
        if (n[f] !== undefined)
          ctx.report(
            'not_a_worker_step',
            `${f} only applies to a step the run waits for (expects: done or answer); this node is a status message`,
            [f],
            'warning',
          );
    }
    if (n.location !== undefined) ctx.locationTerm(n.location, ['location']);
  },
  step(n, ctx) {
    if (!n.expects) {
      ctx.emit(ctx.render(n.say) ?? '', 'say');
      return ctx.goTo(n.next);
    }
    ctx.awaitWorker({
      text: ctx.renderSpoken(n.say) ?? { en: n.say },
      expects: n.expects,
      ...(n.options ? { options: n.options } : {}),
      ...(n.timeout !== undefined ? { timeoutS: n.timeout } : {}),
      ...(n.duration !== undefined ? { durationS: n.duration } : {}),
      ...(n.location !== undefined ? { location: ctx.resolveLocation(n.location) } : {}),
    });
    return ctx.goTo(n.next);
  },
  spoken: (n) => n.say,
  palette: {
    label: localized('Say', 'Sagen'),
    help: localized(
      'Tells the worker something, e.g. "Your watch is ready." {expression} inserts a value. With "waits for", a step of the worker\'s own that the task waits for.',
      'Sagt dem Werker etwas, z. B. „Ihre Uhr ist fertig.“ {Ausdruck} setzt einen Wert ein. Mit „wartet auf“ ein Schritt des Werkers, auf den die Aufgabe wartet.',
    ),
    category: 'people',
    icon: 'speech',
    colour: '#ef6c00',
  },
  fields: () => [
    ...COMMON_FIELDS,
    {
      type: 'template',
      path: ['say'],
      filePath: ['say'],
      label: localized('Text', 'Text'),
      help: localized('What is said; {expression} inserts a value', 'Was gesagt wird; {Ausdruck} setzt einen Wert ein'),
      required: true,
    },
    {
      type: 'enum',
      options: [
        { value: 'done', label: localized('the worker’s “done”', '„fertig“ des Werkers') },
        { value: 'answer', label: localized('the worker’s answer', 'die Antwort des Werkers') },
      ],
      path: ['expects'],
      filePath: ['expects'],
      label: localized('Waits for', 'Wartet auf'),
      help: localized(
        'Empty: a message, the task goes on. Otherwise the worker does a step of their own and the task waits for it',
        'Leer: eine Mitteilung, die Aufgabe läuft weiter. Sonst erledigt der Werker einen eigenen Schritt, und die Aufgabe wartet darauf',
      ),
      required: false,
    },
    {
      type: 'number',
      min: 0,
      unit: 's',
      path: ['timeout'],
      filePath: ['timeout'],
      label: localized('Timeout', 'Zeitlimit'),
      help: localized(
        'Seconds the task waits for the worker before someone is asked what to do',
        'Sekunden, die die Aufgabe auf den Werker wartet, bevor jemand gefragt wird, wie es weitergeht',
      ),
      required: false,
    },
    {
      type: 'number',
      min: 0,
      unit: 's',
      path: ['duration'],
      filePath: ['duration'],
      label: localized('Worker’s time', 'Zeit des Werkers'),
      help: localized(
        'Seconds the step takes the worker; the planner weighs it against the robots’ time',
        'Sekunden, die der Schritt den Werker kostet; die Planung wägt sie gegen die Zeit der Roboter ab',
      ),
      required: false,
    },
    {
      type: 'location-term',
      path: ['location'],
      filePath: ['location'],
      label: localized('Where', 'Wo'),
      help: localized(
        'Where the worker does the step, if not where they stand; the way there counts as their time',
        'Wo der Werker den Schritt erledigt, wenn nicht an seinem Platz; der Weg dorthin zählt als seine Zeit',
      ),
      required: false,
    },
  ],
  create: (id: NodeId, options = {}) => ({
    id,
    type: 'interaction',
    say: '',
    next: UNCONNECTED,
    ...(options.position ? { position: options.position } : {}),
  }),
};
