import type { Download, Locator, Page } from 'playwright-core';

/** The export page: preview (examples, overlaps, problems) and the two download buttons. */
export class ExportPage {
  constructor(
    readonly page: Page,
    readonly baseUrl: string,
  ) {}

  async open(): Promise<void> {
    await this.page.goto(`${this.baseUrl}/export`);
    await this.page.getByTestId('view.export').waitFor();
    await this.page.getByTestId('export.intents').waitFor();
  }

  count(task: string, lang: string): Locator {
    return this.page.getByTestId(`export.count.${task}.${lang}`);
  }

  /** Clicks a download button and hands back the file the browser saved. */
  async download(format: 'rasa' | 'mix'): Promise<Download> {
    const [download] = await Promise.all([
      this.page.waitForEvent('download'),
      this.page.getByTestId(`export.${format}`).click(),
    ]);
    return download;
  }

  /** Clicks one TRSX file of the Mix card (one language) and hands back what the browser saved. */
  async downloadMixFile(file: string): Promise<Download> {
    const [download] = await Promise.all([
      this.page.waitForEvent('download'),
      this.page.getByTestId(`export.mix.file.${file}`).click(),
    ]);
    return download;
  }
}
