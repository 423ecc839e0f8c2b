// Damerau–Levenshtein distance in its "optimal string alignment" form: insertions, deletions,
// substitutions and transpositions of ADJACENT characters each cost 1 ("EdelGlod" → "EdelGold" is
// one edit, not two). The unrestricted variant differs only for edits inside a transposed pair,
// which does not matter for the 1–2 edits we tolerate. Works on UTF-16 code units of folded
// (mostly ASCII) tokens.

/**
 * Returns the distance, or `max + 1` as soon as it is certain to exceed `max`. The early exit keeps
 * fuzzy matching cheap: almost every comparison is rejected by the length check or the first row.
 */
export function damerauLevenshtein(a: string, b: string, max: number): number {
  const la = a.length;
  const lb = b.length;
  if (Math.abs(la - lb) > max) return max + 1;
  if (la === 0 || lb === 0) return Math.max(la, lb);
  // Three rolling rows: two back is needed for the transposition case.
  let prev2 = new Array<number>(lb + 1).fill(0);
  let prev = new Array<number>(lb + 1);
  let cur = new Array<number>(lb + 1);
  for (let j = 0; j <= lb; j++) prev[j] = j;
  for (let i = 1; i <= la; i++) {
    cur[0] = i;
    let rowMin = i;
    const ca = a.charCodeAt(i - 1);
    for (let j = 1; j <= lb; j++) {
      const cb = b.charCodeAt(j - 1);
      const cost = ca === cb ? 0 : 1;
      let d = Math.min(prev[j]! + 1, cur[j - 1]! + 1, prev[j - 1]! + cost);
      if (i > 1 && j > 1 && ca === b.charCodeAt(j - 2) && a.charCodeAt(i - 2) === cb) {
        d = Math.min(d, prev2[j - 2]! + 1);
      }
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
