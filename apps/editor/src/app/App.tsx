import { lazy, type ReactNode, Suspense, useCallback, useEffect } from 'react';
import { useServerEvents, type ServerEvent } from '../api/events.ts';
import { useT } from '../i18n/useT.ts';
import { useScenario } from '../store/scenarioStore.ts';
import { useRoute } from './router.ts';
import { Header } from '../shell/Header.tsx';
import { StatusBar } from '../shell/StatusBar.tsx';
import { EditorView } from '../shell/EditorView.tsx';
import { SessionGate } from '../shell/SessionGate.tsx';
import { Toasts } from '../shell/Toasts.tsx';
import { DialogHost } from '../shell/Dialogs.tsx';

// The other views load when first visited: a planner opening a task waits for the editor's code
// only, a worker's voice tab does not carry the KB forms.
const ScenarioPage = lazy(() => import('../scenario/ScenarioPage.tsx').then((m) => ({ default: m.ScenarioPage })));
const VoicePage = lazy(() => import('../voice/VoicePage.tsx').then((m) => ({ default: m.VoicePage })));
const FloorPage = lazy(() => import('../floor/FloorPage.tsx').then((m) => ({ default: m.FloorPage })));
const RunsPage = lazy(() => import('../runs/RunsPage.tsx').then((m) => ({ default: m.RunsPage })));
const RunView = lazy(() => import('../runs/RunView.tsx').then((m) => ({ default: m.RunView })));
const KbPage = lazy(() => import('../kb/KbPage.tsx').then((m) => ({ default: m.KbPage })));
const ExportPage = lazy(() => import('../export/ExportPage.tsx').then((m) => ({ default: m.ExportPage })));

/** The app shell: header with navigation, one view per route, the status bar. */
export function App() {
  return (
    <SessionGate>
      <Shell />
    </SessionGate>
  );
}

function Shell() {
  const t = useT();
  const route = useRoute();
  const status = useScenario((s) => s.status);
  const error = useScenario((s) => s.error);
  const load = useScenario((s) => s.load);
  useEffect(() => {
    void load();
  }, [load]);
  // The event stream for every view: the task list and the fleet stay current.
  const refreshRobots = useScenario((s) => s.refreshRobots);
  const refreshLibrary = useScenario((s) => s.refreshLibrary);
  const onEvent = useCallback(
    (e: ServerEvent) => {
      if (e.type === 'robot_presence' || e.type === 'robot_joined') void refreshRobots();
      else if (e.type === 'library_changed') void refreshLibrary();
    },
    [refreshRobots, refreshLibrary],
  );
  useServerEvents(onEvent);

  const loading = (
    <div className="centered muted" data-testid="app.loading">
      {t('app.loading')}
    </div>
  );
  let view: ReactNode;
  // The editor opens its task while the scenario is still loading (its task list fills in).
  if (route.name === 'editor' && status !== 'failed') view = <EditorView taskId={route.task} />;
  else if (status === 'loading') view = loading;
  else if (status === 'failed')
    view = (
      <div className="centered">
        <div className="empty" data-testid="app.loadFailed">
          <p>{t('app.loadFailed', { message: error ?? '' })}</p>
          <button type="button" className="btn" onClick={() => void load()}>
            {t('app.retry')}
          </button>
        </div>
      </div>
    );
  else if (route.name === 'editor') view = <EditorView taskId={route.task} />;
  else if (route.name === 'scenario') view = <ScenarioPage />;
  else if (route.name === 'voice') view = <VoicePage />;
  else if (route.name === 'floor') view = <FloorPage />;
  else if (route.name === 'runs') view = <RunsPage />;
  else if (route.name === 'run') view = <RunView id={route.id} />;
  else if (route.name === 'kb') view = <KbPage tab={route.tab} />;
  else view = <ExportPage />;

  return (
    <div className="app">
      <Header route={route} />
      <main style={{ minHeight: 0 }}>
        <Suspense fallback={loading}>{view}</Suspense>
      </main>
      <StatusBar route={route} />
      <Toasts />
      <DialogHost />
    </div>
  );
}
