import { z } from 'zod';
import { localized } from '../../localized.ts';
import type { NodeId, ParallelNode } from '../model.ts';
import { BRANCHES_FIELD } from './selector.ts';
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
import type { NodeKind } from './types.ts';

const schema = z
  .object({
    type: z.literal('parallel'),
    ...common,
    branches: branchList,
    next: nodeRef.describe('Where all branches synchronise'),
  })
  .strict();

/** Parallel execution (§4.5.5): every branch runs, by other robots where possible; they meet at `next`. */
export const parallelKind: NodeKind<ParallelNode, typeof schema> = {
  type: 'parallel',
  schema,
  fromFile: (n, base) => ({ ...base, type: 'parallel', branches: n.branches.map(asNodeId), next: asNodeId(n.next) }),
  toFile: (n) => ({ branches: [...n.branches], next: n.next }),
  handles: (n) => [
    ...branchHandles(n.branches),
    nextHandle(n.next, localized('when all are done', 'wenn alle fertig'), 'continuation'),
  ],
  connect(n, h, target, options) {
    if (h === 'next') return { ...n, next: target ?? UNCONNECTED };
    const branches = connectBranch(n.branches, h, target, options?.insert);
    return branches && { ...n, branches };
  },
  block: (n) => ({ branches: n.branches, join: n.next }),
  validate(n, ctx) {
    if (n.branches.length === 1)
      ctx.report('single_branch', 'a parallel with one branch is just a sequence', ['branches'], 'warning');
  },
  step: (n, ctx) => ctx.forkBranches({ branches: n.branches, join: n.next }),
  itax: 'XD',
  segment: 'forks',
  palette: {
    label: localized('Parallel', 'Parallel'),
    help: localized(
      'Branches that all run, by several robots at once where the fleet allows; the task goes on when all are done.',
      'Zweige, die alle laufen, wo möglich gleichzeitig durch mehrere Roboter; die Aufgabe geht weiter, wenn alle fertig sind.',
    ),
    category: 'structure',
    icon: 'parallel',
    colour: '#4527a0',
  },
  fields: () => [...COMMON_FIELDS, BRANCHES_FIELD],
  create: (id: NodeId, options = {}) => ({
    id,
    type: 'parallel',
    branches: [],
    next: UNCONNECTED,
    ...(options.position ? { position: options.position } : {}),
  }),
};
