import { create } from 'zustand';
import { CATALOGUES, format, LANGS, type Lang, type MessageKey } from './messages.ts';

const STORAGE_KEY = 'skillflow.lang';

function initialLang(): Lang {
  const stored = globalThis.localStorage?.getItem(STORAGE_KEY);
  if (stored && (LANGS as readonly string[]).includes(stored)) return stored as Lang;
  return globalThis.navigator?.language?.toLowerCase().startsWith('de') ? 'de' : 'en';
}

interface LangState {
  readonly lang: Lang;
  setLang(lang: Lang): void;
}

export const useLang = create<LangState>((set) => ({
  lang: initialLang(),
  setLang(lang) {
    globalThis.localStorage?.setItem(STORAGE_KEY, lang);
    document.documentElement.lang = lang;
    set({ lang });
  },
}));

export type Translate = (key: MessageKey, params?: Readonly<Record<string, string | number>>) => string;

const translators = new Map<Lang, Translate>();

/** One function per language, so that components and hooks can depend on it without re-running. */
export function translator(lang: Lang): Translate {
  let t = translators.get(lang);
  if (!t) {
    const catalogue = CATALOGUES[lang];
    t = (key, params) => format(catalogue[key], params);
    translators.set(lang, t);
  }
  return t;
}

/** The UI text function for the current language; components re-render when it changes. */
export function useT(): Translate {
  const lang = useLang((s) => s.lang);
  return translator(lang);
}
