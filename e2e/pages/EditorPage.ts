import type { Locator, Page } from 'playwright-core';

/**
 * The task editor as a user sees it: task list, palette, canvas, inspector, problems panel and
 * status bar, addressed by their dotted test ids (`palette.robot.grab`, `inspector.field.condition`).
 */
export class EditorPage {
  constructor(
    readonly page: Page,
    readonly baseUrl: string,
  ) {}

  async open(task: string): Promise<void> {
    await this.page.goto(`${this.baseUrl}/tasks/${encodeURIComponent(task)}`);
    await this.waitReady(task);
  }

  async waitReady(task: string): Promise<void> {
    await this.page.getByTestId(`canvas.ready.${task}`).waitFor({ state: 'attached' });
    await this.page.locator('.react-flow__node').first().waitFor();
  }

  canvas(): Locator {
    return this.page.locator('.react-flow__pane');
  }

  node(id: string): Locator {
    return this.page.getByTestId(`canvas.node.${id}`);
  }

  nodeProblems(id: string): Locator {
    return this.page.getByTestId(`canvas.node.${id}.problems`);
  }

  handle(node: string, handle: string): Locator {
    return this.page.getByTestId(`canvas.handle.${node}.${handle}`);
  }

  inputHandle(node: string): Locator {
    return this.node(node).locator('.react-flow__handle[data-handleid="in"]');
  }

  field(path: string): Locator {
    return this.page.getByTestId(`inspector.field.${path}`);
  }

  problem(code: string, node?: string): Locator {
    const items = this.page.getByTestId(`problems.item.${code}`);
    return node === undefined ? items : items.and(this.page.locator(`[data-node="${node}"]`));
  }

  /**
   * Drags a palette entry onto the canvas at a point relative to the canvas' top-left corner and
   * returns the id the new node got (it is selected, so the inspector shows it).
   */
  async drop(paletteKey: string, at: { x: number; y: number }): Promise<string> {
    const before = await this.nodeIds();
    await this.page.getByTestId(`palette.${paletteKey}`).dragTo(this.canvas(), { targetPosition: at });
    await this.page.waitForFunction((n) => document.querySelectorAll('.react-flow__node').length > n, before.length);
    const after = await this.nodeIds();
    const added = after.filter((id) => !before.includes(id));
    if (added.length !== 1) throw new Error(`expected one new node, got ${added.join(', ')}`);
    await this.page.getByTestId(`inspector.node.${added[0]}`).waitFor();
    return added[0]!;
  }

  async nodeIds(): Promise<string[]> {
    return this.page.locator('.react-flow__node').evaluateAll((els) => els.map((e) => e.getAttribute('data-id') ?? ''));
  }

  /** Draws an edge from a node's handle to another node's input, with the mouse. */
  async connect(source: string, handle: string, target: string): Promise<void> {
    const from = await this.handle(source, handle).boundingBox();
    const to = await this.inputHandle(target).boundingBox();
    if (!from || !to) throw new Error(`cannot see handle ${source}.${handle} or the input of ${target}`);
    const m = this.page.mouse;
    await m.move(from.x + from.width / 2, from.y + from.height / 2);
    await m.down();
    await m.move(to.x + to.width / 2, to.y + to.height / 2, { steps: 12 });
    await m.up();
    await this.page.locator(`.react-flow__edge[data-id="${source}:${handle}"]`).waitFor();
  }

  /** Clicks the node when it is in view; otherwise finds it with Ctrl+F, as a planner would. */
  async selectNode(id: string): Promise<void> {
    const target = this.node(id).locator('.tnode-title, .container-header').first();
    if (await this.inView(target)) await target.click();
    else await this.find(id);
    await this.page.getByTestId(`inspector.node.${id}`).waitFor();
  }

  async find(id: string): Promise<void> {
    await this.focusCanvas();
    await this.page.keyboard.press('Control+f');
    await this.page.getByTestId('find.input').fill(id);
    await this.page.getByTestId(`find.hit.${id}`).click();
    // The canvas glides to the node; wait until it is there.
    await this.page.waitForFunction(
      (nodeId) => {
        const el = document.querySelector(`[data-testid="canvas.node.${CSS.escape(nodeId)}"]`);
        const pane = document.querySelector('.react-flow__pane');
        const vp = document.querySelector('.react-flow__viewport') as HTMLElement | null;
        if (!el || !pane || !vp) return false;
        const b = el.getBoundingClientRect();
        const p = pane.getBoundingClientRect();
        const cx = b.x + b.width / 2;
        const cy = b.y + b.height / 2;
        return Math.abs(cx - (p.x + p.width / 2)) < 4 && Math.abs(cy - (p.y + p.height / 2)) < 4;
      },
      id,
      { polling: 'raf' },
    );
  }

  /** Whether the element's centre lies inside the visible canvas. */
  async inView(el: Locator): Promise<boolean> {
    const [box, pane] = await Promise.all([el.boundingBox(), this.canvas().boundingBox()]);
    if (!box || !pane) return false;
    const cx = box.x + box.width / 2;
    const cy = box.y + box.height / 2;
    return cx > pane.x + 8 && cx < pane.x + pane.width - 190 && cy > pane.y + 8 && cy < pane.y + pane.height - 8;
  }

  /** Types into an inspector field and leaves it (one undo step per field visit). */
  async setField(path: string, value: string): Promise<void> {
    const f = this.field(path);
    await f.fill(value);
    await f.press('Tab');
  }

  /** Clicks an empty spot of the canvas, so keyboard shortcuts go to the editor. */
  async focusCanvas(): Promise<void> {
    await this.canvas().click({ position: { x: 12, y: 12 } });
  }

  async shortcut(keys: string): Promise<void> {
    await this.page.keyboard.press(keys);
  }

  statusSaved(): Locator {
    return this.page.getByTestId('status.saved');
  }

  async version(): Promise<string> {
    return (await this.page.getByTestId('status.version').getAttribute('title')) !== null
      ? ((await this.page.getByTestId('status.version').textContent()) ?? '')
      : '';
  }

  async save(): Promise<void> {
    await this.page.getByTestId('toolbar.save').click();
  }

  async waitSaved(): Promise<void> {
    await this.page.locator('[data-testid="status.saved"][data-dirty="false"]').waitFor();
  }

  async waitUnsaved(): Promise<void> {
    await this.page.locator('[data-testid="status.saved"][data-dirty="true"]').waitFor();
  }
}
