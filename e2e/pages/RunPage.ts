import type { Locator, Page } from 'playwright-core';

/** A run's page: its state, controls, the canvas with the run's marks, the timeline and its events. */
export class RunPage {
  constructor(readonly page: Page) {}

  view(): Locator {
    return this.page.getByTestId('run.view');
  }

  async waitLoaded(): Promise<void> {
    await this.view().waitFor();
    await this.page.getByTestId('run.canvas.ready').waitFor({ state: 'attached' });
  }

  id(): Promise<string | null> {
    return this.view().getAttribute('data-run');
  }

  async waitState(state: string): Promise<void> {
    await this.page.locator(`[data-testid="run.state"][data-state="${state}"]`).waitFor();
  }

  /** The run state a node shows (running, done, failed, …), or null when it shows none. */
  async nodeState(node: string): Promise<string | null> {
    const el = this.page.getByTestId(`canvas.node.${node}.run`);
    return (await el.count()) ? el.getAttribute('data-run-state') : null;
  }

  async waitNode(node: string, state: string): Promise<void> {
    await this.page.locator(`[data-testid="canvas.node.${node}.run"][data-run-state="${state}"]`).waitFor();
  }

  /** Nodes showing any run state, in document order. */
  async litNodes(): Promise<string[]> {
    return this.page.locator('[data-testid$=".run"][data-run-state]').evaluateAll((els) =>
      els.map((e) =>
        e
          .getAttribute('data-testid')!
          .replace(/^canvas\.node\./, '')
          .replace(/\.run$/, ''),
      ),
    );
  }

  /** Sequence numbers of the events the timeline lists, in order. */
  async eventSeqs(): Promise<number[]> {
    return this.page.getByTestId('run.event').evaluateAll((els) => els.map((e) => Number(e.getAttribute('data-seq'))));
  }

  events(): Locator {
    return this.page.getByTestId('run.event');
  }

  button(name: 'pause' | 'resume' | 'cancel' | 'replay' | 'toStart' | 'live'): Locator {
    return this.page.getByTestId(`run.${name}`);
  }

  /** The timeline's events of one type (and state), in order. */
  eventsOf(type: string, state?: string): Locator {
    return this.page.locator(`[data-testid="run.event"][data-type="${type}"]${state ? `[data-state="${state}"]` : ''}`);
  }

  /** What an event of the timeline says, without the robot's or planner's own words shown beside it. */
  async sentence(event: Locator): Promise<string> {
    return event.locator('.x').evaluate((x) => x.firstChild?.textContent ?? '');
  }

  /** The robot's or planner's own words beside an event, or null when it has none. */
  async detail(event: Locator): Promise<string | null> {
    const d = event.getByTestId('run.event.detail');
    return (await d.count()) ? d.textContent() : null;
  }

  /** Why the run ended, as the header says it (without the detail beside it). */
  async reason(): Promise<string> {
    return this.page.getByTestId('run.reason').evaluate((x) => x.firstChild?.textContent ?? '');
  }
}
