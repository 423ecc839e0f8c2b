/**
 * React keys for a list whose rows have no id of their own (messages, sample sentences, text
 * lines): the key is what the row shows, with `#2`, `#3`… for repeats, so equal rows stay apart
 * and a row keeps its key (and React its element) when rows before it come or go.
 */
export function keyed<T>(
  items: readonly T[],
  textOf: (item: T) => string,
): { readonly key: string; readonly item: T; readonly index: number }[] {
  const seen = new Map<string, number>();
  return items.map((item, index) => {
    const text = textOf(item);
    const n = (seen.get(text) ?? 0) + 1;
    seen.set(text, n);
    return { key: n === 1 ? text : `${text}#${n}`, item, index };
  });
}
