import { create } from 'zustand';
import { api } from '../api/client.ts';
import type { ServerEvent } from '../api/events.ts';

/**
 * What the floor view draws, kept current from the event stream: every object of the KB with its
 * resolved properties (colour, grid cell, what it is attached to) and where it is, and each
 * robot's destination while it moves. Robots themselves (online, location, current action) come
 * from the scenario store's `/api/robots`, refreshed when an action starts or ends.
 */
export interface FloorObject {
  readonly id: string;
  readonly name: string;
  readonly concepts: readonly string[];
  /** A location id, the id of what carries it (a robot, the workpiece), or null. */
  readonly location: string | null;
  readonly properties: Readonly<Record<string, unknown>>;
}

interface InstanceDetail {
  readonly id: string;
  readonly name: string;
  readonly concepts: readonly string[];
  readonly properties: Readonly<Record<string, unknown>>;
  readonly location: string | null;
}

interface FloorState {
  readonly status: 'idle' | 'loading' | 'ready' | 'failed';
  readonly objects: ReadonlyMap<string, FloorObject>;
  /** Robot → the location its running move goes to. */
  readonly heading: Readonly<Record<string, string>>;
  /** Bumped on every change the map animates from (tests wait for it to settle). */
  readonly version: number;
  load(robotIds: readonly string[]): Promise<void>;
  onEvent(e: ServerEvent, refreshRobots: () => void): void;
}

const pending = new Set<string>();
let flush: ReturnType<typeof setTimeout> | undefined;
let robotSet = new Set<string>();

async function detail(id: string): Promise<FloorObject | null> {
  try {
    const res = await fetch(`/api/kb/instances/${encodeURIComponent(id)}`, {
      credentials: 'same-origin',
      headers: { accept: 'application/json' },
    });
    if (!res.ok) return null;
    const d = (await res.json()) as InstanceDetail;
    return {
      id: d.id,
      name: d.name,
      concepts: d.concepts,
      location: typeof d.location === 'string' ? d.location : null,
      properties: d.properties ?? {},
    };
  } catch {
    return null;
  }
}

export const useFloor = create<FloorState>((set, get) => {
  const refetch = (ids: Iterable<string>) => {
    for (const id of ids) pending.add(id);
    if (flush) return;
    flush = setTimeout(() => {
      flush = undefined;
      const ids = [...pending];
      pending.clear();
      void Promise.all(ids.map(detail)).then((found) => {
        const objects = new Map(get().objects);
        found.forEach((o, i) => {
          if (o) objects.set(o.id, o);
          else objects.delete(ids[i]!);
        });
        set({ objects, version: get().version + 1 });
      });
    }, 40);
  };

  return {
    status: 'idle',
    objects: new Map(),
    heading: {},
    version: 0,
    async load(robotIds) {
      robotSet = new Set(robotIds);
      if (get().status === 'loading') return;
      set({ status: get().status === 'ready' ? 'ready' : 'loading' });
      try {
        const list = await api.instances();
        const wanted = list.filter((i) => !robotSet.has(i.id));
        const found = await Promise.all(wanted.map((i) => detail(i.id)));
        const objects = new Map<string, FloorObject>();
        for (const o of found) if (o) objects.set(o.id, o);
        set({ status: 'ready', objects, version: get().version + 1 });
      } catch {
        set({ status: 'failed' });
      }
    },
    onEvent(e, refreshRobots) {
      switch (e.type) {
        case 'kb_change': {
          const change = e['change'] as { type?: string; instance?: string | { id?: string } } | undefined;
          const id = typeof change?.instance === 'string' ? change.instance : change?.instance?.id;
          if (!id) return;
          if (robotSet.has(id)) refreshRobots();
          else if (change?.type === 'instance_remove') {
            const objects = new Map(get().objects);
            objects.delete(id);
            set({ objects, version: get().version + 1 });
          } else refetch([id]);
          return;
        }
        case 'action_sent': {
          const robot = String(e['robot'] ?? '');
          if (e['skill'] === 'move' && typeof e['location'] === 'string')
            set({ heading: { ...get().heading, [robot]: e['location'] }, version: get().version + 1 });
          refreshRobots();
          return;
        }
        case 'action_state': {
          const status = e['status'];
          if (status === 'finished' || status === 'failed') {
            const robot = String(e['robot'] ?? '');
            const { [robot]: _done, ...heading } = get().heading;
            void _done;
            set({ heading, version: get().version + 1 });
            refreshRobots();
          }
          return;
        }
        case 'task_state':
          if (e['state'] === 'done' || e['state'] === 'failed' || e['state'] === 'cancelled') refreshRobots();
          return;
        default:
          return;
      }
    },
  };
});
