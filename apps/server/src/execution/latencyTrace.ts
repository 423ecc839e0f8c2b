/**
 * Where the time between a worker's words and the first robot command goes (issue 13), for
 * `LATENCY_TRACE=1 npm run bench -- latency`: one trace per utterance, opened by the dialogue when
 * the turn arrives, carried by the run it starts, and printed to stderr as one `TRACE` line when
 * that run's first order goes on the wire — each span as milliseconds since the turn arrived.
 * Off (no clock read, nothing kept) unless LATENCY_TRACE is set. One turn is traced at a time: the
 * bench speaks one utterance after the other, as a worker does.
 */
const enabled = Boolean(process.env['LATENCY_TRACE']);

export interface LatencyTrace {
  mark(span: string): void;
  /** Prints the trace (once) and closes it. */
  end(span: string): void;
  /** The turn is over: runs started from now on are not this turn's (a turn that started none is never printed). */
  release(): void;
}

class Trace implements LatencyTrace {
  readonly #t0 = performance.now();
  readonly #spans: string[] = [];
  #ended = false;
  constructor(readonly label: string) {}
  mark(span: string): void {
    if (!this.#ended) this.#spans.push(`${span}=${(performance.now() - this.#t0).toFixed(1)}`);
  }
  end(span: string): void {
    if (this.#ended) return;
    this.mark(span);
    this.#ended = true;
    if (open === this) open = undefined;
    process.stderr.write(`TRACE ${this.#spans.join(' ')}  [${this.label.slice(0, 60)}]\n`);
  }
  release(): void {
    if (open === this) open = undefined;
  }
}

let open: Trace | undefined;

/** A new trace for the turn that starts now (none when tracing is off). */
export function beginTrace(label: string): LatencyTrace | undefined {
  if (!enabled) return undefined;
  open = new Trace(label);
  return open;
}

/** The trace of the turn being handled, for the run it starts. */
export function currentTrace(): LatencyTrace | undefined {
  return open;
}
