/**
 * Runs jobs one after the other, in the order they were queued; a failing job does not stop the
 * ones behind it. The task library's writes go through one queue: each save is validated against
 * the whole library, so two saves (even of different files) must not both be checked against a
 * library that has neither, and the version check, the write and the update of the live library
 * must happen as one step.
 */
export class SerialQueue {
  #tail: Promise<unknown> = Promise.resolve();

  run<T>(job: () => Promise<T> | T): Promise<T> {
    const result = this.#tail.then(job);
    this.#tail = result.catch(() => undefined);
    return result;
  }

  /** Resolves once every job queued so far has finished. */
  idle(): Promise<void> {
    return this.run(() => undefined);
  }
}

/**
 * A job that only needs to run for the latest state (retraining the NLU engine after library
 * changes): calls while it runs make it run once more afterwards, not once per call.
 */
export function latestOnly(job: () => Promise<void> | void, onError: (e: unknown) => void): () => void {
  let running = false;
  let again = false;
  const run = async () => {
    running = true;
    do {
      again = false;
      try {
        await job();
      } catch (e) {
        onError(e);
      }
    } while (again);
    running = false;
  };
  return () => {
    if (running) again = true;
    else void run();
  };
}
