import { useEffect, useMemo, useState } from 'react';
import {
  Background,
  BackgroundVariant,
  Controls,
  MarkerType,
  ReactFlow,
  ReactFlowProvider,
  useReactFlow,
  useStoreApi,
} from '@xyflow/react';
import type { TaskDefinition } from '@skillflow/core';
import { useLang, useT } from '../i18n/useT.ts';
import { api } from '../api/client.ts';
import { fromFileData } from '../model/fileData.ts';
import { arrange } from '../canvas/layoutService.ts';
import { toFlow, type TaskFlowEdge, type TaskFlowNode } from '../canvas/toFlow.ts';
import { useCardTranslation } from '../canvas/useCardTranslation.ts';
import { ContainerNodeView, TaskNodeView } from '../canvas/TaskNodeView.tsx';
import { TransitionEdge } from '../canvas/TransitionEdge.tsx';

const nodeTypes = { task: TaskNodeView, container: ContainerNodeView };
const edgeTypes = { transition: TransitionEdge };
const defaultEdgeOptions = { markerEnd: { type: MarkerType.ArrowClosed, width: 16, height: 16, color: '#9aa3b2' } };

/** The task of a run, read from the library (laid out when its file has no positions). */
export function useTaskGraph(id: string | undefined): { task: TaskDefinition | null; error: string | null } {
  const [state, setState] = useState<{ task: TaskDefinition | null; error: string | null }>({
    task: null,
    error: null,
  });
  useEffect(() => {
    if (!id) return;
    let live = true;
    void (async () => {
      try {
        const doc = await api.task(id);
        const parsed = fromFileData(doc.data);
        if (!parsed.ok) throw new Error(parsed.issues.map((i) => i.message).join('\n'));
        let task = parsed.task;
        if (!task.nodes.every((n) => n.position)) {
          const positions = await arrange(doc.data, `${doc.id}@${doc.version}`);
          task = {
            ...task,
            nodes: task.nodes.map((n) => (n.position ? n : { ...n, position: positions.get(n.id) ?? { x: 0, y: 0 } })),
          };
        }
        if (live) setState({ task, error: null });
      } catch (e) {
        if (live) setState({ task: null, error: (e as Error).message });
      }
    })();
    return () => {
      live = false;
    };
  }, [id]);
  return state;
}

/**
 * A task graph to look at, not to edit: the editor's node cards and edges (so a run's marks look
 * like the plan's), pan and zoom, no dragging or connecting.
 */
export function RunCanvas({
  task,
  follow,
  testid = 'run.canvas',
}: {
  readonly task: TaskDefinition;
  readonly follow?: string | undefined;
  readonly testid?: string;
}) {
  return (
    <ReactFlowProvider>
      <Inner task={task} follow={follow} testid={testid} />
    </ReactFlowProvider>
  );
}

/** Below this zoom node text is unreadable (as in the editor): a long task opens at READABLE at its start. */
const MIN_READABLE = 0.6;
const READABLE = 0.8;

function Inner({
  task,
  follow,
  testid,
}: {
  readonly task: TaskDefinition;
  readonly follow: string | undefined;
  readonly testid: string;
}) {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const flow = useReactFlow();
  const rf = useStoreApi();
  // The cards say what the worker heard: a spoken node's text in the UI language where the scenario's words have it.
  const translation = useCardTranslation(task.id);
  const projection = useMemo(
    () => toFlow(task, { lang, more: (n) => t('canvas.more', { n }), ...(translation ? { translation } : {}) }),
    [task, lang, t, translation],
  );
  const [ready, setReady] = useState(false);
  // The whole task when it is readable that way, else its start at a readable zoom.
  useEffect(() => {
    if (!ready) return;
    const { width, height } = rf.getState();
    const all = [...projection.rects.values()];
    if (!all.length || !width || !height) return;
    const minX = Math.min(...all.map((r) => r.x));
    const minY = Math.min(...all.map((r) => r.y));
    const maxX = Math.max(...all.map((r) => r.x + r.width));
    const maxY = Math.max(...all.map((r) => r.y + r.height));
    const zoom = Math.min(width / (maxX - minX), height / (maxY - minY)) * 0.86;
    if (zoom >= MIN_READABLE) void flow.fitView({ padding: 0.14, maxZoom: 1, duration: 0 });
    else
      void flow.setViewport(
        { x: 40 - minX * READABLE, y: height / 2 - ((minY + maxY) / 2) * READABLE, zoom: READABLE },
        { duration: 0 },
      );
  }, [ready, projection, flow, rf]);
  // The node the run is at stays in view: the canvas glides to it when it would leave the screen.
  useEffect(() => {
    if (!ready || !follow) return;
    const r = projection.rects.get(follow);
    if (!r) return;
    const { width, height, transform } = rf.getState();
    const [tx, ty, zoom] = transform;
    const left = r.x * zoom + tx;
    const top = r.y * zoom + ty;
    const inside = left > 24 && top > 24 && left + r.width * zoom < width - 24 && top + r.height * zoom < height - 24;
    if (!inside)
      void flow.setCenter(r.x + r.width / 2, r.y + r.height / 2, { zoom: Math.max(zoom, READABLE), duration: 300 });
  }, [ready, follow, projection, flow, rf]);
  return (
    <>
      <ReactFlow<TaskFlowNode, TaskFlowEdge>
        nodes={projection.nodes as TaskFlowNode[]}
        edges={projection.edges as TaskFlowEdge[]}
        nodeTypes={nodeTypes}
        edgeTypes={edgeTypes}
        defaultEdgeOptions={defaultEdgeOptions}
        nodesDraggable={false}
        nodesConnectable={false}
        elementsSelectable={false}
        edgesFocusable={false}
        zoomOnDoubleClick={false}
        minZoom={0.1}
        maxZoom={2}
        onInit={() => setReady(true)}
        proOptions={{ hideAttribution: true }}
        data-testid={testid}
      >
        <Background variant={BackgroundVariant.Dots} gap={16} size={1.2} color="#c9cfda" />
        <Controls showInteractive={false} position="bottom-left" />
      </ReactFlow>
      {ready ? <span hidden data-testid={`${testid}.ready`} /> : null}
    </>
  );
}
