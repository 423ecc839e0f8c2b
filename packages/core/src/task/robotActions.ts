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
  /** Its name in the robot protocol when that differs (inspect's `for` is VDA 5050's `criteria`). */
  readonly protocolName?: string;
}

/**
 * Limits of the robot the model-based feasibility check applies to a skill (thesis §6.3.1):
 * `payload`: the robot's `payload_kg` must be at least the object's `weight_kg`; `gripper`: an
 * object's `required_gripper` must be the robot's `gripper`. A robot or object without the
 * property is not limited by it.
 */
export type ActionLimit = 'payload' | 'gripper';

/** What a robot action needs to compute its effect on the KB. */
export interface ActionContext {
  readonly kb: KnowledgeBase;
  /** The robot doing it: a fleet robot in execution, a stand-in per robot segment in simulation. */
  readonly robot: string;
  /** Where it happens: a location id, or a still-open `$variable` in simulation. */
  readonly location: string;
  readonly inputs: Readonly<Record<string, PropertyValue>>;
}

export type EffectResult =
  | { readonly ok: true; readonly changes: readonly KbChange[] }
  | { readonly ok: false; readonly code: string; readonly message: string };

/**
 * The typed schema of a robot node per skill (thesis §4.5.2, Fig. 53): its inputs besides the
 * location, its outcomes (the first is success), and its effect on the KB when it succeeds,
 * applied alike in simulation and in execution.
 */
export interface RobotActionSpec {
  readonly capability: Capability;
  readonly inputs: Readonly<Record<string, ActionInputSpec>>;
  readonly outcomes: readonly string[];
  /** The robot limits checked before it is planned (see {@link ActionLimit}). */
  readonly limits: readonly ActionLimit[];
  /** What it changes in the knowledge base when it succeeds, for planners (the docs). */
  readonly effectText: string;
  /** Checks preconditions and computes the changes; never mutates `ctx.kb`. */
  effect(ctx: ActionContext): EffectResult;
}

const input = (
  type: ActionInputType,
  required: boolean,
  label: [en: string, de: string],
  help: [en: string, de: string],
  protocolName?: string,
): ActionInputSpec => ({
  type,
  required,
  description: help[0],
  label: localized(...label),
  help: localized(...help),
  ...(protocolName ? { protocolName } : {}),
});
const object = (): ActionInputSpec =>
  input('object', true, ['Object', 'Objekt'], ['the object to act on', 'das Objekt, an dem gearbeitet wird']);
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
  const id = ctx.inputs[OBJECT_INPUT];
  if (typeof id !== 'string' || !ctx.kb.getInstance(id))
    return {
      ok: false,
      code: 'unknown_object',
      message: `${capability}: no object '${String(id)}' in the knowledge base`,
    };
  const needed = capabilitySpec(capability)?.entityConcept;
  if (needed && !ctx.kb.isA(id, needed)) {
    return {
      ok: false,
      code: 'not_manipulable',
      message: `'${id}' is not a ${needed}, so it cannot be ${pastTense(capability)}`,
    };
  }
  if (needPresence) {
    const at = whereIs(ctx.kb, id);
    if (at !== undefined && at !== ctx.location && !(at === ctx.robot)) {
      return { ok: false, code: 'object_not_there', message: `'${id}' is at ${at}, not at ${ctx.location}` };
    }
  }
  return id;
}

/** The input naming the object a skill acts on (the one that must be of the skill's capability concept). */
export const OBJECT_INPUT = 'object';

/** "pressed", "cut": how messages say that a skill was applied. */
export function pastTense(capability: string): string {
  const irregular: Record<string, string> = {
    grab: 'grabbed',
    cut: 'cut',
    store: 'stored',
    place: 'placed',
    engrave: 'engraved',
    glue: 'glued',
    magnetize: 'magnetized',
  };
  return irregular[capability] ?? `${capability}ed`;
}

interface ObjectActionOptions {
  readonly inputs?: Record<string, ActionInputSpec>;
  readonly outcomes?: string[];
  readonly limits?: ActionLimit[];
}

function objectAction(
  capability: string,
  effectText: string,
  effect: (ctx: ActionContext, id: string) => KbChange[],
  options: ObjectActionOptions = {},
): RobotActionSpec {
  return {
    capability: capability as Capability,
    inputs: { object: object(), ...options.inputs },
    outcomes: options.outcomes ?? ['success', 'error'],
    limits: options.limits ?? [],
    effectText,
    effect(ctx) {
      const id = objectAt(ctx, capability, true);
      return typeof id === 'string' ? okChanges(effect(ctx, id)) : id;
    },
  };
}

const attach = (ctx: ActionContext, id: string): KbChange[] => {
  const to = ctx.inputs['to'];
  return typeof to === 'string'
    ? [set(ctx.kb, id, 'attached_to', to), set(ctx.kb, id, 'location', ctx.location)]
    : [set(ctx.kb, id, 'location', ctx.location)];
};

const SPECS: readonly RobotActionSpec[] = [
  {
    capability: 'move' as Capability,
    inputs: {},
    outcomes: ['success', 'navigation_error', 'error'],
    limits: [],
    effectText: 'the robot is at the location; what it carries comes along',
    // Objects the robot carries reference it as their location, so they move along for free.
    effect: (ctx) => okChanges([set(ctx.kb, ctx.robot, 'location', ctx.location)]),
  },
  // Grab picks up what lies at the location; from a carrier standing there it unloads onto the
  // location instead — the thesis's "move object from A to B" ends with (grab, {B}) (§4.2.2, §7.4).
  objectAction(
    'grab',
    'an object lying at the location is then on the robot; an object on another robot standing there (a carrier) is put down at the location',
    (ctx, id) => {
      const current = ctx.kb.getProperty(id, 'location');
      const lying = typeof current === 'string' && (current.startsWith('$') || !!ctx.kb.getLocation(current));
      return [set(ctx.kb, id, 'location', lying ? ctx.robot : ctx.location)];
    },
    { outcomes: ['success', 'not_found', 'error'], limits: ['payload', 'gripper'] },
  ),
  objectAction(
    'store',
    'the object is on board the robot and travels with it',
    (ctx, id) => [set(ctx.kb, id, 'location', ctx.robot)],
    { limits: ['payload'] },
  ),
  objectAction('place', 'the object lies at the location', (ctx, id) => [set(ctx.kb, id, 'location', ctx.location)], {
    limits: ['payload'],
  }),
  objectAction(
    'paint',
    'the object has the colour (its `colour` property)',
    (ctx, id) => [set(ctx.kb, id, 'colour', ctx.inputs['colour'] ?? null)],
    {
      inputs: {
        colour: input('colour', true, ['Colour', 'Farbe'], ['the colour to paint', 'die Farbe, in der lackiert wird']),
      },
    },
  ),
  objectAction('glue', 'the object is `attached_to` the part given as `to`, at the location', attach, {
    inputs: {
      to: input(
        'object',
        false,
        ['Glue to', 'Kleben an'],
        ['the part to glue it to', 'das Teil, an das es geklebt wird'],
      ),
    },
  }),
  objectAction('screw', 'the object is `attached_to` the part given as `to`, at the location', attach, {
    inputs: {
      to: input(
        'object',
        false,
        ['Screw to', 'Schrauben an'],
        ['the part to screw it to', 'das Teil, an das es geschraubt wird'],
      ),
    },
  }),
  objectAction('inspect', 'nothing; the outcome `defect` says the object failed', () => [], {
    inputs: {
      for: input(
        'string',
        false,
        ['Inspect for', 'Prüfen auf'],
        ['what to inspect for, e.g. scratches', 'worauf geprüft wird, z. B. Kratzer'],
        'criteria',
      ),
    },
    outcomes: ['success', 'defect', 'error'],
  }),
  objectAction(
    'magnetize',
    'the object hangs on the robot (as after grab)',
    (ctx, id) => [set(ctx.kb, id, 'location', ctx.robot)],
    { limits: ['payload'] },
  ),
  objectAction('press', 'nothing the model records', () => []),
  objectAction('drill', 'nothing the model records', () => []),
  objectAction('cut', 'nothing the model records', () => []),
  objectAction(
    'engrave',
    'the object has the text as its `engraving` property',
    (ctx, id) => [set(ctx.kb, id, 'engraving', ctx.inputs['text'] ?? null)],
    {
      inputs: { text: input('string', true, ['Text', 'Text'], ['the text to engrave', 'der Text, der graviert wird']) },
    },
  ),
];

const BY_CAPABILITY = new Map<string, RobotActionSpec>(SPECS.map((s) => [s.capability, s]));

export function robotActionSpec(capability: string): RobotActionSpec | undefined {
  return BY_CAPABILITY.get(capability);
}

export const ROBOT_ACTION_SPECS: readonly RobotActionSpec[] = SPECS;
