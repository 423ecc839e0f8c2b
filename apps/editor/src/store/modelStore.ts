import { create } from 'zustand';
import { loadScenario, type KnowledgeBase, type TaskLibrary } from '@skillflow/core';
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
      const sources = await api.scenarioSources();
      const r = loadScenario(sources as Parameters<typeof loadScenario>[0]);
      if (!r.ok) {
        set({ status: 'failed', error: r.issues.map((i) => i.message).join('\n') });
        return;
      }
      set({ status: 'ready', kb: r.value.kb, library: r.value.library });
    } catch (e) {
      set({ status: 'failed', error: (e as Error).message });
    }
  },
}));
