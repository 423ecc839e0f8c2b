import { useEffect } from 'react';
import { create } from 'zustand';
import {
  displayName,
  loadKnowledgeBase,
  namesIn,
  type KnowledgeBase,
  type KnowledgeBaseSources,
  type SourceFile,
} from '@skillflow/core';
import { api } from '../api/client.ts';
import type { Lang } from '../i18n/messages.ts';

/**
 * The scenario's knowledge base built in the page by core from the files the server loaded, so
 * views speak display names per language, offer names and synonyms in pickers and check an edit
 * before it is sent. The server's live KB stays the authority (runs move objects there); this one
 * is rebuilt when a KB file changes.
 */
interface KbModelState {
  readonly status: 'idle' | 'loading' | 'ready' | 'failed';
  readonly error?: string | undefined;
  readonly kb: KnowledgeBase | null;
  /** The KB files' texts as served (`concepts`, `instances`, …; null when the scenario has none). */
  readonly sources: Readonly<Record<string, SourceFile | null>>;
  /** Task files, for checking what a KB edit breaks. */
  readonly tasks: readonly SourceFile[];
  readonly planner: SourceFile | null;
  load(force?: boolean): Promise<void>;
}

const KB_SOURCE_KINDS = ['concepts', 'instances', 'locations', 'robots', 'vocabulary'] as const;

/** Core's loader wants absent files absent, not null. */
export function kbSources(sources: Readonly<Record<string, SourceFile | null | undefined>>): KnowledgeBaseSources {
  return Object.fromEntries(
    KB_SOURCE_KINDS.filter((k) => sources[k]).map((k) => [k, sources[k]!]),
  ) as KnowledgeBaseSources;
}

let loading: Promise<void> | null = null;

export const useKbModel = create<KbModelState>((set, get) => ({
  status: 'idle',
  kb: null,
  sources: {},
  tasks: [],
  planner: null,
  async load(force = false) {
    if (loading && !force) return loading;
    if (get().status === 'ready' && !force) return;
    set((s) => (s.status === 'ready' ? s : { status: 'loading' }));
    loading = (async () => {
      try {
        const raw = (await api.scenarioSources()) as Record<string, unknown>;
        const sources = Object.fromEntries(
          KB_SOURCE_KINDS.map((k) => [k, (raw[k] as SourceFile | null | undefined) ?? null]),
        );
        const r = loadKnowledgeBase(kbSources(sources));
        if (!r.ok) {
          set({ status: 'failed', error: r.issues.map((i) => i.message).join('\n'), sources });
          return;
        }
        set({
          status: 'ready',
          kb: r.value,
          sources,
          tasks: (raw['tasks'] as SourceFile[] | undefined) ?? [],
          planner: (raw['planner'] as SourceFile | null | undefined) ?? null,
          error: undefined,
        });
      } catch (e) {
        set({ status: 'failed', error: (e as Error).message });
      } finally {
        loading = null;
      }
    })();
    return loading;
  },
}));

/**
 * What a person calls a thing of the KB in `lang`: an instance's, location's or robot's display
 * name, else the id itself (a concept, or something the page's KB does not know yet).
 */
export function nameOf(kb: KnowledgeBase | null, id: string, lang: Lang): string {
  if (!kb) return id;
  const thing = kb.getLocation(id) ?? kb.getInstance(id);
  return thing ? displayName(thing, lang) : id;
}

/** Every name and synonym of an instance or location in `lang` (display name first). */
export function wordsOf(kb: KnowledgeBase | null, id: string, lang: Lang): string[] {
  if (!kb) return [id];
  const thing = kb.getLocation(id) ?? kb.getInstance(id);
  return thing ? namesIn(thing, lang) : [id];
}

/**
 * The KB the page built from the server's files, loaded here when no view has yet (null until
 * then): for views that name things (display names, the scenario's words). A save of a KB file
 * rebuilds it, and the views follow.
 */
export function useLoadedKb(): KnowledgeBase | null {
  const kb = useKbModel((s) => s.kb);
  const load = useKbModel((s) => s.load);
  useEffect(() => {
    void load();
  }, [load]);
  return kb;
}
