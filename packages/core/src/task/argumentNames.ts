import { fits, isObject, locationNames, nameOf, objectNames } from '../dialogue/grounding.ts';
import { distinctIds, matchNames, words, type Named } from '../dialogue/text.ts';
import type { KnowledgeBase } from '../kb/knowledgeBase.ts';
import { suggest } from '../model/loadKnowledgeBase.ts';
import type { ArgumentIssue } from './argumentIssue.ts';
import type { ArgumentValue } from './initialize.ts';
import type { Parameter } from './model.ts';

/** How a name given for an argument was understood. */
export interface NamedArgument {
  readonly parameter: string;
  /** What was written. */
  readonly given: string;
  /** The instance or location it means. */
  readonly id: string;
  /** Its display name. */
  readonly name: string;
  readonly via: 'id' | 'name' | 'synonym' | 'similar name';
}

/**
 * Arguments given by name, as a worker says them to the dialogue (display names and synonyms,
 * case and spacing aside, a typo forgiven), turned into the ids `initializeTask` takes: for the
 * command line and other callers that type what they mean. An id stays an id. A name several
 * instances share is refused, naming them; one that fits nothing is left for `initializeTask` to
 * refuse, with a "did you mean" where a name is near.
 */
export function resolveArgumentNames(
  kb: KnowledgeBase,
  parameters: readonly Parameter[],
  args: Readonly<Record<string, ArgumentValue>>,
): { args: Record<string, ArgumentValue>; named: NamedArgument[]; issues: ArgumentIssue[] } {
  const out: Record<string, ArgumentValue> = { ...args };
  const named: NamedArgument[] = [];
  const issues: ArgumentIssue[] = [];
  for (const p of parameters) {
    const given = args[p.name];
    if (typeof given !== 'string' || (p.type !== 'object' && p.type !== 'location')) continue;
    const candidates = p.type === 'object' ? objectNames(kb) : locationNames(kb);
    const isId = p.type === 'object' ? isObject(kb, given) : kb.getLocation(given) !== undefined;
    if (isId) {
      named.push({ parameter: p.name, given, id: given, name: nameOf(kb, given), via: 'id' });
      continue;
    }
    const usable = (id: string) => (p.type === 'object' ? fits(kb, p, id) : true);
    const found = lookUp(given, candidates, usable);
    if (found.ids.length === 1) {
      const id = found.ids[0]!;
      out[p.name] = id;
      const inst = kb.getLocation(id) ?? kb.getInstance(id);
      const via = found.exact ? (same(inst?.name ?? '', given) ? 'name' : 'synonym') : 'similar name';
      named.push({ parameter: p.name, given, id, name: nameOf(kb, id), via });
    } else if (found.ids.length > 1) {
      issues.push({
        code: 'unknown_instance',
        parameter: p.name,
        label: p.label,
        given,
        message: `'${given}' could be ${found.ids.map((id) => `'${nameOf(kb, id)}' (${id})`).join(' or ')}; give the id`,
      });
    } else {
      const all = candidates.flatMap((c) => c.surfaces);
      issues.push({
        code: 'unknown_instance',
        parameter: p.name,
        label: p.label,
        given,
        message: `I do not know any ${p.label} called '${given}'${suggest(given, all)}`,
      });
    }
  }
  return { args: out, named, issues };
}

function same(a: string, b: string): boolean {
  return words(a).join(' ') === words(b).join(' ');
}

/** Names equal to `given` (case and spacing aside); else a similar one the dialogue would accept. */
function lookUp(
  given: string,
  candidates: readonly Named[],
  usable: (id: string) => boolean,
): { ids: string[]; exact: boolean } {
  const exact = candidates.filter((c) => c.surfaces.some((s) => same(s, given))).map((c) => c.id);
  const exactUsable = exact.filter(usable);
  if (exactUsable.length) return { ids: [...new Set(exactUsable)], exact: true };
  if (exact.length) return { ids: [...new Set(exact)], exact: true };
  // The whole text must be the name: "gold housing", not a sentence that mentions one.
  const near = matchNames(given, candidates, 'en')
    .concat(matchNames(given, candidates, 'de'))
    .filter((m) => m.start === 0 && m.length === words(given).length);
  const ids = distinctIds(near);
  const nearUsable = ids.filter(usable);
  return { ids: nearUsable.length ? nearUsable : ids, exact: false };
}
