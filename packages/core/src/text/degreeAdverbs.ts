// "right" as a degree adverb: in "right away", "right now", "right here" it only stresses the
// adverb after it ("at once", "now", "here") and names no side. A direction is "right" before a
// noun or at the end ("to the right", "the right side", "on the right"). Told by the word after it,
// a closed class of time and place adverbs, so that "fetch it right away" is not read as a direction.
import { baseLanguage } from './stem.ts';
import { tokenize } from './tokens.ts';

/** Per language: the degree adverb and the adverbs it may stress (folded). */
const STRESSED: Readonly<Record<string, { readonly adverb: string; readonly before: readonly string[] }>> = {
  en: { adverb: 'right', before: ['away', 'now', 'here', 'there', 'then', 'after', 'before', 'off'] },
};

/** The text with every degree-adverb "right" blanked out by spaces (offsets kept). */
export function withoutDegreeAdverbs(text: string, lang: string): string {
  const w = STRESSED[baseLanguage(lang)];
  if (w === undefined) return text;
  const tokens = tokenize(text);
  let out = text;
  for (let i = 0; i + 1 < tokens.length; i++) {
    const t = tokens[i]!;
    if (t.folded === w.adverb && w.before.includes(tokens[i + 1]!.folded))
      out = out.slice(0, t.start) + ' '.repeat(t.end - t.start) + out.slice(t.end);
  }
  return out;
}
