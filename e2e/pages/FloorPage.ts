import type { Locator, Page } from 'playwright-core';

/** The floor view: stations, robots and objects on the map; the workpiece's grid beside it. */
export class FloorPage {
  constructor(readonly page: Page) {}

  /** Opens the view from the navigation (the app keeps its state, as a worker switching tabs). */
  async show(): Promise<void> {
    await this.page.getByTestId('nav.floor').click();
    await this.page.getByTestId('floor.map').waitFor();
  }

  object(id: string): Locator {
    return this.page.getByTestId(`floor.object.${id}`);
  }

  robot(id: string): Locator {
    return this.page.getByTestId(`floor.robot.${id}`);
  }

  /** Waits until the object is drawn at `location`. */
  async objectAt(id: string, location: string, timeout = 30_000): Promise<void> {
    await this.object(id)
      .and(this.page.locator(`[data-location="${location}"]`))
      .waitFor({ timeout });
  }

  workpiece(id: string): Locator {
    return this.page.getByTestId(`floor.workpiece.${id}`);
  }

  /** The parts drawn on a workpiece's grid: id, cell, colour, shape. */
  async parts(workpiece: string): Promise<{ id: string; x: number; y: number; colour: string; shape: string }[]> {
    return this.workpiece(workpiece)
      .locator('[data-testid^="floor.part."]')
      .evaluateAll((els) =>
        els.map((e) => ({
          id: e.getAttribute('data-testid')!.slice('floor.part.'.length),
          x: Number(e.getAttribute('data-x')),
          y: Number(e.getAttribute('data-y')),
          colour: e.getAttribute('data-colour')!,
          shape: e.getAttribute('data-shape')!,
        })),
      );
  }
}
