import { useEffect, useMemo, useRef, useState } from 'react';
import { api, ApiError } from '../api/client.ts';
import { navigate } from '../app/router.ts';
import { Icon } from '../icons/Icon.tsx';
import { useT, type Translate } from '../i18n/useT.ts';
import { useScenario } from '../store/scenarioStore.ts';
import { drafts, useDrafts } from '../store/drafts.ts';
import { useEditor } from '../store/editorStore.ts';
import { dialogs } from './Dialogs.tsx';

const TASK_ID = /^[A-Za-z_][A-Za-z0-9_]*$/;

function idProblem(t: Translate, ids: readonly string[], value: string, except?: string): string | null {
  if (!TASK_ID.test(value)) return t('tasks.invalidId');
  if (value !== except && ids.includes(value)) return t('tasks.exists', { task: value });
  return null;
}

/**
 * The version a rename or delete is made against: the open document's when it is the one being
 * edited (so a change on disk meanwhile is refused), else the server's current one.
 */
async function currentVersion(id: string): Promise<string> {
  const doc = useEditor.getState().doc;
  return doc?.id === id ? doc.version : (await api.task(id)).version;
}

/** The scenario's tasks: search, open, and create / copy / rename / delete through the server. */
export function TaskList({ active }: { readonly active: string | undefined }) {
  const t = useT();
  const library = useScenario((s) => s.library);
  const refresh = useScenario((s) => s.refreshLibrary);
  const draftIds = useDrafts((s) => s.ids);
  const [query, setQuery] = useState('');
  const [menu, setMenu] = useState<string | null>(null);
  const ids = library.map((e) => e.id);
  const shown = useMemo(() => {
    const q = query.trim().toLowerCase();
    const list = [...library].sort((a, b) => a.id.localeCompare(b.id));
    return q
      ? list.filter((e) => e.id.toLowerCase().includes(q) || (e.description ?? '').toLowerCase().includes(q))
      : list;
  }, [library, query]);

  const fail = (e: unknown) =>
    void dialogs.alert({ title: t('app.title'), body: e instanceof Error ? e.message : String(e) });

  const create = async (copyOf?: string) => {
    const id = await dialogs.prompt({
      title: copyOf ? t('tasks.copy') : t('tasks.new'),
      label: copyOf ? t('tasks.copyPrompt', { task: copyOf }) : t('tasks.newPrompt'),
      initial: copyOf ? `${copyOf}_copy` : '',
      confirm: t('dialog.create'),
      validate: (v) => idProblem(t, ids, v),
    });
    if (!id) return;
    try {
      await api.createTask(id, copyOf);
      await refresh();
      navigate({ name: 'editor', task: id });
    } catch (e) {
      fail(e);
    }
  };
  const rename = async (from: string) => {
    const to = await dialogs.prompt({
      title: t('tasks.rename'),
      label: t('tasks.renamePrompt', { task: from }),
      initial: from,
      confirm: t('tasks.rename'),
      validate: (v) => idProblem(t, ids, v, from),
    });
    if (!to || to === from) return;
    try {
      await api.renameTask(from, await currentVersion(from), to);
      const draft = drafts.get(from);
      if (draft) {
        drafts.remove(from);
        drafts.put(to, { ...draft, task: { ...draft.task, id: to as typeof draft.task.id } });
      }
      await refresh();
      if (active === from) navigate({ name: 'editor', task: to }, { replace: true });
    } catch (e) {
      fail(e);
    }
  };
  const remove = async (id: string) => {
    const ok = await dialogs.confirm({
      title: t('tasks.delete'),
      body: t('tasks.deleteConfirm', { task: id }),
      confirm: t('tasks.delete'),
      danger: true,
    });
    if (!ok) return;
    try {
      await api.deleteTask(id, await currentVersion(id));
      drafts.remove(id);
      await refresh();
      if (active === id) navigate({ name: 'editor' }, { replace: true });
    } catch (e) {
      if (e instanceof ApiError && e.code === 'task_in_use') {
        const callers = Array.isArray(e.body['callers']) ? (e.body['callers'] as unknown[]).map(String).join(', ') : '';
        void dialogs.alert({ title: t('tasks.delete'), body: t('tasks.inUse', { task: id, callers }) });
      } else fail(e);
    }
  };

  return (
    <section className="panel-section" data-testid="tasks">
      <div className="panel-head">
        <span className="grow">{t('tasks.title')}</span>
        <button
          type="button"
          className="btn sm ghost"
          onClick={() => void create()}
          title={t('tasks.new')}
          data-testid="tasks.new"
        >
          <Icon name="plus" size={14} />
          <span className="hide-narrow">{t('tasks.new')}</span>
        </button>
      </div>
      <div className="panel-tools">
        <div className="search">
          <Icon name="search" size={14} />
          <input
            className="input"
            placeholder={t('tasks.search')}
            value={query}
            onChange={(e) => setQuery(e.target.value)}
            aria-label={t('tasks.search')}
            data-testid="tasks.search"
          />
        </div>
      </div>
      <div className="scroll">
        {shown.length === 0 ? (
          <div className="empty">{query ? t('tasks.noMatch', { query }) : t('tasks.none')}</div>
        ) : (
          <ul className="task-list">
            {shown.map((e) => (
              <li
                key={e.id}
                className={`task-item ${active === e.id ? 'active' : ''}`}
                title={e.description ?? e.id}
                data-testid={`tasks.item.${e.id}`}
              >
                {/* The task's name opens it; its click area covers the row (see .task-item .name::after). */}
                <button
                  type="button"
                  className="name"
                  onClick={() => navigate({ name: 'editor', task: e.id })}
                  aria-current={active === e.id ? 'true' : undefined}
                >
                  {e.id}
                </button>
                {draftIds.includes(e.id) ? (
                  <span className="dot unsaved" title={t('tasks.draft')} data-testid={`tasks.item.${e.id}.draft`} />
                ) : null}
                {e.callable ? (
                  <span
                    className="badge accent icon-badge"
                    role="img"
                    title={t('tasks.callableHelp')}
                    aria-label={t('tasks.callableHelp')}
                    data-testid={`tasks.item.${e.id}.callable`}
                  >
                    <Icon name="voice" size={11} />
                  </span>
                ) : null}
                <TaskMenu
                  id={e.id}
                  open={menu === e.id}
                  onToggle={(open) => setMenu(open ? e.id : null)}
                  onCopy={() => void create(e.id)}
                  onRename={() => void rename(e.id)}
                  onDelete={() => void remove(e.id)}
                  t={t}
                />
              </li>
            ))}
          </ul>
        )}
      </div>
    </section>
  );
}

function TaskMenu(props: {
  id: string;
  open: boolean;
  onToggle(open: boolean): void;
  onCopy(): void;
  onRename(): void;
  onDelete(): void;
  t: Translate;
}) {
  const { id, open, onToggle, t } = props;
  const ref = useRef<HTMLDivElement>(null);
  useEffect(() => {
    if (!open) return;
    const onDown = (e: MouseEvent) => {
      if (!ref.current?.contains(e.target as Node)) onToggle(false);
    };
    document.addEventListener('mousedown', onDown);
    return () => document.removeEventListener('mousedown', onDown);
  }, [open, onToggle]);
  const item = (label: string, icon: string, run: () => void, key: string, danger = false) => (
    <button
      type="button"
      className={danger ? 'danger' : ''}
      onClick={(e) => {
        e.stopPropagation();
        onToggle(false);
        run();
      }}
      data-testid={`tasks.menu.${key}`}
    >
      <Icon name={icon} size={14} />
      {label}
    </button>
  );
  return (
    <div ref={ref} style={{ position: 'relative' }}>
      <button
        type="button"
        className="btn sm ghost icon menu-btn"
        aria-haspopup="menu"
        aria-expanded={open}
        aria-label={t('tasks.actions', { task: id })}
        onClick={() => onToggle(!open)}
        data-testid={`tasks.item.${id}.menu`}
      >
        <Icon name="more" size={14} />
      </button>
      {open ? (
        <div className="menu" role="menu" style={{ right: 0, top: 28 }}>
          {item(t('tasks.copy'), 'copy', props.onCopy, 'copy')}
          {item(t('tasks.rename'), 'pencil', props.onRename, 'rename')}
          {item(t('tasks.delete'), 'trash', props.onDelete, 'delete', true)}
        </div>
      ) : null}
    </div>
  );
}
