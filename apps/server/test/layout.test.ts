// POST /api/layout: the editor's automatic layout, run by the server in its warm layout thread.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { layoutOfFile } from '@skillflow/editor/layout';
import { startServe } from './helpers.ts';
import { until } from './support/until.ts';

describe('automatic layout on the server', () => {
  let server: Awaited<ReturnType<typeof startServe>>;
  beforeAll(async () => {
    server = await startServe(['--models', 'models/mrk40']);
  });
  afterAll(async () => {
    await server?.stop();
  });
  const layout = (body: unknown) =>
    fetch(`${server.url}/api/layout`, {
      method: 'POST',
      headers: { 'content-type': 'application/json' },
      body: typeof body === 'string' ? body : JSON.stringify(body),
    });
  const taskData = async (id: string) =>
    ((await (await fetch(`${server.url}/api/library/${id}`)).json()) as { data: Record<string, unknown> }).data;

  it('tells a readiness probe once its warm-ups (planner, dialogue, layout thread) are done', async () => {
    const health = async () =>
      (await (await fetch(`${server.url}/api/health`)).json()) as { status: string; warmedUp: boolean };
    expect((await health()).status).toBe('ok');
    await until('/api/health to say warmedUp', async () => (await health()).warmedUp);
  });

  it('places every node of a task as the editor would, each at a place of its own', async () => {
    const data = await taskData('inspect_object');
    const res = await layout({ data });
    expect(res.status).toBe(200);
    const { positions } = (await res.json()) as { positions: Record<string, { x: number; y: number }> };
    const nodes = Object.keys(data['nodes'] as object);
    expect(Object.keys(positions).sort()).toEqual([...nodes].sort());
    expect(new Set(Object.values(positions).map((p) => `${p.x},${p.y}`)).size).toBe(nodes.length);
    // The same layout the editor's own code computes in-process: one algorithm, wherever it runs.
    const local = await layoutOfFile(data);
    if (!local.ok) throw new Error(local.issues[0]!.message);
    expect(positions).toEqual(Object.fromEntries(local.positions));
  });

  it('lays out a graph as drawn, not saved, and names what is wrong with a broken one', async () => {
    const data = await taskData('inspect_object');
    const nodes = data['nodes'] as Record<string, Record<string, unknown>>;
    const end = Object.keys(nodes).find((id) => nodes[id]!['type'] === 'end')!;
    const drawn = { ...data, nodes: { ...nodes, note: { type: 'log', message: 'drawn, not saved', next: end } } };
    const ok = (await (await layout({ data: drawn })).json()) as { positions: Record<string, unknown> };
    expect(ok.positions['note']).toEqual({ x: expect.any(Number), y: expect.any(Number) });

    const broken = await layout({ data: { ...data, nodes: { ...nodes, bad: { type: 'teleport' } } } });
    expect(broken.status).toBe(422);
    const why = (await broken.json()) as { code: string; message: string; issues: { message: string }[] };
    expect(why.code).toBe('invalid_task');
    expect(why.message).toMatch(/bad/);
    expect(why.message).toMatch(/teleport/);
    expect(why.issues.length).toBeGreaterThan(0);
  });

  it('refuses malformed bodies and graphs too large to lay out, and keeps serving', async () => {
    const notJson = await layout('{"data":');
    expect(notJson.status).toBe(400);
    const extra = await layout({ data: {}, also: 1 });
    expect(extra.status).toBe(400);
    expect(((await extra.json()) as { message: string }).message).toMatch(/unknown field 'also'/);
    const wrongType = await layout({ data: 5 });
    expect(wrongType.status).toBe(400);

    const nodes: Record<string, unknown> = {};
    for (let i = 0; i < 2001; i++) nodes[`n${i}`] = { type: 'log', message: 'x' };
    const huge = await layout({ data: { id: 'huge', nodes } });
    expect(huge.status).toBe(413);
    expect((await huge.json()) as { code: string; message: string }).toEqual({
      code: 'too_large',
      message: 'the task has 2001 nodes; automatic layout takes at most 2000',
    });
    expect((await fetch(`${server.url}/api/health`)).status).toBe(200);
  });
});
