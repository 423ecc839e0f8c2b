import { useT } from '../i18n/useT.ts';
import type { Route } from '../app/router.ts';
import { useEditor } from '../store/editorStore.ts';
import { useConnection } from '../api/events.ts';
import { Icon } from '../icons/Icon.tsx';

/** Saved or not, the file's version, the draft and the live connection to the server. */
export function StatusBar({ route }: { readonly route: Route }) {
  const t = useT();
  const doc = useEditor((s) => s.doc);
  const task = useEditor((s) => s.task);
  const dirty = useEditor((s) => s.dirty);
  const restored = useEditor((s) => s.restoredDraft);
  const saveError = useEditor((s) => s.saveError);
  const connected = useConnection((s) => s.connected);
  const editing = route.name === 'editor' && doc && task;
  return (
    <footer className="statusbar" data-testid="statusbar">
      {editing ? (
        <>
          <span className="item" data-testid="status.saved" data-dirty={dirty ? 'true' : 'false'}>
            {dirty ? <span className="dot unsaved" /> : <Icon name="check" size={12} />}
            {dirty ? t('status.unsaved') : t('status.saved')}
          </span>
          {restored ? (
            <span className="item" data-testid="status.draft">
              {t('status.draft')}
            </span>
          ) : null}
          {saveError ? (
            <span className="item" style={{ color: 'var(--danger)' }} data-testid="status.saveError">
              {t('save.failed', { message: saveError })}
            </span>
          ) : null}
          <span className="sep" />
          <span className="item mono" data-testid="status.version" title={doc.file}>
            {t('status.version', { version: doc.version })}
          </span>
          <span className="sep" />
          <span className="item">{t('status.nodes', { n: task.nodes.length })}</span>
        </>
      ) : null}
      <span className="spacer" />
      <span className="item" data-testid="status.connection" title={connected ? '' : t('status.disconnected')}>
        <span className={`dot ${connected ? 'online' : 'offline'}`} />
        {connected ? t('status.connected') : t('status.disconnected')}
      </span>
    </footer>
  );
}
