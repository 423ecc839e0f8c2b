import { CAPABILITIES, MODEL_FILE_SCHEMAS, modelJsonSchema, NODE_TYPES, robotActionSpec, type KnowledgeBase } from '@skillflow/core';

/** One skill as the editor's forms need it: its inputs, its outcomes and what an object must be. */
export interface SkillEntry {
  readonly skill: string;
  readonly description: string;
  /** The concept a robot inherits to have the skill. */
  readonly skillConcept: string;
  /** The capability concept an object needs for the skill to apply to it; null when it acts on the robot itself. */
  readonly objectConcept: string | null;
  /** Inputs besides `location` (which every robot node has). */
  readonly inputs: readonly { readonly name: string; readonly type: string; readonly required: boolean; readonly description: string }[];
  /** Outcomes of the action; the first is success, the others are transitions under `on:`. */
  readonly outcomes: readonly string[];
  /** Robots of the scenario that offer it, and where. */
  readonly offeredBy: readonly { readonly robot: string; readonly locations: readonly string[] }[];
}

/** Everything the editor builds its palette and forms from. */
export interface Catalogue {
  readonly skills: readonly SkillEntry[];
  readonly kinds: readonly { readonly type: string; readonly schema: unknown }[];
  /** JSON Schema of every model file, by kind (`task`, `concepts`, …). */
  readonly schemas: Readonly<Record<string, unknown>>;
}

export function buildCatalogue(kb: KnowledgeBase): Catalogue {
  const skills = CAPABILITIES.map((c): SkillEntry => {
    const spec = robotActionSpec(c.capability);
    return {
      skill: c.capability,
      description: c.description,
      skillConcept: c.skillConcept,
      objectConcept: c.entityConcept,
      inputs: Object.entries(spec?.inputs ?? {}).map(([name, i]) => ({ name, type: i.type, required: i.required, description: i.description })),
      outcomes: spec?.outcomes ?? ['success', 'error'],
      offeredBy: [...kb.getRobots()].flatMap((r) => {
        const s = [...r.skillset.values()].find((x) => x.capability === c.capability);
        return s ? [{ robot: r.id as string, locations: [...s.locations].map(String) }] : [];
      }),
    };
  });
  return { skills, ...staticParts() };
}

let cached: Pick<Catalogue, 'kinds' | 'schemas'> | undefined;

/** The schemas do not change while the server runs; the fleet (who offers which skill) does. */
function staticParts(): Pick<Catalogue, 'kinds' | 'schemas'> {
  if (cached) return cached;
  const schemas = Object.fromEntries(Object.keys(MODEL_FILE_SCHEMAS).map((k) => [k, modelJsonSchema(k as keyof typeof MODEL_FILE_SCHEMAS)]));
  // Until the node-kind registry describes each kind, its part of the task file schema does.
  const nodeSchemas = (schemas['task'] as { properties?: { nodes?: { additionalProperties?: { oneOf?: { properties?: { type?: { const?: string } } }[] } } } }).properties?.nodes?.additionalProperties?.oneOf ?? [];
  const kinds = NODE_TYPES.map((type) => ({ type: type as string, schema: nodeSchemas.find((s) => s.properties?.type?.const === type) ?? null }));
  cached = { kinds, schemas };
  return cached;
}
