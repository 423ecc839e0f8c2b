import {
  createNode,
  MODEL_FILE_SCHEMAS,
  modelJsonSchema,
  NODE_KIND_LIST,
  skillCatalogue,
  type FieldDescriptor,
  type KnowledgeBase,
  type NodePalette,
  type SkillInfo,
} from '@skillflow/core';

/** One skill as the editor's forms need it (core's `SkillInfo`), and who in the fleet offers it where. */
export interface SkillEntry extends SkillInfo {
  readonly offeredBy: readonly { readonly robot: string; readonly locations: readonly string[] }[];
}

/** A node kind as the palette and the inspector need it. */
export interface KindEntry {
  readonly type: string;
  readonly palette: NodePalette;
  /** The inspector fields of a new node of the kind (a robot node's inputs follow its skill: see `skills`). */
  readonly fields: readonly FieldDescriptor[];
  /** Its part of the task file schema. */
  readonly schema: unknown;
}

/** Everything the editor builds its palette and forms from. */
export interface Catalogue {
  readonly skills: readonly SkillEntry[];
  readonly kinds: readonly KindEntry[];
  /** JSON Schema of every model file, by kind (`task`, `concepts`, …). */
  readonly schemas: Readonly<Record<string, unknown>>;
}

export function buildCatalogue(kb: KnowledgeBase): Catalogue {
  const skills = skillCatalogue().map(
    (s): SkillEntry => ({
      ...s,
      offeredBy: [...kb.getRobots()].flatMap((r) => {
        const offered = [...r.skillset.values()].find((x) => x.capability === s.skill);
        return offered ? [{ robot: r.id as string, locations: [...offered.locations].map(String) }] : [];
      }),
    }),
  );
  return { skills, ...staticParts() };
}

let cached: Pick<Catalogue, 'kinds' | 'schemas'> | undefined;

/** The kinds and schemas do not change while the server runs; the fleet (who offers which skill) does. */
function staticParts(): Pick<Catalogue, 'kinds' | 'schemas'> {
  if (cached) return cached;
  const schemas = Object.fromEntries(
    Object.keys(MODEL_FILE_SCHEMAS).map((k) => [k, modelJsonSchema(k as keyof typeof MODEL_FILE_SCHEMAS)]),
  );
  const nodeSchemas =
    (
      schemas['task'] as {
        properties?: {
          nodes?: { additionalProperties?: { oneOf?: { properties?: { type?: { const?: string } } }[] } };
        };
      }
    ).properties?.nodes?.additionalProperties?.oneOf ?? [];
  const kinds = NODE_KIND_LIST.map(
    (k): KindEntry => ({
      type: k.type,
      palette: k.palette,
      fields: k.fields(createNode(k.type, 'node')),
      schema: nodeSchemas.find((s) => s.properties?.type?.const === k.type) ?? null,
    }),
  );
  cached = { kinds, schemas };
  return cached;
}
