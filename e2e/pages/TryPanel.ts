import type { Locator, Page } from 'playwright-core';

/** The editor's Try panel and what it puts on the canvas and under it (plan overlay, schedule). */
export class TryPanel {
  constructor(readonly page: Page) {}

  async open(): Promise<void> {
    if (!(await this.page.getByTestId('try').isVisible())) await this.page.getByTestId('toolbar.try').click();
    await this.page.getByTestId('try').waitFor();
  }

  arg(name: string): Locator {
    return this.page.getByTestId(`try.arg.${name}`);
  }

  /** Plans with these arguments (as typed: names and synonyms are fine) and waits for the answer. */
  async plan(args: Readonly<Record<string, string>>, oracle: 'model' | 'fleet' = 'model'): Promise<Locator> {
    for (const [k, v] of Object.entries(args)) await this.arg(k).fill(v);
    await this.page.getByTestId(`try.oracle.${oracle}`).click();
    const panel = this.page.getByTestId('try');
    const before = Number(await panel.getAttribute('data-answers'));
    await this.page.getByTestId('try.plan').click();
    // The panel counts the answers: the next one has come when the count moves on.
    await this.page.waitForFunction(
      (n) => Number(document.querySelector('[data-testid="try"]')?.getAttribute('data-answers')) > n,
      before,
    );
    return this.result();
  }

  result(): Locator {
    return this.page.getByTestId('try.result');
  }

  /** The robot chips the plan put on a canvas node. */
  robotsOn(node: string): Locator {
    return this.page.getByTestId(`canvas.node.${node}.plan`).locator('[data-robot]');
  }

  refusals(node: string): Locator {
    return this.page.getByTestId(`try.refusal.${node}`);
  }

  gantt(): Locator {
    return this.page.getByTestId('gantt');
  }

  path(index: number): Locator {
    return this.page.getByTestId(`try.path.${index}`);
  }
}
