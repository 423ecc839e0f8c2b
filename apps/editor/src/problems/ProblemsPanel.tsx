import { useState } from 'react';
import { Icon } from '../icons/Icon.tsx';
import { useT } from '../i18n/useT.ts';
import { useEditor } from '../store/editorStore.ts';
import type { Problem } from './problems.ts';

/** Every problem of the open task; clicking one selects its node or edge and centres it. */
export function ProblemsPanel({ problems }: { readonly problems: readonly Problem[] }) {
  const t = useT();
  const [open, setOpen] = useState(true);
  const select = useEditor((s) => s.select);
  const requestView = useEditor((s) => s.requestView);
  const selectedNodes = useEditor((s) => s.selectedNodes);
  const errors = problems.filter((p) => p.severity === 'error').length;
  const warnings = problems.length - errors;
  const show = (p: Problem) => {
    const node = p.node ?? p.edgeSource;
    if (p.edge && !p.node) select([], [p.edge]);
    else if (node) select([node]);
    if (node) requestView({ kind: 'focus', ids: [node] });
  };
  return (
    <section className={`problems ${open ? 'open' : ''}`} data-testid="problems">
      <button
        type="button"
        className="panel-head"
        onClick={() => setOpen(!open)}
        aria-expanded={open}
        data-testid="problems.toggle"
      >
        <Icon name={open ? 'chevron-down' : 'chevron-right'} size={14} />
        <span>{t('problems.title')}</span>
        {errors ? (
          <span className="badge danger" data-testid="problems.errors">
            {errors}
          </span>
        ) : null}
        {warnings ? <span className="badge warning">{warnings}</span> : null}
        <span className="grow" />
      </button>
      {open ? (
        <div className="scroll">
          {problems.length === 0 ? (
            <div className="empty" style={{ padding: '12px', flexDirection: 'row' }} data-testid="problems.none">
              <Icon name="check-circle" size={16} />
              {t('problems.none')}
            </div>
          ) : (
            <ul className="problem-list">
              {problems.map((p) => (
                <li key={p.id}>
                  <button
                    type="button"
                    className={`problem-item ${p.node && selectedNodes.includes(p.node) ? 'selected' : ''}`}
                    onClick={() => show(p)}
                    data-testid={`problems.item.${p.code}`}
                    data-node={p.node ?? p.edgeSource ?? ''}
                  >
                    <span className={`sev ${p.severity}`}>
                      <Icon name={p.severity === 'error' ? 'error' : 'warning'} size={14} />
                    </span>
                    <span className="where">
                      {p.node ?? p.edgeSource ?? (p.source === 'fleet' ? t('problems.fleet') : t('problems.task'))}
                    </span>
                    <span className="msg">
                      {p.message}
                      {p.source === 'fleet' ? (
                        <span className="badge neutral" style={{ marginLeft: 6 }}>
                          {t('problems.fleet')}
                        </span>
                      ) : null}
                    </span>
                  </button>
                </li>
              ))}
            </ul>
          )}
        </div>
      ) : null}
    </section>
  );
}
