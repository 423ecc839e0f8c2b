/**
 * What a worker says that is no task (thesis ch. 8): the microphone check ("Hello robot"), thanks,
 * corrections ("that's wrong"), "never mind", and the follow-ups during a run — "is it there yet?",
 * "stop", "done". Recognised from the dialogue's word lists (messages.ts), not by the NLU engine,
 * which rightly turns them away as no task: an utterance is small talk when, apart from filler words
 * ("robot", "please"), it is one of the phrases of the session's language or of English.
 */
import { DIALOGUE_LEXICON, type Lexicon } from './messages.ts';
import { words } from './text.ts';
import type { DialogueLang } from './types.ts';

export type SmallTalk = 'greeting' | 'thanks' | 'correction' | 'never_mind' | 'progress' | 'stop' | 'done';

const KINDS: readonly (readonly [SmallTalk, keyof Lexicon])[] = [
  ['correction', 'corrections'],
  ['never_mind', 'neverMind'],
  ['progress', 'progress'],
  ['stop', 'stop'],
  ['done', 'done'],
  ['thanks', 'thanks'],
  ['greeting', 'greetings'],
];

const phraseLists = new Map<string, readonly (readonly string[])[]>();

function fillersOf(lang: DialogueLang): ReadonlySet<string> {
  return new Set(DIALOGUE_LEXICON[lang].fillers.flatMap((f) => words(f)));
}

/** The phrases of a list as words, fillers left out (a phrase that is only fillers keeps them). */
function phrases(lang: DialogueLang, key: keyof Lexicon): readonly (readonly string[])[] {
  const id = `${lang}:${String(key)}`;
  let list = phraseLists.get(id);
  if (list === undefined) {
    const fillers = fillersOf(lang);
    list = (DIALOGUE_LEXICON[lang][key] as readonly string[]).map((p) => {
      const all = words(p);
      const kept = all.filter((w) => !fillers.has(w));
      return kept.length ? kept : all;
    });
    phraseLists.set(id, list);
  }
  return list;
}

/** Whether `said` is one or more of `list`'s phrases in a row ("hello, can you hear me"). */
function madeOf(said: readonly string[], list: readonly (readonly string[])[]): boolean {
  const ok = new Array<boolean>(said.length + 1).fill(false);
  ok[0] = true;
  for (let i = 0; i < said.length; i++) {
    if (!ok[i]) continue;
    for (const p of list) if (p.length && p.every((w, k) => said[i + k] === w)) ok[i + p.length] = true;
  }
  return said.length > 0 && ok[said.length]!;
}

/** The kind of small talk `text` is, in `lang` or in English; null for anything else. */
export function smallTalkOf(text: string, lang: DialogueLang): SmallTalk | null {
  for (const l of lang === 'en' ? (['en'] as const) : ([lang, 'en'] as const)) {
    const fillers = fillersOf(l);
    const all = words(text);
    const kept = all.filter((w) => !fillers.has(w));
    for (const [kind, key] of KINDS) if (madeOf(kept, phrases(l, key)) || madeOf(all, phrases(l, key))) return kind;
  }
  return null;
}
