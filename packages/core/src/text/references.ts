// Words that refer to an object instead of naming it ("bring it to me", "kleb es oben an", "hat das
// da Kratzer?"), shared by the NLU engine, which reads such a word as the object slot of a sentence
// ("bring __object__ to me" is a bring request), and the dialogue, which grounds it (§5.2.5).
import { questionTag } from './questionTags.ts';
import { baseLanguage } from './stem.ts';
import { tokenize, type Token } from './tokens.ts';

interface ReferenceWords {
  /** Always a reference: "it", "es". Folded words; several words are a phrase. */
  readonly pronouns: readonly string[];
  /** A reference only where no noun follows ("this" in "check this one", not in "this housing"). */
  readonly determiners: readonly string[];
  /** Words after a determiner that do not make it a noun's article: "bring this to me", "das da". */
  readonly after: readonly string[];
  /** Demonstratives that refer together with the noun after them: "this housing", "diese Kugel". */
  readonly demonstratives: readonly string[];
  /** Case-sensitive exceptions: a capitalised German `Sie` is "you". */
  readonly onlyLowerCase: readonly string[];
  /** Next to one of these, a pronoun is the empty subject of the sentence ("what time is it", "wie spät ist es"). */
  readonly expletiveNear: readonly string[];
  /** Conjunctions that open a clause: a pronoun after one stands first in its clause, as a subject. */
  readonly clauseOpeners: readonly string[];
  /** Complementizers: a clause-initial pronoun with one of these later is the placeholder of that clause. */
  readonly complementizers: readonly string[];
  /** Whether nouns are capitalised: then a clause-initial pronoun in a clause without a noun is impersonal ("es schneit bald"). */
  readonly capitalisedNouns: boolean;
}

const WORDS: Readonly<Record<string, ReferenceWords>> = {
  en: {
    pronouns: [
      'it',
      'them',
      'this one',
      'that one',
      'the same',
      'my current workpiece',
      'the current workpiece',
      'my workpiece',
    ],
    determiners: ['this', 'that', 'these', 'those'],
    after: [
      'to',
      'for',
      'on',
      'onto',
      'in',
      'into',
      'with',
      'please',
      'again',
      'off',
      'out',
      'over',
      'up',
      'here',
      'there',
      'and',
      'now',
      'too',
      'at',
      'from',
      'one',
    ],
    demonstratives: ['this', 'these', 'those'],
    onlyLowerCase: [],
    expletiveNear: ['is', 's', 'was', 'will', 'gets', 'looks', 'seems', 'rains', 'if', 'that', 'when'],
    clauseOpeners: ['and', 'but', 'so', 'because', 'if', 'when', 'that', 'maybe', 'or', 'as', 'since', 'though'],
    complementizers: ['if', 'that', 'whether', 'when'],
    capitalisedNouns: false,
  },
  de: {
    pronouns: [
      'es',
      'ihn',
      'ihm',
      'sie',
      'dasselbe',
      'dieselbe',
      'denselben',
      'das da',
      'den da',
      'die da',
      'mein aktuelles werkstueck',
      'meinem aktuellen werkstueck',
      'das aktuelle werkstueck',
      'dem aktuellen werkstueck',
      'mein werkstueck',
      'meinem werkstueck',
    ],
    determiners: ['das', 'dies', 'dieses', 'diese', 'diesen', 'diesem', 'dieser'],
    after: [
      'da',
      'an',
      'auf',
      'ab',
      'bitte',
      'mal',
      'noch',
      'hier',
      'dort',
      'mit',
      'zu',
      'zum',
      'zur',
      'in',
      'ins',
      'fest',
      'dran',
      'drauf',
      'und',
      'jetzt',
      'her',
      'rueber',
      'fuer',
      'oben',
      'unten',
      'links',
      'rechts',
    ],
    demonstratives: ['dieses', 'diese', 'diesen', 'diesem', 'dieser'],
    onlyLowerCase: ['sie'],
    expletiveNear: ['ist', 'war', 'wird', 'gibt', 'geht', 'regnet', 'sind'],
    clauseOpeners: ['und', 'aber', 'denn', 'weil', 'wenn', 'dass', 'ob', 'oder', 'vielleicht', 'falls', 'obwohl'],
    complementizers: ['dass', 'wenn', 'ob', 'falls'],
    capitalisedNouns: true,
  },
};

/** Every reference word of a language (for the dialogue's word lists). */
export function referenceWords(lang: string): readonly string[] {
  const w = WORDS[baseLanguage(lang)];
  return w ? [...w.pronouns, ...w.determiners] : [];
}

const ARTICLES = new Set([
  'the',
  'a',
  'an',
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
  'einer',
]);

const PAUSE = /[,;:.!?\u2013\u2014]/;
const SENTENCE_END = /[.!?]/;

/**
 * A pronoun that is the empty subject of its clause, told by its place in the sentence, not by the
 * verb: first in its clause (at the start, after a pause or a conjunction), with a complementizer
 * later ("it would be nice if …", "es wäre gut, wenn …") or, in a language that capitalises nouns,
 * in a clause without a noun ("ich glaube, es schneit bald"); or the subject of a question tag
 * ("…, isn't it?").
 */
function isExpletive(text: string, tokens: readonly Token[], i: number, w: ReferenceWords, lang: string): boolean {
  const gap = (a: number) => text.slice(tokens[a]!.end, tokens[a + 1]?.start ?? text.length);
  const previous = tokens[i - 1];
  const tag = questionTag(text, lang, tokens);
  if (tag !== null && tokens[i]!.start >= tag.start) return true;
  const initial = previous === undefined || PAUSE.test(gap(i - 1)) || w.clauseOpeners.includes(previous.folded);
  if (!initial) return false;
  let sentenceEnd = tokens.length;
  for (let k = i; k < tokens.length - 1; k++)
    if (SENTENCE_END.test(gap(k))) {
      sentenceEnd = k + 1;
      break;
    }
  if (tokens.slice(i + 1, sentenceEnd).some((t) => w.complementizers.includes(t.folded))) return true;
  if (!w.capitalisedNouns) return false;
  let clauseEnd = i + 1;
  while (clauseEnd < tokens.length && !PAUSE.test(gap(clauseEnd - 1))) clauseEnd++;
  const clause = tokens.slice(i + 1, clauseEnd);
  return clause.length > 0 && clause.every((t) => t.raw === t.raw.toLowerCase());
}

/**
 * A reference by what happened to the object: a head ("the one", "the part", "die", "das Teil")
 * with a relative clause in the past ("… you just painted", "…, das du eben gebracht hast"). The
 * clause's verb tells which object, not what to do with it: in "bring me the one you just painted"
 * the request is to bring. Per language: heads, words that may open the clause, its subjects and
 * adverbs, and how its verb ends it.
 */
interface RelativeWords {
  /** Words after an article that make a head ("one", "Teil"); `null`: the article alone is one ("die, die …"). */
  readonly heads: readonly string[];
  readonly articles: readonly string[];
  /** Relative pronouns ("that", "das", "die"); optional in English. */
  readonly relatives: readonly string[];
  readonly subjects: readonly string[];
  /** Words inside the clause around its verb ("just", "eben", "vorhin", "me"). */
  readonly fillers: readonly string[];
  /** German: the auxiliary that ends the clause after the participle ("hast"). */
  readonly auxiliaries: readonly string[];
  /** English past forms that do not end in -ed. */
  readonly irregularPast: readonly string[];
}

const RELATIVE: Readonly<Record<string, RelativeWords>> = {
  en: {
    heads: ['one', 'ones', 'part', 'thing', 'piece'],
    articles: ['the', 'that'],
    relatives: ['that', 'which'],
    subjects: ['you', 'we', 'i', 'they', 'it'],
    fillers: ['just', 'already', 'earlier', 'recently', 'me', 'us', 'over', 'here', 'now', 'before', 'back', 'in'],
    auxiliaries: [],
    irregularPast: ['brought', 'sent', 'made', 'put', 'got', 'took', 'gave', 'did', 'stuck', 'held', 'set', 'had'],
  },
  de: {
    heads: ['teil', 'ding', 'stueck'],
    articles: ['das', 'die', 'den', 'der', 'dem'],
    relatives: ['das', 'die', 'den', 'der', 'dem', 'welches', 'welche', 'welchen'],
    subjects: ['du', 'ihr', 'wir', 'ich', 'sie', 'er'],
    fillers: ['eben', 'gerade', 'vorhin', 'schon', 'mir', 'uns', 'grade', 'zuletzt', 'zuerst', 'her', 'hier'],
    auxiliaries: ['hast', 'hat', 'habt', 'haben', 'habe', 'hab', 'hattest', 'hatte'],
    irregularPast: [],
  },
};

/** Token count of a relative reference starting at token `i`, or 0. */
function relativeReferenceAt(
  text: string,
  tokens: readonly Token[],
  i: number,
  lang: string,
  taken: readonly boolean[],
): number {
  const w = RELATIVE[baseLanguage(lang)];
  const free = (k: number) => tokens[k] !== undefined && !taken[k];
  if (w === undefined || !free(i) || !w.articles.includes(tokens[i]!.folded)) return 0;
  let j = i + 1;
  if (free(j) && w.heads.includes(tokens[j]!.folded)) j++;
  else if (baseLanguage(lang) !== 'de') return 0;
  const german = baseLanguage(lang) === 'de';
  if (german) {
    // "das Teil, das …", "die, die …": a comma, then the relative pronoun.
    if (!free(j) || !text.slice(tokens[j - 1]!.end, tokens[j]!.start).includes(',')) return 0;
    if (!w.relatives.includes(tokens[j]!.folded)) return 0;
    j++;
  } else if (free(j) && w.relatives.includes(tokens[j]!.folded)) j++;
  if (!free(j) || !w.subjects.includes(tokens[j]!.folded)) return 0;
  j++;
  // The clause: fillers and one verb, at most five words; English ends at its past form (and the
  // fillers after it), German at the auxiliary after the participle.
  for (let n = 0; n < 5 && free(j); n++, j++) {
    const f = tokens[j]!.folded;
    if (w.fillers.includes(f)) continue;
    if (german) {
      if (w.auxiliaries.includes(f)) return j + 1 - i;
      continue;
    }
    if ((f.length >= 5 && f.endsWith('ed')) || w.irregularPast.includes(f)) {
      let end = j + 1;
      while (free(end) && w.fillers.includes(tokens[end]!.folded)) end++;
      return end - i;
    }
    return 0;
  }
  return 0;
}

/** Whether the text refers to an object by what happened to it ("the one you just brought"). */
export function hasRelativeReference(text: string, lang: string, tokens: readonly Token[] = tokenize(text)): boolean {
  return tokens.some((_, i) => relativeReferenceAt(text, tokens, i, lang, []) > 0);
}

export interface ReferenceSpan {
  readonly tokenStart: number;
  readonly tokenEnd: number;
  readonly start: number;
  readonly end: number;
}

/**
 * Token spans of `tokens` that refer to an object. `taken` marks tokens already explained
 * (entity names): a determiner right before a name is that name's article. `text` is the text the
 * tokens were cut from, to see clause punctuation.
 */
export function referenceSpans(
  text: string,
  tokens: readonly Token[],
  lang: string,
  taken: readonly boolean[] = [],
): ReferenceSpan[] {
  const w = WORDS[baseLanguage(lang)];
  if (w === undefined) return [];
  const out: ReferenceSpan[] = [];
  const phrase = (i: number, words: readonly string[]) =>
    words.every((x, k) => tokens[i + k]?.folded === x && !taken[i + k]);
  for (let i = 0; i < tokens.length; i++) {
    if (taken[i]) continue;
    const t = tokens[i]!;
    if (w.onlyLowerCase.includes(t.folded) && t.raw !== t.raw.toLowerCase()) continue;
    let length = relativeReferenceAt(text, tokens, i, lang, taken);
    if (length > 0) {
      out.push({ tokenStart: i, tokenEnd: i + length, start: t.start, end: tokens[i + length - 1]!.end });
      i += length - 1;
      continue;
    }
    for (const p of w.pronouns) {
      const parts = p.split(' ');
      if (parts.length > length && phrase(i, parts)) length = parts.length;
    }
    if (
      length === 1 &&
      (w.expletiveNear.includes(tokens[i - 1]?.folded ?? '') ||
        w.expletiveNear.includes(tokens[i + 1]?.folded ?? '') ||
        isExpletive(text, tokens, i, w, lang))
    )
      length = 0;
    if (length === 0 && w.determiners.includes(t.folded)) {
      const next = tokens[i + 1];
      const clauseEnds = next === undefined || /[.,;:!?]/.test(text.slice(t.end, next.start));
      if (clauseEnds || (!taken[i + 1] && w.after.includes(next.folded))) length = 1;
      // "this housing", "diese Kugel": a demonstrative with a noun that is no name (names are taken).
      else if (
        w.demonstratives.includes(t.folded) &&
        !taken[i + 1] &&
        !w.expletiveNear.includes(next.folded) &&
        !ARTICLES.has(next.folded) &&
        /^\p{L}{3,}$/u.test(next.folded)
      )
        length = 2;
    }
    if (length > 0) {
      out.push({ tokenStart: i, tokenEnd: i + length, start: t.start, end: tokens[i + length - 1]!.end });
      i += length - 1;
    }
  }
  return out;
}
