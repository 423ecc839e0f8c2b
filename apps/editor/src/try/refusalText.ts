import { spokenValue, type KnowledgeBase, type Refusal } from '@skillflow/core';
import type { Translate } from '../i18n/useT.ts';
import type { Lang } from '../i18n/messages.ts';

/** What a refusal needs to be read: who refused, its words as sent, and its data when the robot gave it. */
export interface RefusalLike {
  readonly robot: string;
  readonly reason: string;
  readonly refusal?: Refusal;
}

/**
 * A refusal in the planner's language with display names (a German planner reads German). Only
 * the words a robot sent, without data the planner knows, stay as they are: nobody can translate
 * a robot's free text.
 */
export function refusalText(
  r: RefusalLike,
  t: Translate,
  name: (id: string) => string,
  kb: KnowledgeBase | null,
  lang: Lang,
): string {
  const f = r.refusal;
  if (!f) return r.reason;
  const kg = (n: number) => new Intl.NumberFormat(lang, { maximumFractionDigits: 3 }).format(n);
  // Enum values of the model (a gripper kind) in the scenario's words for the language, if it has them.
  const word = (v: string) => (kb ? spokenValue(kb.vocabulary, v, lang) : v);
  switch (f.code) {
    case 'too_heavy':
      return t('try.refusal.too_heavy', {
        object: name(f.object),
        weight: kg(f.weightKg),
        payload: kg(f.payloadKg),
        robot: name(r.robot),
      });
    case 'wrong_gripper':
      return t(f.has !== undefined ? 'try.refusal.wrong_gripper' : 'try.refusal.no_gripper', {
        object: name(f.object),
        needed: word(f.needed),
        has: f.has !== undefined ? word(f.has) : '',
        robot: name(r.robot),
      });
    case 'robot_not_allowed':
      return t('try.refusal.robot_not_allowed', { allowed: f.allowed.join(', '), robot: name(r.robot) });
  }
}
