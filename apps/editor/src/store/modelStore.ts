import { create } from 'zustand';
import { loadScenario, type KnowledgeBase, type ScenarioSources, type TaskLibrary } from '@skillflow/core';
import { api } from '../api/client.ts';

/**
 * The scenario's knowledge base and task library, built in the browser by core from the model
 * files the server hands out, so validation runs while the planner types. The server stays the
 * authority on save.
 */
interface ModelState {
  readonly status: 'idle' | 'loading' | 'ready' | 'failed';
  readonly error?: string;
  readonly kb: KnowledgeBase | null;
  readonly library: TaskLibrary | null;
  load(): Promise<void>;
}

export const useModel = create<ModelState>((set) => ({
  status: 'idle',
  kb: null,
  library: null,
  async load() {
    set((s) => (s.status === 'ready' ? s : { status: 'loading' }));
    try {
      const raw = (await api.scenarioSources()) as Record<string, unknown>;
      // Files the scenario does not have come as null; core's loader wants them absent.
      const sources = Object.fromEntries(Object.entries(raw).filter(([, v]) => v !== null)) as ScenarioSources;
      const r = loadScenario(sources);
      if (!r.kb || !r.library) {
        set({ status: 'failed', error: r.issues.map((i) => i.message).join('\n') });
        return;
      }
      set({ status: 'ready', kb: r.kb, library: r.library });
    } catch (e) {
      set({ status: 'failed', error: (e as Error).message });
    }
  },
}));
