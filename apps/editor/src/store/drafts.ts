import { create } from 'zustand';
import type { TaskDefinition } from '@skillflow/core';

/**
 * Unsaved work kept in this browser (localStorage), one draft per task: a reload, a crash or a
 * switch to another task loses nothing. A draft remembers the version it was based on, so that
 * opening it over a newer file on the server shows the conflict instead of hiding it.
 */
export interface Draft {
  readonly baseVersion: string;
  /**
   * The working copy as the domain task, not as file data: a graph being drawn has unconnected
   * transitions, which no task file may have.
   */
  readonly task: TaskDefinition;
  readonly savedAt: number;
}

const PREFIX = 'skillflow.draft.';

function read(id: string): Draft | undefined {
  try {
    const raw = localStorage.getItem(PREFIX + id);
    if (!raw) return undefined;
    const d = JSON.parse(raw) as Draft;
    return d && typeof d.baseVersion === 'string' && d.task && typeof d.task === 'object' && Array.isArray(d.task.nodes)
      ? d
      : undefined;
  } catch {
    return undefined;
  }
}

function listIds(): string[] {
  const ids: string[] = [];
  for (let i = 0; i < localStorage.length; i++) {
    const k = localStorage.key(i);
    if (k?.startsWith(PREFIX)) ids.push(k.slice(PREFIX.length));
  }
  return ids.sort();
}

/** Task ids with a draft, for the task list's "unsaved" marks; updated by every write. */
export const useDrafts = create<{ ids: readonly string[] }>(() => ({
  ids: typeof localStorage === 'undefined' ? [] : listIds(),
}));

export const drafts = {
  get: read,
  put(id: string, draft: Draft): void {
    try {
      localStorage.setItem(PREFIX + id, JSON.stringify(draft));
    } catch {
      // Storage full or disabled: the editor still works, the draft just does not survive a reload.
    }
    if (!useDrafts.getState().ids.includes(id)) useDrafts.setState({ ids: listIds() });
  },
  remove(id: string): void {
    localStorage.removeItem(PREFIX + id);
    if (useDrafts.getState().ids.includes(id)) useDrafts.setState({ ids: listIds() });
  },
};

// Another tab of the editor writing a draft updates the marks here too.
if (typeof window !== 'undefined') {
  window.addEventListener('storage', (e) => {
    if (e.key === null || e.key.startsWith(PREFIX)) useDrafts.setState({ ids: listIds() });
  });
}
