import { z } from 'zod';

/**
 * Shape of a task file `models/<scenario>/tasks/<id>.yaml`, published as JSON Schema
 * (`models/schema/task.schema.json`). Node ids are readable names; transitions name node ids.
 */
const nodeRef = z.string().min(1).describe('Id of the node to go to');
const expression = z.string().min(1).describe('Expression in the safe expression language');
const locationTerm = z.string().min(1).describe('A location id, or $variable (an unassigned one stays open for the planner)');
const template = z.string().describe('Text with {expression} placeholders');
const common = {
  label: z.string().optional().describe('Title shown in the editor'),
  description: z.string().optional(),
  position: z.object({ x: z.number(), y: z.number() }).strict().optional().describe('Editor layout'),
};

export const parameterSchema = z
  .object({
    label: z.string().min(1).optional().describe('How the dialogue asks for it ("Which object?"); defaults to the name'),
    type: z.enum(['object', 'location', 'enum', 'number', 'string']),
    concepts: z.array(z.string().min(1)).optional().describe('Concepts an object argument must all be'),
    values: z.array(z.string().min(1)).optional().describe('Allowed values of an enum parameter'),
    optional: z.boolean().optional(),
  })
  .strict();

const entry = z
  .object({
    type: z.literal('entry'),
    ...common,
    callable: z.boolean().optional().describe('Whether workers can ask for it by voice'),
    parameters: z.record(z.string().regex(/^[A-Za-z_][A-Za-z0-9_]*$/), parameterSchema).optional(),
    sentences: z.record(z.string().min(2), z.array(z.string().min(1))).optional().describe('Annotated NLU sentences per language; {parameter} placeholders'),
    next: nodeRef,
  })
  .strict();

const end = z.object({ type: z.literal('end'), ...common }).strict();

const robot = z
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


const step = z.union([
  z.object({ set: z.string().min(1), value: expression }).strict(),
  z.object({ increment: z.string().min(1), by: expression.optional() }).strict(),
  z
    .object({
      find: z.string().min(1).describe('Variable that receives the instance'),
      concepts: z.array(z.string().min(1)).min(1),
      where: z.record(z.string(), expression).optional(),
      nearest_to: expression.optional(),
    })
    .strict(),
  z.object({ write: z.string().min(1).describe('Property name'), of: expression, value: expression }).strict(),
]);

const computation = z
  .object({
    type: z.literal('computation'),
    ...common,
    steps: z.array(step).min(1),
    next: nodeRef,
    not_found: nodeRef.optional().describe('Where to go when a find step finds nothing'),
  })
  .strict();

const ifNode = z.object({ type: z.literal('if'), ...common, condition: expression, then: nodeRef, else: nodeRef }).strict();
const branches = z.array(nodeRef).min(1).describe('First node of each branch');
const call = z
  .object({
    type: z.literal('call'),
    ...common,
    task: z.string().min(1),
    args: z.record(z.string(), expression).optional(),
    next: nodeRef,
    on_error: nodeRef.optional().describe('Where to go when the subtask raises an exception'),
  })
  .strict();

export const taskNodeSchema = z.discriminatedUnion('type', [
  entry,
  end,
  robot,
  z.object({ type: z.literal('turnover'), ...common, next: nodeRef }).strict(),
  z.object({ type: z.literal('interaction'), ...common, say: template, next: nodeRef }).strict(),
  computation,
  ifNode,
  z.object({ type: z.literal('selector'), ...common, branches, next: nodeRef.describe('Where every branch continues') }).strict(),
  z.object({ type: z.literal('parallel'), ...common, branches, next: nodeRef.describe('Where all branches synchronise') }).strict(),
  call,
  z.object({ type: z.literal('exception'), ...common, message: template }).strict(),
  z.object({ type: z.literal('log'), ...common, message: template, level: z.enum(['info', 'warn', 'error']).optional(), next: nodeRef }).strict(),
]);

export const taskFileSchema = z
  .object({
    id: z.string().regex(/^[A-Za-z_][A-Za-z0-9_]*$/, 'a task id is a letter or _ followed by letters, digits or _'),
    description: z.string().optional(),
    nodes: z.record(z.string().min(1), taskNodeSchema),
  })
  .strict()
  .describe('A task graph (thesis §4.5)');

export type TaskFile = z.infer<typeof taskFileSchema>;
export type TaskFileNode = z.infer<typeof taskNodeSchema>;
