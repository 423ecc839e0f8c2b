// The page's entry is kept tiny on purpose: on a task's page it first asks for that task and its
// layout (layoutService.ts), so that these run beside the download and start of the app's own
// bundle; opening a task without positions waits for both.
import { startLayout } from './canvas/layoutService.ts';

startLayout(location.pathname);
void import('./app/start.tsx');
