import { useEffect, useMemo } from 'react';
import { create } from 'zustand';
import { displayName, loadScenario, type ScenarioSources } from '@skillflow/core';
import { api } from '../api/client.ts';
import { useLang } from '../i18n/useT.ts';

/**
 * Display names per language of everything a worker reads about (instances, robots, locations):
 * the model's `name: {en, de}`, read by core's loader from the model files the server hands out
 * (the API's lists give one name only). Ids are never shown when the model names a thing.
 */
type Nameable = Parameters<typeof displayName>[0];

const useNames = create<{ things: ReadonlyMap<string, Nameable>; loading: boolean; load(): Promise<void> }>(
  (set, get) => ({
    things: new Map(),
    loading: false,
    async load() {
      if (get().loading || get().things.size) return;
      set({ loading: true });
      try {
        const raw = (await api.scenarioSources()) as Record<string, unknown>;
        const sources = Object.fromEntries(Object.entries(raw).filter(([, v]) => v !== null)) as ScenarioSources;
        const r = loadScenario(sources);
        const things = new Map<string, Nameable>();
        if (r.kb) {
          for (const i of r.kb.getInstances()) things.set(i.id, i);
          for (const l of r.kb.getLocations()) things.set(l.id, l);
        }
        set({ things, loading: false });
      } catch {
        set({ loading: false });
      }
    },
  }),
);

/** `name(id)`: the display name in the UI language; the id itself only when the model has nothing. */
export function useDisplayNames(): (id: string) => string {
  const lang = useLang((s) => s.lang);
  const things = useNames((s) => s.things);
  const load = useNames((s) => s.load);
  useEffect(() => {
    void load();
  }, [load]);
  return useMemo(
    () => (id: string) => {
      const t = things.get(id);
      return t ? displayName(t, lang) : id;
    },
    [things, lang],
  );
}
