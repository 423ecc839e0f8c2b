import type { Express } from 'express';
import { z } from 'zod';
import type { AppContext } from './context.ts';
import { HttpError } from './errors.ts';
import { parse } from './libraryRoutes.ts';
import { limiter } from './rateLimits.ts';
import { TaskLayout } from '../layout/index.ts';

/**
 * More nodes than a planner can read on one canvas; elkjs needs seconds for them. The body limit
 * (1 MB) would let about 5,000 through.
 */
export const MAX_LAYOUT_NODES = 2_000;

// The task's shape is checked by core when the thread reads it, with the messages a file gets.
const layoutBody = z.object({ data: z.record(z.string(), z.unknown()) }).strict();

/**
 * `POST /api/layout {data}`: the automatic layout of a task graph (the task file's data, saved or
 * as drawn), for opening a task without positions, Arrange and the run view. Changes nothing.
 */
export function mountLayout(app: Express, ctx: AppContext, perMinute: number): void {
  // Tests that build an app without the server's services get a thread of their own, on first use.
  let own: TaskLayout | undefined;
  const layout = (): TaskLayout => {
    if (ctx.layout) return ctx.layout;
    own ??= new TaskLayout();
    return own;
  };
  app.post('/api/layout', limiter(perMinute, 'layout'), async (req, res) => {
    const { data } = parse(layoutBody, req);
    const nodes = data['nodes'];
    const count = nodes && typeof nodes === 'object' ? Object.keys(nodes).length : 0;
    if (count > MAX_LAYOUT_NODES)
      throw new HttpError(
        413,
        'too_large',
        `the task has ${count} nodes; automatic layout takes at most ${MAX_LAYOUT_NODES}`,
      );
    let laidOut: Awaited<ReturnType<TaskLayout['arrange']>>;
    try {
      laidOut = await layout().arrange(data);
    } catch (e) {
      throw new HttpError(503, 'layout_failed', `automatic layout failed: ${(e as Error).message}`);
    }
    if (!laidOut.ok) {
      const first = laidOut.issues[0];
      const where = first?.path?.length ? `${first.path.join('.')}: ` : '';
      throw new HttpError(422, 'invalid_task', `the task cannot be laid out: ${where}${first?.message ?? 'invalid'}`, {
        issues: laidOut.issues,
      });
    }
    res.json({ positions: laidOut.positions, ms: laidOut.ms });
  });
}
