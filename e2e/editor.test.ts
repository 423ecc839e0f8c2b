import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { launchBrowser, openContext, runCli, startScenarioServer, type ScenarioServer } from './harness.ts';
import { EditorPage } from './pages/EditorPage.ts';

const COMMENT = "# Planner's note: the inspection station is left open on purpose (thesis §7.4).";

describe('the task editor', { timeout: 120_000 }, () => {
  let server: ScenarioServer;
  let browser: Browser;
  beforeAll(async () => {
    [server, browser] = await Promise.all([startScenarioServer(), launchBrowser()]);
  });
  afterAll(async () => {
    await browser?.close();
    await server?.stop();
  });

  it('draws a robot node and an if into inspect_object, checks them while typing, undoes, saves with the comments kept', async () => {
    const file = join(server.dir, 'tasks/inspect_object.yaml');
    writeFileSync(file, readFileSync(file, 'utf8').replace('nodes:\n', `${COMMENT}\nnodes:\n`));
    const { context, page, errors } = await openContext(browser);
    const editor = new EditorPage(page, server.url);
    await editor.open('inspect_object');
    expect(await editor.statusSaved().getAttribute('data-dirty')).toBe('false');

    const grab = await editor.drop('robot.grab', { x: 160, y: 50 });
    expect(grab).toBe('grab');
    const cond = await editor.drop('if', { x: 480, y: 50 });
    expect(cond).toBe('if');
    await editor.waitUnsaved();
    await editor.connect('grab', 'success', 'if');

    await editor.selectNode('grab');
    await editor.setField('location', 'Shipping');
    await editor.setField('inputs.object', 'object');
    await editor.selectNode('if');
    await editor.setField('condition', 'object is Nonsense');
    // Core's validation runs in the page: the problem is listed and marked on the node.
    await editor.problem('unknown_concept', 'if').waitFor();
    await expect.poll(() => editor.nodeProblems('if').getAttribute('title')).toContain("unknown concept 'Nonsense'");
    await editor.setField('condition', 'object is InspectableEntity');
    await editor.problem('unknown_concept', 'if').waitFor({ state: 'detached' });
    expect(await editor.nodeProblems('if').getAttribute('title')).not.toContain('Nonsense');

    // Undo brings the faulty condition back, redo the fixed one.
    await editor.focusCanvas();
    await editor.shortcut('Control+z');
    await editor.problem('unknown_concept', 'if').waitFor();
    await editor.shortcut('Control+Shift+z');
    await editor.problem('unknown_concept', 'if').waitFor({ state: 'detached' });
    await editor.selectNode('if');
    expect(await editor.field('condition').inputValue()).toBe('object is InspectableEntity');
    // Transitions can be set from the inspector as well. The server saves only a graph without
    // errors: the new nodes go between handing the object back and bringing it back.
    await page.getByTestId('inspector.transition.then').selectOption('back');
    await page.getByTestId('inspector.transition.else').selectOption('back');
    await page.locator('.react-flow__edge[data-id="if:else"]').waitFor();
    await editor.selectNode('hand_back');
    await page.getByTestId('inspector.transition.next').selectOption('grab');
    await page.getByTestId('problems.none').waitFor();

    const before = await editor.version();
    await editor.shortcut('Control+s');
    await editor.waitSaved();
    expect(await editor.version()).not.toBe(before);

    await page.reload();
    await editor.waitReady('inspect_object');
    await editor.node('grab').waitFor();
    await editor.node('if').waitFor();
    expect(await editor.statusSaved().getAttribute('data-dirty')).toBe('false');

    const text = readFileSync(file, 'utf8');
    expect(text).toContain(COMMENT);
    expect(text).toMatch(/\n {2}grab:\n {4}type: robot\n {4}skill: grab\n {4}location: Shipping\n/);
    expect(text).toMatch(/\n {4}inputs:\n {6}object: object\n {4}next: if\n/);
    expect(text).toContain('condition: object is InspectableEntity');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('keeps unsaved work as a draft across a reload, and asks before leaving', async () => {
    const { context, page } = await openContext(browser);
    const editor = new EditorPage(page, server.url);
    await editor.open('move_object');
    await editor.drop('log', { x: 200, y: 40 });
    await editor.setField('message', 'moving {object}');
    await editor.waitUnsaved();
    const dialogs: string[] = [];
    page.on('dialog', (d) => {
      dialogs.push(d.type());
      void d.accept();
    });
    await page.reload();
    await editor.waitReady('move_object');
    expect(dialogs).toEqual(['beforeunload']);
    await editor.node('log').waitFor();
    await page.getByTestId('status.draft').waitFor();
    expect(await editor.statusSaved().getAttribute('data-dirty')).toBe('true');
    await context.close();
  });

  it('refuses a stale save from a second page with 409 and says what happened', async () => {
    const a = await openContext(browser);
    const b = await openContext(browser);
    const pa = new EditorPage(a.page, server.url);
    const pb = new EditorPage(b.page, server.url);
    await pa.open('glue_objects');
    await pb.open('glue_objects');
    // B has unsaved work when A saves: B is told the file changed, and B's save is refused.
    await pb.selectNode('start');
    await pb.setField('label', 'Glue, saved by page B');
    await pb.waitUnsaved();
    await pa.selectNode('start');
    await pa.setField('label', 'Glue, saved by page A');
    await pa.save();
    await pa.waitSaved();
    await pb.page.getByTestId('conflict').waitFor();
    const put = pb.page.waitForResponse(
      (r) => r.request().method() === 'PUT' && r.url().endsWith('/api/library/glue_objects'),
    );
    await pb.save();
    expect((await put).status()).toBe(409);
    await expect
      .poll(() => pb.page.getByTestId('conflict').textContent())
      .toContain('Someone else saved this task meanwhile');
    // Compare shows both versions side by side.
    await pb.page.getByTestId('conflict.compare').click();
    await expect.poll(() => pb.page.getByTestId('compare.theirs').textContent()).toContain('Glue, saved by page A');
    expect(await pb.page.getByTestId('compare.mine').textContent()).toContain('Glue, saved by page B');
    await pb.page.getByTestId('compare.close').click();
    // Nothing of page B reached the file.
    const text = readFileSync(join(server.dir, 'tasks/glue_objects.yaml'), 'utf8');
    expect(text).toContain('Glue, saved by page A');
    expect(text).not.toContain('page B');
    await a.context.close();
    await b.context.close();
  });

  it('creates a new task, draws and saves it, and skillflow validate accepts the scenario', async () => {
    // A scenario of its own: the other tests change tasks of theirs.
    const server = await startScenarioServer();
    try {
      const { context, page, errors } = await openContext(browser);
      const editor = new EditorPage(page, server.url);
      await page.goto(`${server.url}/tasks`);
      await page.getByTestId('tasks.new').click();
      await page.getByTestId('dialog.input').fill('greet_worker');
      await page.getByTestId('dialog.confirm').click();
      await page.waitForURL(/\/tasks\/greet_worker$/);
      await page.getByTestId('canvas.ready.greet_worker').waitFor({ state: 'attached' });
      await page.getByTestId('tasks.item.greet_worker').waitFor();

      const ids = await editor.nodeIds();
      const entry = ids.find((id) => /start|entry/.test(id)) ?? (await editor.drop('entry', { x: 60, y: 60 }));
      const end = ids.find((id) => /end|done/.test(id)) ?? (await editor.drop('end', { x: 700, y: 60 }));
      const say = await editor.drop('interaction', { x: 60, y: 40 });
      await editor.setField('say', 'Hello, the cell is ready.');
      await page.getByTestId('inspector.transition.next').selectOption(end);
      await editor.selectNode(entry);
      await page.getByTestId('inspector.transition.next').selectOption(say);
      await page.getByTestId('problems.none').waitFor();
      await editor.save();
      await editor.waitSaved();

      const v = runCli(['validate', '--models', server.dir]);
      expect(v.stderr).toBe('');
      expect(v.code).toBe(0);
      expect(readFileSync(join(server.dir, 'tasks/greet_worker.yaml'), 'utf8')).toContain(
        'say: Hello, the cell is ready.',
      );
      expect(errors).toEqual([]);
      await context.close();
    } finally {
      await server.stop();
    }
  });
});
