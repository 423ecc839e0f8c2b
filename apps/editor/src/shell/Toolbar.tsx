import { useMemo, useState, type KeyboardEvent } from 'react';
import { Icon } from '../icons/Icon.tsx';
import { useT } from '../i18n/useT.ts';
import { useEditor } from '../store/editorStore.ts';
import { useTry } from '../try/tryStore.ts';
import { focusOnMount } from './focusOnMount.ts';

const mod = typeof navigator !== 'undefined' && /Mac/.test(navigator.platform) ? '⌘' : 'Ctrl+';

/** Undo, redo, layout, fit, find and save for the open task. */
export function Toolbar({ onFind, onFit }: { readonly onFind: () => void; readonly onFit: () => void }) {
  const t = useT();
  const { doc, dirty, saving, undoStack, redoStack, undo, redo, save, autoLayout } = useEditor();
  const trying = useTry((s) => s.open);
  const setTrying = useTry((s) => s.setOpen);
  if (!doc) return <div className="toolbar" />;
  return (
    <div className="toolbar" data-testid="toolbar">
      <div className="title">
        <Icon name="editor" size={16} />
        <span data-testid="toolbar.task">{doc.id}</span>
        {dirty ? <span className="dot unsaved" title={t('status.unsaved')} /> : null}
      </div>
      <span className="sep" />
      <button
        type="button"
        className="btn ghost icon"
        onClick={undo}
        disabled={!undoStack.length}
        title={`${t('toolbar.undo')} (${mod}Z)`}
        aria-label={t('toolbar.undo')}
        data-testid="toolbar.undo"
      >
        <Icon name="undo" />
      </button>
      <button
        type="button"
        className="btn ghost icon"
        onClick={redo}
        disabled={!redoStack.length}
        title={`${t('toolbar.redo')} (${mod}Shift+Z)`}
        aria-label={t('toolbar.redo')}
        data-testid="toolbar.redo"
      >
        <Icon name="redo" />
      </button>
      <span className="sep" />
      <button
        type="button"
        className="btn ghost"
        onClick={() => void autoLayout()}
        title={t('toolbar.layout')}
        data-testid="toolbar.layout"
      >
        <Icon name="layout" />
        <span className="hide-narrow">{t('toolbar.layout')}</span>
      </button>
      <button
        type="button"
        className="btn ghost icon"
        onClick={onFit}
        title={`${t('toolbar.fit')} (F)`}
        aria-label={t('toolbar.fit')}
        data-testid="toolbar.fit"
      >
        <Icon name="fit" />
      </button>
      <button
        type="button"
        className="btn ghost icon"
        onClick={onFind}
        title={`${t('toolbar.find')} (${mod}F)`}
        aria-label={t('toolbar.find')}
        data-testid="toolbar.find"
      >
        <Icon name="search" />
      </button>
      <span className="spacer" />
      <button
        type="button"
        className={`btn ${trying ? 'active' : ''}`}
        onClick={() => setTrying(!trying)}
        aria-pressed={trying}
        title={t('try.open')}
        data-testid="toolbar.try"
      >
        <Icon name="flask" />
        <span className="hide-narrow">{t('try.button')}</span>
      </button>
      <button
        type="button"
        className="btn primary"
        onClick={() => void save()}
        disabled={!dirty || saving}
        title={`${t('toolbar.save')} (${mod}S)`}
        data-testid="toolbar.save"
      >
        <Icon name="save" />
        {saving ? t('toolbar.saving') : t('toolbar.save')}
      </button>
    </div>
  );
}

/** Find a node by id or label (Ctrl+F); Enter or a click selects and centres it. */
export function FindBox({ onClose }: { readonly onClose: () => void }) {
  const t = useT();
  const task = useEditor((s) => s.task);
  const select = useEditor((s) => s.select);
  const requestView = useEditor((s) => s.requestView);
  const [query, setQuery] = useState('');
  const [active, setActive] = useState(0);
  const hits = useMemo(() => {
    const q = query.trim().toLowerCase();
    if (!task || !q) return [];
    return task.nodes
      .filter((n) => n.id.toLowerCase().includes(q) || (n.label ?? '').toLowerCase().includes(q))
      .slice(0, 50);
  }, [task, query]);
  const go = (id: string) => {
    select([id]);
    requestView({ kind: 'focus', ids: [id] });
    onClose();
  };
  const onKey = (e: KeyboardEvent) => {
    if (e.key === 'Escape') onClose();
    else if (e.key === 'ArrowDown') setActive((a) => Math.min(a + 1, hits.length - 1));
    else if (e.key === 'ArrowUp') setActive((a) => Math.max(a - 1, 0));
    else if (e.key === 'Enter' && hits[active]) go(hits[active]!.id);
    else return;
    e.preventDefault();
  };
  return (
    <div className="findbox" data-testid="find">
      <div className="search">
        <Icon name="search" size={14} />
        <input
          className="input"
          ref={focusOnMount}
          placeholder={t('toolbar.findPlaceholder')}
          value={query}
          onChange={(e) => {
            setQuery(e.target.value);
            setActive(0);
          }}
          onKeyDown={onKey}
          onBlur={onClose}
          data-testid="find.input"
        />
      </div>
      {query.trim() ? (
        hits.length ? (
          <ul>
            {hits.map((n, i) => (
              <li key={n.id}>
                <button
                  type="button"
                  className={i === active ? 'active' : ''}
                  onMouseDown={(e) => e.preventDefault()}
                  onClick={() => go(n.id)}
                  data-testid={`find.hit.${n.id}`}
                >
                  <span className="mono">{n.id}</span>
                  {n.label ? <span className="muted">{n.label}</span> : null}
                </button>
              </li>
            ))}
          </ul>
        ) : (
          <div className="none">{t('toolbar.noNodeFound')}</div>
        )
      ) : null}
    </div>
  );
}
