import { TaskList } from './TaskList.tsx';
import { useT } from '../i18n/useT.ts';
import { Icon } from '../icons/Icon.tsx';

export function EditorView({ taskId }: { readonly taskId: string | undefined }) {
  const t = useT();
  return (
    <div className="workbench">
      <aside className="sidebar">
        <TaskList active={taskId} />
        <section className="panel-section" />
      </aside>
      <div className="main">
        <div className="toolbar" />
        <div className="canvas-wrap">
          <div className="empty" style={{ height: '100%' }}>
            <Icon name="inbox" size={40} />
            <h2>{t('editor.empty.title')}</h2>
            <p>{t('editor.empty.body')}</p>
          </div>
        </div>
      </div>
      <aside className="inspector" />
    </div>
  );
}
