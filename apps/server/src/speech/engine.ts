/**
 * A speech recogniser behind the voice tab's push-to-talk (thesis §5.2.2), as a pluggable engine:
 * the browser streams 16-bit mono PCM while the button is held; the engine turns one press into
 * text. Streaming engines may report partial text; batch engines (whisper.cpp) answer at the end.
 */
export interface RecognitionResult {
  readonly text: string;
  /** 0…1 when the engine gives one. */
  readonly confidence?: number;
}

export interface RecognitionOptions {
  /** BCP 47 tag as the browser sends it (`de-DE`); engines map it to theirs. */
  readonly lang: string;
  readonly sampleRate: number;
  /** Partial text while the worker speaks (streaming engines only). */
  readonly onPartial?: (text: string) => void;
}

/** One press of the button: audio in, text out. */
export interface Recognition {
  write(pcm: Buffer): void;
  /** The button was released: the final text. Rejects with an `EngineError`. */
  end(): Promise<RecognitionResult>;
  /** The connection went away: drop what was heard. */
  abort(): void;
}

export interface SpeechEngine {
  /** Shown to the worker ("Server (whisper.cpp)"). */
  readonly name: string;
  open(options: RecognitionOptions): Recognition;
}

/** A recognition that failed, with a code the browser can act on and words for the worker. */
export class EngineError extends Error {
  readonly code: string;
  constructor(code: string, message: string) {
    super(message);
    this.code = code;
  }
}
