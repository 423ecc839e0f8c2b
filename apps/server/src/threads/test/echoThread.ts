// A thread for requestThread.test.ts: doubles numbers, fails on 'fail', ends itself on 'exit',
// never answers 'hang' (it keeps the thread busy for good).
import { serveRequests } from '../requestThread.ts';

serveRequests<number | 'fail' | 'exit' | 'hang'>((r) => {
  if (r === 'exit') process.exit(3);
  if (r === 'hang') for (;;);
  if (r === 'fail') throw new Error('asked to fail');
  return r * 2;
});
