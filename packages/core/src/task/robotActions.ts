import { capabilitySpec } from '../capabilities.ts';
import type { Capability } from '../ids.ts';
import type { KbChange, KnowledgeBase } from '../kb/knowledgeBase.ts';
import type { PropertyValue } from '../kb/values.ts';
import { localized, type LocalizedText } from '../localized.ts';

/** Kinds of robot-node inputs; the location input is common to all nodes and not listed here. */
export type ActionInputType = 'object' | 'location' | 'string' | 'number' | 'colour';

export interface ActionInputSpec {
  readonly type: ActionInputType;
  readonly required: boolean;
  readonly description: string;
  /** Name of the input for planners (inspector). */
  readonly label: LocalizedText;
  /** `description` for planners, in their language. */
  readonly help: LocalizedText;
}

/** What a robot action needs to compute its effect on the KB. */
export interface ActionContext {
  readonly kb: KnowledgeBase;
  /** The robot doing it: a fleet robot in execution, a stand-in per robot segment in simulation. */
  readonly robot: string;
  /** Where it happens: a location id, or a still-open `$variable` in simulation. */
  readonly location: string;
  readonly inputs: Readonly<Record<string, PropertyValue>>;
}

export type EffectResult = { readonly ok: true; readonly changes: readonly KbChange[] } | { readonly ok: false; readonly code: string; readonly message: string };

/**
 * The typed schema of a robot node per skill (thesis §4.5.2, Fig. 53): its inputs besides the
 * location, its outcomes (the first is success), and its effect on the KB when it succeeds,
 * applied alike in simulation and in execution.
 */
export interface RobotActionSpec {
  readonly capability: Capability;
  readonly inputs: Readonly<Record<string, ActionInputSpec>>;
  readonly outcomes: readonly string[];
  /** Checks preconditions and computes the changes; never mutates `ctx.kb`. */
  effect(ctx: ActionContext): EffectResult;
}

const input = (type: ActionInputType, required: boolean, label: [en: string, de: string], help: [en: string, de: string]): ActionInputSpec => ({
  type,
  required,
  description: help[0],
  label: localized(...label),
  help: localized(...help),
});
const object = (): ActionInputSpec => input('object', true, ['Object', 'Objekt'], ['the object to act on', 'das Objekt, an dem gearbeitet wird']);
const okChanges = (changes: KbChange[]): EffectResult => ({ ok: true, changes });
const set = (kb: KnowledgeBase, instance: string, property: string, after: PropertyValue): KbChange => {
  const inst = kb.getInstance(instance);
  return {
    type: 'property_set',
    instance: instance as never,
    property,
    before: inst && Object.hasOwn(inst.properties, property) ? inst.properties[property] : undefined,
    after,
  };
};

/**
 * Where an instance is, following carriers (an object on a robot is where the robot is); `$var`
 * when that is a still-open location variable. Undefined when nobody knows.
 */
export function whereIs(kb: KnowledgeBase, id: string): string | undefined {
  let current = id;
  for (let hop = 0; hop < 16; hop++) {
    if (current.startsWith('$') || kb.getLocation(current)) return current;
    const value = kb.getProperty(current, 'location');
    if (typeof value !== 'string') return undefined;
    current = value;
  }
  return undefined;
}

/** The skill's own precondition shared by all object actions: the object exists, is manipulable this way and is there. */
function objectAt(ctx: ActionContext, capability: string, needPresence: boolean): EffectResult | string {
  const id = ctx.inputs['object'];
  if (typeof id !== 'string' || !ctx.kb.getInstance(id)) return { ok: false, code: 'unknown_object', message: `${capability}: no object '${String(id)}' in the knowledge base` };
  const needed = capabilitySpec(capability)?.entityConcept;
  if (needed && !ctx.kb.isA(id, needed)) {
    return { ok: false, code: 'not_manipulable', message: `'${id}' is not a ${needed}, so it cannot be ${pastTense(capability)}` };
  }
  if (needPresence) {
    const at = whereIs(ctx.kb, id);
    if (at !== undefined && at !== ctx.location && !(at === ctx.robot)) {
      return { ok: false, code: 'object_not_there', message: `'${id}' is at ${at}, not at ${ctx.location}` };
    }
  }
  return id;
}

function pastTense(capability: string): string {
  const irregular: Record<string, string> = { grab: 'grabbed', cut: 'cut', store: 'stored', place: 'placed', engrave: 'engraved', glue: 'glued', magnetize: 'magnetized' };
  return irregular[capability] ?? `${capability}ed`;
}

function objectAction(capability: string, effect: (ctx: ActionContext, id: string) => KbChange[], extraInputs: Record<string, ActionInputSpec> = {}, outcomes = ['success', 'error'], needPresence = true): RobotActionSpec {
  return {
    capability: capability as Capability,
    inputs: { object: object(), ...extraInputs },
    outcomes,
    effect(ctx) {
      const id = objectAt(ctx, capability, needPresence);
      return typeof id === 'string' ? okChanges(effect(ctx, id)) : id;
    },
  };
}

const attach = (ctx: ActionContext, id: string): KbChange[] => {
  const to = ctx.inputs['to'];
  return typeof to === 'string' ? [set(ctx.kb, id, 'attached_to', to), set(ctx.kb, id, 'location', ctx.location)] : [set(ctx.kb, id, 'location', ctx.location)];
};

const SPECS: readonly RobotActionSpec[] = [
  {
    capability: 'move' as Capability,
    inputs: {},
    outcomes: ['success', 'navigation_error', 'error'],
    // Objects the robot carries reference it as their location, so they move along for free.
    effect: (ctx) => okChanges([set(ctx.kb, ctx.robot, 'location', ctx.location)]),
  },
  // Grab picks up what lies at the location; from a carrier standing there it unloads onto the
  // location instead — the thesis's "move object from A to B" ends with (grab, {B}) (§4.2.2, §7.4).
  objectAction(
    'grab',
    (ctx, id) => {
      const current = ctx.kb.getProperty(id, 'location');
      const lying = typeof current === 'string' && (current.startsWith('$') || !!ctx.kb.getLocation(current));
      return [set(ctx.kb, id, 'location', lying ? ctx.robot : ctx.location)];
    },
    {},
    ['success', 'not_found', 'error'],
  ),
  objectAction('store', (ctx, id) => [set(ctx.kb, id, 'location', ctx.robot)]),
  objectAction('place', (ctx, id) => [set(ctx.kb, id, 'location', ctx.location)]),
  objectAction('paint', (ctx, id) => [set(ctx.kb, id, 'colour', ctx.inputs['colour'] ?? null)], {
    colour: input('colour', true, ['Colour', 'Farbe'], ['the colour to paint', 'die Farbe, in der lackiert wird']),
  }),
  objectAction('glue', attach, { to: input('object', false, ['Glue to', 'Kleben an'], ['the part to glue it to', 'das Teil, an das es geklebt wird']) }),
  objectAction('screw', attach, { to: input('object', false, ['Screw to', 'Schrauben an'], ['the part to screw it to', 'das Teil, an das es geschraubt wird']) }),
  objectAction('inspect', () => [], { for: input('string', false, ['Inspect for', 'Prüfen auf'], ['what to inspect for, e.g. scratches', 'worauf geprüft wird, z. B. Kratzer']) }, ['success', 'defect', 'error']),
  objectAction('magnetize', (ctx, id) => [set(ctx.kb, id, 'location', ctx.robot)]),
  objectAction('press', () => []),
  objectAction('drill', () => []),
  objectAction('cut', () => []),
  objectAction('engrave', (ctx, id) => [set(ctx.kb, id, 'engraving', ctx.inputs['text'] ?? null)], {
    text: input('string', true, ['Text', 'Text'], ['the text to engrave', 'der Text, der graviert wird']),
  }),
];

const BY_CAPABILITY = new Map<string, RobotActionSpec>(SPECS.map((s) => [s.capability, s]));

export function robotActionSpec(capability: string): RobotActionSpec | undefined {
  return BY_CAPABILITY.get(capability);
}

export const ROBOT_ACTION_SPECS: readonly RobotActionSpec[] = SPECS;
