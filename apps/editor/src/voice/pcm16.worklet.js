/**
 * AudioWorklet of the server recogniser (recognition.ts): the microphone's samples, resampled to
 * the engine's rate (16 kHz) by averaging, as 16-bit little-endian PCM in chunks of 100 ms.
 * Plain JavaScript: the browser loads it as a module of its own, outside the app's bundle.
 */
class Pcm16 extends AudioWorkletProcessor {
  constructor(options) {
    super();
    const target = options?.processorOptions?.targetRate ?? 16000;
    // `sampleRate` is the context's rate, a global of the worklet scope.
    this.step = sampleRate / target;
    this.chunk = new Int16Array(Math.round(target / 10));
    this.filled = 0;
    this.acc = 0;
    this.count = 0;
    this.pos = 0;
    this.port.onmessage = (e) => {
      if (e.data === 'flush') this.flush();
    };
  }

  flush() {
    if (this.filled === 0) return;
    const out = this.chunk.slice(0, this.filled);
    this.port.postMessage(out.buffer, [out.buffer]);
    this.filled = 0;
  }

  process(inputs) {
    const channel = inputs[0]?.[0];
    if (!channel) return true;
    for (let i = 0; i < channel.length; i++) {
      this.acc += channel[i];
      this.count++;
      this.pos += 1;
      if (this.pos >= this.step) {
        this.pos -= this.step;
        const v = Math.max(-1, Math.min(1, this.acc / this.count));
        this.acc = 0;
        this.count = 0;
        this.chunk[this.filled++] = v < 0 ? v * 0x8000 : v * 0x7fff;
        if (this.filled === this.chunk.length) {
          this.port.postMessage(this.chunk.buffer.slice(0));
          this.filled = 0;
        }
      }
    }
    return true;
  }
}

registerProcessor('pcm16', Pcm16);
