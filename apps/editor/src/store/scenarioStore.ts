import { create } from 'zustand';
import {
  api,
  ApiError,
  type ConceptView,
  type InstanceView,
  type LibraryEntry,
  type LocationView,
  type RobotView,
} from '../api/client.ts';

/**
 * What the server knows about the loaded scenario, for every view: the task list, the fleet with
 * its skills × locations, the KB's concepts and instances. Refreshed on demand and when the event
 * stream says something changed.
 */
export interface ScenarioState {
  readonly status: 'loading' | 'ready' | 'failed';
  readonly error?: string;
  /** The scenario folder as the server names it (`models/mrk40`). */
  readonly dir: string;
  readonly library: readonly LibraryEntry[];
  readonly robots: readonly RobotView[];
  readonly locations: readonly LocationView[];
  readonly concepts: readonly ConceptView[];
  readonly instances: readonly InstanceView[];
  load(): Promise<void>;
  refreshLibrary(): Promise<void>;
  refreshRobots(): Promise<void>;
}

export const useScenario = create<ScenarioState>((set) => ({
  status: 'loading',
  dir: '',
  library: [],
  robots: [],
  locations: [],
  concepts: [],
  instances: [],
  async load() {
    // A reload (after a KB save) keeps the views up: "loading" would unmount the page and lose
    // what the planner had open (the selected object, the search, the scroll position).
    set((s) => (s.status === 'ready' ? s : { status: 'loading' }));
    try {
      const [health, library, robots, locations, concepts, instances] = await Promise.all([
        api.health(),
        api.library(),
        api.robots(),
        api.locations(),
        api.concepts(),
        api.instances(),
      ]);
      set({ status: 'ready', dir: health.scenario, library, robots, locations, concepts, instances });
    } catch (e) {
      set({ status: 'failed', error: e instanceof ApiError ? e.message : String(e) });
    }
  },
  async refreshLibrary() {
    set({ library: await api.library() });
  },
  async refreshRobots() {
    set({ robots: await api.robots() });
  },
}));

/** The scenario's short name: the last segment of its folder. */
export function scenarioName(dir: string): string {
  return dir.split(/[\\/]/).filter(Boolean).pop() ?? dir;
}
