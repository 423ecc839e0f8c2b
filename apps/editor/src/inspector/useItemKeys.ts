import { useRef } from 'react';

/**
 * Keys for the rows of an editable list whose items have no id (a node's parameters, sentences,
 * steps, branches). A row keeps its key while it is edited, so its inputs keep their focus;
 * `removed(i)`, called with the removal, drops that row's key so the rows after it keep theirs.
 * Rows that come from elsewhere (undo, another node) get new keys at the end.
 */
export function useItemKeys(length: number): { readonly keys: readonly string[]; removed(index: number): void } {
  const state = useRef<{ next: number; keys: string[] }>({ next: 0, keys: [] });
  const s = state.current;
  // Idempotent for a given length, so a render that React repeats changes nothing.
  while (s.keys.length < length) s.keys.push(`row${s.next++}`);
  if (s.keys.length > length) s.keys.length = length;
  return {
    keys: s.keys,
    removed: (index) => {
      s.keys.splice(index, 1);
    },
  };
}
