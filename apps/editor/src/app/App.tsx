import { type ReactNode, useCallback, useEffect } from 'react';
import { useServerEvents, type ServerEvent } from '../api/events.ts';
import { useT } from '../i18n/useT.ts';
import { useScenario } from '../store/scenarioStore.ts';
import { useRoute } from './router.ts';
import { Header } from '../shell/Header.tsx';
import { StatusBar } from '../shell/StatusBar.tsx';
import { ScenarioPage } from '../scenario/ScenarioPage.tsx';
import { EditorView } from '../shell/EditorView.tsx';
import { SessionGate } from '../shell/SessionGate.tsx';
import { Toasts } from '../shell/Toasts.tsx';
import { DialogHost } from '../shell/Dialogs.tsx';
import { VoicePage } from '../voice/VoicePage.tsx';
import { FloorPage } from '../floor/FloorPage.tsx';
import { RunsPage } from '../runs/RunsPage.tsx';
import { RunView } from '../runs/RunView.tsx';
import { KbPage } from '../kb/KbPage.tsx';
import { ExportPage } from '../export/ExportPage.tsx';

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

  let view: ReactNode;
  // The editor opens its task while the scenario is still loading (its task list fills in).
  if (route.name === 'editor' && status !== 'failed') view = <EditorView taskId={route.task} />;
  else if (status === 'loading')
    view = (
      <div className="centered muted" data-testid="app.loading">
        {t('app.loading')}
      </div>
    );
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
      <main style={{ minHeight: 0 }}>{view}</main>
      <StatusBar route={route} />
      <Toasts />
      <DialogHost />
    </div>
  );
}
