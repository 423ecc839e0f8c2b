// Test helpers of the dialogue: hand-made NLU results (the engines live in apps/server) and a
// driver that threads the state through a conversation.
import type { NluParse, ParsedEntity } from '../nlu.ts';
import { initialDialogueState, step } from './manager.ts';
import type {
  AnswerInput,
  DialogueContext,
  DialogueEffect,
  DialogueInput,
  DialogueState,
  SpeechReply,
  DialogueStepResult,
  UtteranceInput,
} from './types.ts';

/** `[surface as said, canonical value, entity name (default 'object')]`. */
export type EntitySpec = readonly [surface: string, value: string, entity?: string];

/** What an NLU engine would return: the intent with its confidence and entities with their spans. */
export function nluParse(
  text: string,
  intent: string | null,
  confidence: number,
  entities: readonly EntitySpec[] = [],
  lang = 'en',
): NluParse {
  let from = 0;
  const parsed: ParsedEntity[] = entities.map(([surface, value, entity = 'object']) => {
    const start = text.indexOf(surface, from);
    if (start < 0) throw new Error(`'${surface}' does not occur in '${text}'`);
    from = start + surface.length;
    return { entity, value, start, end: start + surface.length, text: surface, confidence: 0.95 };
  });
  const top = intent === null ? null : { name: intent, confidence };
  return { text, lang, intent: top, ranking: top ? [top] : [], entities: parsed };
}

export function utterance(
  text: string,
  intent: string | null,
  confidence: number,
  entities: readonly EntitySpec[] = [],
  lang = 'en',
): UtteranceInput {
  return { kind: 'utterance', text, lang, parse: nluParse(text, intent, confidence, entities, lang) };
}

export function answer(text: string, lang = 'en'): AnswerInput {
  return { kind: 'answer', text, lang };
}

/** A conversation: feed inputs one by one, keep every step's result. */
export class Conversation {
  state: DialogueState;
  readonly steps: DialogueStepResult[] = [];
  constructor(
    readonly ctx: DialogueContext,
    state: DialogueState = initialDialogueState(),
  ) {
    this.state = state;
  }

  send(input: DialogueInput): DialogueStepResult {
    const r = step(this.state, input, this.ctx);
    this.state = r.state;
    this.steps.push(r);
    return r;
  }

  /** Sends one input and returns what was said in reply. */
  talk(input: DialogueInput): string[] {
    return this.send(input).replies.map((r: SpeechReply) => r.text);
  }

  /** Texts spoken in the last step. */
  get said(): string[] {
    return this.steps.at(-1)?.replies.map((r: SpeechReply) => r.text) ?? [];
  }

  get effects(): DialogueEffect[] {
    return this.steps.flatMap((s) => s.effects);
  }
}
