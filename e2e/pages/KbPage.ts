import type { Locator, Page } from 'playwright-core';

/** The knowledge base page: its tabs, the file's save bar, and the tab's lists and forms. */
export class KbPage {
  constructor(
    readonly page: Page,
    readonly baseUrl: string,
  ) {}

  async open(tab: 'concepts' | 'instances' | 'locations' | 'robots' | 'vocabulary'): Promise<void> {
    await this.page.goto(`${this.baseUrl}/kb/${tab}`);
    await this.page.locator(`[data-testid="view.kb"][data-tab="${tab}"]`).waitFor();
    await this.page.locator('[data-testid="kb.savebar"]').waitFor();
  }

  saveBar(): Locator {
    return this.page.getByTestId('kb.savebar');
  }

  async save(): Promise<void> {
    await this.page.getByTestId('kb.save').click();
  }

  async waitSaved(): Promise<void> {
    await this.page.locator('[data-testid="kb.savebar"][data-dirty="false"]').waitFor();
  }

  async waitUnsaved(): Promise<void> {
    await this.page.locator('[data-testid="kb.savebar"][data-dirty="true"]').waitFor();
  }

  /** Adds a word to a chip list (Enter commits it). */
  async addChip(testid: string, word: string): Promise<void> {
    const input = this.page.getByTestId(`${testid}.input`);
    await input.fill(word);
    await input.press('Enter');
  }

  /**
   * Adds a row to a property table, committing with Enter as a typing planner does, and waits for
   * the row. A click on the add button lost the row twice in full runs under load (the robot was
   * saved without it), most likely because the check results that render above the table moved it
   * between Playwright's hit test and its click; a key goes to the focused input. `button` clicks
   * the add button: for a form that nothing re-renders above while it is filled.
   */
  async addProperty(testid: string, name: string, value: string, commit: 'enter' | 'button' = 'enter'): Promise<void> {
    await this.page.getByTestId(`${testid}.newKey`).fill(name);
    const input = this.page.getByTestId(`${testid}.newValue`);
    await input.fill(value);
    if (commit === 'enter') await input.press('Enter');
    else await this.page.getByTestId(`${testid}.add`).click();
    await this.page.getByTestId(`${testid}.row.${name}`).waitFor();
  }
}
