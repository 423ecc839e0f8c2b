import { z } from 'zod';
import { localized } from '../../localized.ts';
import type { NodeId, SelectorNode } from '../model.ts';
import {
  asNodeId,
  branchHandles,
  branchList,
  common,
  COMMON_FIELDS,
  connectBranch,
  nextHandle,
  nodeRef,
  UNCONNECTED,
} from './shared.ts';
import type { FieldDescriptor, NodeKind } from './types.ts';

const schema = z
  .object({
    type: z.literal('selector'),
    ...common,
    branches: branchList,
    next: nodeRef.describe('Where every branch continues'),
  })
  .strict();

/** The branch-list field of selector and parallel nodes. */
export const BRANCHES_FIELD: FieldDescriptor = {
  type: 'branches',
  path: ['branches'],
  filePath: ['branches'],
  label: localized('Branches', 'Zweige'),
  help: localized('The first node of each branch, in order', 'Der erste Knoten jedes Zweigs, der Reihe nach'),
  required: true,
};

/** Skill selector (§4.5.5): alternative ways to the same result; the planner picks exactly one. */
export const selectorKind: NodeKind<SelectorNode, typeof schema> = {
  type: 'selector',
  schema,
  fromFile: (n, base) => ({ ...base, type: 'selector', branches: n.branches.map(asNodeId), next: asNodeId(n.next) }),
  toFile: (n) => ({ branches: [...n.branches], next: n.next }),
  handles: (n) => [...branchHandles(n.branches), nextHandle(n.next, localized('afterwards', 'danach'), 'continuation')],
  connect(n, h, target, options) {
    if (h === 'next') return { ...n, next: target ?? UNCONNECTED };
    const branches = connectBranch(n.branches, h, target, options?.insert);
    return branches && { ...n, branches };
  },
  block: (n) => ({ branches: n.branches, join: n.next }),
  validate(n, ctx) {
    if (n.branches.length === 1)
      ctx.report('single_branch', 'a selector with one branch is just a sequence', ['branches'], 'warning');
  },
  step: (n, ctx) => ctx.chooseBranch({ branches: n.branches, join: n.next }),
  itax: 'CD',
  palette: {
    label: localized('Skill selector', 'Alternativen'),
    help: localized(
      'Alternative ways to the same result, one per branch; the planner picks the one the fleet does best. Every branch ends at the node after it.',
      'Alternative Wege zum selben Ergebnis, einer je Zweig; die Planung wählt den, den die Flotte am besten kann. Jeder Zweig endet am Knoten danach.',
    ),
    category: 'structure',
    icon: 'alternatives',
    colour: '#ad1457',
  },
  fields: () => [...COMMON_FIELDS, BRANCHES_FIELD],
  create: (id: NodeId, options = {}) => ({
    id,
    type: 'selector',
    branches: [],
    next: UNCONNECTED,
    ...(options.position ? { position: options.position } : {}),
  }),
};
