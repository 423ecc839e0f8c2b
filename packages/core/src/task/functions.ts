import { exprFailure, instanceRef, locationRef, type ExprFunction } from '../expr/index.ts';
import type { KnowledgeBase } from '../kb/knowledgeBase.ts';

/**
 * The functions task expressions may call — the whole whitelist. They give expressions a way to
 * name a fixed location or instance (`location("Shipping")`) and to count, without giving model
 * text any other reach into the host.
 */
export const TASK_FUNCTION_NAMES = ['location', 'instance', 'count'] as const;

export function taskFunctions(kb: KnowledgeBase): Record<(typeof TASK_FUNCTION_NAMES)[number], ExprFunction> {
  return {
    location([id]) {
      if (typeof id !== 'string' || !kb.getLocation(id))
        return exprFailure(`location(${JSON.stringify(id)}): no such location`);
      return locationRef(id);
    },
    instance([id]) {
      if (typeof id !== 'string' || !kb.getInstance(id) || kb.getLocation(id))
        return exprFailure(`instance(${JSON.stringify(id)}): no such instance`);
      return instanceRef(id);
    },
    count([concept]) {
      if (typeof concept !== 'string' || kb.tbox.resolve(concept) === undefined)
        return exprFailure(`count(${JSON.stringify(concept)}): no such concept`);
      return kb.instancesOf(concept).length;
    },
  };
}

export const TASK_FUNCTION_TYPES = { location: 'location', instance: 'instance', count: 'number' } as const;
