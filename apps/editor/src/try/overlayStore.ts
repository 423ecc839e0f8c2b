import { create } from 'zustand';

/** How far a run has got at a node (from `node_state`, action and worker-step events). */
export type NodeRunState = 'running' | 'done' | 'failed' | 'blocked' | 'waiting' | 'skipped' | 'cancelled';

export type Resolution = 'retry' | 'skip' | 'replan' | 'abort';

/** What a plan or a run has to say about one node of the canvas. */
export interface NodeOverlay {
  /** Robots at work on it, with their colour (one per robot across the views). */
  readonly robots?: readonly { readonly id: string; readonly name: string; readonly colour: string }[];
  /** Open location variables and the location the plan bound them to (display names). */
  readonly bindings?: readonly { readonly variable: string; readonly location: string }[];
  /** Robots that refused an action here, with the reason in words. */
  readonly refusals?: readonly { readonly robot: string; readonly reason: string }[];
  readonly state?: NodeRunState;
  /** What is going on inside (a subtask's node, an action's state, an error), shown under the card. */
  readonly detail?: string;
  /** Transfer of control waiting at this node: the choices and why. */
  readonly choices?: { readonly options: readonly Resolution[]; readonly reason: string };
  /** Part of the pre-flight path or plan segment shown (the rest is dimmed). */
  readonly highlighted?: boolean;
}

interface OverlayState {
  /** The task the overlay belongs to; a canvas of another task shows nothing. */
  readonly task: string | null;
  readonly nodes: Readonly<Record<string, NodeOverlay>>;
  /** Dim the nodes that are not highlighted (a pre-flight path is selected). */
  readonly dim: boolean;
  /** Answers a transfer of control (set by the view that shows a run). */
  readonly resolve: ((action: Resolution) => void) | null;
}

/**
 * Decorations the Try panel and the run view put on the task canvas. The canvas's node cards
 * read their own entry (one subscription per card), so a run's events re-render only the cards
 * whose state changed.
 */
export const useCanvasOverlay = create<OverlayState>(() => ({ task: null, nodes: {}, dim: false, resolve: null }));

export function clearOverlay(task?: string): void {
  const s = useCanvasOverlay.getState();
  if (task === undefined || s.task === task)
    useCanvasOverlay.setState({ task: null, nodes: {}, dim: false, resolve: null });
}
