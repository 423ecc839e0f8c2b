import { describe, expect, it } from 'vitest';
import { RequestThread } from './requestThread.ts';

describe('RequestThread', () => {
  it('answers requests, passes errors back, and starts again after the thread died', async () => {
    let lost = 0;
    const thread = new RequestThread<number | 'fail' | 'exit' | 'hang', number>(
      new URL('./test/echoThread.ts', import.meta.url),
      'echo thread',
      () => lost++,
    );
    try {
      expect(await Promise.all([thread.call(1), thread.call(20)])).toEqual([2, 40]);
      await expect(thread.call('fail')).rejects.toThrow('asked to fail');
      // A thread that dies fails what waits for it, says so once, and the next request gets a new one.
      await expect(thread.call('exit')).rejects.toThrow('the echo thread stopped: exit 3');
      expect(lost).toBe(1);
      expect(await thread.call(4)).toBe(8);
    } finally {
      await thread.close();
    }
    await expect(thread.call(1)).rejects.toThrow('the echo thread was closed');
    expect(lost).toBe(1);
  });

  it('stops a thread that does not answer in time, and the next request gets a new one', async () => {
    const thread = new RequestThread<number | 'hang', number>(
      new URL('./test/echoThread.ts', import.meta.url),
      'echo thread',
    );
    try {
      expect(await thread.call(2, 10_000)).toBe(4);
      await expect(thread.call('hang', 300)).rejects.toThrow('the echo thread took longer than 300 ms and was stopped');
      expect(await thread.call(5, 10_000)).toBe(10);
    } finally {
      await thread.close();
    }
  });
});
