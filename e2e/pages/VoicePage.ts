import type { Locator, Page } from 'playwright-core';

/**
 * The worker's voice tab. Headless Chromium has no microphone and no speech engine, so the page
 * gets two stand-ins before any script runs: `window.SpeechRecognition` is a scripted recogniser
 * that, once started, hears the sentence the test chose (as the Web Speech API's `result` events:
 * interim, then final) and ends when stopped; `speechSynthesis.speak()` is recorded instead of
 * played. Everything else — the app, the dialogue socket, the server, the fleet — is real.
 */
export async function installSpeechStandIns(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const w = window as unknown as Record<string, unknown>;
    w['__nextSpeech'] = null;
    w['__spoken'] = [];
    w['__micOpen'] = false;
    // Written without class fields: the function is sent to the page as source text, and a
    // transpiler's helpers for fields would not come along.
    function ScriptedRecognition(this: Record<string, unknown>) {
      this['lang'] = 'en-US';
      this['continuous'] = false;
      this['interimResults'] = false;
      this['maxAlternatives'] = 1;
      this['onresult'] = null;
      this['onerror'] = null;
      this['onend'] = null;
      this['heard'] = false;
    }
    const proto = ScriptedRecognition.prototype as Record<string, unknown>;
    proto['start'] = function (this: Record<string, unknown>) {
      w['__micOpen'] = true;
      w['__lastLang'] = this['lang'];
      const said = w['__nextSpeech'] as { transcript: string; confidence: number } | null;
      w['__nextSpeech'] = null;
      if (!said) return;
      const emit = (isFinal: boolean, text: string) => {
        const r = Object.assign([{ transcript: text, confidence: said.confidence }], { isFinal });
        (this['onresult'] as ((e: unknown) => void) | null)?.({ resultIndex: 0, results: [r] });
      };
      const words = said.transcript.split(' ');
      setTimeout(() => emit(false, words.slice(0, Math.ceil(words.length / 2)).join(' ')), 10);
      setTimeout(() => {
        this['heard'] = true;
        emit(true, said.transcript);
      }, 30);
    };
    proto['stop'] = function (this: Record<string, unknown>) {
      w['__micOpen'] = false;
      // The engine delivers what it heard before it ends.
      setTimeout(() => (this['onend'] as (() => void) | null)?.(), this['heard'] ? 10 : 60);
    };
    proto['abort'] = proto['stop'];
    w['SpeechRecognition'] = ScriptedRecognition;
    w['webkitSpeechRecognition'] = ScriptedRecognition;
    const synth = {
      speaking: false,
      pending: false,
      paused: false,
      speak(u: { text: string; lang: string }) {
        (w['__spoken'] as { text: string; lang: string }[]).push({ text: u.text, lang: u.lang });
      },
      cancel() {},
      pause() {},
      resume() {},
      getVoices() {
        return [];
      },
      addEventListener() {},
      removeEventListener() {},
    };
    Object.defineProperty(window, 'speechSynthesis', { value: synth, configurable: true });
  });
}

export class VoicePage {
  constructor(
    readonly page: Page,
    readonly baseUrl: string,
  ) {}

  async open(): Promise<void> {
    await this.page.goto(`${this.baseUrl}/voice`);
    await this.page.getByTestId('view.voice').waitFor();
    // The dialogue socket is up when the "not connected" note is gone.
    await this.page.getByTestId('voice.offline').waitFor({ state: 'detached' });
  }

  /** Holds the talk button, lets the stand-in hear `sentence`, releases it. */
  async speak(sentence: string, confidence = 0.92): Promise<void> {
    const answered = await this.systemLines().count();
    await this.page.evaluate(
      ([t, c]) => ((window as unknown as Record<string, unknown>)['__nextSpeech'] = { transcript: t, confidence: c }),
      [sentence, confidence] as const,
    );
    const talk = this.page.getByTestId('voice.talk');
    const box = (await talk.boundingBox())!;
    await this.page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await this.page.mouse.down();
    await this.page.getByTestId('voice.light.listening').and(this.page.locator('[data-on="true"]')).waitFor();
    // The live transcript shows the words while the button is held.
    await this.page.getByTestId('voice.partial').filter({ hasText: sentence }).waitFor();
    await this.page.mouse.up();
    await this.workerLines().filter({ hasText: sentence }).last().waitFor();
    void answered;
  }

  /** Types into the field that always works. */
  async type(sentence: string): Promise<void> {
    await this.page.getByTestId('voice.input').fill(sentence);
    await this.page.getByTestId('voice.send').click();
  }

  workerLines(): Locator {
    return this.page.getByTestId('voice.line.worker');
  }

  systemLines(): Locator {
    return this.page.getByTestId('voice.line.system');
  }

  /** Waits until the system has said something matching `text` and returns that line. */
  async heard(text: RegExp | string): Promise<Locator> {
    // The line's own words (its text content also holds the speaker's name).
    const line = this.systemLines()
      .filter({ has: this.page.locator('p', { hasText: text }) })
      .last();
    await line.waitFor();
    return line;
  }

  async spoken(): Promise<{ text: string; lang: string }[]> {
    return this.page.evaluate(
      () => (window as unknown as Record<string, unknown>)['__spoken'] as { text: string; lang: string }[],
    );
  }

  async micOpen(): Promise<boolean> {
    return this.page.evaluate(() => (window as unknown as Record<string, unknown>)['__micOpen'] as boolean);
  }

  answers(): Locator {
    return this.page.getByTestId('voice.answers');
  }

  choices(): Locator {
    return this.page.getByTestId('voice.choice');
  }

  task(index = 0): Locator {
    return this.page.getByTestId('voice.task').nth(index);
  }

  /** Waits for the newest task card to reach `state`. */
  async taskEnds(state = 'done', timeout = 90_000): Promise<Locator> {
    const card = this.task(0);
    await card.and(this.page.locator(`[data-state="${state}"]`)).waitFor({ timeout });
    return card;
  }
}
