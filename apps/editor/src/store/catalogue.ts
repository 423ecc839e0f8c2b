import { useLang } from '../i18n/useT.ts';

/** Display names of domain things (skills) in the UI language. Filled from core's skill catalogue. */
export function useCatalogue() {
  const lang = useLang((s) => s.lang);
  return {
    lang,
    skillLabel: (skill: string) => skill,
  };
}
