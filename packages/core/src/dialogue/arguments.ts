/**
 * From speech to task arguments: the entities of an utterance's parse assigned to parameters
 * (§5.1.1: NLU cannot relate two entities of one type, so constraints and order decide), grounding
 * of what is left (§5.2.5), and the reading of an answer to an enquiry, which only accepts a value
 * of the asked parameter's kind (§5.2.3: "the question about a location cannot be answered with a
 * colour").
 */
import type { KnowledgeBase } from '../kb/knowledgeBase.ts';
import { heardText } from '../text/heard.ts';
import { selfRepairs, type SelfRepair, type TextRange } from '../text/selfRepair.ts';
import { hasDigit, tokenize } from '../text/tokens.ts';
import { spokenLabelOf, spokenValue as vocabularyWord, taskPhrases, valueSurfaces } from '../kb/vocabulary.ts';
import type { NluParse, ParsedEntity } from '../nlu.ts';
import type { ArgumentValue } from '../task/initialize.ts';
import type { EntryNode, Parameter } from '../task/model.ts';
import {
  conceptsFor,
  fits,
  isObject,
  lastObjectFor,
  locationNames,
  mentionedConcepts,
  nameOf,
  objectNames,
  relationWords,
  resolveRelative,
  type RelativeResult,
} from './grounding.ts';
import { listOf, reply } from './messages.ts';
import type { GridDirection } from './messages.ts';
import { actualValue, byName, hasValues, objectMentions, type ObjectMention, type ValueWord } from './descriptions.ts';
import {
  directionIn,
  distinctIds,
  hasContextCue,
  hasLocationPronoun,
  hasObjectPronoun,
  matchNames,
  numberIn,
  words,
} from './text.ts';
import type {
  DialogueConfig,
  DiscourseMemory,
  GroundedArgument,
  GroundingKind,
  DialogueLang,
  SpeechReply,
  WorkspaceGrid,
} from './types.ts';

export interface Env {
  readonly kb: KnowledgeBase;
  readonly grid: WorkspaceGrid | undefined;
  readonly config: DialogueConfig;
  /** Where the worker stands; "this", "it" fall back to what is there. */
  readonly workerLocation?: string | undefined;
  /**
   * Whether an object may be chosen for a parameter together with the other arguments (the manager
   * asks initialize and the simulation); without it every fitting object may.
   */
  readonly usable?: ((p: Parameter, id: string, args: Readonly<Record<string, ArgumentValue>>) => boolean) | undefined;
  /** Objects the session's running tasks use: never chosen for "a ball". */
  readonly busy?: readonly string[] | undefined;
  /** Objects the session has worked with: chosen for "a ball" only when no other will do. */
  readonly touched?: readonly string[] | undefined;
  /** Property values descriptions may name (descriptions.ts); all of the vocabulary's when not given. */
  readonly describable?: ReadonlySet<string> | undefined;
}

/** What an utterance supplies for a task. */
export interface Extraction {
  readonly args: Record<string, ArgumentValue>;
  readonly grounded: GroundedArgument[];
  /** Things worth saying even though the request goes on (a relative position that led nowhere). */
  readonly notes: SpeechReply[];
}

/** The text with the entity spans blanked out: what is left is what the NLU did not explain. */
function outsideSpans(text: string, spans: readonly { readonly start: number; readonly end: number }[]): string {
  let out = text;
  for (const e of spans) {
    if (e.start < 0 || e.end > text.length || e.end <= e.start) continue;
    out = out.slice(0, e.start) + ' '.repeat(e.end - e.start) + out.slice(e.end);
  }
  return out;
}

/** An entity an engine tagged on a pronoun ("bring it"): no value of the KB, so grounding gets it. */
function isPronounEntity(e: ParsedEntity, kb: KnowledgeBase, lang: DialogueLang): boolean {
  if (kb.getInstance(e.value) || kb.getLocation(e.value)) return false;
  const surface = e.text || e.value;
  return words(surface).length <= 2 && (hasObjectPronoun(surface, lang) || hasLocationPronoun(surface, lang));
}

/**
 * Entities in text order, one per stretch of text: engines with two extractors (Rasa's DIET and its
 * lookup tables) report one mention twice, and one mention is one argument, not two.
 */
function oneReadingPerSpan(entities: readonly ParsedEntity[]): ParsedEntity[] {
  const kept: ParsedEntity[] = [];
  for (const e of [...entities].sort(
    (a, b) => a.start - b.start || b.end - b.start - (a.end - a.start) || b.confidence - a.confidence,
  )) {
    if (kept.some((k) => e.start < k.end && k.start < e.end)) continue;
    kept.push(e);
  }
  return kept;
}

type Kind = Parameter['type'];

/**
 * Of two values of one enum parameter said in one request, the one said in more words: "on the
 * right side" says more than the "onto" before it, "on top" more than the "right" of "right now".
 * Only where the task has a single parameter for them; same-length rivals stay for the order to decide.
 */
function mostSpecific(entities: readonly ParsedEntity[], params: readonly Parameter[]): ParsedEntity[] {
  const length = (e: ParsedEntity) => words(e.text || e.value).length;
  const param = (e: ParsedEntity) => {
    const ps = params.filter((p) => p.type === 'enum' && p.values?.includes(e.value));
    return ps.length === 1 ? ps[0]! : undefined;
  };
  return entities.filter((e) => {
    const p = param(e);
    return (
      p === undefined ||
      !entities.some((f) => f !== e && f.value !== e.value && param(f) === p && length(f) > length(e))
    );
  });
}

/**
 * The entities a self-repair leaves (text/selfRepair.ts): none inside a slip, and where only the
 * editing term is known ("paint ball 2 red, no, yellow"), a value of the repair replaces the values
 * of the same kind said before it: the same entity type, for objects also a shared concept.
 */
function repairedEntities(
  entities: readonly ParsedEntity[],
  repairs: readonly SelfRepair[],
  kb: KnowledgeBase,
): ParsedEntity[] {
  if (!repairs.length) return [...entities];
  const within = (e: ParsedEntity, r: TextRange) => e.start >= r.start && e.end <= r.end;
  const concepts = (e: ParsedEntity) => kb.getInstance(e.value)?.concepts ?? [];
  const sameKind = (a: ParsedEntity, b: ParsedEntity) =>
    a.entity === b.entity &&
    (a.entity !== 'object' || concepts(a).some((c) => concepts(b).includes(c)) || concepts(a).length === 0);
  return entities.filter(
    (e) =>
      !repairs.some(
        (r) =>
          (r.reparandum !== null && within(e, r.reparandum)) ||
          within(e, r.editing) ||
          (r.reparandum === null &&
            e.end <= r.editing.start &&
            entities.some((f) => within(f, r.repair) && sameKind(e, f))),
      ),
  );
}

function kindOfEntity(e: ParsedEntity, kb: KnowledgeBase, params: readonly Parameter[]): Kind | null {
  if (kb.getLocation(e.value)) return 'location';
  if (isObject(kb, e.value)) return 'object';
  if (e.entity === 'object') return 'object';
  if (e.entity === 'location') return 'location';
  if (e.entity === 'number') return 'number';
  if (params.some((p) => p.type === 'enum' && p.values?.includes(e.value))) return 'enum';
  if (params.some((p) => p.type === 'string' && entityIsFor(e, p))) return 'string';
  return null;
}

/** An engine names entities after the kind (`object`) or, for enums and free text, after the parameter (`colour`, `colour_string`). */
function entityIsFor(e: ParsedEntity, p: Parameter): boolean {
  return e.entity === p.name || e.entity.startsWith(`${p.name}_`);
}

function entityValue(e: ParsedEntity, kind: Kind): ArgumentValue | undefined {
  if (kind !== 'number') return e.value;
  const n = Number(e.value.replace(',', '.'));
  return Number.isFinite(n) ? n : undefined;
}

const overlaps = (a: { start: number; end: number }, b: { start: number; end: number }) =>
  a.start < b.end && b.start < a.end;

/**
 * Arguments of an utterance (§5.1.1, §5.2.5). Objects come from the mentions of the text in text
 * order (descriptions.ts): a name, checked against the property words said with it ("the black
 * Ball 1"); a definite description ("the blue rectangle") resolved to the one object it fits; an
 * indefinite one ("a ball") to a free object the system chooses. Mentions that say where something
 * goes ("right of the red ball") are no arguments. The other entities fill the parameters of their
 * kind, except property words that belong to a description. What is still free is grounded from
 * the discourse memory when the utterance refers to something known ("it", "the appropriate
 * screws", "my current workpiece"), locations from relative positions; last, a named object that
 * fits no parameter goes to one of its kind, so that initialize can say why it does not fit.
 */
export function argumentsFromUtterance(
  entry: EntryNode,
  text: string,
  parse: NluParse,
  env: Env,
  memory: DiscourseMemory,
  lang: DialogueLang,
): Extraction {
  const { kb } = env;
  const params = entry.parameters;
  const args: Record<string, ArgumentValue> = {};
  const grounded: GroundedArgument[] = [];
  const notes: SpeechReply[] = [];
  const repairs = selfRepairs(parse.text || text, lang);
  const said = heardText(parse.text || text, lang, repairs);
  const entities = repairedEntities(
    oneReadingPerSpan(parse.entities).filter((e) => !isPronounEntity(e, kb, lang)),
    repairs,
    kb,
  );
  const free = (p: Parameter) => args[p.name] === undefined;
  const all = objectMentions(said, lang, kb, entities, env.describable);
  const mentions = all.filter((m) => !m.anchor && !m.contextual);
  // "above the ball" says where, so its concept does not narrow what "it" is.
  const anchors = all.filter((m) => m.anchor);

  // Property words of descriptions describe an object; the other entities are arguments.
  let described = mentions.flatMap((m) => m.values);
  const plain = entities.filter((e) => !isObject(kb, e.value) && !described.some((v) => overlaps(v, e)));
  assignEntities(mostSpecific(plain, params), params, args, kb);
  // "I need a red ball" for a painting task: the colour is the task's, any ball will do.
  const released = new Set<ValueWord>();
  for (const p of params) {
    if (p.type !== 'enum' || p.optional || !free(p)) continue;
    const v = mentions
      .filter((m) => m.determiner === 'indefinite' && !m.named)
      .flatMap((m) => m.values)
      .find((w) => p.values?.includes(w.value) && !released.has(w));
    if (v) {
      args[p.name] = v.value;
      released.add(v);
    }
  }
  described = described.filter((v) => !released.has(v));

  const refused = new Set<string>();
  const unfitting: string[] = [];
  const namedLater = (m: ObjectMention) =>
    m.concepts.length > 0 &&
    mentions.some((n) => n.start > m.start && n.named !== undefined && m.concepts.every((c) => kb.isA(n.named!, c)));
  const resolved: ObjectMention[] = [];
  for (const m of mentions) {
    const mention: ObjectMention = released.size ? { ...m, values: m.values.filter((v) => !released.has(v)) } : m;
    const open = params.filter((p) => p.type === 'object' && free(p) && !refused.has(p.name));
    if (!open.length) break;
    if (mention.named !== undefined) {
      const id = mention.named;
      if (Object.values(args).includes(id)) continue;
      const target = open.find((p) => fits(kb, p, id));
      if (!target) {
        unfitting.push(id);
        continue;
      }
      const wrong = mention.values.find((v) => !hasValues(kb, id, [v]));
      if (wrong) {
        notes.push(mismatchReply(kb, id, wrong, lang));
        refused.add(target.name);
        continue;
      }
      args[target.name] = id;
      continue;
    }
    // A shared name of objects none of which fits ("the workpiece" as the part): refused by initialize below.
    if (
      mention.among &&
      mention.reading !== undefined &&
      !open.some((p) => mention.among!.some((id) => fits(kb, p, id)))
    ) {
      unfitting.push(mention.reading);
      continue;
    }
    let first: DescriptionResult | undefined;
    for (const p of open) {
      const r = resolveDescription(mention, p, env, memory, args, lang);
      first ??= r;
      if (r.kind === 'value') {
        args[p.name] = r.id;
        if (r.via) grounded.push({ parameter: p.name, value: r.id, via: r.via });
        first = r;
        break;
      }
      if (r.kind === 'ambiguous') {
        first = r;
        break;
      }
    }
    if (first && first.kind === 'value') resolved.push(mention);
    else if (first?.kind === 'ambiguous' && namedLater(mention)) {
      // "before I close the case I need the screws for the silver housing", "once the housing is
      // clean, glue … onto the Berger Gold A1": a description that fits several objects, and a name
      // of that kind said later, which is the argument; the description is its background.
      resolved.push(mention);
    } else if (first && (first.kind === 'ambiguous' || mention.values.length || mention.determiner === 'indefinite')) {
      // A bare "the housing" that fits nothing by itself is left to the grounding below.
      notes.push(first.reply);
      const p = open.find((q) => descriptionConcepts(kb, mention, q).length || mention.concepts.length === 0);
      if (p) refused.add(p.name);
      resolved.push(mention);
    }
  }

  const blanked = outsideSpans(said, [...entities, ...resolved, ...anchors]);
  const pronoun = hasObjectPronoun(blanked, lang);
  const cue = hasContextCue(blanked, lang);
  if (pronoun || cue) {
    // A concept named beside an entity of that concept is explained by it ("a Crystalclear 45mm cover glass").
    const named = Object.values(args).filter((v): v is string => typeof v === 'string');
    const mentioned = mentionedConcepts(kb, blanked, lang).filter((c) => !named.some((v) => kb.isA(v, c)));
    for (const p of params) {
      if (p.type !== 'object' || !free(p) || refused.has(p.name)) continue;
      const used = Object.values(args).filter((v): v is string => typeof v === 'string');
      const id = lastObjectFor(memory, kb, p, used, conceptsFor(kb, p, mentioned), env.workerLocation);
      if (id === undefined) continue;
      args[p.name] = id;
      grounded.push({ parameter: p.name, value: id, via: cue ? 'context' : 'pronoun' });
      // One pronoun stands for one thing; context words ("the matching screws") for all that is missing.
      if (!cue) break;
    }
  }
  // A named object that fits nothing, and object entities of unknown names: initialize says why.
  for (const id of [
    ...unfitting,
    ...entities
      .filter((e) => e.entity === 'object' && !kb.getInstance(e.value) && !kb.getLocation(e.value))
      .map((e) => e.value),
  ]) {
    const target = params.find((p) => p.type === 'object' && free(p) && !refused.has(p.name));
    if (target && !Object.values(args).includes(id)) args[target.name] = id;
  }

  for (const p of params) {
    if (p.type !== 'location' || !free(p)) continue;
    const dir = directionIn(blanked, lang);
    if (dir) {
      const r = resolveRelative(dir.direction, memory, kb, env.grid);
      if (r.ok) {
        args[p.name] = r.location;
        grounded.push({ parameter: p.name, value: r.location, via: 'relative' });
      } else notes.push(relativeRefusal(r, dir.direction, dir.word, kb, lang));
      break;
    }
    if (hasLocationPronoun(blanked, lang) && memory.locations[0] !== undefined) {
      args[p.name] = memory.locations[0];
      grounded.push({ parameter: p.name, value: memory.locations[0], via: 'pronoun' });
      break;
    }
  }
  return { args, grounded, notes };
}

/** Non-object entities to parameters: first those whose value fits, then the rest to one of their kind, to be refused with a reason. */
function assignEntities(
  entities: readonly ParsedEntity[],
  params: readonly Parameter[],
  args: Record<string, ArgumentValue>,
  kb: KnowledgeBase,
): void {
  const free = (p: Parameter) => args[p.name] === undefined;
  const leftover: { e: ParsedEntity; kind: Kind }[] = [];
  for (const e of entities) {
    const kind = kindOfEntity(e, kb, params);
    if (kind === null || kind === 'object') continue;
    const value = entityValue(e, kind);
    if (value === undefined) continue;
    const candidates = params.filter((p) => p.type === kind && free(p));
    const good = candidates.filter((p) => acceptsDirectly(p, value, kb));
    const target = good.find((p) => entityIsFor(e, p)) ?? good[0];
    if (target) args[target.name] = value;
    else leftover.push({ e, kind });
  }
  for (const { e, kind } of leftover) {
    const value = entityValue(e, kind)!;
    if (Object.values(args).includes(value)) continue;
    const candidates = params.filter((p) => p.type === kind && free(p));
    const target = candidates.find((p) => entityIsFor(e, p)) ?? candidates[0];
    if (target) args[target.name] = value;
  }
}

// ── Descriptions ─────────────────────────────────────────────────────────────────────────────────

type DescriptionResult =
  | { readonly kind: 'value'; readonly id: string; readonly via?: GroundingKind }
  | { readonly kind: 'ambiguous' | 'none'; readonly reply: SpeechReply };

/** The concepts of a mention that objects fitting `p` can have (none when the head names none of them). */
function descriptionConcepts(kb: KnowledgeBase, m: ObjectMention, p: Parameter): string[] {
  return conceptsFor(kb, p, m.concepts);
}

/**
 * The object a description means for parameter `p`. Definite ("the red ball"): the one object that
 * fits; of several, the one last talked about, else the only one the task can be done with, else
 * the only one at the worker's place, else the worker is asked which. Indefinite ("a ball", "one
 * of the balls"): a free one the system chooses — not used by the request or a running task, one
 * the task can be done with, preferably one not talked about yet — in name order.
 */
function resolveDescription(
  m: ObjectMention,
  p: Parameter,
  env: Env,
  memory: DiscourseMemory,
  args: Readonly<Record<string, ArgumentValue>>,
  lang: DialogueLang,
): DescriptionResult {
  const { kb } = env;
  const concepts = descriptionConcepts(kb, m, p);
  const none = (): DescriptionResult => ({ kind: 'none', reply: reply('no_such', lang, { description: m.text }) });
  if (m.concepts.length && !concepts.length) return none();
  if (m.among && !m.among.some((id) => fits(kb, p, id))) return none();
  const used = Object.entries(args)
    .filter(([k, v]) => k !== p.name && typeof v === 'string')
    .map(([, v]) => v as string);
  // A measure said with the kind ("the 45mm glass") is part of the name of the one meant.
  const numbers = tokenize(m.text)
    .filter((t) => hasDigit(t.folded) && /\p{L}/u.test(t.folded))
    .map((t) => t.folded);
  const numbered = (id: string) =>
    numbers.length === 0 ||
    numbers.every((n) =>
      objectNames(kb)
        .find((o) => o.id === id)
        ?.surfaces.some((s) => tokenize(s).some((t) => t.folded === n)),
    );
  const candidates = (m.among ?? objectNames(kb).map((o) => o.id))
    .filter(
      (id) =>
        fits(kb, p, id) &&
        concepts.every((c) => kb.isA(id, c)) &&
        hasValues(kb, id, m.values) &&
        !used.includes(id) &&
        numbered(id),
    )
    .sort(byName(kb));
  if (!candidates.length) return none();
  const usable = (id: string) => env.usable?.(p, id, args) ?? true;
  if (m.determiner === 'indefinite') {
    const busy = new Set(env.busy ?? []);
    const touched = new Set([...memory.objects, ...(env.touched ?? [])]);
    // Free first: standing on its own (not part of or carried by another object), not worked with yet.
    const standalone = (id: string) => {
      const at = kb.getProperty(id, 'location');
      return typeof at !== 'string' || kb.getLocation(at) !== undefined;
    };
    const rank = (id: string) => (standalone(id) ? 0 : 2) + (touched.has(id) ? 1 : 0);
    const ordered = candidates.filter((id) => !busy.has(id)).sort((a, b) => rank(a) - rank(b));
    // When none works, the first is taken all the same: the simulation then says why (a taken cell).
    const chosen = ordered.find(usable) ?? ordered[0];
    return chosen !== undefined
      ? { kind: 'value', id: chosen, via: 'chosen' }
      : { kind: 'none', reply: reply('none_free', lang, { description: m.text }) };
  }
  if (candidates.length === 1) return { kind: 'value', id: candidates[0]! };
  const remembered = memory.objects.find((id) => candidates.includes(id));
  if (remembered !== undefined) return { kind: 'value', id: remembered, via: 'context' };
  const workable = candidates.filter(usable);
  if (workable.length === 1) return { kind: 'value', id: workable[0]! };
  // "the black rectangle" among rectangles that nothing tells apart (same kind, same values, same
  // place): any of them is meant, as with "a black rectangle".
  const pool = workable.length ? workable : candidates;
  if (pool.length > 1 && alike(kb, pool, env.describable))
    return resolveDescription({ ...m, determiner: 'indefinite' }, p, env, memory, args, lang);
  const here = (workable.length ? workable : candidates).filter(
    (id) => env.workerLocation !== undefined && kb.locationOf(id) === env.workerLocation,
  );
  if (here.length === 1) return { kind: 'value', id: here[0]! };
  const options = workable.length ? workable : candidates;
  return { kind: 'ambiguous', reply: ambiguousReply(options, kb, lang, env.config.suggestUpTo) };
}

/** Whether nothing but their names tells the objects apart: the same concepts, place and describable values. */
function alike(kb: KnowledgeBase, ids: readonly string[], describable: ReadonlySet<string> | undefined): boolean {
  const signature = (id: string) => {
    const values = kb
      .getPropertyNames(id)
      .map((p) => [p, kb.getProperty(id, p)] as const)
      .filter(([, v]) => typeof v === 'string' && (describable === undefined || describable.has(v)));
    return JSON.stringify([[...(kb.getInstance(id)?.concepts ?? [])].sort(), kb.locationOf(id) ?? null, values.sort()]);
  };
  const first = signature(ids[0]!);
  return ids.every((id) => signature(id) === first);
}

/** "Ball 1 is red, not black." */
function mismatchReply(kb: KnowledgeBase, id: string, wrong: ValueWord, lang: DialogueLang): SpeechReply {
  const actual = actualValue(kb, id, wrong.value);
  const params = { name: nameOf(kb, id, lang), wanted: vocabularyWord(kb.vocabulary, wrong.value, lang) };
  return actual !== undefined
    ? reply('description_mismatch', lang, { ...params, actual: vocabularyWord(kb.vocabulary, actual, lang) })
    : reply('description_not', lang, params);
}

function ambiguousReply(ids: readonly string[], kb: KnowledgeBase, lang: DialogueLang, upTo: number): SpeechReply {
  const shown = ids.slice(0, Math.max(upTo, 4));
  const names = shown.map((id) => nameOf(kb, id, lang));
  return reply(ids.length > shown.length ? 'ambiguous_many' : 'ambiguous', lang, {
    options: listOf(names, lang),
    count: ids.length,
  });
}

function acceptsDirectly(p: Parameter, value: ArgumentValue, kb: KnowledgeBase): boolean {
  switch (p.type) {
    case 'object':
      return typeof value === 'string' && fits(kb, p, value);
    case 'location':
      return typeof value === 'string' && kb.getLocation(value) !== undefined;
    case 'enum':
      return typeof value === 'string' && (p.values?.includes(value) ?? false);
    case 'number':
      return typeof value === 'number';
    case 'string':
      return typeof value === 'string';
  }
}

function relativeRefusal(
  r: Extract<RelativeResult, { ok: false }>,
  direction: GridDirection,
  word: string,
  kb: KnowledgeBase,
  lang: DialogueLang,
): SpeechReply {
  switch (r.reason) {
    case 'no_grid':
      return reply('relative_no_grid', lang, { direction: word });
    case 'no_reference':
      return reply('relative_no_reference', lang, { direction: word });
    case 'off_grid':
      return reply('relative_off_grid', lang, {
        relation: relationWords(direction, lang),
        name: nameOf(kb, r.reference ?? '', lang),
      });
  }
}

// ── Answers to an enquiry ────────────────────────────────────────────────────────────────────────

export type AnswerReading =
  | { readonly kind: 'value'; readonly value: ArgumentValue; readonly via?: GroundingKind }
  /** Understood, but not a usable answer; `reply` says why. */
  | { readonly kind: 'refused'; readonly code: string; readonly reply: SpeechReply }
  /** Nothing of the asked kind in it. */
  | { readonly kind: 'none' };

/** Reads an answer to "Which {label}?" for parameter `p`; `args` are the values already given. */
export function readAnswer(
  p: Parameter,
  text: string,
  parse: NluParse | undefined,
  env: Env,
  memory: DiscourseMemory,
  args: Readonly<Record<string, ArgumentValue>>,
  lang: DialogueLang,
): AnswerReading {
  const { kb } = env;
  const entities = parse?.entities ?? [];
  const label = spokenLabel(p, lang, env.config, kb);
  const exclude = Object.entries(args)
    .filter(([k, v]) => k !== p.name && typeof v === 'string')
    .map(([, v]) => v as string);
  switch (p.type) {
    case 'object': {
      // Descriptions ("the blue one", "a ball") and names checked against what is said with them.
      const mentions = objectMentions(
        text,
        lang,
        kb,
        parse?.entities.length ? parse.entities : undefined,
        env.describable,
      ).filter((m) => !m.anchor && !m.contextual);
      for (const m of mentions) {
        const wrong = m.named !== undefined ? m.values.find((v) => !hasValues(kb, m.named!, [v])) : undefined;
        if (wrong)
          return { kind: 'refused', code: 'description_mismatch', reply: mismatchReply(kb, m.named!, wrong, lang) };
      }
      const description = mentions.find((m) => m.named === undefined);
      if (description && !mentions.some((m) => m.named !== undefined)) {
        const r = resolveDescription(description, p, env, memory, args, lang);
        if (r.kind === 'value') return { kind: 'value', value: r.id, ...(r.via ? { via: r.via } : {}) };
        return { kind: 'refused', code: r.kind === 'ambiguous' ? 'ambiguous' : 'no_such', reply: r.reply };
      }
      const objectEntities = entities.filter((e) => isObject(kb, e.value));
      const freshEntities = objectEntities.filter((e) => !exclude.includes(e.value));
      const fitting = [...new Set(freshEntities.filter((e) => fits(kb, p, e.value)).map((e) => e.value))];
      if (fitting.length === 1) return { kind: 'value', value: fitting[0]! };
      if (fitting.length > 1) return ambiguous(fitting, kb, lang);
      if (freshEntities.length) return { kind: 'value', value: freshEntities[0]!.value };
      if (objectEntities.length)
        return {
          kind: 'refused',
          code: 'already_used',
          reply: reply('already_used', lang, { name: nameOf(kb, objectEntities[0]!.value, lang) }),
        };
      const objects = matchNames(text, objectNames(kb), lang);
      const fittingNames = distinctIds(objects).filter((id) => fits(kb, p, id) && !exclude.includes(id));
      if (fittingNames.length === 1) return { kind: 'value', value: fittingNames[0]! };
      if (fittingNames.length > 1) return ambiguous(fittingNames, kb, lang);
      const fresh = objects.filter((m) => !exclude.includes(m.id));
      if (fresh.length) return { kind: 'value', value: fresh[0]!.id };
      if (objects.length)
        return {
          kind: 'refused',
          code: 'already_used',
          reply: reply('already_used', lang, { name: nameOf(kb, objects[0]!.id, lang) }),
        };
      const place =
        entities.find((e) => kb.getLocation(e.value))?.value ?? matchNames(text, locationNames(kb), lang)[0]?.id;
      if (place !== undefined)
        return {
          kind: 'refused',
          code: 'wrong_type',
          reply: reply('location_for_object', lang, { name: nameOf(kb, place, lang), label }),
        };
      const mentioned = conceptsFor(kb, p, mentionedConcepts(kb, text, lang));
      const pronoun = hasObjectPronoun(text, lang);
      const cue = hasContextCue(text, lang);
      if (pronoun || cue || mentioned.length) {
        const id = lastObjectFor(memory, kb, p, exclude, mentioned, env.workerLocation);
        if (id !== undefined)
          return { kind: 'value', value: id, via: pronoun ? 'pronoun' : cue ? 'context' : 'concept' };
        if (mentioned.length) {
          const candidates = kb
            .instancesOf(mentioned[0]!)
            .filter((i) => fits(kb, p, i.id) && mentioned.every((c) => kb.isA(i.id, c)) && !exclude.includes(i.id));
          if (candidates.length === 1) return { kind: 'value', value: candidates[0]!.id, via: 'concept' };
          if (candidates.length > 1)
            return ambiguous(
              candidates.map((c) => c.id),
              kb,
              lang,
            );
        }
      }
      return { kind: 'none' };
    }
    case 'location': {
      const fromParse = entities.find((e) => kb.getLocation(e.value));
      if (fromParse) return { kind: 'value', value: fromParse.value };
      const places = distinctIds(matchNames(text, locationNames(kb), lang));
      if (places.length === 1) return { kind: 'value', value: places[0]! };
      if (places.length > 1) return ambiguous(places, kb, lang);
      const dir = directionIn(text, lang);
      if (dir) {
        const r = resolveRelative(dir.direction, memory, kb, env.grid);
        if (r.ok) return { kind: 'value', value: r.location, via: 'relative' };
        return {
          kind: 'refused',
          code: `relative_${r.reason}`,
          reply: relativeRefusal(r, dir.direction, dir.word, kb, lang),
        };
      }
      if (hasLocationPronoun(text, lang) && memory.locations[0] !== undefined)
        return { kind: 'value', value: memory.locations[0], via: 'pronoun' };
      const thing =
        entities.find((e) => isObject(kb, e.value))?.value ?? matchNames(text, objectNames(kb), lang)[0]?.id;
      if (thing !== undefined)
        return {
          kind: 'refused',
          code: 'wrong_type',
          reply: reply('object_for_location', lang, { name: nameOf(kb, thing, lang) }),
        };
      return { kind: 'none' };
    }
    case 'number': {
      const e = entities.find((x) => x.entity === 'number' || entityIsFor(x, p));
      const fromEntity = e ? Number(e.value.replace(',', '.')) : NaN;
      if (Number.isFinite(fromEntity)) return { kind: 'value', value: fromEntity };
      const n = numberIn(text, lang);
      if (n !== null) return { kind: 'value', value: n };
      return { kind: 'refused', code: 'wrong_type', reply: reply('no_number', lang, { label }) };
    }
    case 'enum': {
      const values = p.values ?? [];
      const e = entities.find((x) => values.includes(x.value));
      if (e) return { kind: 'value', value: e.value };
      // The scenario's words for the values in the worker's language, and the values themselves.
      const hits = distinctIds(
        matchNames(
          text,
          values.map((v) => ({ id: v, surfaces: [v, ...valueSurfaces(kb.vocabulary, v, lang)] })),
          lang,
        ),
      );
      if (hits.length === 1) return { kind: 'value', value: hits[0]! };
      if (hits.length > 1)
        return {
          kind: 'refused',
          code: 'ambiguous',
          reply: reply('ambiguous', lang, {
            options: listOf(
              hits.map((v) => vocabularyWord(kb.vocabulary, v, lang)),
              lang,
            ),
          }),
        };
      return { kind: 'none' };
    }
    case 'string': {
      const e = entities.find((x) => entityIsFor(x, p));
      if (e) return { kind: 'value', value: e.value };
      const t = text.trim();
      return t ? { kind: 'value', value: t } : { kind: 'none' };
    }
  }
}

function ambiguous(ids: readonly string[], kb: KnowledgeBase, lang: DialogueLang): AnswerReading {
  return {
    kind: 'refused',
    code: 'ambiguous',
    reply: reply('ambiguous', lang, {
      options: listOf(
        ids.map((id) => nameOf(kb, id, lang)),
        lang,
      ),
    }),
  };
}

// ── What the dialogue says about a task ──────────────────────────────────────────────────────────

/** A parameter's label as spoken in `lang`: config `labels`, else the scenario's vocabulary, else the model's label. */
export function spokenLabel(p: Parameter, lang: DialogueLang, config: DialogueConfig, kb?: KnowledgeBase): string {
  return config.labels[lang]?.[p.label] ?? (kb ? spokenLabelOf(kb.vocabulary, p.label, lang) : undefined) ?? p.label;
}

/** "Which finished watch?", with the possible answers when there are only a few; `only` restricts them (the values the simulation found to work). */
export function question(
  p: Parameter,
  lang: DialogueLang,
  env: Env,
  exclude: readonly string[],
  only?: readonly string[],
): SpeechReply {
  const { kb, config } = env;
  const label = spokenLabel(p, lang, config, kb);
  switch (p.type) {
    case 'object':
    case 'location': {
      const q = reply(p.type === 'object' ? 'ask_object' : 'ask_location', lang, { label });
      const options = (
        p.type === 'object'
          ? objectNames(kb).filter((o) => fits(kb, p, o.id) && !exclude.includes(o.id))
          : locationNames(kb)
      ).filter((o) => !only || only.includes(o.id));
      if (options.length === 0 || options.length > config.suggestUpTo) return q;
      return {
        ...q,
        text: `${q.text.replace(/\?$/, '')}? (${listOf(
          options.map((o) => nameOf(kb, o.id, lang)),
          lang,
        )})`,
      };
    }
    case 'number':
      return reply('ask_number', lang, { label });
    case 'enum':
      return reply('ask_enum', lang, {
        label,
        options: listOf(
          (p.values ?? []).filter((v) => !only || only.includes(v)).map((v) => vocabularyWord(kb.vocabulary, v, lang)),
          lang,
        ),
      });
    case 'string':
      return reply('ask_string', lang, { label });
  }
}

/** An argument in the worker's words: an object's or place's name, an enum value's word, a number. */
export function spokenValue(kb: KnowledgeBase, v: ArgumentValue, lang?: DialogueLang): string {
  if (typeof v !== 'string') return String(v);
  if (kb.getInstance(v) || kb.getLocation(v)) return nameOf(kb, v, lang);
  return lang ? vocabularyWord(kb.vocabulary, v, lang) : v;
}

/**
 * The request in the worker's words, for "I understood: …" (§5.2.3): the task's own NLU sentence
 * that uses exactly the given arguments, filled in; a sentence using fewer of them, else the
 * task id with the values.
 */
export function describeRequest(
  entry: EntryNode,
  taskId: string,
  args: Readonly<Record<string, ArgumentValue>>,
  lang: DialogueLang,
  kb: KnowledgeBase,
): string {
  const given = new Set(Object.keys(args).filter((k) => args[k] !== undefined));
  const sentences = entry.sentences[lang] ?? entry.sentences['en'] ?? [];
  const slots = (s: string) => new Set([...s.matchAll(/\{(\w+)\}/g)].map((m) => m[1]!));
  const exact = sentences.find((s) => {
    const used = slots(s);
    return used.size === given.size && [...used].every((u) => given.has(u));
  });
  const subset = sentences
    .filter((s) => [...slots(s)].every((u) => given.has(u)))
    .sort((a, b) => slots(b).size - slots(a).size)[0];
  // Else the sentence that misses the fewest values; what is missing is said by its label.
  const closest = sentences
    .map((s) => ({
      s,
      missing: [...slots(s)].filter((u) => !given.has(u)).length,
      used: [...slots(s)].filter((u) => given.has(u)).length,
    }))
    .sort((a, b) => a.missing - b.missing || b.used - a.used)[0]?.s;
  const chosen = exact ?? subset ?? closest;
  if (chosen !== undefined) return fillPhrase(chosen, entry, args, lang, kb);
  return taskTitle(taskId, args, kb, lang);
}

/** A phrase with its `{parameter}`s in the worker's words; a parameter without a value is said by its label. */
function fillPhrase(
  phrase: string,
  entry: EntryNode | undefined,
  args: Readonly<Record<string, ArgumentValue>>,
  lang: DialogueLang,
  kb: KnowledgeBase,
): string {
  return phrase.replace(/\{(\w+)\}/g, (_, name: string) => {
    if (args[name] !== undefined) return spokenValue(kb, args[name]!, lang);
    const p = entry?.parameters.find((x) => x.name === name);
    return p ? (spokenLabelOf(kb.vocabulary, p.label, lang) ?? p.label) : name;
  });
}

/**
 * The vocabulary's phrase for a task (`will`: "paint Ball 1 red", `done`: "Ball 1 is red now"), the
 * first of its phrases whose placeholders all have values, in the worker's words.
 */
export function taskSummary(
  kb: KnowledgeBase,
  taskId: string,
  which: 'will' | 'done',
  args: Readonly<Record<string, ArgumentValue>>,
  lang: DialogueLang,
  incomplete?: EntryNode,
): string | undefined {
  const phrases = taskPhrases(kb.vocabulary, taskId, which, lang);
  const slots = (phrase: string) => [...phrase.matchAll(/\{(\w+)\}/g)].map((m) => m[1]!);
  const complete = phrases.find((phrase) => slots(phrase).every((x) => args[x] !== undefined));
  if (complete !== undefined) return fillPhrase(complete, undefined, args, lang, kb);
  // With the task's entry, a phrase may miss values (a confirmation before the enquiry): the one missing fewest.
  if (!incomplete || !phrases.length) return undefined;
  const missing = (phrase: string) => slots(phrase).filter((x) => args[x] === undefined).length;
  return fillPhrase([...phrases].sort((a, b) => missing(a) - missing(b))[0]!, incomplete, args, lang, kb);
}

/** Short name of a task for status speech: `bring object (EdelGold B-)`. */
export function taskTitle(
  taskId: string,
  args: Readonly<Record<string, ArgumentValue>>,
  kb: KnowledgeBase,
  lang?: DialogueLang,
): string {
  const values = Object.values(args).map((v) => spokenValue(kb, v, lang));
  const name = taskId.replace(/_/g, ' ');
  return values.length ? `${name} (${values.join(', ')})` : name;
}
