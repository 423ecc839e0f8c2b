import { z } from 'zod';
import { CAPABILITIES, capabilitySpec } from '../../capabilities.ts';
import { quoteHint } from '../../model/shape.ts';
import { capability } from '../../ids.ts';
import type { PropertyValue } from '../../kb/values.ts';
import { localized } from '../../localized.ts';
import type { NodeId, RobotNode } from '../model.ts';
import { OBJECT_INPUT, pastTense, robotActionSpec } from '../robotActions.ts';
import { INPUT_EXPR_TYPE, outcomeLabel, skillInfo } from '../skillCatalogue.ts';
import { asNodeId, common, COMMON_FIELDS, expression, handle, locationTerm, nodeRef, UNCONNECTED } from './shared.ts';
import type { NodeHandle, NodeKind, NodeValidationContext } from './types.ts';

const schema = z
  .object({
    type: z.literal('robot'),
    ...common,
    skill: z
      .string({
        error: (issue) =>
          issue.input === undefined
            ? undefined
            : `expected a skill (${CAPABILITIES.map((c) => c.capability).join(', ')}), got ${issue.input === null ? 'nothing' : typeof issue.input === 'boolean' ? `the YAML boolean ${issue.input}` : JSON.stringify(issue.input)}${quoteHint(issue.input, ['skill'])}`,
      })
      .min(1)
      .describe('Capability: move, grab, store, place, paint, glue, inspect, …'),
    location: locationTerm,
    inputs: z.record(z.string(), expression).optional(),
    next: nodeRef.describe('Where to go on success'),
    on: z
      .record(z.string(), nodeRef)
      .optional()
      .describe('Transitions for the other outcomes (navigation_error, error, defect, …)'),
    retry: z.number().int().min(0).max(100).optional(),
    timeout: z.number().positive().optional().describe('Seconds'),
    robots: z
      .array(z.string().min(1))
      .min(1)
      .optional()
      .describe(
        'Only a robot of one of these concepts may do it (e.g. a concept of stationary grabbers); default: any robot',
      ),
  })
  .strict();

/** The skill's outcomes (success first), then outcomes the node names that the skill does not have. */
function outcomeIds(n: RobotNode): string[] {
  const declared = skillInfo(n.skill)?.outcomes.map((o) => o.id) ?? ['success'];
  return [...declared, ...Object.keys(n.on).filter((k) => !declared.includes(k))];
}

/** `on` with `outcome` → `target` added where the skill's outcome order puts it. */
function withOutcome(n: RobotNode, outcome: string, target: NodeId): Record<string, NodeId> {
  if (outcome in n.on) return Object.fromEntries(Object.entries(n.on).map(([k, v]) => [k, k === outcome ? target : v]));
  const order = outcomeIds(n);
  // An outcome the skill does not declare goes last.
  const rank = (k: string) => (order.includes(k) ? order.indexOf(k) : order.length);
  const entries = Object.entries(n.on);
  const at = entries.findIndex(([k]) => rank(k) > rank(outcome));
  entries.splice(at < 0 ? entries.length : at, 0, [outcome, target]);
  return Object.fromEntries(entries);
}

/**
 * The object a skill acts on must be able to take it (thesis §4.4: only a `PressableEntity` can be
 * pressed), checked against what the object input is known to be here: an error when nothing of
 * that type could be, a warning when only some instances are.
 */
function checkActedOn(n: RobotNode, ctx: NodeValidationContext): void {
  const needed = capabilitySpec(n.skill)?.entityConcept;
  const source = n.inputs[OBJECT_INPUT];
  if (!needed || !source) return;
  const known = ctx.conceptsOf(source);
  if (!known) return;
  const { kb } = ctx;
  const done = pastTense(n.skill);
  if (known.instance !== undefined) {
    if (!kb.isA(known.instance, needed))
      ctx.report('not_manipulable', `'${source}' is not a ${needed}, so it cannot be ${done}`, [
        'inputs',
        OBJECT_INPUT,
      ]);
    return;
  }
  const type = known.concepts.map((c) => kb.tbox.resolve(c)).filter((c) => c !== undefined);
  // An unknown concept is reported already; an object without constraints could be anything.
  if (type.length !== known.concepts.length || type.length === 0) return;
  if (kb.tbox.ancestorSet(type).has(needed)) return;
  const described = type.join(' and ');
  // Could anything of that type take the skill: a concept below all of them and the needed one, or an instance that is all of them?
  const all = [...type, needed];
  const conceptCan = [...kb.tbox.getConcepts()].some((c) => all.every((t) => kb.tbox.ancestorSet([c.id]).has(t)));
  const instances = kb.findInstances({ concepts: type });
  const able = instances.filter((i) => kb.isA(i.id, needed));
  const hint = `add ${needed} to the concepts of '${source}', or check '${source} is ${needed}' before`;
  if (!conceptCan && able.length === 0) {
    ctx.report('not_manipulable', `no ${described} is a ${needed}, so '${source}' cannot be ${done} (${hint})`, [
      'inputs',
      OBJECT_INPUT,
    ]);
  } else if (able.length < instances.length) {
    const not = instances.filter((i) => !kb.isA(i.id, needed)).map((i) => `'${i.id}'`);
    ctx.report(
      'maybe_not_manipulable',
      `not every ${described} is a ${needed} (${not.slice(0, 3).join(', ')}${not.length > 3 ? ', …' : ''} ${not.length === 1 ? 'is' : 'are'} not), so '${source}' may not be ${done} (${hint})`,
      ['inputs', OBJECT_INPUT],
      'warning',
    );
  }
}

/** `robots`: known concepts that some robot of the fleet is. */
function checkRobotConcepts(n: RobotNode, ctx: NodeValidationContext): void {
  const { kb } = ctx;
  (n.robots ?? []).forEach((name, i) => {
    const c = kb.tbox.resolve(name);
    if (c === undefined) {
      ctx.report(
        'unknown_concept',
        `robots: unknown concept '${name}'${ctx.suggest(
          name,
          [...kb.tbox.getConcepts()].filter((x) => kb.tbox.isSubconceptOf(x.id, 'Robot')).map((x) => x.id),
        )}`,
        ['robots', i],
      );
      return;
    }
    const robots = [...kb.getRobots()];
    if (robots.length && !robots.some((r) => kb.isA(r.id, c))) {
      ctx.report(
        'no_robot_of_concept',
        `robots: no robot of the fleet is a ${name} (robots: ${robots.map((r) => r.id).join(', ')})`,
        ['robots', i],
        'warning',
      );
    }
  });
}

/** One skill of one robot (thesis §4.5.2): where, with which inputs, and where each outcome leads. */
export const robotKind: NodeKind<RobotNode, typeof schema> = {
  type: 'robot',
  schema,
  fromFile: (n, base) => ({
    ...base,
    type: 'robot',
    skill: capability(n.skill),
    location: n.location,
    inputs: n.inputs ?? {},
    on: {
      success: asNodeId(n.next),
      ...Object.fromEntries(Object.entries(n.on ?? {}).map(([k, v]) => [k, asNodeId(v)])),
    },
    ...(n.retry !== undefined ? { retry: n.retry } : {}),
    ...(n.timeout !== undefined ? { timeout: n.timeout } : {}),
    ...(n.robots !== undefined ? { robots: n.robots } : {}),
  }),
  toFile(n) {
    const { success, ...others } = n.on;
    return {
      skill: n.skill,
      location: n.location,
      ...(Object.keys(n.inputs).length ? { inputs: { ...n.inputs } } : {}),
      next: success,
      ...(Object.keys(others).length ? { on: { ...others } } : {}),
      ...(n.retry !== undefined ? { retry: n.retry } : {}),
      ...(n.timeout !== undefined ? { timeout: n.timeout } : {}),
      ...(n.robots !== undefined ? { robots: [...n.robots] } : {}),
    };
  },
  handles: (n) =>
    outcomeIds(n).map(
      (id): NodeHandle =>
        handle(
          id,
          outcomeLabel(id),
          id === 'success' ? 'flow' : 'error',
          id === 'success' ? ['next'] : ['on', id],
          n.on[id] || undefined,
          id === 'success',
        ),
    ),
  connect(n, outcome, target) {
    if (outcome === 'success') return { ...n, on: { ...n.on, success: target ?? UNCONNECTED } };
    // Any outcome name may get a transition (validation flags those the skill does not have).
    if (target) return { ...n, on: withOutcome(n, outcome, target) };
    if (!(outcome in n.on)) return outcomeIds(n).includes(outcome) ? n : undefined;
    const { [outcome]: _gone, ...rest } = n.on;
    return { ...n, on: rest as RobotNode['on'] };
  },
  validate(n, ctx) {
    const spec = robotActionSpec(n.skill);
    if (!spec || !capabilitySpec(n.skill)) {
      if (n.skill) ctx.report('unknown_skill', `unknown skill '${n.skill}'`, ['skill']);
      return;
    }
    ctx.locationTerm(n.location, ['location']);
    for (const [name, source] of Object.entries(n.inputs)) {
      const input = spec.inputs[name];
      if (!input)
        ctx.report(
          'unknown_input',
          `skill '${n.skill}' has no input '${name}' (it has ${Object.keys(spec.inputs).join(', ') || 'none besides location'})`,
          ['inputs', name],
        );
      else ctx.expression(source, ['inputs', name], INPUT_EXPR_TYPE[input.type]);
    }
    for (const [name, input] of Object.entries(spec.inputs)) {
      if (input.required && !n.inputs[name])
        ctx.report('missing_input', `skill '${n.skill}' needs input '${name}' (${input.description})`, ['inputs']);
    }
    for (const outcome of Object.keys(n.on)) {
      if (!spec.outcomes.includes(outcome))
        ctx.report(
          'unknown_outcome',
          `skill '${n.skill}' has no outcome '${outcome}' (it has ${spec.outcomes.join(', ')})`,
          ['on', outcome],
        );
    }
    checkActedOn(n, ctx);
    checkRobotConcepts(n, ctx);
  },
  action: (n) => ({ skill: n.skill, location: n.location, ...(n.robots ? { robots: n.robots } : {}) }),
  step(n, ctx) {
    const spec = robotActionSpec(n.skill);
    if (!spec) return ctx.abort('unknown_skill', `unknown skill '${n.skill}'`);
    const location = ctx.resolveLocation(n.location);
    const inputs: Record<string, PropertyValue> = {};
    for (const [name, source] of Object.entries(n.inputs)) inputs[name] = ctx.property(source, `input ${name}`);
    const robot = ctx.segmentRobot();
    // A robot acting at a place is there (stationary robots never move; mobile ones moved).
    if (ctx.kb.getProperty(robot, 'location') === undefined) ctx.kb.setProperty(robot, 'location', location);
    const key = ctx.actionKey();
    const happened = ctx.replayedOutcome(key);
    const failed = happened !== undefined && happened !== 'success';
    if (!failed) {
      const effect = spec.effect({ kb: ctx.kb, robot, location, inputs });
      if (!effect.ok) ctx.abort(effect.code, `${n.skill} at ${location}: ${effect.message}`);
      else ctx.kb.applyChanges(effect.changes);
    }
    ctx.recordAction({
      key,
      skill: n.skill,
      location,
      inputs,
      ...(n.retry !== undefined ? { retry: n.retry } : {}),
      ...(n.timeout !== undefined ? { timeout: n.timeout } : {}),
      ...(n.robots !== undefined ? { robots: n.robots } : {}),
      ...(failed ? { outcome: happened } : {}),
    });
    if (failed) {
      // The model's transition for what happened; `error` catches any outcome it does not name.
      const next = n.on[happened] ?? n.on['error'];
      if (!next)
        return ctx.abort(
          'unhandled_outcome',
          `${n.skill} at ${location} ended with '${happened}', and the task has no transition for it`,
        );
      return ctx.goTo(next);
    }
    return ctx.goTo(n.on['success']!);
  },
  palette: {
    label: localized('Robot action', 'Roboteraktion'),
    help: localized(
      'One skill of one robot at a location, e.g. grab the object at the workplace. Each outcome can lead elsewhere.',
      'Eine Fähigkeit eines Roboters an einem Ort, z. B. das Objekt am Arbeitsplatz greifen. Jedes Ergebnis kann woanders hinführen.',
    ),
    category: 'robot',
    icon: 'robot',
    colour: '#1565c0',
  },
  fields: (n) => [
    ...COMMON_FIELDS,
    {
      type: 'skill',
      path: ['skill'],
      filePath: ['skill'],
      label: localized('Skill', 'Fähigkeit'),
      help: localized('What the robot does', 'Was der Roboter tut'),
      required: true,
    },
    {
      type: 'location-term',
      path: ['location'],
      filePath: ['location'],
      label: localized('Location', 'Ort'),
      help: localized(
        'Where it happens: a location, or $variable to let the planner choose',
        'Wo es geschieht: ein Ort, oder $Variable, damit die Planung ihn wählt',
      ),
      required: true,
    },
    {
      type: 'skill-inputs',
      skill: n.skill,
      inputs: skillInfo(n.skill)?.inputs ?? [],
      path: ['inputs'],
      filePath: ['inputs'],
      label: localized('Inputs', 'Eingaben'),
      help: localized('What the skill acts on, as expressions', 'Worauf die Fähigkeit wirkt, als Ausdrücke'),
      required: false,
    },
    {
      type: 'number',
      integer: true,
      min: 0,
      max: 100,
      path: ['retry'],
      filePath: ['retry'],
      label: localized('Retries', 'Wiederholungen'),
      help: localized(
        'How often the robot tries again before the outcome counts',
        'Wie oft der Roboter es erneut versucht, bevor das Ergebnis zählt',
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
      help: localized('Seconds before the action is given up', 'Sekunden, bis die Aktion aufgegeben wird'),
      required: false,
    },
    {
      type: 'concepts',
      path: ['robots'],
      filePath: ['robots'],
      label: localized('Only robots', 'Nur Roboter'),
      help: localized(
        'Robot concepts of which the robot must be one, e.g. stationary grabbers; empty: any robot that can',
        'Roboterkonzepte, von denen der Roboter eines sein muss, z. B. stationäre Greifer; leer: jeder Roboter, der es kann',
      ),
      required: false,
    },
  ],
  create: (id: NodeId, options = {}) => ({
    id,
    type: 'robot',
    skill: capability(options.skill ?? 'move'),
    location: '',
    inputs: {},
    on: { success: UNCONNECTED },
    ...(options.position ? { position: options.position } : {}),
  }),
};
