import { create } from 'zustand';
import type { TaskDefinition, TaskNode } from '@skillflow/core';
import { api, ApiError, type TaskFileData, type WordsFollowed } from '../api/client.ts';
import { applyEdits, followOrigins, moveChange, renamesOf, type NodeOrigins, type TaskChange } from '../model/edits.ts';
import { fingerprint, fromFileData, toFileData } from '../model/fileData.ts';
import { arrange, type Positions } from '../canvas/layoutService.ts';
import { drafts } from './drafts.ts';

/** One undoable step: what was done and what undoes it, both typed task changes. */
interface HistoryEntry {
  readonly changes: readonly TaskChange[];
  readonly inverse: readonly TaskChange[];
  /** Consecutive edits with the same key (typing in one field) make one step. */
  readonly key?: string;
  readonly at: number;
}

export type Conflict =
  /** A save was refused: the file on the server moved on to `version`. */
  | { readonly kind: 'stale_save'; readonly version: string }
  /** The file changed on disk (or by another editor) while open here. */
  | { readonly kind: 'changed_elsewhere'; readonly version: string; readonly by: string }
  /** A draft from this browser was based on an older version than the server's. */
  | { readonly kind: 'stale_draft'; readonly version: string };

/** The task open in the editor. */
export interface OpenDocument {
  readonly id: string;
  readonly file: string;
  /** Version of the file the working copy is based on (sent as If-Match). */
  readonly version: string;
  /** What the server has, as last read or written. */
  readonly savedData: TaskFileData;
  readonly savedFingerprint: string;
  /** The saved nodes the working copy renamed (see NodeOrigins): a save names them, so their words follow. */
  readonly origins: NodeOrigins;
}

const NO_ORIGINS: NodeOrigins = new Map();

/** The node ids of a task file's data. */
function savedIds(data: TaskFileData): ReadonlySet<string> {
  const nodes = (data as { nodes?: unknown }).nodes;
  return new Set(nodes && typeof nodes === 'object' ? Object.keys(nodes) : []);
}

export interface EditorState {
  readonly status: 'idle' | 'loading' | 'ready' | 'missing' | 'failed';
  readonly error?: string | undefined;
  readonly doc: OpenDocument | null;
  /** The working copy: the source of truth of the canvas and the inspector. */
  readonly task: TaskDefinition | null;
  readonly dirty: boolean;
  readonly restoredDraft: boolean;
  readonly undoStack: readonly HistoryEntry[];
  readonly redoStack: readonly HistoryEntry[];
  readonly selectedNodes: readonly string[];
  readonly selectedEdges: readonly string[];
  readonly saving: boolean;
  readonly saveError: string | null;
  /** What the last save did to the renamed nodes' translations (null: it renamed none that had any). */
  readonly savedWords: WordsFollowed | null;
  readonly conflict: Conflict | null;
  /** Bumped by actions that want the canvas to fit or centre (open, layout, problem click). */
  readonly viewRequest: { readonly kind: 'fit' } | { readonly kind: 'focus'; readonly ids: readonly string[] } | null;
  readonly viewSerial: number;
  /** Set once the canvas has drawn the open task the first time. */
  readonly drawn: boolean;

  open(id: string): Promise<void>;
  close(): void;
  apply(changes: readonly TaskChange[], options?: { readonly key?: string; readonly select?: readonly string[] }): void;
  /** Ends the current typing step: the next edit of the same field is a step of its own. */
  seal(): void;
  undo(): void;
  redo(): void;
  select(nodes: readonly string[], edges?: readonly string[]): void;
  requestView(v: NonNullable<EditorState['viewRequest']>): void;
  save(options?: { readonly force?: boolean }): Promise<boolean>;
  reloadFromServer(): Promise<void>;
  dismissConflict(): void;
  /** The server says the file changed (event stream). */
  noteChanged(version: string, by: string): void;
  autoLayout(): Promise<void>;
}

const COALESCE_MS = 1500;

function isDirty(task: TaskDefinition, doc: OpenDocument): boolean {
  return fingerprint(toFileData(task)) !== doc.savedFingerprint;
}

/**
 * Positions for nodes the file does not place yet (hand-written YAML); none when all are placed.
 * `version` names the server's copy (`id@version`), whose layout the page may have begun already.
 */
async function withLayout(task: TaskDefinition, version?: string): Promise<TaskDefinition> {
  if (task.nodes.every((n) => n.position)) return task;
  return placed(task, await arrange(toFileData(task), version));
}

function placed(task: TaskDefinition, positions: Positions): TaskDefinition {
  return {
    ...task,
    nodes: task.nodes.map((n) => (n.position ? n : { ...n, position: positions.get(n.id) ?? { x: 0, y: 0 } })),
  };
}

let draftTimer: ReturnType<typeof setTimeout> | undefined;

export const useEditor = create<EditorState>((set, get) => {
  /** Keeps the local draft in step with the working copy (or drops it once nothing is unsaved). */
  const writeDraft = () => {
    clearTimeout(draftTimer);
    draftTimer = undefined;
    const { doc, task, dirty } = get();
    if (!doc || !task) return;
    if (dirty) drafts.put(doc.id, { baseVersion: doc.version, task, savedAt: Date.now() });
    else drafts.remove(doc.id);
  };
  const persistDraft = () => {
    clearTimeout(draftTimer);
    draftTimer = setTimeout(writeDraft, 150);
  };
  // A reload or a closed tab right after an edit still keeps it.
  if (typeof window !== 'undefined') {
    const flush = () => draftTimer !== undefined && writeDraft();
    window.addEventListener('pagehide', flush);
    window.addEventListener('beforeunload', flush);
    document.addEventListener('visibilitychange', () => document.visibilityState === 'hidden' && flush());
  }
  const replaceTask = (task: TaskDefinition, changes: readonly TaskChange[], patch: Partial<EditorState> = {}) => {
    const before = get().doc!;
    const origins = followOrigins(before.origins, changes, savedIds(before.savedData));
    const doc = origins === before.origins ? before : { ...before, origins };
    set({ task, doc, dirty: isDirty(task, doc), ...patch });
    persistDraft();
  };

  return {
    status: 'idle',
    doc: null,
    task: null,
    dirty: false,
    restoredDraft: false,
    undoStack: [],
    redoStack: [],
    selectedNodes: [],
    selectedEdges: [],
    saving: false,
    saveError: null,
    savedWords: null,
    conflict: null,
    viewRequest: null,
    viewSerial: 0,
    drawn: false,

    async open(id) {
      if (get().doc?.id === id && get().status === 'ready') return;
      set({
        status: 'loading',
        drawn: false,
        doc: null,
        task: null,
        undoStack: [],
        redoStack: [],
        selectedNodes: [],
        selectedEdges: [],
        conflict: null,
        saveError: null,
        savedWords: null,
        restoredDraft: false,
        error: undefined,
      });
      let server: Awaited<ReturnType<typeof api.task>>;
      try {
        server = await api.task(id);
      } catch (e) {
        set({ status: e instanceof ApiError && e.status === 404 ? 'missing' : 'failed', error: (e as Error).message });
        return;
      }
      if (get().status !== 'loading') return;
      const parsed = fromFileData(server.data);
      if (!parsed.ok) {
        set({ status: 'failed', error: parsed.issues.map((i) => i.message).join('\n') });
        return;
      }
      // A file without positions is laid out on opening; that alone is no unsaved change (the
      // positions are written with the first real edit).
      const serverTask = await withLayout(parsed.task, `${id}@${server.version}`);
      const doc: OpenDocument = {
        id,
        file: server.file,
        version: server.version,
        savedData: server.data,
        savedFingerprint: fingerprint(toFileData(serverTask)),
        origins: NO_ORIGINS,
      };
      const draft = drafts.get(id);
      const task = draft ? await withLayout(draft.task) : serverTask;
      const conflict: Conflict | null =
        draft && draft.baseVersion !== server.version ? { kind: 'stale_draft', version: server.version } : null;
      set({
        status: 'ready',
        doc,
        task,
        dirty: isDirty(task, doc),
        restoredDraft: !!draft,
        conflict,
        viewRequest: { kind: 'fit' },
        viewSerial: get().viewSerial + 1,
      });
    },

    close() {
      set({
        status: 'idle',
        doc: null,
        task: null,
        dirty: false,
        undoStack: [],
        redoStack: [],
        selectedNodes: [],
        selectedEdges: [],
        conflict: null,
      });
    },

    apply(changes, options = {}) {
      const { task, undoStack } = get();
      if (!task || changes.length === 0) return;
      const r = applyEdits(task, changes);
      const now = Date.now();
      const top = undoStack[undoStack.length - 1];
      const merge = options.key !== undefined && top?.key === options.key && now - top.at < COALESCE_MS;
      const entry: HistoryEntry = merge
        ? {
            changes: [...top!.changes, ...changes],
            inverse: [...r.inverse, ...top!.inverse],
            key: options.key!,
            at: now,
          }
        : { changes, inverse: r.inverse, ...(options.key !== undefined ? { key: options.key } : {}), at: now };
      replaceTask(r.task, changes, {
        undoStack: merge ? [...undoStack.slice(0, -1), entry] : [...undoStack, entry],
        redoStack: [],
        restoredDraft: false,
        saveError: null,
        ...(options.select ? { selectedNodes: options.select, selectedEdges: [] } : {}),
      });
    },

    seal() {
      const { undoStack } = get();
      const top = undoStack[undoStack.length - 1];
      if (top?.key !== undefined)
        set({ undoStack: [...undoStack.slice(0, -1), { changes: top.changes, inverse: top.inverse, at: top.at }] });
    },

    undo() {
      const { task, undoStack, redoStack } = get();
      const entry = undoStack[undoStack.length - 1];
      if (!task || !entry) return;
      const r = applyEdits(task, entry.inverse);
      replaceTask(r.task, entry.inverse, {
        undoStack: undoStack.slice(0, -1),
        redoStack: [...redoStack, { changes: entry.changes, inverse: entry.inverse, at: 0 }],
      });
    },

    redo() {
      const { task, undoStack, redoStack } = get();
      const entry = redoStack[redoStack.length - 1];
      if (!task || !entry) return;
      const r = applyEdits(task, entry.changes);
      replaceTask(r.task, entry.changes, {
        redoStack: redoStack.slice(0, -1),
        undoStack: [...undoStack, { changes: entry.changes, inverse: entry.inverse, at: 0 }],
      });
    },

    select(nodes, edges = []) {
      const s = get();
      if (same(s.selectedNodes, nodes) && same(s.selectedEdges, edges)) return;
      set({ selectedNodes: nodes, selectedEdges: edges });
    },

    requestView(v) {
      set({ viewRequest: v, viewSerial: get().viewSerial + 1 });
    },

    async save(options = {}) {
      const { doc, task, saving } = get();
      if (!doc || !task || saving) return false;
      set({ saving: true, saveError: null });
      const data = toFileData(task);
      try {
        const version = options.force && get().conflict ? get().conflict!.version : doc.version;
        const r = await api.saveTask(doc.id, version, data, renamesOf(doc.origins, task));
        const saved: OpenDocument = {
          ...doc,
          version: r.version,
          savedData: data,
          savedFingerprint: fingerprint(data),
          origins: NO_ORIGINS,
        };
        set({
          doc: saved,
          saving: false,
          dirty: isDirty(get().task!, saved),
          conflict: null,
          restoredDraft: false,
          savedWords: r.words && (r.words.moved.length || r.words.refused) ? r.words : null,
        });
        persistDraft();
        return true;
      } catch (e) {
        if (e instanceof ApiError && e.status === 409 && e.code === 'version_mismatch') {
          set({ saving: false, conflict: { kind: 'stale_save', version: String(e.body['version'] ?? '') } });
        } else if (e instanceof ApiError && e.status === 422) {
          // The server lists every error; the problems panel shows the same ones from the page.
          const issues = Array.isArray(e.body['issues'])
            ? (e.body['issues'] as { message?: string }[]).map((i) => i.message).filter(Boolean)
            : [];
          set({
            saving: false,
            saveError: issues.length
              ? issues.slice(0, 3).join(' · ') + (issues.length > 3 ? ` (+${issues.length - 3})` : '')
              : e.message,
          });
        } else {
          set({ saving: false, saveError: (e as Error).message });
        }
        return false;
      }
    },

    async reloadFromServer() {
      const doc = get().doc;
      if (!doc) return;
      drafts.remove(doc.id);
      set({ status: 'idle' });
      await get().open(doc.id);
    },

    dismissConflict() {
      set({ conflict: null });
    },

    noteChanged(version, by) {
      const { doc, dirty, saving } = get();
      if (!doc || saving || version === doc.version) return;
      // Nothing unsaved here: take the new version quietly; otherwise ask.
      if (!dirty) void get().reloadFromServer();
      else set({ conflict: { kind: 'changed_elsewhere', version, by } });
    },

    async autoLayout() {
      const { task } = get();
      if (!task) return;
      const positions = await arrange(toFileData(task));
      const changes: TaskChange[] = [];
      for (const n of task.nodes) {
        const p = positions.get(n.id);
        if (p && (n.position?.x !== p.x || n.position?.y !== p.y)) changes.push(nodeMoved(n, p));
      }
      get().apply(changes);
      get().requestView({ kind: 'fit' });
    },
  };
});

function same(a: readonly string[], b: readonly string[]): boolean {
  return a.length === b.length && a.every((x, i) => x === b[i]);
}

/** A node moved to `p`. */
export function nodeMoved(n: TaskNode, p: { x: number; y: number }): TaskChange {
  return moveChange(n, p);
}
