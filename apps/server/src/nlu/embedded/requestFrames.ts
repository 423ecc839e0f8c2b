// A request wrapped in a wish, a plea or a causative frame states its action in the verb of the
// frame's complement: "I'd like the Watch 0815 to be dispatched" asks to dispatch it, "can I ask
// you to screw Ball 4 underneath" to screw it, "ich hätte gern, dass die Uhr versendet wird" to
// send it, "darf ich dich bitten, das Deckglas aufzukleben" to glue it on. The frame's own verb
// ("like", "want", "haben") is the verb of a plain "I'd like the …", so left in place it draws the
// request to bring_object. `statedRequest` rewrites such a shape to the request it states, the
// complement's verb first ("dispatch the __object__ …"), at parse time (features.ts toShape); the
// entities' spans are untouched (they come from the original text).
import { baseLanguage, stem } from '@skillflow/core';
import type { Lexicon } from '../lexicon/lexicon.ts';
import type { ShapeToken } from './shapeToken.ts';

/** English verbs whose complement names the action: a wish, a need, a plea, a causative "have/get". */
const EN_FRAME_VERBS = new Set(['like', 'want', 'need', 'wish', 'prefer', 'love', 'ask', 'arrange', 'have', 'get']);
/** Who the plea is addressed to ("ask you to …"): the addressee, not part of the request. */
const EN_ADDRESSEES = new Set([
  'you',
  'someone',
  'somebody',
  'anyone',
  'anybody',
  'one',
  'robot',
  'a',
  'the',
  'of',
  'robots',
]);
// (the addressee is left out of the stated request: "ask you to screw …" states "screw …")
/** Auxiliaries of a passive complement: "to be dispatched", "to get shipped". */
const EN_PASSIVE_AUX = new Set(['be', 'get', 'been']);
/** Irregular English past participles of request verbs (a closed class of the grammar). */
const EN_IRREGULAR: Readonly<Record<string, string>> = {
  brought: 'bring',
  sent: 'send',
  taken: 'take',
  given: 'give',
  put: 'put',
  stuck: 'stick',
  made: 'make',
  done: 'do',
  seen: 'see',
  got: 'get',
  gotten: 'get',
  held: 'hold',
  set: 'set',
  fixed: 'fix',
};

/** German wish and plea verbs in the forms of a request (folded). */
const DE_FRAME_VERBS = new Set([
  'haette',
  'haetten',
  'moechte',
  'moechten',
  'will',
  'wollen',
  'wuensche',
  'wuenschen',
  'bitte',
  'bitten',
  'wuerde',
]);
/** Auxiliaries after the participle at the end of a German passive clause. */
const DE_PASSIVE_AUX = new Set([
  'wird',
  'werden',
  'wuerde',
  'wuerden',
  'wurde',
  'worden',
  // The recipient passive: "… will die Uhr geschickt bekommen".
  'bekommen',
  'bekommt',
  'kriegen',
  'kriegt',
]);
/** German separable-verb particles that can precede "ge" or "zu" inside a participle or infinitive. */
const DE_PARTICLES = [
  'zusammen',
  'vorbei',
  'heran',
  'herbei',
  'rueber',
  'runter',
  'drauf',
  'dran',
  'fest',
  'hoch',
  'raus',
  'rein',
  'nach',
  'auf',
  'aus',
  'ein',
  'her',
  'hin',
  'mit',
  'weg',
  'los',
  'an',
  'ab',
  'zu',
];
/** Irregular German participle stems (after "ge" and the particle are removed) → infinitive. */
const DE_IRREGULAR: Readonly<Record<string, string>> = {
  bracht: 'bringen',
  sandt: 'senden',
  geben: 'geben',
  nommen: 'nehmen',
  holt: 'holen',
};

function word(folded: string, lang: string, german: boolean): ShapeToken {
  return { folded, norm: folded, placeholder: false, stem: stem(folded, lang), ...(german ? { german } : {}) };
}

/** The base form of an English past participle ("glued" → "glue", "shipped" → "ship"), or undefined. */
export function englishBaseOf(participle: string, lexicon: Lexicon | null): string | undefined {
  const irregular = EN_IRREGULAR[participle];
  if (irregular !== undefined) return irregular;
  if (participle.length < 5 || !participle.endsWith('ed')) return undefined;
  const bare = participle.slice(0, -2);
  const candidates = [
    participle.endsWith('ied') ? `${participle.slice(0, -3)}y` : undefined,
    /([b-df-hj-np-tv-z])\1$/.test(bare) ? bare.slice(0, -1) : undefined,
    bare,
    participle.slice(0, -1),
  ].filter((c): c is string => c !== undefined);
  if (lexicon !== null) {
    const known = candidates.find((c) => lexicon.senses(stem(c, 'en')).length > 0);
    if (known !== undefined) return known;
  }
  return bare;
}

/**
 * The infinitive of a German past participle, zu-infinitive or third-person verb at the end of a
 * clause ("versendet" → "versenden", "angeschraubt" → "anschrauben", "aufzukleben" → "aufkleben"),
 * or undefined when the word does not look like one.
 */
export function germanInfinitiveOf(form: string): string | undefined {
  if (form.length < 5) return undefined;
  const particle = DE_PARTICLES.find((p) => form.startsWith(p) && form.length - p.length >= 4) ?? '';
  let rest = form.slice(particle.length);
  if (particle !== '' && rest.startsWith('zu') && rest.endsWith('en')) return particle + rest.slice(2);
  if (rest.startsWith('ge') && rest.length >= 6) rest = rest.slice(2);
  const irregular = DE_IRREGULAR[rest];
  if (irregular !== undefined) return particle + irregular;
  if (rest.endsWith('en')) return particle + rest;
  if ((rest.endsWith('et') || rest.endsWith('st')) && rest.length >= 5)
    return `${particle}${rest.slice(0, rest.endsWith('est') ? -3 : -2)}en`;
  if (rest.endsWith('t') && rest.length >= 4) return `${particle}${rest.slice(0, -1)}en`;
  return undefined;
}

function isEnglishParticiple(t: ShapeToken | undefined, lexicon: Lexicon | null): t is ShapeToken {
  return t !== undefined && !t.placeholder && englishBaseOf(t.folded, lexicon) !== undefined;
}

function english(shape: readonly ShapeToken[], lexicon: Lexicon | null): ShapeToken[] | undefined {
  const f = shape.findIndex((t) => !t.placeholder && EN_FRAME_VERBS.has(t.folded));
  if (f < 0) return undefined;
  for (let j = f + 1; j < shape.length; j++) {
    const t = shape[j]!;
    if (t.placeholder) {
      // Causative "have the … inspected", "want the … glued to …": the participle right after the object.
      const next = shape[j + 1];
      if (isEnglishParticiple(next, lexicon) && !EN_PASSIVE_AUX.has(next.folded))
        return rebuild(shape, f, j + 1, j + 2, englishBaseOf(next.folded, lexicon)!, 'en');
      continue;
    }
    if (t.folded !== 'to' && t.folded !== 'for') continue;
    const after = shape[j + 1];
    if (after === undefined) continue;
    if (!after.placeholder && EN_PASSIVE_AUX.has(after.folded)) {
      // "… to be dispatched", "… to get shipped".
      const p = shape[j + 2];
      if (isEnglishParticiple(p, lexicon)) return rebuild(shape, f, j, j + 3, englishBaseOf(p.folded, lexicon)!, 'en');
      continue;
    }
    // "ask you to screw …", "like someone to inspect …": only after an addressee, since "to" is also the
    // preposition of a goal ("I need the band to my desk").
    const between = shape.slice(f + 1, j);
    if (t.folded === 'to' && between.length > 0 && between.every((b) => !b.placeholder && EN_ADDRESSEES.has(b.folded)))
      // The verb can be a value the sentence names ("ask you to screw …" in a task whose method is a parameter).
      return after.placeholder ? shape.slice(j + 1) : rebuild(shape, j, j + 1, j + 2, after.folded, 'en');
  }
  return undefined;
}

function german(shape: readonly ShapeToken[]): ShapeToken[] | undefined {
  const f = shape.findIndex((t) => !t.placeholder && DE_FRAME_VERBS.has(t.folded));
  if (f < 0) return undefined;
  // The complement runs to the end: "…, dass die Uhr versendet wird", "…, das Deckglas aufzukleben".
  let end = shape.length;
  while (end > f + 1 && !shape[end - 1]!.placeholder && DE_PASSIVE_AUX.has(shape[end - 1]!.folded)) end--;
  const last = shape[end - 1];
  if (last === undefined || last.placeholder || end - 1 <= f) return undefined;
  const dass = shape.findIndex((t, i) => i > f && !t.placeholder && t.folded === 'dass');
  const zu = end - 2 > f && shape[end - 2]!.folded === 'zu' && !shape[end - 2]!.placeholder;
  const joinedZu = DE_PARTICLES.some((p) => p !== 'zu' && last.folded.startsWith(`${p}zu`));
  const passive = end < shape.length;
  // Only a clause that is one: after "dass", a zu-infinitive, or a passive auxiliary at the end.
  if (dass < 0 && !zu && !joinedZu && !passive) return undefined;
  const verb = germanInfinitiveOf(last.folded) ?? (zu ? last.folded : undefined);
  if (verb === undefined) return undefined;
  const verbAt = zu ? end - 2 : end - 1;
  // The complement begins after "dass", or after the last pause before its verb: in "bitte den
  // Roboter, das Gehäuse zu prüfen" the addressee is no part of the request.
  let start = dass >= 0 ? dass : f;
  for (let k = verbAt - 1; k > start; k--)
    if (shape[k]!.clauseStart === true) {
      start = k - 1;
      break;
    }
  return rebuild(shape, start, verbAt, shape.length, verb, 'de');
}

/** The verb first, then what stood between the frame and the verb, then what followed the verb. */
function rebuild(
  shape: readonly ShapeToken[],
  frame: number,
  verbAt: number,
  resume: number,
  verb: string,
  lang: string,
): ShapeToken[] {
  return [word(verb, lang, lang === 'de'), ...shape.slice(frame + 1, verbAt), ...shape.slice(resume)];
}

/**
 * The shape of the request a frame states ("I'd like the __object__ to be dispatched right away" →
 * "dispatch the __object__ right away"); the shape itself when it has no such frame.
 */
export function statedRequest(shape: readonly ShapeToken[], lang: string, lexicon: Lexicon | null): ShapeToken[] {
  const base = baseLanguage(lang);
  const stated = base === 'en' ? english(shape, lexicon) : base === 'de' ? german(shape) : undefined;
  return stated ?? [...shape];
}
