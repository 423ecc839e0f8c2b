// Self-repairs in speech (Levelt 1983, "Monitoring and self-repair in speech"): a speaker who slips
// stops, says an editing term ("sorry", "I mean", "nein") and starts again: "bring me the EdelGold,
// sorry, the EdelSilver C", "prüf die, nein, verschick die fertige Uhr". What the repair replaces
// (the reparandum) no longer counts, neither for the task nor for its arguments. Shared by the NLU
// engine, which classifies the repaired sentence, and the dialogue, which takes the arguments from it.
//
// The reparandum is found from the shape of the repair, not from what is said: a repair usually
// restarts with the word that began the slip ("the EdelGold, sorry, the EdelSilver C", "fürs
// Berger-, nee, fürs goldene Gehäuse"), so the slip runs from the last earlier occurrence of the
// repair's first word; a speaker who broke off inside a phrase ("inspect the, no, ship …") dropped
// the whole clause so far. Otherwise ("paint ball 2 red, no, yellow") only the editing term is known:
// a value after it replaces one of the same kind before it, which the caller decides (`repair`).
import { baseLanguage } from './stem.ts';
import { tokenize, type Token } from './tokens.ts';

interface RepairWords {
  /** Editing terms (folded; several words are a phrase). */
  readonly editing: readonly string[];
  /** Editing terms that mark a repair without a pause before them ("the small I mean the large"). */
  readonly phrases: readonly string[];
  /** What opens a negated clause: "don't inspect it, ship it", "no glue, screw it" say what not to do, then what to do. */
  readonly negations: readonly string[];
  /** Hesitations that may stand beside an editing term ("äh nein"). */
  readonly hesitations: readonly string[];
  /**
   * Words that cannot end a phrase: a speaker who stops after one broke the phrase off. Articles and
   * prepositions that are no verb particle ("kleb es an," ends a clause, "für," does not).
   */
  readonly unfinished: readonly string[];
}

const WORDS: Readonly<Record<string, RepairWords>> = {
  en: {
    editing: ['sorry', 'no', 'nope', 'wait', 'rather', 'actually', 'oops', 'pardon'],
    phrases: ['i mean', 'i meant', 'or rather', 'that is', 'no wait'],
    negations: ['don t', 'dont', 'do not', 'not', 'never', 'no'],
    hesitations: ['uh', 'um', 'er', 'erm', 'uhm', 'hm'],
    unfinished: ['the', 'a', 'an', 'my', 'your', 'for', 'onto', 'with', 'of', 'and'],
  },
  de: {
    editing: ['nein', 'nee', 'sorry', 'entschuldigung', 'pardon', 'warte', 'halt', 'vielmehr', 'beziehungsweise'],
    phrases: ['ich meine', 'ich mein', 'ich meinte', 'besser gesagt', 'oder besser', 'nein warte'],
    negations: ['nicht', 'kein', 'keine', 'keinen', 'keinem', 'nie'],
    hesitations: ['aeh', 'aehm', 'oeh', 'hm', 'hmm', 'em'],
    unfinished: [
      'der',
      'die',
      'das',
      'den',
      'dem',
      'des',
      'ein',
      'eine',
      'einen',
      'einem',
      'mein',
      'meine',
      'fuer',
      'fuers',
      'aufs',
      'am',
      'zum',
      'zur',
      'und',
    ],
  },
};

export interface TextRange {
  readonly start: number;
  readonly end: number;
}

export interface SelfRepair {
  /** What the repair replaces; null when only the editing term is known ("red, no, yellow"). */
  readonly reparandum: TextRange | null;
  /** The editing term with the hesitations around it. */
  readonly editing: TextRange;
  /** The repair: from after the editing term to the next clause punctuation or the end. */
  readonly repair: TextRange;
}

const PAUSE = /[,;:\u2013\u2014-]|\.\.\./;
const SENTENCE_END = /[.!?]/;

/** Length in tokens of the longest listed phrase at `i`, 0 if none. */
function phraseAt(tokens: readonly Token[], i: number, phrases: readonly string[]): number {
  let best = 0;
  for (const p of phrases) {
    const parts = p.split(' ');
    if (parts.length > best && parts.every((w, k) => tokens[i + k]?.folded === w)) best = parts.length;
  }
  return best;
}

/** The self-repairs of an utterance, in text order. */
export function selfRepairs(text: string, lang: string, tokens: readonly Token[] = tokenize(text)): SelfRepair[] {
  const w = WORDS[baseLanguage(lang)];
  if (w === undefined) return [];
  const between = (a: number, b: number) => text.slice(tokens[a]!.end, tokens[b]!.start);
  const out: SelfRepair[] = [];
  // Where the current stretch of speech began: the sentence start or the end of the last repair.
  let from = 0;
  for (let i = 0; i < tokens.length; i++) {
    if (i > 0 && SENTENCE_END.test(between(i - 1, i))) from = i;
    const paused = i > 0 && PAUSE.test(between(i - 1, i));
    let j = i;
    let terms = 0;
    let phrase = false;
    for (;;) {
      const p = phraseAt(tokens, j, w.phrases);
      if (p > 0) {
        j += p;
        terms++;
        phrase = true;
        continue;
      }
      if (phraseAt(tokens, j, w.editing) > 0) {
        j++;
        terms++;
        continue;
      }
      if (phraseAt(tokens, j, w.hesitations) > 0) {
        j++;
        continue;
      }
      break;
    }
    if (terms === 0) continue;
    // Nothing before it to repair ("no wait, I meant …"), or nothing after it; a single editing
    // word is one only between pauses ("ball 2, sorry, ball 9"): "no screws" is none.
    if (i <= from || j >= tokens.length || (!phrase && !(paused && PAUSE.test(between(j - 1, j))))) {
      i = j - 1;
      continue;
    }
    const onset = tokens[j]!;
    let k = i - 1;
    while (k >= from && tokens[k]!.folded !== onset.folded) k--;
    let reparandum: TextRange | null = null;
    if (k >= from) reparandum = { start: tokens[k]!.start, end: tokens[i - 1]!.end };
    else if (w.unfinished.includes(tokens[i - 1]!.folded)) {
      // Broken off inside a phrase: the clause so far is dropped, from its last pause.
      let c = i - 1;
      while (c > from && !PAUSE.test(between(c - 1, c))) c--;
      reparandum = { start: tokens[c]!.start, end: tokens[i - 1]!.end };
    }
    let e = j;
    while (e + 1 < tokens.length && !PAUSE.test(between(e, e + 1)) && !SENTENCE_END.test(between(e, e + 1))) e++;
    out.push({
      reparandum,
      editing: { start: tokens[i]!.start, end: tokens[j - 1]!.end },
      repair: { start: onset.start, end: tokens[e]!.end },
    });
    from = j;
    i = j - 1;
  }
  return [...out, ...negatedClauses(text, tokens, w)].sort((a, b) => a.editing.start - b.editing.start);
}

/**
 * A clause that opens with a negation and a clause after it that does not ("don't inspect it, ship
 * the watch", "nicht prüfen, verschicken"): the first says what not to do, so it counts as a slip
 * whose repair is the next clause; there is no editing term.
 */
function negatedClauses(text: string, tokens: readonly Token[], w: RepairWords): SelfRepair[] {
  const clauses: { from: number; to: number }[] = [];
  let from = 0;
  for (let i = 1; i <= tokens.length; i++) {
    if (
      i === tokens.length ||
      PAUSE.test(text.slice(tokens[i - 1]!.end, tokens[i]!.start)) ||
      SENTENCE_END.test(text.slice(tokens[i - 1]!.end, tokens[i]!.start))
    ) {
      clauses.push({ from, to: i });
      from = i;
    }
  }
  // A negation with what it negates: "no glue", not the editing terms "no" or "no wait" on their own.
  const negated = (c: { from: number; to: number }) => {
    const n = phraseAt(tokens, c.from, w.negations);
    if (n === 0) return false;
    for (let k = c.from + n; k < c.to; k++)
      if (phraseAt(tokens, k, w.editing) === 0 && phraseAt(tokens, k, w.hesitations) === 0) return true;
    return false;
  };
  const out: SelfRepair[] = [];
  for (let k = 0; k + 1 < clauses.length; k++) {
    const c = clauses[k]!;
    const next = clauses[k + 1]!;
    if (!negated(c) || negated(next)) continue;
    const end = tokens[c.to - 1]!.end;
    out.push({
      reparandum: { start: tokens[c.from]!.start, end },
      editing: { start: end, end },
      repair: { start: tokens[next.from]!.start, end: tokens[next.to - 1]!.end },
    });
  }
  return out;
}

/**
 * The text with every reparandum and editing term blanked out by spaces, so that offsets into it
 * are offsets into what was said: what a listener keeps of the utterance.
 */
export function withoutReparanda(
  text: string,
  lang: string,
  repairs: readonly SelfRepair[] = selfRepairs(text, lang),
): string {
  let out = text;
  for (const r of repairs) {
    for (const range of r.reparandum ? [r.reparandum, r.editing] : [r.editing]) {
      out = out.slice(0, range.start) + ' '.repeat(range.end - range.start) + out.slice(range.end);
    }
  }
  return out;
}
