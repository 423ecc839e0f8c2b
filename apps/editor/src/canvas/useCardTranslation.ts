import { useMemo } from 'react';
import type { TaskNode } from '@skillflow/core';
import type { MessageKey } from '../i18n/messages.ts';
import { useLang, useT } from '../i18n/useT.ts';
import { useLoadedKb } from '../kb/kbModel.ts';
import { translationOf } from '../kb/taskTexts.ts';
import type { CardTranslation } from './summary.ts';

/**
 * What a canvas asks for a spoken node's card: its text in the UI language from the scenario's
 * words, as the worker hears it, with what its language tag says. The KB the page built from the
 * server's files (loaded here when no other view has) holds those words; a save of
 * `vocabulary.yaml` rebuilds it, and the cards follow.
 */
export function useCardTranslation(task: string): ((node: TaskNode) => CardTranslation | undefined) | undefined {
  const lang = useLang((s) => s.lang);
  const t = useT();
  const kb = useLoadedKb();
  return useMemo(() => {
    if (!kb) return undefined;
    const title = t('kb.texts.translated', { lang: t(`kb.texts.lang.${lang}` as MessageKey) });
    return (node: TaskNode) => {
      const found = translationOf(kb.vocabulary, task, node.id, lang);
      return found && { ...found, title };
    };
  }, [kb, task, lang, t]);
}
