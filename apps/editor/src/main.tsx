// The page's entry is kept tiny on purpose: it starts elkjs in its worker first, so that loading
// and warming up the layout engine runs beside the download and start of the app's own bundle
// (opening a task without positions waits for both).
import { elkEngine } from './canvas/elkEngine.ts';

void elkEngine();
void import('./app/start.tsx');
