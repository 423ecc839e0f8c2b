/**
 * The dialogue's one message catalogue (English and German) and the small word lists it
 * understands in answers. Templates use `{name}` placeholders; a missing value renders as empty.
 * Texts that come from the model (task speech, exception messages, initialize's issues) are spoken
 * as they are: the model writes them in one language.
 */
import { referenceWords } from '../text/references.ts';
import type { DialogueLang, SpeechReply } from './types.ts';

export const DIALOGUE_MESSAGES = {
  en: {
    rephrase: 'Sorry, I did not understand that. Could you say it in other words?',
    unknown_task: 'Sorry, that is nothing I can do.',
    confirm_intent: 'I understood: "{request}". Is that right?',
    confirm_again: 'Please answer yes or no: "{request}"?',
    denied: 'Okay, I will not do that. Please tell me again what you would like.',
    ask_object: 'Which {label}?',
    ask_location: 'Which {label}?',
    ask_number: 'What is the {label}?',
    ask_enum: 'Which {label}: {options}?',
    ask_string: 'What is the {label}?',
    ask_options: '{question} ({options})',
    not_understood: 'Sorry, I did not catch which {label} you mean.',
    ambiguous: 'Did you mean {options}? Please name one.',
    already_used: 'I am already using {name} for this task.',
    location_for_object: '{name} is a place, not a {label}.',
    object_for_location: '{name} is an object, not a place.',
    no_number: 'The {label} has to be a number.',
    issue: '{message}',
    issue_constraint: '{message}',
    issue_unknown: '{message}',
    issue_value: '{message}',
    no_way: 'I found no way to do that.',
    gave_up: 'Sorry, I could not work out the {label}, so I have dropped the request.',
    gave_up_confirm: 'Sorry, I did not get a yes or a no, so I have dropped the request.',
    cancelled: 'Okay, I have cancelled that.',
    not_possible: 'That is not possible: {reason}',
    invalid: 'That does not work: {reason}',
    grounded: 'I am using {list}.',
    grounded_item: '{name} as the {label}',
    relative_no_grid: 'I cannot tell where "{direction}" is here. Please name the place.',
    relative_no_reference: 'Nothing has been put down yet, so I do not know what "{direction}" refers to.',
    relative_off_grid: 'There is no place {relation} {name}.',
    task_started: 'Okay, I am on it.',
    task_duration: 'Okay, I am on it. It will take about {minutes}.',
    task_approaching: 'Attention: {robot} is about to move near you.',
    task_approaching_at: 'Attention: {robot} is about to move to {location}, near you.',
    task_progress: 'Status of {task}: about {minutes} left.',
    task_completed: 'Done: {task}.',
    task_failed: '{task} did not work: {reason}',
    feedback_thanks: 'Thank you for the feedback.',
    feedback_sorry: 'Sorry about that. Please tell me again what you wanted.',
    feedback_nothing: 'There is nothing to give feedback on yet.',
  },
  de: {
    rephrase: 'Entschuldigung, das habe ich nicht verstanden. Können Sie es anders formulieren?',
    unknown_task: 'Das kann ich leider nicht.',
    confirm_intent: 'Ich habe verstanden: „{request}“. Ist das richtig?',
    confirm_again: 'Bitte antworten Sie mit ja oder nein: „{request}“?',
    denied: 'Gut, dann nicht. Bitte sagen Sie noch einmal, was Sie möchten.',
    ask_object: 'Welches Objekt meinen Sie ({label})?',
    ask_location: 'Welchen Ort meinen Sie ({label})?',
    ask_number: 'Welchen Wert hat {label}?',
    ask_enum: 'Was ist {label}: {options}?',
    ask_string: 'Bitte nennen Sie {label}.',
    ask_options: '{question} ({options})',
    not_understood: 'Entschuldigung, ich habe nicht verstanden, was Sie meinen ({label}).',
    ambiguous: 'Meinen Sie {options}? Bitte nennen Sie eines.',
    already_used: 'Ich verwende {name} schon für diesen Auftrag.',
    location_for_object: '{name} ist ein Ort, kein Objekt ({label}).',
    object_for_location: '{name} ist ein Objekt, kein Ort.',
    no_number: '{label} muss eine Zahl sein.',
    issue: 'Das geht leider nicht: {message}',
    issue_constraint: '„{name}“ kann nicht als {label} verwendet werden: es ist kein {missing}.',
    issue_unknown: 'Ich kenne nichts namens „{given}“ ({label}).',
    issue_value: '„{given}“ ist kein gültiger Wert für {label}.',
    no_way: 'Ich habe keinen Weg gefunden, das zu tun.',
    gave_up: 'Entschuldigung, ich konnte {label} nicht klären und habe den Auftrag verworfen.',
    gave_up_confirm: 'Entschuldigung, ich habe kein Ja oder Nein verstanden und den Auftrag verworfen.',
    cancelled: 'In Ordnung, ich habe das abgebrochen.',
    not_possible: 'Das ist leider nicht möglich: {reason}',
    invalid: 'Das geht leider nicht: {reason}',
    grounded: 'Ich verwende {list}.',
    grounded_item: '{name} als {label}',
    relative_no_grid: 'Ich weiß hier nicht, wo „{direction}“ ist. Bitte nennen Sie den Ort.',
    relative_no_reference: 'Es wurde noch nichts abgelegt, daher weiß ich nicht, worauf sich „{direction}“ bezieht.',
    relative_off_grid: 'Es gibt keinen Platz {relation} {name}.',
    task_started: 'In Ordnung, ich kümmere mich darum.',
    task_duration: 'In Ordnung, ich kümmere mich darum. Das dauert etwa {minutes}.',
    task_approaching: 'Achtung: {robot} bewegt sich gleich in Ihre Nähe.',
    task_approaching_at: 'Achtung: {robot} fährt gleich zu {location}, in Ihre Nähe.',
    task_progress: 'Stand von {task}: noch etwa {minutes}.',
    task_completed: 'Erledigt: {task}.',
    task_failed: '{task} hat nicht geklappt: {reason}',
    feedback_thanks: 'Danke für die Rückmeldung.',
    feedback_sorry: 'Das tut mir leid. Bitte sagen Sie noch einmal, was Sie wollten.',
    feedback_nothing: 'Es gibt noch nichts, wozu Sie eine Rückmeldung geben könnten.',
  },
} as const satisfies Record<DialogueLang, Record<string, string>>;

export type DialogueMessageKey = keyof (typeof DIALOGUE_MESSAGES)['en'];

// The German catalogue must have every English key (and nothing else).
const _sameKeys: Record<DialogueMessageKey, string> = DIALOGUE_MESSAGES.de;
void _sameKeys;

export type MessageParams = Readonly<Record<string, string | number>>;

/** Renders a catalogue entry. */
export function message(key: DialogueMessageKey, lang: DialogueLang, params: MessageParams = {}): string {
  return DIALOGUE_MESSAGES[lang][key].replace(/\{(\w+)\}/g, (_, name: string) => (params[name] === undefined ? '' : String(params[name])));
}

export function reply(key: DialogueMessageKey, lang: DialogueLang, params: MessageParams = {}): SpeechReply {
  return { key, lang, text: message(key, lang, params) };
}

/** Language of a tag (`de-DE` → `de`); anything that is not German is answered in English. */
export function toLang(tag: string | undefined, fallback: DialogueLang = 'en'): DialogueLang {
  if (!tag) return fallback;
  const t = tag.toLowerCase();
  if (t.startsWith('de')) return 'de';
  if (t.startsWith('en')) return 'en';
  return fallback;
}

/** "a, b or c" / "a, b oder c". */
export function listOf(items: readonly string[], lang: DialogueLang, conjunction: 'or' | 'and' = 'or'): string {
  const word = lang === 'de' ? (conjunction === 'or' ? 'oder' : 'und') : conjunction;
  if (items.length <= 1) return items.join('');
  return `${items.slice(0, -1).join(', ')} ${word} ${items[items.length - 1]}`;
}

/** "about 3 minutes" / "etwa 3 Minuten": whole minutes, at least one. */
export function minutesOf(seconds: number, lang: DialogueLang): string {
  const m = Math.max(1, Math.round(seconds / 60));
  if (lang === 'de') return m === 1 ? '1 Minute' : `${m} Minuten`;
  return m === 1 ? '1 minute' : `${m} minutes`;
}

// ── Word lists ───────────────────────────────────────────────────────────────────────────────────
// Compared with normalised tokens (lower case). Multi-word entries match as a token sequence.

export interface Lexicon {
  readonly yes: readonly string[];
  readonly no: readonly string[];
  readonly cancel: readonly string[];
  /** Refer to the last object (§5.2.5: "Colour it red"). */
  readonly objectPronouns: readonly string[];
  /** Refer to the last location. */
  readonly locationPronouns: readonly string[];
  /**
   * Words that make a missing argument depend on the context ("the appropriate screws", "my
   * current workpiece"); entries ending in `*` match as prefixes (German inflection).
   */
  readonly contextCues: readonly string[];
  readonly directions: Readonly<Record<GridDirection, readonly string[]>>;
  readonly relations: Readonly<Record<GridDirection, string>>;
  readonly numbers: readonly string[];
}

export type GridDirection = 'left' | 'right' | 'above' | 'below';

export const DIRECTION_OFFSETS: Readonly<Record<GridDirection, { readonly dx: number; readonly dy: number }>> = {
  left: { dx: -1, dy: 0 },
  right: { dx: 1, dy: 0 },
  above: { dx: 0, dy: 1 },
  below: { dx: 0, dy: -1 },
};

export const DIALOGUE_LEXICON: Readonly<Record<DialogueLang, Lexicon>> = {
  en: {
    yes: ['yes', 'yeah', 'yep', 'yup', 'correct', 'right', 'exactly', 'sure', 'ok', 'okay', 'affirmative', 'true', 'of course', 'do it', 'go ahead', 'please do'],
    no: ['no', 'nope', 'nah', 'not', 'wrong', 'incorrect', 'false', "don't", 'dont', 'negative'],
    cancel: ['cancel', 'abort', 'stop', 'never mind', 'nevermind', 'forget it'],
    // The words the NLU engine also reads as an object slot (text/references.ts).
    objectPronouns: referenceWords('en'),
    locationPronouns: ['there', 'over there'],
    contextCues: ['appropriate', 'matching', 'suitable', 'fitting', 'proper', 'correct', 'current', 'present', 'same', 'corresponding', 'workpiece'],
    directions: {
      left: ['left'],
      right: ['right'],
      above: ['above', 'on top', 'top', 'upper'],
      below: ['below', 'under', 'underneath', 'beneath', 'bottom', 'lower'],
    },
    relations: { left: 'to the left of', right: 'to the right of', above: 'above', below: 'below' },
    numbers: ['zero', 'one', 'two', 'three', 'four', 'five', 'six', 'seven', 'eight', 'nine', 'ten', 'eleven', 'twelve'],
  },
  de: {
    yes: ['ja', 'jawohl', 'jo', 'genau', 'richtig', 'korrekt', 'stimmt', 'ok', 'okay', 'gerne', 'gern', 'sicher', 'klar', 'natürlich', 'passt', 'bitte ja', 'mach das'],
    no: ['nein', 'ne', 'nö', 'nee', 'nicht', 'falsch', 'kein', 'keine', 'lieber nicht'],
    cancel: ['abbrechen', 'abbruch', 'stopp', 'stop', 'halt', 'vergiss es', 'egal'],
    // `sie` counts only in lower case (a capitalised `Sie` is the formal "you"); see text/references.ts.
    objectPronouns: referenceWords('de'),
    locationPronouns: ['dort', 'da', 'dorthin', 'dahin'],
    contextCues: ['passend*', 'richtig*', 'aktuell*', 'entsprechend*', 'geeignet*', 'jetzig*', 'derzeitig*', 'gleich*', 'selb*', 'werkstück*'],
    directions: {
      left: ['links', 'linken', 'linke'],
      right: ['rechts', 'rechten', 'rechte'],
      above: ['oben', 'über', 'oberhalb', 'darüber'],
      below: ['unten', 'unter', 'unterhalb', 'darunter'],
    },
    relations: { left: 'links von', right: 'rechts von', above: 'über', below: 'unter' },
    numbers: ['null', 'eins', 'zwei', 'drei', 'vier', 'fünf', 'sechs', 'sieben', 'acht', 'neun', 'zehn', 'elf', 'zwölf'],
  },
};
