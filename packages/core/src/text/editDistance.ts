// The one bounded edit distance, and the one tolerance rule, of Skillflow's language handling.
//
// Damerau–Levenshtein distance in its "optimal string alignment" form: insertions, deletions,
// substitutions and transpositions of ADJACENT elements each cost 1 ("EdelGlod" → "EdelGold" is
// one edit, not two). The unrestricted variant differs only for edits inside a transposed pair,
// which does not matter for the 1–2 edits we tolerate. Works on strings (UTF-16 code units of
// folded, mostly ASCII words) and on other sequences (tokens, for near-duplicate sentences).

/**
 * The distance, or `max + 1` as soon as it is certain to exceed `max` (default: unbounded). The
 * early exit keeps fuzzy matching cheap: almost every comparison is rejected by the length check
 * or the first row.
 */
export function editDistance<T>(a: ArrayLike<T>, b: ArrayLike<T>, max = Infinity): number {
  const la = a.length;
  const lb = b.length;
  if (Math.abs(la - lb) > max) return max + 1;
  if (la === 0 || lb === 0) return Math.max(la, lb);
  const at = typeof a === 'string' && typeof b === 'string' ? null : [a, b];
  const sa = a as unknown as string;
  const sb = b as unknown as string;
  const same =
    at === null
      ? (i: number, j: number) => sa.charCodeAt(i) === sb.charCodeAt(j)
      : (i: number, j: number) => a[i] === b[j];
  // Three rolling rows: two back is needed for the transposition case.
  let prev2 = new Array<number>(lb + 1).fill(0);
  let prev = new Array<number>(lb + 1);
  let cur = new Array<number>(lb + 1);
  for (let j = 0; j <= lb; j++) prev[j] = j;
  for (let i = 1; i <= la; i++) {
    cur[0] = i;
    let rowMin = i;
    for (let j = 1; j <= lb; j++) {
      const cost = same(i - 1, j - 1) ? 0 : 1;
      let d = Math.min(prev[j]! + 1, cur[j - 1]! + 1, prev[j - 1]! + cost);
      if (i > 1 && j > 1 && same(i - 1, j - 2) && same(i - 2, j - 1)) d = Math.min(d, prev2[j - 2]! + 1);
      cur[j] = d;
      if (d < rowMin) rowMin = d;
    }
    if (rowMin > max) return max + 1;
    const t = prev2;
    prev2 = prev;
    prev = cur;
    cur = t;
  }
  return Math.min(prev[lb]!, max + 1);
}

/** Edits tolerated for a dictionary word of this length: none below 4, 1 for 4–7, 2 from 8. */
export function allowedEdits(length: number): number {
  if (length >= 8) return 2;
  if (length >= 4) return 1;
  return 0;
}

/**
 * Edits between a word as said (`heard`) and a known word, when that is within the known word's
 * budget, else undefined. Both are folded words. The first letter must agree and the heard word
 * must have 4 letters at least: keyboard and recogniser slips rarely hit the first letter, and
 * short function words ("let", "den") would otherwise match short names ("left", "der"). Words
 * with digits never match approximately ("A3" is not "A4", "45mm" is not "40mm").
 */
export function typoDistance(heard: string, known: string): number | undefined {
  if (heard === known) return 0;
  if (heard.length < 4 || heard[0] !== known[0] || /\p{N}/u.test(heard) || /\p{N}/u.test(known)) return undefined;
  const max = allowedEdits(known.length);
  if (max === 0) return undefined;
  const d = editDistance(heard, known, max);
  return d <= max ? d : undefined;
}
