import { create } from 'zustand';
import {
  dumpYaml,
  loadKnowledgeBase,
  parseYaml,
  updateYamlText,
  type CoreIssue,
  type KnowledgeBase,
  type SourceFile,
} from '@skillflow/core';
import { ApiError } from '../api/client.ts';
import { KB_KINDS, studio, type KbImpact, type KbKind } from '../api/studio.ts';
import { useScenario } from '../store/scenarioStore.ts';
import { kbSources, useKbModel } from './kbModel.ts';
import type { KbCheckReply, KbCheckRequest } from './kbCheck.worker.ts';

export type KbData = Readonly<Record<string, unknown>>;

/** One KB file in the browser: what the server has, the working copy, and what a save would do. */
export interface KbFileState {
  /** `readonly`: the server serves no KB files (no `GET /api/kb/files/:kind`): browse only. */
  readonly status: 'loading' | 'ready' | 'readonly' | 'failed';
  readonly error?: string | undefined;
  readonly file: string;
  readonly version: string | null;
  readonly saved: KbData;
  readonly data: KbData;
  readonly dirty: boolean;
  /** The server's `POST …/check` of the working copy. */
  readonly check: {
    readonly busy: boolean;
    readonly result?: KbImpact | undefined;
    readonly error?: string | undefined;
  };
  readonly saving: boolean;
  readonly saveError?:
    | { readonly message: string; readonly issues: readonly { readonly message: string }[] }
    | undefined;
  /** A save was refused: the file moved on to `version` (409). */
  readonly conflict?: { readonly version: string } | undefined;
}

interface LocalCheck {
  /** The KB as edited, built by core in the page; null while the edits do not load. */
  readonly kb: KnowledgeBase | null;
  /** Problems of the edited KB files themselves. */
  readonly issues: readonly CoreIssue[];
  /** Task problems the edits would cause (ones that exist without them are left out). */
  readonly breaks: readonly (CoreIssue & { readonly task?: string })[];
  readonly busy: boolean;
}

interface KbFilesState {
  readonly files: Partial<Record<KbKind, KbFileState>>;
  readonly local: LocalCheck;
  loadAll(): Promise<void>;
  edit(kind: KbKind, recipe: (data: KbData) => KbData): void;
  revert(kind: KbKind): void;
  save(kind: KbKind): Promise<boolean>;
  /**
   * Takes the server's current file. After a conflict the planner chose to drop the working copy;
   * for a change saved elsewhere (`keepEdits`), edits made while the file was on its way stay.
   */
  reload(kind: KbKind, keepEdits?: boolean): Promise<void>;
}

const same = (a: unknown, b: unknown) => JSON.stringify(a) === JSON.stringify(b);
const taskOf = (i: CoreIssue) => (i.file ? /(?:^|\/)tasks\/([^/]+)\.yaml$/.exec(i.file)?.[1] : undefined);
const issueKey = (i: CoreIssue) => `${i.file ?? ''}|${i.code}|${i.message}`;

let worker: Worker | undefined;
let serial = 0;
let baseline: Set<string> | null = null;
let localTimer: ReturnType<typeof setTimeout> | undefined;
const serverTimers = new Map<KbKind, ReturnType<typeof setTimeout>>();

function checkInWorker(sources: Record<string, unknown>): Promise<KbCheckReply['issues']> {
  worker ??= new Worker(new URL('./kbCheck.worker.ts', import.meta.url), {
    type: 'module',
    name: 'skillflow-kb-check',
  });
  const id = ++serial;
  return new Promise((resolve) => {
    const w = worker!;
    const on = (e: MessageEvent<KbCheckReply>) => {
      if (e.data.id !== id) return;
      w.removeEventListener('message', on);
      resolve(e.data.issues);
    };
    w.addEventListener('message', on);
    w.postMessage({ id, sources } as KbCheckRequest);
  });
}

/** The texts core loads: each KB file as served, with the working copy's changes written in. */
function editedSources(files: KbFilesState['files']): Record<string, SourceFile | null> {
  const served = useKbModel.getState().sources;
  const out: Record<string, SourceFile | null> = {};
  for (const kind of KB_KINDS) {
    const f = files[kind];
    const original = served[kind];
    if (!f) out[kind] = original ?? null;
    else if (!f.dirty)
      out[kind] = original ?? (Object.keys(f.data).length ? { path: f.file, text: dumpYaml(f.data) } : null);
    else
      out[kind] = {
        path: original?.path ?? f.file,
        text: original ? updateYamlText(original.text, f.data) : dumpYaml(f.data),
      };
  }
  return out;
}

export const useKbFiles = create<KbFilesState>((set, get) => {
  const patch = (kind: KbKind, p: Partial<KbFileState>) => {
    const f = get().files[kind];
    if (f) set({ files: { ...get().files, [kind]: { ...f, ...p } } });
  };

  /** Core's checks in the page, right after an edit: the KB at once, the tasks in the worker. */
  const checkLocally = () => {
    clearTimeout(localTimer);
    localTimer = setTimeout(async () => {
      const sources = editedSources(get().files);
      const kb = loadKnowledgeBase(kbSources(sources));
      set({
        local: {
          ...get().local,
          kb: kb.ok ? kb.value : null,
          issues: kb.ok ? get().local.issues : kb.issues,
          breaks: kb.ok ? get().local.breaks : [],
          busy: kb.ok,
        },
      });
      if (!kb.ok) return;
      const model = useKbModel.getState();
      const all = {
        ...Object.fromEntries(Object.entries(sources).filter(([, v]) => v)),
        tasks: model.tasks,
        ...(model.planner ? { planner: model.planner } : {}),
      };
      // Held here: a save or a reload while the worker checks drops the module's baseline (it was
      // read as null after the await: "Cannot read properties of null", a page error in the e2e run).
      let known = baseline;
      if (!known) {
        const base = {
          ...Object.fromEntries(Object.entries(model.sources).filter(([, v]) => v)),
          tasks: model.tasks,
          ...(model.planner ? { planner: model.planner } : {}),
        };
        known = new Set((await checkInWorker(base)).map(issueKey));
        baseline = known;
      }
      const issues = await checkInWorker(all);
      const fileIssues = issues.filter((i) => !taskOf(i) && !known.has(issueKey(i)));
      const breaks = issues
        .filter((i) => taskOf(i) && !known.has(issueKey(i)))
        .map((i) => ({ ...i, task: taskOf(i)! }));
      set({ local: { kb: kb.value, issues: fileIssues, breaks, busy: false } });
    }, 200);
  };

  /** The server's word on what the working copy would break, shortly after the last edit. */
  const checkOnServer = (kind: KbKind) => {
    clearTimeout(serverTimers.get(kind));
    serverTimers.set(
      kind,
      setTimeout(async () => {
        const f = get().files[kind];
        if (!f?.dirty || f.status !== 'ready') return patch(kind, { check: { busy: false } });
        patch(kind, { check: { ...f.check, busy: true } });
        const data = f.data;
        try {
          const result = await studio.checkKbFile(kind, data);
          if (same(get().files[kind]?.data, data)) patch(kind, { check: { busy: false, result } });
        } catch (e) {
          patch(kind, {
            check: {
              busy: false,
              error:
                e instanceof ApiError && e.status === 422 && Array.isArray(e.body['issues'])
                  ? (e.body['issues'] as { message: string }[]).map((i) => i.message).join('; ')
                  : (e as Error).message,
            },
          });
        }
      }, 500),
    );
  };

  async function loadOne(kind: KbKind): Promise<KbFileState> {
    try {
      const f = await studio.kbFile(kind);
      const data = (f.data ?? {}) as KbData;
      return {
        status: 'ready',
        file: f.file,
        version: f.version,
        saved: data,
        data,
        dirty: false,
        check: { busy: false },
        saving: false,
      };
    } catch (e) {
      if (!(e instanceof ApiError && e.status === 404 && e.code === 'not_found')) {
        return {
          status: 'failed',
          error: (e as Error).message,
          file: `${kind}.yaml`,
          version: null,
          saved: {},
          data: {},
          dirty: false,
          check: { busy: false },
          saving: false,
        };
      }
      // No files API on this server: the texts it loaded, read-only.
      const src = useKbModel.getState().sources[kind];
      const parsed = src ? parseYaml(src) : null;
      const data = (parsed?.ok ? (parsed.parsed.data as KbData | null) : null) ?? {};
      return {
        status: 'readonly',
        file: src?.path ?? `${kind}.yaml`,
        version: null,
        saved: data,
        data,
        dirty: false,
        check: { busy: false },
        saving: false,
      };
    }
  }

  return {
    files: {},
    local: { kb: null, issues: [], breaks: [], busy: false },

    async loadAll() {
      await useKbModel.getState().load();
      const loaded = await Promise.all(KB_KINDS.map(async (k) => [k, await loadOne(k)] as const));
      const files: KbFilesState['files'] = { ...get().files };
      // A file with unsaved edits keeps them; only clean ones take the server's state.
      for (const [k, f] of loaded) if (!files[k]?.dirty) files[k] = f;
      set({ files, local: { ...get().local, kb: useKbModel.getState().kb } });
      if (Object.values(files).some((f) => f?.dirty)) checkLocally();
    },

    edit(kind, recipe) {
      const f = get().files[kind];
      if (f?.status !== 'ready') return;
      const data = recipe(f.data);
      patch(kind, { data, dirty: !same(data, f.saved), saveError: undefined });
      checkLocally();
      checkOnServer(kind);
    },

    revert(kind) {
      const f = get().files[kind];
      if (!f) return;
      patch(kind, { data: f.saved, dirty: false, saveError: undefined, conflict: undefined, check: { busy: false } });
      checkLocally();
    },

    async save(kind) {
      const f = get().files[kind];
      if (f?.status !== 'ready' || !f.version || f.saving) return false;
      patch(kind, { saving: true, saveError: undefined });
      try {
        const r = await studio.saveKbFile(kind, f.version, f.data);
        const data = get().files[kind]!.data;
        patch(kind, {
          saving: false,
          version: r.version,
          saved: f.data,
          dirty: !same(data, f.data),
          conflict: undefined,
          check: { busy: false },
        });
        baseline = null;
        // Names, robots and locations everywhere follow the saved file.
        await useKbModel.getState().load(true);
        void useScenario.getState().refreshRobots();
        void useScenario.getState().load();
        checkLocally();
        return true;
      } catch (e) {
        if (e instanceof ApiError && e.status === 409)
          patch(kind, { saving: false, conflict: { version: String(e.body['version'] ?? '') } });
        else if (e instanceof ApiError && e.status === 422)
          patch(kind, {
            saving: false,
            saveError: {
              message: e.message,
              issues: Array.isArray(e.body['issues']) ? (e.body['issues'] as { message: string }[]) : [],
            },
          });
        else patch(kind, { saving: false, saveError: { message: (e as Error).message, issues: [] } });
        return false;
      }
    },

    async reload(kind, keepEdits = false) {
      const f = await loadOne(kind);
      if (keepEdits && get().files[kind]?.dirty) return;
      set({ files: { ...get().files, [kind]: f } });
      baseline = null;
      await useKbModel.getState().load(true);
      checkLocally();
    },
  };
});

/** The KB the views show: the edited one when it loads, else the one the server's files make. */
export function useShownKb(): KnowledgeBase | null {
  const local = useKbFiles((s) => s.local.kb);
  const served = useKbModel((s) => s.kb);
  return local ?? served;
}
