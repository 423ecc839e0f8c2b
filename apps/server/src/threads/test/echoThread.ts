// A thread for requestThread.test.ts: doubles numbers, fails on 'fail', ends itself on 'exit'.
import { serveRequests } from '../requestThread.ts';

serveRequests<number | 'fail' | 'exit'>((r) => {
  if (r === 'exit') process.exit(3);
  if (r === 'fail') throw new Error('asked to fail');
  return r * 2;
});
