/**
 * Grounding (thesis §5.2.5): a discourse memory of the objects and locations the last interactions
 * happened with, used to resolve "it"/"es" to the last object and "to the left" to a square of the
 * workspace grid next to the last placed object. Independent of tasks: a parameter's type and
 * concepts are all it needs, no task annotates anything for it.
 */
import type { KnowledgeBase } from '../kb/knowledgeBase.ts';
import { allNames, displayName } from '../kb/names.ts';
import type { Parameter } from '../task/model.ts';
import { DIRECTION_OFFSETS, DIALOGUE_LEXICON, type GridDirection } from './messages.ts';
import { matchNames, type Named } from './text.ts';
import type { DiscourseMemory, GridCell, DialogueLang, WorkspaceGrid } from './types.ts';

export const EMPTY_MEMORY: DiscourseMemory = { objects: [], locations: [], lastPlaced: null };

function pushFront(list: readonly string[], ids: readonly string[], size: number): string[] {
  let out = [...list];
  for (const id of ids) out = [id, ...out.filter((x) => x !== id)];
  return out.slice(0, Math.max(0, size));
}

/** Remembers objects and locations, the last of `ids` becoming the most recent. */
export function remember(
  memory: DiscourseMemory,
  kb: KnowledgeBase,
  ids: readonly string[],
  size: number,
): DiscourseMemory {
  const objects = ids.filter((id) => isObject(kb, id));
  const locations = ids.filter((id) => kb.getLocation(id) !== undefined);
  return {
    ...memory,
    objects: objects.length ? pushFront(memory.objects, objects, size) : memory.objects,
    locations: locations.length ? pushFront(memory.locations, locations, size) : memory.locations,
  };
}

export function isObject(kb: KnowledgeBase, id: string): boolean {
  return kb.getInstance(id) !== undefined && kb.getLocation(id) === undefined && kb.getRobot(id) === undefined;
}

/** Whether an object may fill an object parameter (all of its concepts). */
export function fits(kb: KnowledgeBase, p: Parameter, id: string): boolean {
  return isObject(kb, id) && p.concepts.every((c) => kb.isA(id, c));
}

/**
 * What "it", "this housing" or "my current workpiece" refers to for parameter `p` (§5.2.5): the most
 * recent remembered object that fits `p` and every concept of `narrowing` (the concepts the worker
 * named: "the housing"), skipping the values other parameters already have; when the memory has
 * none, the one such object at the worker's location (what is in front of them), if exactly one is.
 */
export function lastObjectFor(
  memory: DiscourseMemory,
  kb: KnowledgeBase,
  p: Parameter,
  exclude: readonly string[],
  narrowing: readonly string[] = [],
  workerLocation?: string,
): string | undefined {
  const ok = (id: string) => !exclude.includes(id) && fits(kb, p, id) && narrowing.every((c) => kb.isA(id, c));
  const remembered = memory.objects.find(ok);
  if (remembered !== undefined || workerLocation === undefined) return remembered;
  const here = [...kb.getInstances()]
    .filter((i) => ok(i.id) && kb.locationOf(i.id) === workerLocation)
    .map((i) => i.id);
  return here.length === 1 ? here[0] : undefined;
}

// Name lists are made once per KB (a KB is immutable), so the text matcher built from one is too.
// (An instance added at run time makes a new list: the count is part of the key.)
const objectNameLists = new WeakMap<KnowledgeBase, { count: number; names: Named[] }>();
const locationNameLists = new WeakMap<KnowledgeBase, Named[]>();

/** Names of every object of the KB (id, display names and synonyms of every language: a worker may mix). */
export function objectNames(kb: KnowledgeBase): Named[] {
  const count = kb.getInstanceCount();
  const known = objectNameLists.get(kb);
  if (known !== undefined && known.count === count) return known.names;
  const names: Named[] = [];
  for (const inst of kb.getInstances()) {
    if (!isObject(kb, inst.id)) continue;
    names.push({ id: inst.id, surfaces: [inst.id, ...allNames(inst)] });
  }
  objectNameLists.set(kb, { count, names });
  return names;
}

export function locationNames(kb: KnowledgeBase): Named[] {
  let out = locationNameLists.get(kb);
  if (out === undefined) {
    out = [...kb.getLocations()].map((l) => ({ id: l.id, surfaces: [l.id, ...allNames(l)] }));
    locationNameLists.set(kb, out);
  }
  return out;
}

/** Concepts the text names by id or synonym ("the housing", "Uhrwerk"). */
export function mentionedConcepts(kb: KnowledgeBase, text: string, lang: DialogueLang): string[] {
  const concepts: Named[] = [];
  for (const c of kb.tbox.getConcepts()) {
    if (c.builtin) continue;
    concepts.push({ id: c.id, surfaces: [c.id, ...c.synonyms] });
  }
  return [...new Set(matchNames(text, concepts, lang).map((m) => m.id))];
}

/** Concepts of `mentioned` that some object fitting `p` has: the ones that say something about `p`. */
export function conceptsFor(kb: KnowledgeBase, p: Parameter, mentioned: readonly string[]): string[] {
  return mentioned.filter((c) => kb.instancesOf(c).some((i) => fits(kb, p, i.id)));
}

/** Display name of an instance or location in `lang` (the id when unknown). */
export function nameOf(kb: KnowledgeBase, id: string, lang?: string): string {
  const thing = kb.getLocation(id) ?? kb.getInstance(id);
  return thing ? displayName(thing, lang) : id;
}

// ── Relative positions ──────────────────────────────────────────────────────────────────────────

export type RelativeResult =
  | { readonly ok: true; readonly location: string }
  | { readonly ok: false; readonly reason: 'no_grid' | 'no_reference' | 'off_grid'; readonly reference?: string };

/**
 * The square next to the last placed object in `direction`, as a location. The reference is the
 * last placed object (its square is where it was put down); without one, the most recent
 * remembered object that is on the grid.
 */
export function resolveRelative(
  direction: GridDirection,
  memory: DiscourseMemory,
  kb: KnowledgeBase,
  grid: WorkspaceGrid | undefined,
): RelativeResult {
  if (!grid) return { ok: false, reason: 'no_grid' };
  let reference: string | undefined;
  let cell: GridCell | undefined;
  if (memory.lastPlaced) {
    reference = memory.lastPlaced.object;
    cell = grid.cellOf(memory.lastPlaced.location) ?? cellOfObject(memory.lastPlaced.object, kb, grid);
  }
  if (!cell) {
    for (const id of memory.objects) {
      const c = cellOfObject(id, kb, grid);
      if (c) {
        reference = id;
        cell = c;
        break;
      }
    }
  }
  if (!cell || reference === undefined) return { ok: false, reason: 'no_reference' };
  const { dx, dy } = DIRECTION_OFFSETS[direction];
  const location = grid.locationAt({ x: cell.x + dx, y: cell.y + dy });
  if (location === undefined || !kb.getLocation(location)) return { ok: false, reason: 'off_grid', reference };
  return { ok: true, location };
}

function cellOfObject(id: string, kb: KnowledgeBase, grid: WorkspaceGrid): GridCell | undefined {
  const direct = grid.cellOf(id);
  if (direct) return direct;
  const at = kb.locationOf(id);
  return at === undefined ? undefined : grid.cellOf(at);
}

/** "to the left of" / "links von" for messages. */
export function relationWords(direction: GridDirection, lang: DialogueLang): string {
  return DIALOGUE_LEXICON[lang].relations[direction];
}

/**
 * A workspace grid as data: which location is which square. Objects are on the square of their
 * location (the dialogue looks that up in the KB).
 */
export function gridFromCells(cells: Readonly<Record<string, GridCell>>): WorkspaceGrid {
  const byCell = new Map<string, string>();
  for (const [location, c] of Object.entries(cells)) byCell.set(`${c.x},${c.y}`, location);
  return {
    cellOf: (id) => (Object.hasOwn(cells, id) ? cells[id] : undefined),
    locationAt: (c) => byCell.get(`${c.x},${c.y}`),
  };
}
