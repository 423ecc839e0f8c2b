import { z } from 'zod';
import { NODE_KIND_LIST, type NODE_KINDS } from './kinds/index.ts';
import type { NodeType } from './model.ts';

/**
 * Shape of a task file `models/<scenario>/tasks/<id>.yaml`, published as JSON Schema
 * (`models/schema/task.schema.json`). Node ids are readable names; transitions name node ids.
 * Each node kind declares its own shape (`./kinds/`); this is their union.
 */
export { parameterSchema } from './kinds/entry.ts';

type KindSchema = (typeof NODE_KINDS)[NodeType]['schema'];

/** One node of a task file, any kind (discriminated by `type`). */
export const taskNodeSchema = z.discriminatedUnion(
  'type',
  NODE_KIND_LIST.map((k) => k.schema) as unknown as [KindSchema, ...KindSchema[]],
);

/** A whole task file. */
export const taskFileSchema = z
  .object({
    id: z.string().regex(/^[A-Za-z_][A-Za-z0-9_]*$/, 'a task id is a letter or _ followed by letters, digits or _'),
    description: z.string().optional(),
    nodes: z.record(z.string().min(1), taskNodeSchema),
  })
  .strict()
  .describe('A task graph (thesis §4.5)');

/** A node as written in a task file. */
export type TaskFileNode = z.output<KindSchema>;

/** A task file's data, as parsed from YAML or sent over the wire. */
export interface TaskFile {
  readonly id: string;
  readonly description?: string;
  readonly nodes: Readonly<Record<string, TaskFileNode>>;
}
