import type { Locator, Page } from 'playwright-core';

/** The task editor: task list, palette, canvas, inspector, problems, status bar. */
export class EditorPage {
  constructor(
    readonly page: Page,
    readonly baseUrl: string,
  ) {}

  async open(task: string): Promise<void> {
    await this.page.goto(`${this.baseUrl}/tasks/${encodeURIComponent(task)}`);
    await this.page.getByTestId(`canvas.ready.${task}`).waitFor({ state: 'attached' });
  }

  node(id: string): Locator {
    return this.page.getByTestId(`canvas.node.${id}`);
  }

  async selectNode(id: string): Promise<void> {
    await this.node(id).click();
    await this.page.getByTestId(`inspector.node.${id}`).waitFor();
  }
}
