// The one stemmer: Snowball (snowball-stemmers, a pure-JS port of the Snowball algorithms), so that
// "befestige"/"befestigen", "goldene"/"goldenes", "glued"/"gluing" meet in one stem for the engine's
// features, the entity matcher and the dialogue alike. Pure and deterministic; results are cached.
/// <reference path="./snowball.d.ts" />
import snowball from 'snowball-stemmers';

const ALGORITHMS: Readonly<Record<string, string>> = {
  de: 'german',
  en: 'english',
  nl: 'dutch',
  fr: 'french',
  es: 'spanish',
  it: 'italian',
  pt: 'portuguese',
  sv: 'swedish',
  da: 'danish',
  no: 'norwegian',
  fi: 'finnish',
  ru: 'russian',
};

const stemmers = new Map<string, { stem(word: string): string } | null>();
const caches = new Map<string, Map<string, string>>();
const CACHE_LIMIT = 20_000;

function stemmerFor(base: string): { stem(word: string): string } | null {
  const known = stemmers.get(base);
  if (known !== undefined) return known;
  const algorithm = ALGORITHMS[base];
  const made = algorithm === undefined ? null : snowball.newStemmer(algorithm);
  stemmers.set(base, made);
  return made;
}

/** Base language of a tag: `de-DE` → `de`. */
export function baseLanguage(lang: string): string {
  return lang.trim().toLowerCase().replace(/_/g, '-').split('-')[0]!;
}

/**
 * Stem of a folded word (see tokens.ts). German words are first given back their umlauts where
 * folding spelt them out (Snowball's "German2" variant: ae/oe/ue → ä/ö/ü except in "que"), so that
 * "gruen" and "grün" get the same stem. As in German2, a "u" between vowels is a consonant and
 * starts no umlaut: "schauen", "neue", "bauen" keep their "ue" (else "schauen" would stem to
 * "schaun" and miss "schau"). Words with digits and languages without a stemmer are
 * returned unchanged.
 */
export function stem(folded: string, lang: string): string {
  if (folded.length < 3 || /\p{N}/u.test(folded)) return folded;
  const base = baseLanguage(lang);
  const stemmer = stemmerFor(base);
  if (stemmer === null) return folded;
  let cache = caches.get(base);
  if (cache === undefined) {
    cache = new Map();
    caches.set(base, cache);
  }
  const known = cache.get(folded);
  if (known !== undefined) return known;
  const input =
    base === 'de'
      ? folded
          .replace(/(?<![qaeiouyäöü])ue/g, 'ü')
          .replace(/ae/g, 'ä')
          .replace(/oe/g, 'ö')
      : folded;
  const out = stemmer
    .stem(input)
    .normalize('NFD')
    .replace(/[\u0300-\u036f]/g, '');
  if (cache.size >= CACHE_LIMIT) cache.clear();
  cache.set(folded, out);
  return out;
}
