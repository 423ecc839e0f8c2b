import type { Locator, Page } from 'playwright-core';

/** The scenario overview (counts and the fleet's skills × robots table). */
export class ScenarioPage {
  constructor(readonly page: Page) {}

  async open(baseUrl: string): Promise<void> {
    await this.page.goto(`${baseUrl}/scenario`);
    await this.page.getByTestId('view.scenario').waitFor();
  }

  count(what: 'concepts' | 'instances' | 'robots' | 'locations' | 'tasks'): Locator {
    return this.page.getByTestId(`count.${what}`);
  }

  fleetCell(skill: string, robotIndex: number): Locator {
    return this.page.getByTestId(`fleet.skill.${skill}`).locator('td').nth(robotIndex);
  }

  fleetTable(): Locator {
    return this.page.getByTestId('fleet.skills');
  }
}
