// Entry of every worker thread of the server: its module is TypeScript, run through tsx's loader as
// the CLI is. Which module, the thread's creator says (`workerData.entry`, a file URL).
import { workerData } from 'node:worker_threads';
import { register } from 'tsx/esm/api';

register();
await import(workerData.entry);
