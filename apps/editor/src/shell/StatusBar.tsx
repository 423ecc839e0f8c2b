import { useT } from '../i18n/useT.ts';
import type { Route } from '../app/router.ts';
import { useEditor } from '../store/editorStore.ts';

export function StatusBar({ route }: { readonly route: Route }) {
  const t = useT();
  const doc = useEditor((s) => s.doc);
  const dirty = useEditor((s) => s.dirty);
  return (
    <footer className="statusbar" data-testid="statusbar">
      {route.name === 'editor' && doc ? (
        <>
          <span className="item" data-testid="status.saved">
            {dirty ? <span className="dot unsaved" /> : null}
            {dirty ? t('status.unsaved') : t('status.saved')}
          </span>
          <span className="sep" />
          <span className="item" data-testid="status.version">
            {t('status.version', { version: doc.version })}
          </span>
        </>
      ) : null}
      <span className="spacer" />
    </footer>
  );
}
