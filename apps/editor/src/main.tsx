// The page's entry is kept tiny on purpose: it starts the layout worker first (and, on a task's
// page, the fetch and layout of that task), so that this runs beside the download and start of
// the app's own bundle; opening a task without positions waits for both.
import { startLayout } from './canvas/layoutService.ts';

startLayout(location.pathname);
void import('./app/start.tsx');
