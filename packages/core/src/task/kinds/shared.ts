import { z } from 'zod';
import { localized, type LocalizedText } from '../../localized.ts';
import type { NodeId } from '../model.ts';
import type { FieldDescriptor, FieldPath, HandleKind, NodeHandle } from './types.ts';

// Building blocks shared by the kind modules: file-schema atoms, handles, fields.

/** Schema atoms of task files, with the descriptions the published JSON Schema carries: a transition target. */
export const nodeRef = z.string().min(1).describe('Id of the node to go to');
/** An expression in the safe expression language. */
export const expression = z.string().min(1).describe('Expression in the safe expression language');
/** A location id or `$variable`. */
export const locationTerm = z
  .string()
  .min(1)
  .describe('A location id, or $variable (an unassigned one stays open for the planner)');
/** Speech or log text with `{expression}` placeholders. */
export const template = z.string().describe('Text with {expression} placeholders');
/** The branch list of selector and parallel nodes. */
export const branchList = z.array(nodeRef).min(1).describe('First node of each branch');
/** Fields every node may have. */
export const common = {
  label: z.string().optional().describe('Title shown in the editor'),
  description: z.string().optional(),
  position: z.object({ x: z.number(), y: z.number() }).strict().optional().describe('Editor layout'),
};

/** The target of a required transition that is not connected yet (a node fresh from the palette). */
export const UNCONNECTED = '' as NodeId;

/** A node id from file text (ids are the names planners write). */
export const asNodeId = (s: string): NodeId => s as NodeId;

/** A handle of a transition stored in one field. */
export function handle(
  id: string,
  label: LocalizedText,
  kind: HandleKind,
  path: FieldPath,
  target: NodeId | undefined,
  required: boolean,
  name = id,
): NodeHandle {
  return { id, name, label, kind, path, required, ...(target ? { target } : {}) };
}

/** The `next` handle most kinds have. */
export function nextHandle(
  target: NodeId,
  label: LocalizedText = localized('next', 'weiter'),
  kind: HandleKind = 'flow',
): NodeHandle {
  return handle('next', label, kind, ['next'], target, true);
}

/** Handles of a branch list (`branch:0` …) plus its "add branch" handle. */
export function branchHandles(branches: readonly NodeId[]): NodeHandle[] {
  return [
    ...branches.map(
      (target, i): NodeHandle => ({
        ...handle(
          `branch:${i}`,
          localized(`branch ${i + 1}`, `Zweig ${i + 1}`),
          'branch',
          ['branches', i],
          target,
          true,
          `branch ${i + 1}`,
        ),
        slot: true,
      }),
    ),
    {
      id: 'branch:new',
      name: 'new branch',
      label: localized('add branch', 'Zweig hinzufügen'),
      kind: 'branch',
      path: ['branches', branches.length],
      required: false,
      adds: true,
    },
  ];
}

/**
 * A branch list with one handle connected (`branch:new` appends; `insert` makes a new slot) or
 * disconnected (the slot goes); undefined when `handle` is no slot of it.
 */
export function connectBranch(
  branches: readonly NodeId[],
  handleId: string,
  target: NodeId | undefined,
  insert = false,
): NodeId[] | undefined {
  if (handleId === 'branch:new') return target ? [...branches, target] : undefined;
  const m = /^branch:(\d+)$/.exec(handleId);
  if (!m) return undefined;
  const i = Number(m[1]);
  if (insert)
    return target && i <= branches.length ? [...branches.slice(0, i), target, ...branches.slice(i)] : undefined;
  if (i >= branches.length) return i === branches.length && target ? [...branches, target] : undefined;
  return target ? branches.map((b, j) => (j === i ? target : b)) : branches.filter((_, j) => j !== i);
}

/** The inspector fields every node has. */
export const COMMON_FIELDS: readonly FieldDescriptor[] = [
  {
    type: 'text',
    path: ['label'],
    filePath: ['label'],
    label: localized('Title', 'Titel'),
    help: localized('Shown on the canvas instead of the node id', 'Wird im Diagramm statt der Knoten-ID angezeigt'),
    required: false,
  },
  {
    type: 'text',
    multiline: true,
    path: ['description'],
    filePath: ['description'],
    label: localized('Description', 'Beschreibung'),
    help: localized('What the step is for, for the next planner', 'Wozu der Schritt dient, für die nächste Planerin'),
    required: false,
  },
];
