import { z } from 'zod';
import { taskFileSchema } from '../task/schema.ts';
import { plannerConfigSchema } from '../plan/config.ts';

/**
 * The shape of every model file, as zod schemas: the loader validates against them, and
 * `npm run schemas` publishes them as JSON Schema (`models/schema/*.schema.json`) so that editors
 * validate the YAML while it is typed. Semantics (unknown parents, cycles) are checked afterwards.
 */

type Json = null | boolean | number | string | Json[] | { [k: string]: Json };
export const propertyValue: z.ZodType<Json> = z.lazy(() =>
  z.union([z.null(), z.boolean(), z.number(), z.string(), z.array(propertyValue), z.record(z.string(), propertyValue)]),
);

const conceptName = z
  .string()
  .regex(/^[A-Za-z_][A-Za-z0-9_]*$/, 'a concept name is a letter or _ followed by letters, digits or _')
  .describe('Name of a concept (TBox)');
const propertyName = z.string().min(1).describe('Property name; `Concept.property` addresses the slot of one origin');
const properties = z.record(propertyName, propertyValue);
const synonyms = z.array(z.string().min(1)).describe('Other words a worker may use for it (NLU synonyms)');
const languageTag = z
  .string()
  .regex(/^[a-z]{2,3}(-[A-Za-z0-9]{1,8})*$/, 'a language tag such as en, de or de-AT')
  .describe('Language tag (BCP 47): en, de, de-AT …');
/** One name for every language, or one per language (`{en: Ball 1, de: Kugel 1}`). */
const localizedName = z
  .union([z.string().min(1), z.record(languageTag, z.string().min(1))])
  .describe('Display name; a plain name for every language, or a name per language ({en: Ball 1, de: Kugel 1})');
/** One list for every language, or a list per language (`{de: [schwarze Kugel 1]}`). */
const localizedSynonyms = z
  .union([synonyms, z.record(languageTag, synonyms)])
  .describe(
    'Other words a worker may use for it (NLU synonyms): one list for every language, or a list per language ({en: [...], de: [...]})',
  );

export const conceptSchema = z
  .object({
    parents: z.array(conceptName).optional().describe('Parent concepts, in lookup order'),
    properties: properties.optional().describe('Declared properties; null = declared without a value'),
    override: properties.optional().describe('New values for inherited properties'),
    synonyms: synonyms.optional(),
    description: z.string().optional(),
  })
  .strict();

export const conceptsFileSchema = z
  .record(conceptName, conceptSchema.nullable())
  .describe('concepts.yaml: the TBox (thesis Fig. 43, left)');

export const instanceSchema = z
  .object({
    concepts: z.array(conceptName).min(1).describe('Concepts this instance is of'),
    properties: properties.optional().describe('Values, including properties no concept declares'),
    name: localizedName.optional().describe('Display name, per language or for all; defaults to the id'),
    synonyms: localizedSynonyms.optional(),
  })
  .strict();

export const instancesFileSchema = z
  .record(z.string().min(1), instanceSchema)
  .describe('instances.yaml: the ABox (thesis Fig. 43, right)');

export const locationSchema = z
  .object({
    name: localizedName.optional(),
    number: z.number().int().optional().describe('Number on the floor plan'),
    position: z.tuple([z.number(), z.number()]).optional().describe('x, y in metres'),
    zones: z.array(z.string().min(1)).optional().describe('Named areas this location belongs to'),
    synonyms: localizedSynonyms.optional(),
  })
  .strict();

export const locationsFileSchema = z
  .record(z.string().min(1), locationSchema)
  .describe('locations.yaml: the places of the floor plan');

const locationList = z
  .array(z.string().min(1))
  .describe('Location ids; `@zone` stands for every location of a zone, `*` for all locations');

export const robotSchema = z
  .object({
    concepts: z.array(conceptName).min(1).describe('Robot concepts; skills come from the skill concepts they inherit'),
    location: z.string().min(1).describe('Current location'),
    locations: locationList.optional().describe('Where every skill can be used, unless `skills` says otherwise'),
    skills: z.record(z.string(), locationList).optional().describe('Per capability, where the robot can use it'),
    properties: properties.optional().describe('Further properties (payload, gripper, speed …)'),
    name: z.string().min(1).optional(),
    synonyms: synonyms.optional(),
  })
  .strict();

export const robotsFileSchema = z
  .record(z.string().min(1), robotSchema)
  .describe('robots.yaml: the fleet, with skillsets');

const wordList = z.union([z.string().min(1), z.array(z.string().min(1)).min(1)]);
export const vocabularyFileSchema = z
  .object({
    values: z
      .record(z.string().min(1), z.record(languageTag, wordList))
      .optional()
      .describe(
        'Enum values → per language the words a worker says for them; the first word is the one the dialogue speaks ({left: {en: left, de: [links, linke Seite]}})',
      ),
    labels: z
      .record(z.string().min(1), z.record(languageTag, z.string().min(1)))
      .optional()
      .describe(
        'Parameter labels as the task models write them → per language the spoken label ({housing: {de: Gehäuse}})',
      ),
    tasks: z
      .record(
        z.string().min(1),
        z
          .object({
            will: z
              .record(languageTag, wordList)
              .optional()
              .describe(
                "What the dialogue will do, per language, with {parameter} placeholders ({en: 'paint {part} {colour}', de: '{part} {colour} lackieren'}); of several phrases the first whose placeholders all have values is spoken",
              ),
            done: z
              .record(languageTag, wordList)
              .optional()
              .describe("What has been done, per language ({en: '{part} is {colour} now'})"),
            say: z
              .record(z.string().min(1), z.record(languageTag, z.string().min(1)))
              .optional()
              .describe(
                'The texts of the task\'s interaction and exception nodes, by node id, in further languages, with the same {expression} placeholders as the node ({tell: {de: "{part} ist fertig."}})',
              ),
          })
          .strict(),
      )
      .optional()
      .describe('Task ids → how the dialogue speaks about each task, and its texts in further languages'),
  })
  .strict()
  .describe("vocabulary.yaml: the scenario's words per language for enum values, parameter labels and tasks");

export type ConceptsFile = z.infer<typeof conceptsFileSchema>;
export type InstancesFile = z.infer<typeof instancesFileSchema>;
export type LocationsFile = z.infer<typeof locationsFileSchema>;
export type RobotsFile = z.infer<typeof robotsFileSchema>;
export type VocabularyFile = z.infer<typeof vocabularyFileSchema>;

/** Every published schema, by the file name it describes. */
export const MODEL_FILE_SCHEMAS = {
  concepts: conceptsFileSchema,
  instances: instancesFileSchema,
  locations: locationsFileSchema,
  robots: robotsFileSchema,
  vocabulary: vocabularyFileSchema,
  task: taskFileSchema,
  planner: plannerConfigSchema,
} as const;

/** JSON Schema of a model file, for editors (`# yaml-language-server: $schema=…`). */
export function modelJsonSchema(kind: keyof typeof MODEL_FILE_SCHEMAS): unknown {
  return z.toJSONSchema(MODEL_FILE_SCHEMAS[kind], { target: 'draft-2020-12', io: 'input' });
}
