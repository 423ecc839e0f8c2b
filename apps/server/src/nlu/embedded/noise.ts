// Training material for the implicit out-of-scope class. A softmax over the task intents alone
// must spread all probability over those intents, so "the weather is nice" would confidently
// become some task. Three kinds of negatives teach the extra class what "none of these" looks like:
//  - word salads: 3–7 words drawn from the corpus' own vocabulary in random order (known words,
//    wrong shapes — what a misheard sentence looks like),
//  - pseudo-words: random letter strings (unknown words, high #oov — keyboard mash, noise),
//  - a short built-in list of generic off-domain requests per language.
// The generic phrases avoid greetings, yes/no, help, stop and cancel, which dialogue corpora often
// have as real intents; the engine also drops any phrase that mentions a corpus entity value or
// has the same shape as a training example.
import type { Prng } from './prng.ts';
import type { ShapeToken } from './features.ts';
import type { Lexicon } from '../lexicon/lexicon.ts';

export const GENERIC_OUT_OF_SCOPE: Readonly<Record<string, readonly string[]>> = {
  en: [
    "what's the weather like today",
    'tell me a joke',
    'play some music',
    'who won the football game yesterday',
    'what is the capital of france',
    'how do I bake bread',
    'set an alarm for seven',
    'order a pizza for lunch',
    'book a flight to london',
    'how old is the universe',
    'translate this into spanish',
    'what is the meaning of life',
    'remind me to call my mother',
    'how tall is mount everest',
    'recommend a good movie',
    'is it going to rain tomorrow',
    'sing me a song',
    "what's on tv tonight",
    'read me the news',
    'how much is a bitcoin worth',
    'where can I park my car',
    'what is your favourite food',
    'how many people live in berlin',
    'who wrote romeo and juliet',
    'my cat is sleeping on the sofa',
  ],
  de: [
    'wie wird das Wetter morgen',
    'erzähl mir einen Witz',
    'spiel etwas Musik',
    'wer hat gestern das Fußballspiel gewonnen',
    'was ist die Hauptstadt von Frankreich',
    'wie backe ich Brot',
    'stell einen Wecker auf sieben Uhr',
    'bestell mir eine Pizza zum Mittagessen',
    'buche einen Flug nach London',
    'wie alt ist das Universum',
    'übersetze das ins Spanische',
    'was ist der Sinn des Lebens',
    'erinnere mich daran meine Mutter anzurufen',
    'wie hoch ist die Zugspitze',
    'empfiehl mir einen guten Film',
    'regnet es morgen',
    'sing mir ein Lied',
    'was läuft heute im Fernsehen',
    'lies mir die Nachrichten vor',
    'wie viel ist ein Bitcoin wert',
    'wo kann ich mein Auto parken',
    'was ist dein Lieblingsessen',
    'wie viele Menschen leben in Berlin',
    'wer hat Faust geschrieben',
    'meine Katze schläft auf dem Sofa',
  ],
};

const LETTERS = 'abcdefghijklmnopqrstuvwxyz';

/** Random word orders over the corpus vocabulary (placeholders included: they occur in real input). */
export function wordSalads(vocabulary: readonly ShapeToken[], count: number, rng: Prng): ShapeToken[][] {
  if (vocabulary.length === 0) return [];
  const salads: ShapeToken[][] = [];
  for (let i = 0; i < count; i++) {
    const length = 3 + rng.int(5);
    const salad: ShapeToken[] = [];
    for (let j = 0; j < length; j++) salad.push(rng.pick(vocabulary));
    salads.push(salad);
  }
  return salads;
}

/** 1–4 random letter strings of length 3–9. */
export function pseudoWords(count: number, rng: Prng): ShapeToken[][] {
  const out: ShapeToken[][] = [];
  for (let i = 0; i < count; i++) {
    const n = 1 + rng.int(4);
    const shape: ShapeToken[] = [];
    for (let j = 0; j < n; j++) shape.push(pseudoWord(rng));
    out.push(shape);
  }
  return out;
}

function pseudoWord(rng: Prng): ShapeToken {
  const length = 3 + rng.int(7);
  let w = '';
  for (let k = 0; k < length; k++) w += LETTERS[rng.int(LETTERS.length)];
  return { folded: w, norm: w, placeholder: false, stem: w };
}

/**
 * An in-domain sentence with `count` unknown words swapped in for a word (or inserted). Without these,
 * every training sentence of an intent consists of known words only, while every gibberish
 * negative consists of unknown ones, so the classifier learns "an unknown word means out of
 * scope" and rejects real paraphrases such as "ich bräuchte den Kühlkörper".
 */
export function withUnknownWord(shape: readonly ShapeToken[], rng: Prng, count = 1): ShapeToken[] {
  const out = [...shape];
  for (let n = 0; n < count; n++) {
    const words = out.flatMap((t, i) => (t.placeholder ? [] : [i]));
    if (words.length > 1 && rng.next() < 0.5) out[rng.pick(words)] = pseudoWord(rng);
    else out.splice(rng.int(out.length + 1), 0, pseudoWord(rng));
  }
  return out;
}

/**
 * An in-domain sentence with one word exchanged for a synonym from the lexicon that the corpus does
 * not use ("send the X to the customer" → "mail the X to the customer"), carrying the synonym's own
 * concepts. A template corpus uses few verbs per task, so without these copies the classifier can
 * learn every sentence from its words alone and leaves the lexicon's concepts, which are all an
 * unseen verb brings, nearly without weight. Undefined when no word of the sentence has a synonym
 * outside `known`.
 */
export function withSynonym(
  shape: readonly ShapeToken[],
  lexicon: Lexicon,
  known: ReadonlySet<string>,
  rng: Prng,
  depth: number,
): ShapeToken[] | undefined {
  const candidates: { i: number; key: string }[] = [];
  shape.forEach((t, i) => {
    if (t.placeholder) return;
    for (const c of t.concepts ?? []) {
      if (c.level !== 0) continue;
      for (const key of lexicon.members(c.id))
        if (key !== t.stem && !key.includes(' ') && !known.has(key)) candidates.push({ i, key });
    }
  });
  if (candidates.length === 0) return undefined;
  const { i, key } = rng.pick(candidates);
  const t = shape[i]!;
  const concepts = [...lexicon.concepts(key, depth)].map(([id, level]) => ({ id, level }));
  const out = [...shape];
  out[i] = { folded: key, norm: key, placeholder: false, stem: key, ...(t.german ? { german: true } : {}), concepts };
  return out;
}
