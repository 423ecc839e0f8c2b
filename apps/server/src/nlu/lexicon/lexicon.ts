// Lexical knowledge for the embedded engine: which words mean the same or something broader, from
// real lexical resources (WordNet for English, OpenThesaurus for German; README.md in this folder
// says where each file comes from and under which licence). `scripts/buildLexicon.ts` writes the
// files; the format is described there.
//
// Words are looked up by the same key the engine's features use, the Snowball stem of the folded
// word ("mailed" → "mail", "Auftraggebern" → "auftraggeb"), and a term of several words by its
// stems joined with spaces ("hand over"), so that inflected input finds its entry without a
// lemmatiser of its own. The files store these keys (computed by the build script with
// `lexiconKey`, so reading them costs no stemming); irregular English forms ("brought") are listed
// as inflections.
import { readFileSync } from 'node:fs';
import { baseLanguage, stem, tokenize } from '@skillflow/core';

/** The lexicon key of a word or term: its tokens' stems, joined by spaces. */
export function lexiconKey(term: string, lang: string): string {
  return tokenize(term)
    .map((t) => stem(t.folded, lang))
    .join(' ');
}

export interface LexiconProblem {
  readonly line: number;
  readonly message: string;
}

const NONE: readonly number[] = [];

export class Lexicon {
  private constructor(
    readonly lang: string,
    /** Synsets (0-based) per key. */
    private readonly byKey: ReadonlyMap<string, readonly number[]>,
    /** Direct hypernyms per synset. */
    private readonly broader: readonly (readonly number[])[],
    /** Longest term, in words. */
    readonly maxTermWords: number,
  ) {}

  /** Reads a lexicon file (keys, see `lexiconKey`); lines it cannot read are reported, not fatal. */
  static parse(text: string, lang: string): { lexicon: Lexicon; problems: LexiconProblem[] } {
    const byKey = new Map<string, number[]>();
    const broader: number[][] = [];
    const problems: LexiconProblem[] = [];
    const inflections: [string, string][] = [];
    let maxTermWords = 1;
    const add = (key: string, synset: number): void => {
      const list = byKey.get(key);
      if (list === undefined) byKey.set(key, [synset]);
      else if (!list.includes(synset)) list.push(synset);
    };
    const lines = text.split('\n');
    lines.forEach((raw, i) => {
      const line = raw.trimEnd();
      if (line === '' || line.startsWith('#')) return;
      const cells = line.split('\t');
      if (cells[0] === '=') {
        if (cells.length !== 3 || !cells[1] || !cells[2])
          problems.push({ line: i + 1, message: 'an inflection line is "=", TAB, form, TAB, lemma' });
        else inflections.push([cells[1], cells[2]]);
        return;
      }
      const synset = broader.length;
      const hypernyms = (cells[1] ?? '')
        .split(' ')
        .filter((s) => s !== '')
        .map(Number);
      if (hypernyms.some((h) => !Number.isInteger(h) || h < 1))
        problems.push({ line: i + 1, message: `hypernyms must be synset line numbers, got "${cells[1]}"` });
      broader.push(hypernyms.filter((h) => Number.isInteger(h) && h >= 1).map((h) => h - 1));
      for (const key of cells[0]!.split(',')) {
        if (key === '' || key === '-') continue;
        maxTermWords = Math.max(maxTermWords, key.split(' ').length);
        add(key, synset);
      }
    });
    for (const b of broader) {
      const bad = b.find((h) => h >= broader.length);
      if (bad !== undefined) problems.push({ line: 0, message: `hypernym ${bad + 1} is not a synset line` });
    }
    for (let s = 0; s < broader.length; s++) broader[s] = broader[s]!.filter((h) => h < broader.length);
    for (const [form, lemma] of inflections) for (const s of byKey.get(lemma) ?? NONE) add(form, s);
    return { lexicon: new Lexicon(lang, byKey, broader, maxTermWords), problems };
  }

  /** Keys of a synset's words (built on first use: only training needs it). */
  members(synset: number): readonly string[] {
    if (this.byMember === undefined) {
      const lists: string[][] = this.broader.map(() => []);
      for (const [key, synsets] of this.byKey) for (const s of synsets) lists[s]!.push(key);
      this.byMember = lists;
    }
    return this.byMember[synset] ?? [];
  }

  private byMember: readonly (readonly string[])[] | undefined;

  /** Synsets of a key (see `lexiconKey`), empty when the word is not in the lexicon. */
  senses(key: string): readonly number[] {
    return this.byKey.get(key) ?? NONE;
  }

  hypernyms(synset: number): readonly number[] {
    return this.broader[synset] ?? NONE;
  }

  /** Synsets of a key and their hypernyms up to `depth` levels, each with its level (0 = a sense). */
  concepts(key: string, depth: number, into: Map<number, number> = new Map()): Map<number, number> {
    let frontier = this.senses(key);
    for (let level = 0; level <= depth && frontier.length > 0; level++) {
      const next: number[] = [];
      for (const s of frontier) {
        if (into.has(s)) continue;
        into.set(s, level);
        if (level < depth) next.push(...this.hypernyms(s));
      }
      frontier = next;
    }
    return into;
  }

  get size(): number {
    return this.broader.length;
  }
}

const bundled = new Map<string, Lexicon | null>();

/** The lexicon shipped for a language (en, de), read once per process; null for other languages. */
export function bundledLexicon(lang: string): Lexicon | null {
  const base = baseLanguage(lang);
  if (bundled.has(base)) return bundled.get(base)!;
  let lexicon: Lexicon | null = null;
  if (base === 'en' || base === 'de') {
    const file = new URL(`./${base}.txt`, import.meta.url);
    const { lexicon: read, problems } = Lexicon.parse(readFileSync(file, 'utf8'), base);
    if (problems.length > 0) throw new Error(`${file.pathname}:${problems[0]!.line}: ${problems[0]!.message}`);
    lexicon = read;
  }
  bundled.set(base, lexicon);
  return lexicon;
}
