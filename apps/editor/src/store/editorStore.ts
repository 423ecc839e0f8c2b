import { create } from 'zustand';

/** The task open in the editor (filled in with the canvas). */
export interface OpenDocument {
  readonly id: string;
  readonly version: string;
}

export interface EditorState {
  readonly doc: OpenDocument | null;
  readonly dirty: boolean;
}

export const useEditor = create<EditorState>(() => ({ doc: null, dirty: false }));
