import { useCallback, useEffect, useEffectEvent, useMemo, useRef, useState, type DragEvent } from 'react';
import {
  Background,
  BackgroundVariant,
  Controls,
  MarkerType,
  MiniMap,
  ReactFlow,
  applyNodeChanges,
  useReactFlow,
  useStore,
  useStoreApi,
  type Connection,
  type EdgeChange,
  type NodeChange,
  type OnSelectionChangeParams,
} from '@xyflow/react';
import { entryOf, type TaskNode } from '@skillflow/core';
import { useLang, useT } from '../i18n/useT.ts';
import { useEditor, nodeMoved } from '../store/editorStore.ts';
import { createNode, kindOf, readNodeField, type NodeCategory } from '../model/registry.ts';
import { addNodeChanges, connectChanges, type TaskChange } from '../model/edits.ts';
import { navigate } from '../app/router.ts';
import { withDescendants } from '../model/containment.ts';
import { toFlow, type TaskFlowEdge, type TaskFlowNode } from './toFlow.ts';
import { useCardTranslation } from './useCardTranslation.ts';
import { ContainerNodeView, TaskNodeView } from './TaskNodeView.tsx';
import { TransitionEdge } from './TransitionEdge.tsx';
import { marksOf, type Problem } from '../problems/problems.ts';
import { uniqueNodeId } from '../model/ids.ts';

const nodeTypes = { task: TaskNodeView, container: ContainerNodeView };
const edgeTypes = { transition: TransitionEdge };
/** Below this zoom node text is unreadable; a larger task opens at READABLE_ZOOM at its start. */
const MIN_READABLE_ZOOM = 0.6;
const READABLE_ZOOM = 0.8;
/** From this many nodes on, the canvas renders only the nodes and edges in view. */
const VISIBLE_ONLY_FROM = 120;
const defaultEdgeOptions = { markerEnd: { type: MarkerType.ArrowClosed, width: 16, height: 16, color: '#9aa3b2' } };

/** What a palette entry puts on the drag: the node kind and, for robot nodes, the skill. */
export interface PaletteDrop {
  readonly type: string;
  readonly skill?: string;
  readonly task?: string;
  readonly category?: NodeCategory;
}
export const DRAG_MIME = 'application/x-skillflow-node';

/**
 * The task graph on a React Flow canvas. The domain task in the store is the source of truth;
 * React Flow gets a projection (`toFlow`) and every interaction comes back as typed task changes:
 * a drag as position changes when it ends, a connection through the kind's `connect`, a drop
 * from the palette as a new node.
 */
export function TaskCanvas({ problems }: { readonly problems: readonly Problem[] }) {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const task = useEditor((s) => s.task)!;
  const doc = useEditor((s) => s.doc)!;
  const apply = useEditor((s) => s.apply);
  const select = useEditor((s) => s.select);
  const selectedNodes = useEditor((s) => s.selectedNodes);
  const selectedEdges = useEditor((s) => s.selectedEdges);
  const viewRequest = useEditor((s) => s.viewRequest);
  const viewSerial = useEditor((s) => s.viewSerial);
  const flow = useReactFlow<TaskFlowNode, TaskFlowEdge>();
  const rf = useStoreApi();
  const [ready, setReady] = useState(false);
  // The minimap only where there is room for it beside the graph.
  const wide = useStore((s) => s.width >= 720);

  const marks = useMemo(() => marksOf(problems), [problems]);
  const translation = useCardTranslation(task.id);
  const projection = useMemo(
    () =>
      toFlow(task, {
        lang,
        marks: marks.nodes,
        edgeProblems: marks.edges,
        more: (n) => t('canvas.more', { n }),
        ...(translation ? { translation } : {}),
      }),
    [task, lang, marks, t, translation],
  );
  const [nodes, setNodes] = useState<TaskFlowNode[]>([]);
  const [edges, setEdges] = useState<TaskFlowEdge[]>([]);
  const selection = useRef({ nodes: selectedNodes, edges: selectedEdges });
  selection.current = { nodes: selectedNodes, edges: selectedEdges };

  // A new projection replaces what React Flow shows, keeping the selection.
  useEffect(() => {
    const sn = new Set(selection.current.nodes);
    const se = new Set(selection.current.edges);
    setNodes(projection.nodes.map((n) => ({ ...n, selected: sn.has(n.id) })));
    setEdges(projection.edges.map((e) => ({ ...e, selected: se.has(e.id) })));
  }, [projection]);

  // A selection made elsewhere (problems panel, search, paste) shows on the canvas.
  useEffect(() => {
    const sn = new Set(selectedNodes);
    const se = new Set(selectedEdges);
    setNodes((ns) =>
      ns.some((n) => !!n.selected !== sn.has(n.id)) ? ns.map((n) => ({ ...n, selected: sn.has(n.id) })) : ns,
    );
    setEdges((es) =>
      es.some((e) => !!e.selected !== se.has(e.id)) ? es.map((e) => ({ ...e, selected: se.has(e.id) })) : es,
    );
  }, [selectedNodes, selectedEdges]);

  // A view request reads the layout and task of the moment; editing them afterwards must not move the view.
  const applyViewRequest = useEffectEvent(() => {
    if (!viewRequest) return;
    if (viewRequest.kind === 'focus') {
      // Centre what is asked for at a readable zoom; zoom out only as far as needed to show it all.
      const rs = viewRequest.ids.map((id) => projection.rects.get(id)).filter((r) => r !== undefined);
      if (!rs.length) return;
      const { width, height } = rf.getState();
      const minX = Math.min(...rs.map((r) => r.x));
      const minY = Math.min(...rs.map((r) => r.y));
      const maxX = Math.max(...rs.map((r) => r.x + r.width));
      const maxY = Math.max(...rs.map((r) => r.y + r.height));
      const fits = Math.min((width * 0.8) / (maxX - minX), (height * 0.8) / (maxY - minY));
      const zoom = Math.max(0.25, Math.min(1, Math.max(flow.getZoom(), READABLE_ZOOM), fits));
      void flow.setCenter((minX + maxX) / 2, (minY + maxY) / 2, { zoom, duration: 200 });
      return;
    }
    // The whole task when it is readable that way; a long task opens at a readable zoom at its start.
    const { width, height } = rf.getState();
    const all = [...projection.rects.values()];
    if (!all.length || !width || !height) return;
    const minX = Math.min(...all.map((r) => r.x));
    const minY = Math.min(...all.map((r) => r.y));
    const maxX = Math.max(...all.map((r) => r.x + r.width));
    const maxY = Math.max(...all.map((r) => r.y + r.height));
    const zoom = Math.min(width / (maxX - minX), height / (maxY - minY)) * 0.88;
    if (zoom >= MIN_READABLE_ZOOM) void flow.fitView({ padding: 0.1, maxZoom: 1, duration: 0 });
    else {
      const start = entryOf(task) ?? task.nodes[0]!;
      const r = projection.rects.get(start.id)!;
      const z = READABLE_ZOOM;
      void flow.setViewport({ x: 32 - minX * z, y: height / 2 - (r.y + r.height / 2) * z, zoom: z }, { duration: 0 });
    }
  });
  // The frame after the first view is set is the task on screen: React Flow has rendered the
  // nodes in that view by then (a store update renders before the next frame).
  const drawn = useRef(false);
  const markDrawn = useEffectEvent(() => {
    if (drawn.current) return;
    drawn.current = true;
    requestAnimationFrame(() => {
      // Read by `npm run bench`: when the task was first on screen, from the start of the page load.
      performance.mark('skillflow:drawn', {
        detail: {
          task: doc.id,
          nodes: task.nodes.length,
          inView: document.querySelectorAll('.react-flow__node').length,
        },
      });
      useEditor.setState({ drawn: true });
    });
  });
  // Once per request (viewSerial counts them, 0 = none yet), and when the canvas is ready to measure.
  useEffect(() => {
    if (!ready || viewSerial === 0) return;
    applyViewRequest();
    markDrawn();
  }, [viewSerial, ready]);

  const onNodesChange = useCallback((changes: NodeChange<TaskFlowNode>[]) => {
    // Positions and selection live here while dragging; the task changes once the drag ends.
    const local = changes.filter((c) => c.type === 'position' || c.type === 'select' || c.type === 'dimensions');
    if (local.length) setNodes((ns) => applyNodeChanges(local, ns));
  }, []);
  const onEdgesChange = useCallback((changes: EdgeChange<TaskFlowEdge>[]) => {
    const sel = changes.filter((c) => c.type === 'select');
    if (sel.length)
      setEdges((es) =>
        es.map((e) => {
          const c = sel.find((x) => x.id === e.id);
          return c && c.type === 'select' ? { ...e, selected: c.selected } : e;
        }),
      );
  }, []);
  const onSelectionChange = useCallback(
    ({ nodes: ns, edges: es }: OnSelectionChangeParams) => {
      select(
        ns.map((n) => n.id),
        es.map((e) => e.id),
      );
    },
    [select],
  );

  const onNodeDragStop = useCallback(
    (_e: unknown, _node: TaskFlowNode, dragged: TaskFlowNode[]) => {
      const current = useEditor.getState().task!;
      const byId = new Map<string, TaskNode>(current.nodes.map((n) => [n.id, n]));
      const abs = new Map<string, { x: number; y: number }>();
      for (const d of dragged) {
        const before = projection.rects.get(d.id);
        if (!before) continue;
        const parent = projection.containment.parentOf.get(d.id);
        const pr = parent ? projection.rects.get(parent) : undefined;
        const now = { x: (pr?.x ?? 0) + d.position.x, y: (pr?.y ?? 0) + d.position.y };
        const dx = now.x - before.x;
        const dy = now.y - before.y;
        if (dx === 0 && dy === 0) continue;
        // A container carries everything inside it.
        for (const id of withDescendants(d.id, projection.containment)) {
          if (abs.has(id)) continue;
          const r = projection.rects.get(id)!;
          abs.set(id, { x: r.x + dx, y: r.y + dy });
        }
      }
      const changes: TaskChange[] = [];
      for (const [id, p] of abs) {
        const n = byId.get(id);
        if (n) changes.push(nodeMoved(n, p));
      }
      apply(changes);
    },
    [apply, projection],
  );

  const onConnect = useCallback(
    (c: Connection) => {
      const current = useEditor.getState().task!;
      if (!c.source || !c.sourceHandle || !c.target) return;
      apply(connectChanges(current, c.source, c.sourceHandle, c.target));
    },
    [apply],
  );

  // Dragging an edge's end onto another node points the same transition there.
  const onReconnect = useCallback(
    (old: TaskFlowEdge, c: Connection) => {
      const current = useEditor.getState().task!;
      if (!old.sourceHandle || !c.target || c.source !== old.source) return;
      apply(connectChanges(current, old.source, old.sourceHandle, c.target));
    },
    [apply],
  );

  const onNodeDoubleClick = useCallback((_e: unknown, node: TaskFlowNode) => {
    const n = node.data.node;
    const ref = kindOf(n)
      .fields(n)
      .find((f) => f.type === 'task-ref');
    const target = ref ? readNodeField(n, ref.path) : undefined;
    if (typeof target === 'string' && target) navigate({ name: 'editor', task: target });
  }, []);

  const onDragOver = useCallback((e: DragEvent) => {
    if (!e.dataTransfer.types.includes(DRAG_MIME)) return;
    e.preventDefault();
    e.dataTransfer.dropEffect = 'copy';
  }, []);
  const onDrop = useCallback(
    (e: DragEvent) => {
      const raw = e.dataTransfer.getData(DRAG_MIME);
      if (!raw) return;
      e.preventDefault();
      let drop: PaletteDrop;
      try {
        drop = JSON.parse(raw) as PaletteDrop;
      } catch {
        return;
      }
      const p = flow.screenToFlowPosition({ x: e.clientX, y: e.clientY });
      const current = useEditor.getState().task!;
      const id = uniqueNodeId(current, drop.skill ?? drop.task ?? drop.type);
      const node = createNode(drop.type as TaskNode['type'], id, {
        ...(drop.skill ? { skill: drop.skill } : {}),
        ...(drop.task ? { task: drop.task } : {}),
        position: { x: Math.round(p.x - 40), y: Math.round(p.y - 15) },
      });
      apply(addNodeChanges(current, node), { select: [id] });
    },
    [apply, flow],
  );

  return (
    <>
      <ReactFlow<TaskFlowNode, TaskFlowEdge>
        nodes={nodes}
        edges={edges}
        nodeTypes={nodeTypes}
        edgeTypes={edgeTypes}
        defaultEdgeOptions={defaultEdgeOptions}
        onNodesChange={onNodesChange}
        onEdgesChange={onEdgesChange}
        onSelectionChange={onSelectionChange}
        onNodeDragStop={onNodeDragStop}
        onConnect={onConnect}
        onReconnect={onReconnect}
        edgesReconnectable
        onNodeDoubleClick={onNodeDoubleClick}
        onDragOver={onDragOver}
        onDrop={onDrop}
        onInit={() => setReady(true)}
        // A large task opens at a readable zoom showing a part of it: only what is in view is
        // rendered (and what comes into view while panning), so opening does not pay for hundreds
        // of nodes off screen. Small tasks keep every node in the page.
        onlyRenderVisibleElements={task.nodes.length > VISIBLE_ONLY_FROM}
        deleteKeyCode={null}
        selectionKeyCode="Shift"
        multiSelectionKeyCode={['Meta', 'Control']}
        zoomOnDoubleClick={false}
        minZoom={0.1}
        maxZoom={2}
        snapToGrid
        snapGrid={[8, 8]}
        proOptions={{ hideAttribution: true }}
        data-testid="canvas"
      >
        <Background variant={BackgroundVariant.Dots} gap={16} size={1.2} color="#c9cfda" />
        {wide ? (
          <MiniMap
            style={{ width: 168, height: 112 }}
            pannable
            zoomable
            nodeStrokeWidth={2}
            nodeColor={(n) => (n.type === 'container' ? 'rgba(173, 20, 87, 0.08)' : (n as TaskFlowNode).data.colour)}
            nodeStrokeColor={(n) => (n as TaskFlowNode).data.colour}
            nodeBorderRadius={4}
            maskColor="rgba(241,243,247,0.7)"
          />
        ) : null}
        <Controls showInteractive={false} position="bottom-left" />
      </ReactFlow>
      {ready ? <span hidden data-testid={`canvas.ready.${doc.id}`} /> : null}
    </>
  );
}
