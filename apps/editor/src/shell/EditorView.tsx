import { type ReactNode, useCallback, useEffect, useState } from 'react';
import { ReactFlowProvider, useReactFlow } from '@xyflow/react';
import type { TaskDefinition } from '@skillflow/core';
import { TaskList } from './TaskList.tsx';
import { useT } from '../i18n/useT.ts';
import { Icon } from '../icons/Icon.tsx';
import { useEditor } from '../store/editorStore.ts';
import { useModel } from '../store/modelStore.ts';
import { TaskCanvas } from '../canvas/TaskCanvas.tsx';
import { Palette } from '../canvas/Palette.tsx';
import { FindBox, Toolbar } from './Toolbar.tsx';
import { ProblemsPanel } from '../problems/ProblemsPanel.tsx';
import { useProblems } from '../problems/useProblems.ts';
import { Inspector } from '../inspector/Inspector.tsx';
import { ConflictBanner } from './ConflictBanner.tsx';
import { useServerEvents, type ServerEvent } from '../api/events.ts';
import { copyNodes, pasteChanges } from '../store/clipboard.ts';
import { handlesOf } from '../model/registry.ts';
import { edgeId } from '../canvas/toFlow.ts';
import { applyEdits, connectChanges, removeNodesChanges, type TaskChange } from '../model/edits.ts';
import { useToast } from './Toasts.tsx';
import { TryPanel } from '../try/TryPanel.tsx';
import { PlanDock } from '../try/PlanDock.tsx';
import { useTry } from '../try/tryStore.ts';
import { useKbModel } from '../kb/kbModel.ts';

/** The editor: task list and palette, canvas with toolbar and problems, inspector. */
export function EditorView({ taskId }: { readonly taskId: string | undefined }) {
  return (
    <ReactFlowProvider>
      <Workbench taskId={taskId} />
    </ReactFlowProvider>
  );
}

const isTyping = (e: KeyboardEvent) => {
  const el = e.target as HTMLElement | null;
  return (
    !!el && (el.tagName === 'INPUT' || el.tagName === 'TEXTAREA' || el.tagName === 'SELECT' || el.isContentEditable)
  );
};

/** Changes that delete the selected edges, then the selected nodes (with the transitions into them). */
function deleteChanges(task: TaskDefinition, nodes: readonly string[], edgesSel: readonly string[]): TaskChange[] {
  const edgeSet = new Set(edgesSel);
  const cut: TaskChange[] = [];
  for (const n of task.nodes) {
    // Last slot first, so that the slot numbers of the others stay valid.
    for (const h of [...handlesOf(n)].reverse())
      if (h.target && edgeSet.has(edgeId(n.id, h.id)) && !nodes.includes(n.id))
        cut.push(...connectChanges(applyEdits(task, cut).task, n.id, h.id, undefined));
  }
  const after = applyEdits(task, cut).task;
  return [...cut, ...(nodes.length ? removeNodesChanges(after, nodes) : [])];
}

function Workbench({ taskId }: { readonly taskId: string | undefined }) {
  const t = useT();
  const { status, doc, task, error, open, close, dirty } = useEditor();
  const modelStatus = useModel((s) => s.status);
  const loadModel = useModel((s) => s.load);
  const toast = useToast((s) => s.show);
  // A save that carried renamed nodes' translations along (or could not) says so.
  const savedWords = useEditor((s) => s.savedWords);
  useEffect(() => {
    if (savedWords)
      toast(savedWords.refused ? t('save.wordsStayed') : t('save.wordsMoved', { n: savedWords.moved.length }));
  }, [savedWords, toast, t]);
  const flow = useReactFlow();
  const [finding, setFinding] = useState(false);
  const { problems } = useProblems();
  const trying = useTry((s) => s.open);

  // The browser-side KB and library (for validation while typing) are built once the task is on
  // screen: they would compete with layout and first render for the main thread otherwise.
  const drawn = useEditor((s) => s.drawn);
  useEffect(() => {
    if (modelStatus === 'idle' && (drawn || !taskId)) void loadModel();
  }, [drawn, taskId, modelStatus, loadModel]);
  useEffect(() => {
    if (taskId) void open(taskId);
    else close();
  }, [taskId, open, close]);

  // Leaving the page with unsaved changes asks first (the draft survives a reload anyway).
  useEffect(() => {
    if (!dirty) return;
    const onBefore = (e: BeforeUnloadEvent) => {
      e.preventDefault();
      e.returnValue = t('leave.confirm');
      return t('leave.confirm');
    };
    window.addEventListener('beforeunload', onBefore);
    return () => window.removeEventListener('beforeunload', onBefore);
  }, [dirty, t]);

  const onEvent = useCallback(
    (e: ServerEvent) => {
      // The scenario's words changed (a KB save, or a rename that carried a node's translations
      // along): the cards say them from the page's KB, so it is built anew.
      if (e.type === 'kb_file_changed' && useKbModel.getState().status === 'ready')
        void useKbModel.getState().load(true);
      if (e.type !== 'library_changed') return;
      // The shell refreshes the task list; the editor re-checks against the changed library.
      void loadModel();
      const ev = e as Extract<ServerEvent, { type: 'library_changed' }>;
      if (ev.task === useEditor.getState().doc?.id) useEditor.getState().noteChanged(String(ev.version), ev.by);
    },
    [loadModel],
  );
  useServerEvents(onEvent);

  const fit = useCallback(() => void flow.fitView({ padding: 0.12, maxZoom: 1.1, duration: 150 }), [flow]);

  // Keyboard shortcuts of the editor.
  useEffect(() => {
    const onKey = (e: KeyboardEvent) => {
      const s = useEditor.getState();
      if (!s.task) return;
      const mod = e.ctrlKey || e.metaKey;
      const key = e.key.toLowerCase();
      if (mod && key === 's') {
        e.preventDefault();
        void s.save();
        return;
      }
      if (mod && key === 'f') {
        e.preventDefault();
        setFinding(true);
        return;
      }
      if (isTyping(e)) return;
      if (mod && key === 'z' && !e.shiftKey) s.undo();
      else if ((mod && key === 'z' && e.shiftKey) || (mod && key === 'y')) s.redo();
      else if (mod && key === 'c') {
        const n = copyNodes(s.task, s.selectedNodes);
        if (n) toast(t('toast.copied', { n }));
      } else if (mod && key === 'x') {
        const n = copyNodes(s.task, s.selectedNodes);
        if (n) s.apply(deleteChanges(s.task, s.selectedNodes, []), { select: [] });
      } else if (mod && key === 'v') {
        const { changes, ids } = pasteChanges(s.task);
        if (!changes.length) toast(t('toast.nothingToPaste'));
        else {
          s.apply(changes, { select: ids });
          s.requestView({ kind: 'focus', ids });
          toast(t('toast.pasted', { n: ids.length }));
        }
      } else if (mod && key === 'a') s.select(s.task.nodes.map((n) => n.id));
      else if (key === 'delete' || key === 'backspace') {
        if (s.selectedNodes.length || s.selectedEdges.length)
          s.apply(deleteChanges(s.task, s.selectedNodes, s.selectedEdges), { select: [] });
      } else if (key === 'f' && !mod && !e.altKey) fit();
      else if (key === 'escape') s.select([]);
      else return;
      e.preventDefault();
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, [fit, t, toast]);

  let center: ReactNode;
  if (!taskId)
    center = (
      <div className="empty" style={{ height: '100%' }} data-testid="editor.empty">
        <Icon name="inbox" size={40} />
        <h2>{t('editor.empty.title')}</h2>
        <p>{t('editor.empty.body')}</p>
      </div>
    );
  else if (status === 'missing')
    center = (
      <div className="empty" style={{ height: '100%' }}>
        {t('editor.notFound', { task: taskId })}
      </div>
    );
  else if (status === 'failed')
    center = (
      <div className="empty" style={{ height: '100%' }}>
        {error}
      </div>
    );
  else if (status !== 'ready' || !task || !doc)
    center = (
      <div className="empty muted" style={{ height: '100%' }}>
        {t('editor.loading', { task: taskId })}
      </div>
    );
  else
    center = (
      <>
        <TaskCanvas problems={problems} />
        {task.nodes.length === 0 ? (
          <div className="canvas-empty">
            <div className="empty">
              <Icon name="pointer" size={32} />
              <p>{t('editor.canvasEmpty')}</p>
            </div>
          </div>
        ) : null}
        {finding ? <FindBox onClose={() => setFinding(false)} /> : null}
        <ConflictBanner />
      </>
    );

  return (
    <div className="workbench">
      <aside className="sidebar">
        <TaskList active={taskId} />
        <Palette />
      </aside>
      <div className="main">
        <Toolbar onFind={() => setFinding(true)} onFit={fit} />
        <div className="canvas-wrap">{center}</div>
        {status === 'ready' && taskId ? (
          <div className="main-bottom">
            <PlanDock />
            {/* While trying, the schedule needs the room; the problems show up again as soon as there are any. */}
            {trying && problems.length === 0 ? null : <ProblemsPanel problems={problems} />}
          </div>
        ) : (
          <div />
        )}
      </div>
      {trying && status === 'ready' && task ? <TryPanel /> : <Inspector problems={problems} />}
    </div>
  );
}
