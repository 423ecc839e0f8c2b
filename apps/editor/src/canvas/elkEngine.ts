import type { ElkNode } from 'elkjs/lib/elk-api.js';

/** The part of elkjs the editor uses. */
export interface Elk {
  layout(graph: ElkNode): Promise<ElkNode>;
}

/** The editor's layered layout (left to right). */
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
 * elkjs (1.5 MB of compiled Java), loaded once, in-process: this runs in the server's layout
 * thread (`apps/server/src/layout`), where it stays compiled and warm between layouts.
 */
export function elkEngine(): Promise<Elk> {
  // The bundle is CommonJS: its default export is the constructor, whichever resolver typed it.
  engine ??= import('elkjs/lib/elk.bundled.js').then(({ default: ELK }) => new (ELK as unknown as new () => Elk)());
  return engine;
}
