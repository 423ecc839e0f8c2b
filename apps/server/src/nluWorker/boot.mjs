// Entry of the NLU worker thread: the engine is TypeScript, run through tsx's loader as the CLI is.
import { register } from 'tsx/esm/api';

register();
await import('./thread.ts');
