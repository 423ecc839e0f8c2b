import ElkApi from 'elkjs/lib/elk-api.js';
import type { ElkExtendedEdge, ElkNode, ElkPort } from 'elkjs/lib/elk-api';
import workerUrl from 'elkjs/lib/elk-worker.min.js?url';

/** The part of elkjs the editor uses. */
export interface Elk {
  layout(graph: ElkNode): Promise<ElkNode>;
}

/** The editor's layered layout (left to right), shared by the warm-up and every task layout. */
export const LAYERED: Readonly<Record<string, string>> = {
  'elk.algorithm': 'layered',
  'elk.direction': 'RIGHT',
  'elk.spacing.nodeNode': '36',
  'elk.layered.spacing.nodeNodeBetweenLayers': '72',
  'elk.layered.spacing.edgeNodeBetweenLayers': '24',
  'elk.spacing.edgeNode': '20',
  'elk.layered.nodePlacement.strategy': 'BRANDES_KOEPF',
  'elk.layered.crossingMinimization.semiInteractive': 'false',
  // Keep the planner's (file) order where the layering leaves a choice: stable, readable layouts.
  'elk.layered.considerModelOrder.strategy': 'NODES_AND_EDGES',
  'elk.layered.cycleBreaking.strategy': 'MODEL_ORDER',
  'elk.layered.thoroughness': '4',
  // The canvas draws its own edges; ELK's routes only need to keep edges apart from nodes.
  'elk.edgeRouting': 'POLYLINE',
};

let engine: Promise<Elk> | undefined;

/**
 * elkjs, started once per page. It is large (1.6 MB of compiled Java), so in the browser it runs
 * in a Web Worker: loading it and its first layouts, which run elkjs's code before the JavaScript
 * engine has optimized it and are several times slower than later ones, happen on another core
 * while the page boots and fetches the task, instead of blocking the page. `boot.ts` calls this
 * before the app's own bundle has loaded. Where there are no workers (unit tests in Node) elkjs
 * runs in-process.
 */
export function elkEngine(): Promise<Elk> {
  // The worker is created here, synchronously: a continuation would wait for the page's main
  // thread, which is busy starting the app's bundle.
  engine ??= (
    typeof Worker === 'undefined'
      ? import('elkjs/lib/elk.bundled.js').then(({ default: ELK }) => new ELK() as unknown as Elk)
      : Promise.resolve(new ElkApi({ workerFactory: () => new Worker(workerUrl) }) as unknown as Elk)
  ).then(async (elk) => {
    await elk.layout(warmUpGraph());
    return elk;
  });
  return engine;
}

/**
 * A chain of nodes with fixed ports and forward branches, shaped like the editor's own graphs, so
 * that the code paths a task's layout takes are the ones already run (and optimized) at start-up.
 */
function warmUpGraph(): ElkNode {
  const size = 40;
  const port = (id: string, side: 'WEST' | 'EAST', y: number): ElkPort => ({
    id,
    x: side === 'WEST' ? 0 : 159,
    y,
    width: 1,
    height: 1,
    layoutOptions: { 'elk.port.side': side },
  });
  const children: ElkNode[] = [];
  const edges: ElkExtendedEdge[] = [];
  for (let i = 0; i < size; i++) {
    children.push({
      id: `n${i}`,
      width: 160,
      height: 56,
      ports: [port(`n${i}|in`, 'WEST', 20), port(`n${i}|a`, 'EAST', 20), port(`n${i}|b`, 'EAST', 40)],
      layoutOptions: { 'elk.portConstraints': 'FIXED_POS' },
    });
    if (i > 0) edges.push({ id: `a${i}`, sources: [`n${i - 1}|a`], targets: [`n${i}|in`] });
    if (i > 1 && i % 3 === 0) edges.push({ id: `b${i}`, sources: [`n${i - 2}|b`], targets: [`n${i}|in`] });
  }
  return { id: 'warm', layoutOptions: { ...LAYERED }, children, edges };
}
