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
    task_duration: 'It will take about {minutes}.',
    task_approaching: 'Attention: {robot} is about to move near you.',
    task_approaching_at: 'Attention: {robot} is about to move to {location}, near you.',
    task_progress: 'Status of {task}: about {minutes} left.',
    task_completed: 'Done: {task}.',
    task_failed: '{task} did not work: {reason}',
    feedback_thanks: 'Thank you for the feedback.',
    feedback_sorry: 'Sorry about that. Please tell me again what you wanted.',
    feedback_nothing: 'There is nothing to give feedback on yet.',
    no_such: 'I cannot find {description}.',
    none_free: 'There is nothing free that fits "{description}".',
    description_mismatch: '{name} is {actual}, not {wanted}.',
    description_not: '{name} is not {wanted}.',
    ambiguous_many: 'There are {count} that fit, for example {options}. Please name one.',
    grounded_chosen: 'I will take {name} as the {label}.',
    confirm_will: 'Shall I {summary}?',
    task_will: "I'll {summary}.",
    task_will_request: 'Okay, I am on it: {request}.',
    task_done: 'Done: {summary}.',
    task_cancelled: 'Cancelled: {summary}.',
    task_blocked: 'There is a problem with "{summary}": {robot} could not finish its step at {location}. The task waits for a decision.',
    task_failed_plain: 'Sorry, "{summary}" did not work.',
    task_coming: '{robot} is coming to your workplace.',
    greeting: 'Hello! I can hear you. What shall I do?',
    thanks_reply: "You're welcome.",
    okay: 'Okay.',
    never_mind: 'Okay, forget it.',
    correction_nothing: 'Sorry. What did you mean?',
    correction_dropped: 'Sorry, I have dropped that. What did you want?',
    correction_stop: 'Sorry. Shall I cancel the task "{summary}"?',
    stop_confirm: 'Shall I cancel the task "{summary}"?',
    stop_again: 'Please answer yes or no: shall I cancel the task "{summary}"?',
    stop_done: 'Okay, I am cancelling "{summary}".',
    stop_kept: 'Okay, I will carry on.',
    stop_nothing: 'Nothing is running that I could stop.',
    progress: 'Status of "{summary}": {done} of {total} steps done; {robot} {activity}. About {minutes} left.',
    progress_waiting: 'Status of "{summary}": it has not started yet.',
    progress_worker: 'Status of "{summary}": it is waiting for you. {text}',
    progress_none: 'Nothing is running at the moment.',
    progress_done: 'Yes, that is done: {summary}.',
    worker_step: '{text} Say "done" when you have finished.',
    worker_step_answer: '{text} ({options})',
    worker_step_thanks: 'Thank you, I will carry on.',
    worker_step_timed_out: 'Nobody confirmed the step in time, so "{summary}" waits for a decision.',
    worker_step_nothing: 'Nothing is waiting for you right now.',
    worker_step_options: 'Please answer with {options}.',
    worker_step_generic: 'Please do your step for "{summary}".',
    option_refused: '{value} does not work here.',
  },
  de: {
    rephrase: 'Entschuldigung, das habe ich nicht verstanden. Können Sie es anders formulieren?',
    unknown_task: 'Das kann ich leider nicht.',
    confirm_intent: 'Ich habe verstanden: „{request}“. Ist das richtig?',
    confirm_again: 'Bitte antworten Sie mit ja oder nein: „{request}“?',
    denied: 'Gut, dann nicht. Bitte sagen Sie noch einmal, was Sie möchten.',
    ask_object: 'Was soll ich als {label} nehmen?',
    ask_location: 'Welchen Ort meinen Sie ({label})?',
    ask_number: 'Welchen Wert hat {label}?',
    ask_enum: '{label}: {options}?',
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
    task_duration: 'Das dauert etwa {minutes}.',
    task_approaching: 'Achtung: {robot} bewegt sich gleich in Ihre Nähe.',
    task_approaching_at: 'Achtung: {robot} fährt gleich zu {location}, in Ihre Nähe.',
    task_progress: 'Stand von {task}: noch etwa {minutes}.',
    task_completed: 'Erledigt: {task}.',
    task_failed: '{task} hat nicht geklappt: {reason}',
    feedback_thanks: 'Danke für die Rückmeldung.',
    feedback_sorry: 'Das tut mir leid. Bitte sagen Sie noch einmal, was Sie wollten.',
    feedback_nothing: 'Es gibt noch nichts, wozu Sie eine Rückmeldung geben könnten.',
    no_such: 'Ich finde {description} nicht.',
    none_free: 'Für „{description}“ ist nichts Passendes mehr frei.',
    description_mismatch: '{name} ist {actual}, nicht {wanted}.',
    description_not: '{name} ist nicht {wanted}.',
    ambiguous_many: 'Es passen {count}, zum Beispiel {options}. Bitte nennen Sie eines.',
    grounded_chosen: 'Ich nehme {name} als {label}.',
    confirm_will: 'Soll ich {summary}?',
    task_will: 'Ich werde {summary}.',
    task_will_request: 'In Ordnung, ich kümmere mich darum: „{request}“.',
    task_done: 'Erledigt: {summary}.',
    task_cancelled: 'Abgebrochen: {summary}.',
    task_blocked: 'Es gibt ein Problem mit „{summary}“: {robot} konnte seinen Schritt bei {location} nicht beenden. Der Auftrag wartet auf eine Entscheidung.',
    task_failed_plain: 'Leider hat „{summary}“ nicht geklappt.',
    task_coming: '{robot} kommt zu Ihrem Arbeitsplatz.',
    greeting: 'Hallo! Ich höre Sie. Was soll ich tun?',
    thanks_reply: 'Gern geschehen.',
    okay: 'In Ordnung.',
    never_mind: 'In Ordnung, vergessen wir das.',
    correction_nothing: 'Entschuldigung. Was meinten Sie?',
    correction_dropped: 'Entschuldigung, das habe ich verworfen. Was wollten Sie?',
    correction_stop: 'Entschuldigung. Soll ich den Auftrag „{summary}“ abbrechen?',
    stop_confirm: 'Soll ich den Auftrag „{summary}“ abbrechen?',
    stop_again: 'Bitte antworten Sie mit ja oder nein: Soll ich den Auftrag „{summary}“ abbrechen?',
    stop_done: 'In Ordnung, ich breche „{summary}“ ab.',
    stop_kept: 'In Ordnung, ich mache weiter.',
    stop_nothing: 'Es läuft nichts, was ich abbrechen könnte.',
    progress: 'Stand von „{summary}“: {done} von {total} Schritten erledigt; {robot} {activity}. Noch etwa {minutes}.',
    progress_waiting: 'Stand von „{summary}“: es hat noch nicht begonnen.',
    progress_worker: 'Stand von „{summary}“: es wartet auf Sie. {text}',
    progress_none: 'Im Moment läuft nichts.',
    progress_done: 'Ja, das ist erledigt: {summary}.',
    worker_step: '{text} Sagen Sie „fertig“, wenn Sie so weit sind.',
    worker_step_answer: '{text} ({options})',
    worker_step_thanks: 'Danke, ich mache weiter.',
    worker_step_timed_out: 'Der Schritt wurde nicht rechtzeitig bestätigt, daher wartet „{summary}“ auf eine Entscheidung.',
    worker_step_nothing: 'Im Moment wartet nichts auf Sie.',
    worker_step_options: 'Bitte antworten Sie mit {options}.',
    worker_step_generic: 'Bitte erledigen Sie Ihren Schritt für „{summary}“.',
    option_refused: '{value} geht hier nicht.',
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

/**
 * What a robot is doing, for status speech ("Transporter is driving to Paint shop"), by the skill
 * of its action; `{object}` and `{location}` are display names. Without an object, `at` is used.
 */
export const ACTIVITIES: Readonly<Record<DialogueLang, Readonly<Record<string, string>>>> = {
  en: {
    move: 'is driving to {location}',
    grab: 'is picking up {object}',
    store: 'is loading {object}',
    place: 'is putting down {object}',
    paint: 'is painting {object}',
    glue: 'is gluing {object}',
    screw: 'is screwing {object}',
    inspect: 'is inspecting {object}',
    magnetize: 'is magnetizing {object}',
    press: 'is pressing {object}',
    drill: 'is drilling {object}',
    cut: 'is cutting {object}',
    engrave: 'is engraving {object}',
    at: 'is working at {location}',
  },
  de: {
    move: 'fährt zu {location}',
    grab: 'greift {object}',
    store: 'lädt {object} auf',
    place: 'legt {object} ab',
    paint: 'lackiert {object}',
    glue: 'klebt {object}',
    screw: 'schraubt {object}',
    inspect: 'prüft {object}',
    magnetize: 'magnetisiert {object}',
    press: 'presst {object}',
    drill: 'bohrt {object}',
    cut: 'schneidet {object}',
    engrave: 'graviert {object}',
    at: 'arbeitet bei {location}',
  },
};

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
  // Descriptions (descriptions.ts): "the blue rectangle", "a ball", "one of the balls", "the red one".
  readonly definite: readonly string[];
  readonly indefinite: readonly string[];
  /** Said before a plural head: any one will do. */
  readonly anyOf: readonly string[];
  /** Heads that stand for the noun of the parameter ("the red one"). */
  readonly proForms: readonly string[];
  /** Before a description, these make it the reference of a position ("right of the red ball"). */
  readonly anchors: readonly string[];
  /** "the last part": the part placed last, a reference of a position. */
  readonly lastWords: readonly string[];
  /** "my workpiece": what is mine here is for grounding to find. */
  readonly possessives: readonly string[];
  // Small talk and follow-ups (whole utterances or their start; see smallTalk.ts).
  readonly greetings: readonly string[];
  readonly thanks: readonly string[];
  /** "that's wrong": the last thing done was not what was meant. */
  readonly corrections: readonly string[];
  /** "never mind", "doesn't matter": drop what is open. */
  readonly neverMind: readonly string[];
  /** "is it there yet?": how far the running task is. */
  readonly progress: readonly string[];
  /** "stop", "cancel that": stop the running task (confirmed first). */
  readonly stop: readonly string[];
  /** "done": the worker finished their own step. */
  readonly done: readonly string[];
  /** Words that may stand around small talk without changing it ("robot", "please"). */
  readonly fillers: readonly string[];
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
    definite: ['the', 'this', 'that', 'these', 'those'],
    possessives: ['my', 'our', 'your'],
    indefinite: ['a', 'an', 'any', 'some', 'another', 'one', 'one more', 'a new', 'a further', 'some other', 'any other', 'a fresh'],
    anyOf: ['one of the', 'any of the', 'one of', 'any of', 'any one of the', 'one of my', 'some of the'],
    proForms: ['one', 'ones'],
    anchors: ['left of', 'right of', 'top of', 'bottom of', 'side of', 'next to', 'beside', 'besides', 'above', 'below', 'underneath', 'beneath'],
    lastWords: ['last', 'previous', 'latest'],
    greetings: ['hello', 'hi', 'hey', 'good morning', 'good afternoon', 'good evening', 'hello there', 'can you hear me', 'are you there', 'testing', 'test', 'mic check', 'microphone check'],
    thanks: ['thanks', 'thank you', 'thank you very much', 'cheers', 'great thanks', 'perfect thanks', 'thanks a lot', 'many thanks', 'great', 'perfect', 'well done', 'good job'],
    corrections: ["that's wrong", 'that is wrong', "that's not right", 'that is not right', 'that was wrong', 'wrong', 'not that', "that's not what i meant", 'that is not what i meant', 'no that is wrong', 'no thats wrong', 'thats wrong', 'incorrect', 'you got that wrong', 'that was not what i wanted'],
    neverMind: ['never mind', 'nevermind', "doesn't matter", 'does not matter', 'it does not matter', "it doesn't matter", 'forget it', 'forget about it', 'no matter', 'skip it', 'whatever', 'leave it'],
    progress: ['is it there yet', 'is it ready yet', 'is it done yet', 'is it finished', 'is it ready', 'is it done', 'is it there', 'how long', 'how much longer', 'how far', 'what is the status', "what's the status", 'status', 'are you done', 'are you finished', 'ready yet', 'there yet', 'done yet', 'what are you doing', 'progress'],
    stop: ['stop', 'stop it', 'stop that', 'cancel', 'cancel that', 'cancel it', 'abort', 'abort that', 'halt', 'stop the task', 'cancel the task'],
    done: ['done', "i'm done", 'i am done', 'finished', "i'm finished", 'i am finished', 'ready', 'i did it', 'it is done', "it's done", 'all done', 'done that', 'ok done', 'okay done'],
    fillers: ['robot', 'robots', 'please', 'ok', 'okay', 'so', 'well', 'oh', 'uh', 'um', 'hmm', 'now', 'again', 'again please', 'there', 'you', 'very', 'much', 'just', 'then', 'no'],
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
    definite: ['der', 'die', 'das', 'den', 'dem', 'des', 'dieser', 'diese', 'dieses', 'diesen', 'diesem'],
    possessives: ['mein', 'meine', 'meinen', 'meinem', 'meiner', 'meines', 'unser', 'unsere', 'unseren', 'unserem', 'unserer', 'ihr', 'ihre', 'ihren', 'ihrem'],
    indefinite: ['ein', 'eine', 'einen', 'einem', 'einer', 'eines', 'irgendein', 'irgendeine', 'irgendeinen', 'irgendeinem', 'irgendeiner', 'noch ein', 'noch eine', 'noch einen', 'ein neues', 'eine neue', 'einen neuen', 'ein weiteres', 'eine weitere', 'einen weiteren', 'ein anderes', 'eine andere', 'einen anderen'],
    anyOf: ['eine der', 'einen der', 'eines der', 'eins der', 'einer der', 'eine von den', 'einen von den', 'eins von den', 'eine von', 'einen von', 'eins von', 'irgendeine der', 'irgendeinen der', 'irgendeines der', 'irgendeine von den', 'irgendeinen von den'],
    proForms: [],
    anchors: ['links von', 'rechts von', 'links vom', 'rechts vom', 'oben von', 'unten von', 'seite von', 'seite vom', 'neben', 'oberhalb', 'unterhalb'],
    lastWords: ['letzte', 'letzten', 'letztes', 'letzter', 'letztem', 'vorherige', 'vorherigen', 'zuletzt'],
    greetings: ['hallo', 'hi', 'hey', 'guten morgen', 'guten tag', 'guten abend', 'moin', 'servus', 'grüß gott', 'grüß dich', 'hörst du mich', 'hören sie mich', 'bist du da', 'sind sie da', 'test', 'testen', 'mikrofontest', 'eins zwei drei'],
    thanks: ['danke', 'danke schön', 'dankeschön', 'danke sehr', 'vielen dank', 'besten dank', 'super danke', 'prima danke', 'toll', 'super', 'prima', 'perfekt', 'gut gemacht'],
    corrections: ['das ist falsch', 'das war falsch', 'falsch', 'das stimmt nicht', 'das ist nicht richtig', 'das war nicht richtig', 'das meinte ich nicht', 'das habe ich nicht gemeint', 'nein das ist falsch', 'nicht das', 'das war nicht gemeint', 'stimmt nicht'],
    neverMind: ['egal', 'ist egal', 'das ist egal', 'schon gut', 'vergiss es', 'vergessen sie es', 'lass es', 'lass gut sein', 'macht nichts', 'nicht so wichtig', 'ist nicht wichtig', 'spielt keine rolle'],
    progress: ['ist es schon da', 'ist es da', 'ist es schon fertig', 'ist es fertig', 'bist du fertig', 'sind sie fertig', 'schon fertig', 'schon da', 'wie lange noch', 'wie lange dauert es noch', 'wie lange dauert das noch', 'wie weit bist du', 'wie weit ist es', 'wie ist der stand', 'was ist der stand', 'stand', 'status', 'was machst du gerade', 'dauert es noch lange'],
    stop: ['stopp', 'stop', 'halt', 'anhalten', 'abbrechen', 'brich ab', 'brich das ab', 'brich es ab', 'abbruch', 'aufhören', 'hör auf', 'hören sie auf', 'stopp das', 'stoppe das', 'bitte abbrechen', 'den auftrag abbrechen'],
    done: ['fertig', 'ich bin fertig', 'erledigt', 'ist erledigt', 'habe ich erledigt', 'gemacht', 'hab ich gemacht', 'habe ich gemacht', 'ist gemacht', 'erledigt fertig', 'bin fertig', 'so fertig', 'okay fertig', 'geschafft', 'done'],
    fillers: ['roboter', 'bitte', 'ok', 'okay', 'so', 'also', 'äh', 'ähm', 'hm', 'nun', 'jetzt', 'mal', 'noch', 'da', 'du', 'doch', 'sehr', 'schön', 'nein', 'ja', 'dann'],
  },
};
