// Edits of one entry of a KB file (an instance, location, concept or robot), as recipes for
// `useKbFiles().edit`: the tabs' forms differ only in which empty fields they drop.
import type { KbData } from './kbFiles.ts';

export interface PatchOptions {
  /** Also drop empty lists and objects (a field cleared in the form is not written as `[]`). */
  readonly dropEmpty?: boolean;
  /** Lists kept even when empty (a robot's `concepts`, which the schema requires). */
  readonly keepEmpty?: readonly string[];
  /** An entry left with no field is written as `null` (a concept with nothing to say: `Name:`). */
  readonly nullWhenEmpty?: boolean;
}

function isEmpty(key: string, v: unknown, o: PatchOptions): boolean {
  if (v === undefined) return true;
  if (!o.dropEmpty) return false;
  if (Array.isArray(v)) return !v.length && !o.keepEmpty?.includes(key);
  return !!v && typeof v === 'object' && !Object.keys(v).length;
}

/** The file's data with entry `id` patched; a field set to `undefined` is removed. */
export function patchEntry(data: KbData, id: string, patch: object, options: PatchOptions = {}): KbData {
  const next: Record<string, unknown> = { ...((data[id] as object | null) ?? {}), ...patch };
  for (const [k, v] of Object.entries(next)) if (isEmpty(k, v, options)) delete next[k];
  return { ...data, [id]: options.nullWhenEmpty && !Object.keys(next).length ? null : next };
}

/** The file's data without entry `id`. */
export function withoutEntry(data: KbData, id: string): KbData {
  return Object.fromEntries(Object.entries(data).filter(([k]) => k !== id));
}
