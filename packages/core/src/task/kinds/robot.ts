import { z } from 'zod';
import { capabilitySpec } from '../../capabilities.ts';
import { capability } from '../../ids.ts';
import type { PropertyValue } from '../../kb/values.ts';
import { localized } from '../../localized.ts';
import type { NodeId, RobotNode } from '../model.ts';
import { robotActionSpec } from '../robotActions.ts';
import { INPUT_EXPR_TYPE, outcomeLabel, skillInfo } from '../skillCatalogue.ts';
import { asNodeId, common, COMMON_FIELDS, expression, handle, locationTerm, nodeRef, UNCONNECTED } from './shared.ts';
import type { NodeHandle, NodeKind } from './types.ts';

const schema = z
  .object({
    type: z.literal('robot'),
    ...common,
    skill: z.string().min(1).describe('Capability: move, grab, store, place, paint, glue, inspect, …'),
    location: locationTerm,
    inputs: z.record(z.string(), expression).optional(),
    next: nodeRef.describe('Where to go on success'),
    on: z.record(z.string(), nodeRef).optional().describe('Transitions for the other outcomes (navigation_error, error, defect, …)'),
    retry: z.number().int().min(0).max(100).optional(),
    timeout: z.number().positive().optional().describe('Seconds'),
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
    on: { success: asNodeId(n.next), ...Object.fromEntries(Object.entries(n.on ?? {}).map(([k, v]) => [k, asNodeId(v)])) },
    ...(n.retry !== undefined ? { retry: n.retry } : {}),
    ...(n.timeout !== undefined ? { timeout: n.timeout } : {}),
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
    };
  },
  handles: (n) =>
    outcomeIds(n).map((id): NodeHandle => handle(id, outcomeLabel(id), id === 'success' ? 'flow' : 'error', id === 'success' ? ['next'] : ['on', id], n.on[id] || undefined, id === 'success')),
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
      if (!input) ctx.report('unknown_input', `skill '${n.skill}' has no input '${name}' (it has ${Object.keys(spec.inputs).join(', ') || 'none besides location'})`, ['inputs', name]);
      else ctx.expression(source, ['inputs', name], INPUT_EXPR_TYPE[input.type]);
    }
    for (const [name, input] of Object.entries(spec.inputs)) {
      if (input.required && !n.inputs[name]) ctx.report('missing_input', `skill '${n.skill}' needs input '${name}' (${input.description})`, ['inputs']);
    }
    for (const outcome of Object.keys(n.on)) {
      if (!spec.outcomes.includes(outcome)) ctx.report('unknown_outcome', `skill '${n.skill}' has no outcome '${outcome}' (it has ${spec.outcomes.join(', ')})`, ['on', outcome]);
    }
  },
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
      ...(failed ? { outcome: happened } : {}),
    });
    if (failed) {
      // The model's transition for what happened; `error` catches any outcome it does not name.
      const next = n.on[happened] ?? n.on['error'];
      if (!next) return ctx.abort('unhandled_outcome', `${n.skill} at ${location} ended with '${happened}', and the task has no transition for it`);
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
    { type: 'skill', path: ['skill'], filePath: ['skill'], label: localized('Skill', 'Fähigkeit'), help: localized('What the robot does', 'Was der Roboter tut'), required: true },
    {
      type: 'location-term',
      path: ['location'],
      filePath: ['location'],
      label: localized('Location', 'Ort'),
      help: localized('Where it happens: a location, or $variable to let the planner choose', 'Wo es geschieht: ein Ort, oder $Variable, damit die Planung ihn wählt'),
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
      help: localized('How often the robot tries again before the outcome counts', 'Wie oft der Roboter es erneut versucht, bevor das Ergebnis zählt'),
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
