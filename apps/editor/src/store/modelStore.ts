import { create } from 'zustand';
import { api } from '../api/client.ts';
import { Validator } from '../problems/validator.ts';

/**
 * Core's validation in the browser, so problems appear while the planner types: a worker builds
 * the scenario's KB and task library from the model files the server hands out and checks each
 * graph there, off the main thread. The server stays the authority on save.
 */
interface ModelState {
  readonly status: 'idle' | 'loading' | 'ready' | 'failed';
  readonly error?: string;
  /** Bumped whenever the worker has a new scenario, so problems are checked again. */
  readonly generation: number;
  load(): Promise<void>;
}

let validator: Validator | undefined;

/** The validation worker (started on first use). */
export function theValidator(): Validator {
  validator ??= new Validator();
  return validator;
}

export const useModel = create<ModelState>((set, get) => ({
  status: 'idle',
  generation: 0,
  async load() {
    set((s) => (s.status === 'ready' ? s : { status: 'loading' }));
    try {
      const sources = (await api.scenarioSources()) as Record<string, unknown>;
      await theValidator().load(sources);
      set({ status: 'ready', generation: get().generation + 1 });
    } catch (e) {
      set({ status: 'failed', error: (e as Error).message });
    }
  },
}));
