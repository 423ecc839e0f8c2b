/**
 * What the worker can answer to the dialogue's last question, as buttons: yes/no for a
 * confirmation, one button per offered value for an enquiry ("Which wheel? (front wheel or back
 * wheel)"). A reply that names its options (`options`) is taken as it is; otherwise the options
 * are read from the question's text, which the dialogue's catalogue writes as a list ("a, b or c",
 * "a, b oder c") in known places.
 */
import type { DialoguePhase, SpeechReply } from '../api/dialogue.ts';

export type AnswerKind =
  | { readonly kind: 'none' }
  | { readonly kind: 'yes_no' }
  | { readonly kind: 'choice'; readonly options: readonly string[] }
  | { readonly kind: 'open' };

/** Splits "a, b or c" / "a, b oder c" / "a or b" into its items. */
export function splitList(list: string): string[] {
  const parts = list.split(/,\s+|\s+(?:or|oder)\s+/).map((p) => p.trim().replace(/^["„“]|["“”]$/g, ''));
  return parts.filter((p) => p.length > 0);
}

/** The list of options inside a question's text, by the catalogue key it was made from. */
export function optionsInText(reply: SpeechReply): string[] {
  const t = reply.text.trim();
  let m: RegExpExecArray | null = null;
  switch (reply.key) {
    case 'ask_object':
    case 'ask_location':
    case 'ask_options':
      m = /\(([^()]+)\)\s*\??$/.exec(t);
      break;
    case 'ask_enum':
      m = /:\s*(.+?)\?$/.exec(t);
      break;
    case 'ambiguous':
      m = /^(?:Did you mean|Meinen Sie)\s+(.+?)\?/.exec(t);
      break;
    case 'ambiguous_many':
      m = /(?:for example|zum Beispiel|z\. B\.)\s+(.+?)\./.exec(t);
      break;
    default:
      m = null;
  }
  return m ? splitList(m[1]!) : [];
}

/** The answer buttons for the dialogue's state after `replies`. */
export function answerKind(phase: DialoguePhase, replies: readonly SpeechReply[]): AnswerKind {
  if (phase === 'confirming_intent' || phase === 'confirming_stop') return { kind: 'yes_no' };
  if (phase === 'idle') return { kind: 'none' };
  // The question is the last reply; a refusal before it ("Sorry, I did not catch …") has no options.
  for (let i = replies.length - 1; i >= 0; i--) {
    const r = replies[i]!;
    const options = r.options?.length ? [...r.options] : optionsInText(r);
    if (options.length > 1) return { kind: 'choice', options };
  }
  return { kind: 'open' };
}
