// Phrase matching against a dictionary: every value and synonym of every entity type (plus, in the
// NLU engine, every surface form annotated in the training examples) becomes a token pattern,
// matched against an utterance's tokens. The embedded NLU engine extracts its entities with it and
// the dialogue reads names in answers with it, so both accept the same spellings.
//
// Rules, in the order they are applied:
//  - Tokens are compared in folded form (lower case, NFKC, ä→ae, ß→ss, accents removed).
//  - A token matches exactly; or by its Snowball stem ("Uhrwerk" ~ "Uhrwerks", "rot" ~ "rote",
//    "goldene" ~ "goldenes"); or within the shared typo budget (editDistance.ts: 1 edit for words of
//    length 4–7, 2 from length 8, same first letter, "EdelGlod" ~ "EdelGold"), also between stems.
//  - A German compound matches the words it is made of: "Goldgehäuse" ~ "goldenes Gehäuse" (the
//    stem of the compound is the stems of the words run together), "Lederarmband" ~ "Leder Armband".
//  - Words that the corpus uses OUTSIDE entities ("ordinary words") match only exactly: a sentence
//    word such as "lift" is not a misspelt "left" when the training data says people say "lift".
//  - Tokens containing digits match only exactly ("A3" is not "A4", "45mm" is not "40mm"); a number
//    said as a word matches its digits ("block seven" ~ "Rectangle 7"), and the word before the
//    number of a numbered name may be cut short ("rect 5" ~ "Rectangle 5").
//  - Two adjacent utterance tokens may match one dictionary word and vice versa ("crystal clear
//    45 mm" ~ "Crystalclear 45mm").
//  - Symbols that belong to a value ("-" in `EdelGold B-`, "+" in `B+`) are part of its span when
//    the utterance has them right after / before the word; a missing symbol costs a little
//    (transcribed speech drops them), a different symbol costs more. Values with a leading/trailing
//    or free-standing "-", "+" or "&" also match their spoken form ("EdelGold B minus", "nuts and
//    bolts"). Quotes, brackets and sentence punctuation are never part of a value.
//  - German "Uhr" after a number is a clock time ("um 15 Uhr"), never a name; so is "o'clock".
//  - A match may not cross sentence punctuation (, . ; : ! ?); a "." or "," between two tokens
//    without spaces ("M1.0x4", "1,5") is part of a value, not punctuation.
//  - Candidates are chosen greedily, longest (in tokens, then characters) first, then by score;
//    chosen spans never overlap. Equally good readings of the same span (the same surface form
//    listed under two entity types or two values) are all returned; the engine decides between
//    types using the predicted intent (see languageModel.ts).
import type { EntityType } from '../nlu.ts';
import { typoDistance } from './editDistance.ts';
import { baseLanguage, stem } from './stem.ts';
import { numberWordValue } from './numberWords.ts';
import { hasDigit, tokenize, type Token } from './tokens.ts';

export interface EntityReading {
  readonly entity: string;
  readonly value: string;
}

export interface EntityMatch {
  /** UTF-16 offsets into the original text; `end` is exclusive. */
  readonly start: number;
  readonly end: number;
  /** Token index range [tokenStart, tokenEnd). */
  readonly tokenStart: number;
  readonly tokenEnd: number;
  /** 1 for an exact match, lower for inflected, misspelt or symbol-less matches. */
  readonly confidence: number;
  /** Equally good readings, in declaration order (entity types, then values). Never empty. */
  readonly readings: readonly EntityReading[];
}

export interface AnnotatedSurface {
  readonly entity: string;
  readonly value: string;
  readonly text: string;
}

export interface EntityMatcherInput {
  readonly lang: string;
  readonly types: readonly EntityType[];
  /** Surface forms annotated in training examples; learnt as additional synonyms. */
  readonly annotated: readonly AnnotatedSurface[];
  /** Folded words the corpus uses outside entity spans; they match entity words only exactly. */
  readonly ordinaryWords: ReadonlySet<string>;
}

interface Pattern {
  readonly entity: string;
  readonly value: string;
  /** Folded words. */
  readonly words: readonly string[];
  /** Stem of the words run together, for compounds ("goldenes Gehäuse" → "goldgehaus"). */
  readonly compound: string | null;
  /** Significant symbols attached before the first / after the last word ("-" of "B-"). */
  readonly leading: string;
  readonly trailing: string;
  /** Declaration order, for deterministic tie-breaking. */
  readonly order: number;
}

const INFLECTED = 0.95;
const SCORE_CACHE_LIMIT = 50_000;
/** German separable particles and verb prefixes, for "anschrauben" ~ "schrauben". */
const VERB_PREFIXES = new Set([
  'an',
  'auf',
  'ab',
  'aus',
  'ein',
  'fest',
  'dran',
  'drauf',
  'zusammen',
  'ver',
  'be',
  'hin',
  'her',
  'mit',
  'zu',
]);

/** A separable particle or prefix, also with the "zu" of an infinitive after it ("an", "anzu"). */
function separablePrefix(prefix: string): boolean {
  return VERB_PREFIXES.has(prefix) || (prefix.endsWith('zu') && VERB_PREFIXES.has(prefix.slice(0, -2)));
}
const FUZZY_PER_EDIT = 0.1;
const SPLIT_OR_JOIN = 0.97;
/** A word of a numbered name cut short ("rect 5"): less sure than a misspelling of one letter. */
const ABBREVIATED = 0.85;
const MISSING_SYMBOL = 0.95;
const CONFLICTING_SYMBOL = 0.7;
const MIN_CONFIDENCE = 0.5;

/** Never part of a value: quotes, brackets, sentence punctuation. */
const IGNORABLE = /[\s"'`„“”‚‘’«»‹›()[\]{}<>.,;:!?¿¡]/u;
const CLAUSE_BREAK = /[.,;:!?]/u;
const INTRA_WORD_SEPARATOR = /^[.,]$/u;
const WORD_CHAR = /[\p{L}\p{N}\p{M}]/u;
const DASHES = /[\u2010-\u2015\u2212]/g;

const SPOKEN_SYMBOLS: Readonly<Record<string, Readonly<Record<string, readonly string[]>>>> = {
  '-': { '*': ['minus'] },
  '+': { '*': ['plus'] },
  '&': { en: ['and'], de: ['und'], '*': ['and', 'und'] },
};

function spokenForms(symbol: string, lang: string): readonly string[] {
  const forms = SPOKEN_SYMBOLS[symbol];
  if (forms === undefined) return [];
  return forms[lang.split('-')[0]!.toLowerCase()] ?? forms['*'] ?? [];
}

function significant(chars: string): string {
  let out = '';
  for (const c of chars.replace(DASHES, '-')) if (!IGNORABLE.test(c) && !WORD_CHAR.test(c)) out += c;
  return out;
}

/**
 * Characters between two tokens contain no sentence punctuation. A lone "." or "," directly
 * between two tokens, without spaces, is a decimal or part-number separator ("M1.0x4", "1,5 mm"),
 * not the end of a clause.
 */
function joinable(text: string, from: number, to: number): boolean {
  const gap = text.slice(from, to);
  return !CLAUSE_BREAK.test(gap) || INTRA_WORD_SEPARATOR.test(gap);
}

export class EntityMatcher {
  private readonly byInitial = new Map<string, Pattern[]>();
  /** For exact matching (training-time annotation): patterns by their first word. */
  private readonly byFirstWord = new Map<string, Pattern[]>();
  private readonly ordinaryWords: ReadonlySet<string>;
  private readonly lang: string;
  private readonly german: boolean;
  private readonly scores = new Map<string, number>();
  /** Patterns of several words by the first letter of their compound stem. */
  private readonly compounds = new Map<string, Pattern[]>();

  constructor(input: EntityMatcherInput) {
    this.ordinaryWords = input.ordinaryWords;
    this.lang = input.lang;
    this.german = baseLanguage(input.lang) === 'de';

    const seen = new Set<string>();
    const surfaces = new Set<string>();
    let order = 0;
    const addSurface = (entity: string, value: string, surface: string): void => {
      const id = `${entity}\u0000${value}\u0000${surface}`;
      if (surfaces.has(id)) return;
      surfaces.add(id);
      for (const p of this.compile(entity, value, surface, input.lang, order++)) {
        const key = `${entity}\u0000${value}\u0000${p.leading}\u0000${p.words.join(' ')}\u0000${p.trailing}`;
        if (seen.has(key)) continue;
        seen.add(key);
        const initial = p.words[0]![0]!;
        let list = this.byInitial.get(initial);
        if (list === undefined) {
          list = [];
          this.byInitial.set(initial, list);
        }
        list.push(p);
        let exact = this.byFirstWord.get(p.words[0]!);
        if (exact === undefined) {
          exact = [];
          this.byFirstWord.set(p.words[0]!, exact);
        }
        exact.push(p);
        if (p.compound !== null) {
          let list2 = this.compounds.get(p.compound[0]!);
          if (list2 === undefined) {
            list2 = [];
            this.compounds.set(p.compound[0]!, list2);
          }
          list2.push(p);
        }
      }
    };
    for (const type of input.types) {
      for (const v of type.values) {
        addSurface(type.name, v.value, v.value);
        for (const s of v.synonyms) addSurface(type.name, v.value, s);
      }
    }
    for (const a of input.annotated) addSurface(a.entity, a.value, a.text);
  }

  /** The written pattern plus its spoken variants ("B-" → "b minus"). */
  private compile(entity: string, value: string, surface: string, lang: string, order: number): Pattern[] {
    const tokens = tokenize(surface);
    if (tokens.length === 0) return [];
    const words = tokens.map((t) => t.folded);
    const leading = significant(surface.slice(0, tokens[0]!.start));
    const trailing = significant(surface.slice(tokens[tokens.length - 1]!.end));
    const compound = words.length > 1 && !words.some(hasDigit) ? words.map((w) => stem(w, lang)).join('') : null;
    const patterns: Pattern[] = [{ entity, value, words, compound, leading, trailing, order }];
    for (const spoken of spokenForms(trailing, lang)) {
      patterns.push({ entity, value, words: [...words, spoken], compound: null, leading, trailing: '', order });
    }
    for (const spoken of spokenForms(leading, lang)) {
      patterns.push({ entity, value, words: [spoken, ...words], compound: null, leading: '', trailing, order });
    }
    // Free-standing symbols between words ("Nuts & Bolts"): insert the spoken word.
    const internal: string[] = [];
    let hasSpokenGap = false;
    for (let i = 0; i < tokens.length; i++) {
      internal.push(words[i]!);
      const next = tokens[i + 1];
      if (next === undefined) break;
      const gap = surface.slice(tokens[i]!.end, next.start);
      const spoken = /\s/.test(gap) ? spokenForms(significant(gap), lang)[0] : undefined;
      if (spoken !== undefined) {
        internal.push(spoken);
        hasSpokenGap = true;
      }
    }
    if (hasSpokenGap) patterns.push({ entity, value, words: internal, compound: null, leading, trailing, order });
    return patterns;
  }

  /** Similarity of an utterance word to a dictionary word, 0 when they do not match. */
  private tokenScore(u: string, w: string, exactOnly: boolean, composite: boolean): number {
    if (u === w) return 1;
    if (exactOnly) return 0;
    // A number said as a word, as a speech recogniser writes it: "block seven" is "Rectangle 7".
    if (/^\d+$/.test(w) && !hasDigit(u)) return numberWordValue(u, this.lang) === Number(w) ? INFLECTED : 0;
    if (hasDigit(u) || hasDigit(w)) return 0;
    if (!composite && this.ordinaryWords.has(u)) return 0;
    // The same pairs come up for every pattern and every utterance: remember them (bounded).
    const key = `${u}\u0000${w}`;
    const known = this.scores.get(key);
    if (known !== undefined) return known;
    const score = this.similarity(u, w);
    if (this.scores.size >= SCORE_CACHE_LIMIT) this.scores.clear();
    this.scores.set(key, score);
    return score;
  }

  private similarity(u: string, w: string): number {
    const su = stem(u, this.lang);
    const sw = stem(w, this.lang);
    // A stem of at least 3 letters: "die" and "dies" are not one word.
    if (su === sw && su.length >= 3) return INFLECTED;
    const d = typoDistance(u, w);
    if (d !== undefined) return 1 - FUZZY_PER_EDIT * d;
    const ds = su.length >= 4 ? typoDistance(su, sw) : undefined;
    if (ds !== undefined) return INFLECTED - FUZZY_PER_EDIT * ds;
    // A German verb with a separable particle or prefix: "anschrauben", "festkleben" ~ "schrauben", "kleben".
    if (
      this.german &&
      sw.length >= 4 &&
      su.length > sw.length &&
      su.endsWith(sw) &&
      separablePrefix(su.slice(0, su.length - sw.length))
    )
      return INFLECTED * INFLECTED;
    return 0;
  }

  /**
   * Best alignment of pattern words [pi..] to utterance tokens [ui..]; `end` = next token index.
   * Memoised per (pi, ui) in `memo` (cleared by the caller per pattern and start), so the
   * split/join branches stay linear even for long annotated surface forms.
   */
  private align(
    p: Pattern,
    pi: number,
    ui: number,
    tokens: readonly Token[],
    text: string,
    exactOnly: boolean,
    memo: Map<number, { end: number; score: number } | null>,
  ): { end: number; score: number } | null {
    if (pi === p.words.length) return { end: ui, score: 1 };
    const key = pi * (tokens.length + 1) + ui;
    const known = memo.get(key);
    if (known !== undefined) return known;
    const result = this.alignStep(p, pi, ui, tokens, text, exactOnly, memo);
    memo.set(key, result);
    return result;
  }

  private alignStep(
    p: Pattern,
    pi: number,
    ui: number,
    tokens: readonly Token[],
    text: string,
    exactOnly: boolean,
    memo: Map<number, { end: number; score: number } | null>,
  ): { end: number; score: number } | null {
    const t = tokens[ui];
    if (t === undefined) return null;
    if (pi > 0 && !joinable(text, tokens[ui - 1]!.end, t.start)) return null;
    let best: { end: number; score: number } | null = null;
    const consider = (score: number, nextPi: number, nextUi: number): void => {
      if (score <= 0 || (best !== null && score <= best.score)) return;
      const rest = this.align(p, nextPi, nextUi, tokens, text, exactOnly, memo);
      if (rest !== null && score * rest.score > (best?.score ?? 0)) best = { end: rest.end, score: score * rest.score };
    };
    const w = p.words[pi]!;
    consider(this.tokenScore(t.folded, w, exactOnly, false), pi + 1, ui + 1);
    if (exactOnly) return best;
    // The word of a numbered name cut short, as shop-floor shorthand does ("rect 5" for
    // "Rectangle 5"): a start of 3 letters or more, with the number after it said in full.
    const number = p.words[pi + 1];
    if (
      number !== undefined &&
      /^\d+$/.test(number) &&
      t.folded.length >= 3 &&
      w.length >= t.folded.length + 2 &&
      w.startsWith(t.folded) &&
      !hasDigit(t.folded)
    )
      consider(ABBREVIATED, pi + 1, ui + 1);
    const next = tokens[ui + 1];
    if (next !== undefined && joinable(text, t.end, next.start)) {
      consider(this.tokenScore(t.folded + next.folded, w, false, true) * SPLIT_OR_JOIN, pi + 1, ui + 2);
    }
    const w2 = p.words[pi + 1];
    if (w2 !== undefined) consider(this.tokenScore(t.folded, w + w2, false, true) * SPLIT_OR_JOIN, pi + 2, ui + 1);
    return best;
  }

  /**
   * Whether the word at `i` is the unit of a clock time: German "Uhr" after a number ("um 15 Uhr",
   * "gegen drei Uhr") is the hour, not the watch the word also names; English "o'clock" likewise.
   */
  private clockTime(tokens: readonly Token[], i: number): boolean {
    const t = tokens[i]!;
    const unitAt = this.german
      ? t.folded === 'uhr'
        ? i
        : -1
      : t.folded === 'o' && tokens[i + 1]?.folded === 'clock'
        ? i
        : -1;
    const number = tokens[unitAt - 1];
    return (
      number !== undefined &&
      (/^\d{1,2}$/.test(number.folded) || numberWordValue(number.folded, this.lang) !== undefined)
    );
  }

  /**
   * Entity spans in `text` (whose tokens are `tokens`), sorted by start. With `exactOnly`, only
   * exact dictionary matches are returned (used to annotate training examples consistently).
   */
  find(text: string, tokens: readonly Token[], exactOnly = false): EntityMatch[] {
    interface Candidate {
      start: number;
      end: number;
      tokenStart: number;
      tokenEnd: number;
      score: number;
      pattern: Pattern;
    }
    const candidates = new Map<string, Candidate>();
    const memo = new Map<number, { end: number; score: number } | null>();
    for (let ui = 0; ui < tokens.length; ui++) {
      const t = tokens[ui]!;
      if (!exactOnly && !hasDigit(t.folded) && t.folded.length >= 6) {
        // One word for several: a German compound of the pattern's words.
        const st = stem(t.folded, this.lang);
        for (const p of this.compounds.get(st[0]!) ?? []) {
          const d = p.compound === st ? 0 : typoDistance(st, p.compound!);
          if (d === undefined) continue;
          const score = SPLIT_OR_JOIN * INFLECTED - FUZZY_PER_EDIT * d;
          const key = `${ui}:${ui + 1}:${t.start}:${t.end}:${p.entity}\u0000${p.value}`;
          const old = candidates.get(key);
          if (old === undefined || score > old.score)
            candidates.set(key, { start: t.start, end: t.end, tokenStart: ui, tokenEnd: ui + 1, score, pattern: p });
        }
      }
      let patterns = exactOnly ? this.byFirstWord.get(t.folded) : this.byInitial.get(t.folded[0]!);
      if (!exactOnly && this.german) {
        // "anschrauben": also the words that start where the verb after its prefix starts.
        for (const particle of VERB_PREFIXES) {
          // Also with the "zu" of an infinitive between particle and verb ("anzuschrauben").
          for (const prefix of [particle, `${particle}zu`]) {
            if (t.folded.length > prefix.length + 3 && t.folded.startsWith(prefix))
              patterns = [...(patterns ?? []), ...(this.byInitial.get(t.folded[prefix.length]!) ?? [])];
          }
        }
      }
      for (const p of patterns ?? []) {
        memo.clear();
        const aligned = this.align(p, 0, ui, tokens, text, exactOnly, memo);
        if (aligned === null) continue;
        let score = aligned.score;
        let start = t.start;
        let end = tokens[aligned.end - 1]!.end;
        if (p.trailing !== '') {
          const run = symbolRunAfter(text, end);
          const consumed = consume(run, p.trailing);
          if (consumed >= 0) end += consumed;
          else score *= significant(run) === '' ? MISSING_SYMBOL : CONFLICTING_SYMBOL;
        }
        if (p.leading !== '') {
          const run = symbolRunBefore(text, start);
          const consumed = consumeBackwards(run, p.leading);
          if (consumed >= 0) start -= consumed;
          else score *= significant(run) === '' ? MISSING_SYMBOL : CONFLICTING_SYMBOL;
        }
        if (exactOnly ? score < 1 : score < MIN_CONFIDENCE) continue;
        const key = `${ui}:${aligned.end}:${start}:${end}:${p.entity}\u0000${p.value}`;
        const old = candidates.get(key);
        if (old === undefined || score > old.score || (score === old.score && p.order < old.pattern.order)) {
          candidates.set(key, { start, end, tokenStart: ui, tokenEnd: aligned.end, score, pattern: p });
        }
      }
    }
    const sorted = [...candidates.values()]
      .filter((c) => !this.clockTime(tokens, c.tokenStart))
      .sort(
        (a, b) =>
          b.tokenEnd - b.tokenStart - (a.tokenEnd - a.tokenStart) ||
          b.end - b.start - (a.end - a.start) ||
          b.score - a.score ||
          a.start - b.start ||
          a.pattern.order - b.pattern.order,
      );
    const taken: EntityMatch[] = [];
    const used = new Array<boolean>(tokens.length).fill(false);
    for (const c of sorted) {
      let free = true;
      for (let i = c.tokenStart; i < c.tokenEnd; i++) if (used[i]) free = false;
      if (!free) continue;
      for (let i = c.tokenStart; i < c.tokenEnd; i++) used[i] = true;
      const readings = sorted
        .filter(
          (o) =>
            o.tokenStart === c.tokenStart &&
            o.tokenEnd === c.tokenEnd &&
            o.start === c.start &&
            o.end === c.end &&
            Math.abs(o.score - c.score) < 1e-9,
        )
        .sort((a, b) => a.pattern.order - b.pattern.order)
        .map((o) => ({ entity: o.pattern.entity, value: o.pattern.value }));
      // A name said with a synonym overlapping it ("Crystalclear 45mm cover glass": the name and
      // the synonym "45mm cover glass") is one mention: the span grows over the overlapping, free
      // part of a candidate for the same single value.
      let { start, end, tokenStart, tokenEnd } = c;
      if (readings.length === 1) {
        for (const o of sorted) {
          if (o.pattern.entity !== c.pattern.entity || o.pattern.value !== c.pattern.value) continue;
          if (
            !(o.tokenStart < tokenEnd && tokenStart < o.tokenEnd) ||
            (o.tokenStart >= tokenStart && o.tokenEnd <= tokenEnd)
          )
            continue;
          let free = true;
          for (let i = o.tokenStart; i < o.tokenEnd; i++)
            if (used[i] && (i < tokenStart || i >= tokenEnd)) free = false;
          if (!free) continue;
          for (let i = o.tokenStart; i < o.tokenEnd; i++) used[i] = true;
          tokenStart = Math.min(tokenStart, o.tokenStart);
          tokenEnd = Math.max(tokenEnd, o.tokenEnd);
          start = Math.min(start, o.start);
          end = Math.max(end, o.end);
        }
      }
      taken.push({ start, end, tokenStart, tokenEnd, confidence: c.score, readings });
    }
    return taken.sort((a, b) => a.start - b.start);
  }
}

/** Non-word, non-space characters directly after `pos`. */
function symbolRunAfter(text: string, pos: number): string {
  let i = pos;
  while (i < text.length && !WORD_CHAR.test(text[i]!) && !/\s/.test(text[i]!)) i++;
  return text.slice(pos, i);
}

function symbolRunBefore(text: string, pos: number): string {
  let i = pos;
  while (i > 0 && !WORD_CHAR.test(text[i - 1]!) && !/\s/.test(text[i - 1]!)) i--;
  return text.slice(i, pos);
}

/** Length of the prefix of `run` whose significant characters are `symbols`, or −1. */
function consume(run: string, symbols: string): number {
  let matched = 0;
  for (let i = 0; i < run.length; i++) {
    const c = run[i]!.replace(DASHES, '-');
    if (IGNORABLE.test(c)) continue;
    if (c !== symbols[matched]) return -1;
    matched++;
    if (matched === symbols.length) return i + 1;
  }
  return -1;
}

function consumeBackwards(run: string, symbols: string): number {
  let matched = 0;
  for (let i = run.length - 1; i >= 0; i--) {
    const c = run[i]!.replace(DASHES, '-');
    if (IGNORABLE.test(c)) continue;
    if (c !== symbols[symbols.length - 1 - matched]) return -1;
    matched++;
    if (matched === symbols.length) return run.length - i;
  }
  return -1;
}
