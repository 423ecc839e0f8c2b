import { useMemo } from 'react';
import { useLang } from '../i18n/useT.ts';
import { say, skillInfo } from '../model/registry.ts';

/** Display names of domain things (skills) in the UI language, from core's skill catalogue. */
export function useCatalogue() {
  const lang = useLang((s) => s.lang);
  return useMemo(
    () => ({
      lang,
      skillLabel: (skill: string) => {
        const info = skillInfo(skill);
        return info ? say(info.label, lang) : skill;
      },
    }),
    [lang],
  );
}
