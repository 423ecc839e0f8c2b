import { useEffect, useMemo, useState } from 'react';
import { Background, BackgroundVariant, Controls, MarkerType, ReactFlow, ReactFlowProvider, useReactFlow } from '@xyflow/react';
import type { TaskDefinition } from '@skillflow/core';
import { useLang, useT } from '../i18n/useT.ts';
import { api } from '../api/client.ts';
import { fromFileData } from '../model/fileData.ts';
import { layoutTask } from '../canvas/layout.ts';
import { toFlow, type TaskFlowEdge, type TaskFlowNode } from '../canvas/toFlow.ts';
import { ContainerNodeView, TaskNodeView } from '../canvas/TaskNodeView.tsx';
import { TransitionEdge } from '../canvas/TransitionEdge.tsx';

const nodeTypes = { task: TaskNodeView, container: ContainerNodeView };
const edgeTypes = { transition: TransitionEdge };
const defaultEdgeOptions = { markerEnd: { type: MarkerType.ArrowClosed, width: 16, height: 16, color: '#9aa3b2' } };

/** The task of a run, read from the library (laid out when its file has no positions). */
export function useTaskGraph(id: string | undefined): { task: TaskDefinition | null; error: string | null } {
  const [state, setState] = useState<{ task: TaskDefinition | null; error: string | null }>({ task: null, error: null });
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
          const positions = await layoutTask(task);
          task = { ...task, nodes: task.nodes.map((n) => (n.position ? n : { ...n, position: positions.get(n.id) ?? { x: 0, y: 0 } })) };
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
export function RunCanvas({ task, testid = 'run.canvas' }: { readonly task: TaskDefinition; readonly testid?: string }) {
  return (
    <ReactFlowProvider>
      <Inner task={task} testid={testid} />
    </ReactFlowProvider>
  );
}

function Inner({ task, testid }: { readonly task: TaskDefinition; readonly testid: string }) {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const flow = useReactFlow();
  const projection = useMemo(() => toFlow(task, { lang, more: (n) => t('canvas.more', { n }) }), [task, lang, t]);
  const [ready, setReady] = useState(false);
  useEffect(() => {
    if (ready) void flow.fitView({ padding: 0.14, maxZoom: 1, duration: 0 });
  }, [ready, task, flow]);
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
