import { useEffect, useState } from 'react';
import { dumpYaml } from '@skillflow/core';
import { api, type TaskFileData } from '../api/client.ts';
import { Icon } from '../icons/Icon.tsx';
import { useT } from '../i18n/useT.ts';
import { useEditor } from '../store/editorStore.ts';
import { toFileData } from '../model/fileData.ts';
import { keyed } from './keyed.ts';

/**
 * What happens when the file moved on under the editor: a save refused with 409, a change on
 * disk, or a restored draft older than the file. Never a silent overwrite: the planner reloads
 * theirs, compares, or explicitly saves over it.
 */
export function ConflictBanner() {
  const t = useT();
  const { conflict, doc, dirty, reloadFromServer, dismissConflict, save, saveError } = useEditor();
  const [comparing, setComparing] = useState(false);
  if (!conflict && saveError && doc) return <SaveRefused message={saveError} />;
  if (!conflict || !doc) return null;
  const title =
    conflict.kind === 'changed_elsewhere' ? t('disk.changed.title', { task: doc.id }) : t('save.conflict.title');
  const body =
    conflict.kind === 'changed_elsewhere'
      ? dirty
        ? t('disk.changed.bodyDirty', { version: conflict.version })
        : t('disk.changed.body', { version: conflict.version })
      : t('save.conflict.body', { version: conflict.version });
  return (
    <>
      <div className="banner danger" role="alert" data-testid="conflict">
        <h3>
          <Icon name="warning" size={14} /> {title}
        </h3>
        <p data-testid="conflict.message">{body}</p>
        <div className="actions">
          <button
            type="button"
            className="btn sm primary"
            onClick={() => void reloadFromServer()}
            data-testid="conflict.reload"
          >
            <Icon name="refresh" size={14} />
            {conflict.kind === 'changed_elsewhere' ? t('disk.reload') : t('save.conflict.reload')}
          </button>
          <button type="button" className="btn sm" onClick={() => setComparing(true)} data-testid="conflict.compare">
            <Icon name="compare" size={14} />
            {t('save.conflict.compare')}
          </button>
          <button
            type="button"
            className="btn sm danger"
            onClick={() => void save({ force: true })}
            data-testid="conflict.overwrite"
          >
            {t('save.conflict.overwrite')}
          </button>
          <button type="button" className="btn sm ghost" onClick={dismissConflict} data-testid="conflict.dismiss">
            {conflict.kind === 'changed_elsewhere' ? t('disk.keep') : t('save.conflict.dismiss')}
          </button>
        </div>
      </div>
      {comparing ? <CompareDialog onClose={() => setComparing(false)} /> : null}
    </>
  );
}

/** Lines of `a` that `b` lacks (as a multiset), to mark what differs. */
function changedLines(a: readonly string[], b: readonly string[]): Set<number> {
  const counts = new Map<string, number>();
  for (const l of b) counts.set(l, (counts.get(l) ?? 0) + 1);
  const out = new Set<number>();
  a.forEach((l, i) => {
    const c = counts.get(l) ?? 0;
    if (c > 0) counts.set(l, c - 1);
    else out.add(i);
  });
  return out;
}

function CompareDialog({ onClose }: { readonly onClose: () => void }) {
  const t = useT();
  const { doc, task } = useEditor();
  const [theirs, setTheirs] = useState<{ version: string; data: TaskFileData } | null>(null);
  useEffect(() => {
    if (doc) void api.task(doc.id).then((d) => setTheirs({ version: d.version, data: d.data }));
  }, [doc]);
  if (!doc || !task) return null;
  const mine = dumpYaml(toFileData(task)).split('\n');
  const other = theirs ? dumpYaml(theirs.data).split('\n') : [];
  const mineChanged = changedLines(mine, other);
  const otherChanged = changedLines(other, mine);
  return (
    // biome-ignore lint/a11y/noStaticElementInteractions: a press on the backdrop is the pointer's way to close; the keyboard's is the Close button
    <div className="backdrop" onMouseDown={(e) => e.target === e.currentTarget && onClose()}>
      <div className="dialog wide" role="dialog" aria-modal="true" data-testid="compare">
        <header>
          <h2>{t('compare.title')}</h2>
        </header>
        <div className="body compare">
          <div>
            <h3>{t('compare.mine')}</h3>
            <pre data-testid="compare.mine">
              {keyed(mine, (l) => l).map(({ key, item: l, index: i }) => (
                <span key={key} className={mineChanged.has(i) ? 'changed' : undefined}>
                  {l || ' '}
                </span>
              ))}
            </pre>
          </div>
          <div>
            <h3>{t('compare.theirs', { version: theirs?.version ?? '…' })}</h3>
            <pre data-testid="compare.theirs">
              {keyed(other, (l) => l).map(({ key, item: l, index: i }) => (
                <span key={key} className={otherChanged.has(i) ? 'changed' : undefined}>
                  {l || ' '}
                </span>
              ))}
            </pre>
          </div>
        </div>
        <footer>
          <button type="button" className="btn" onClick={onClose} data-testid="compare.close">
            {t('save.conflict.dismiss')}
          </button>
        </footer>
      </div>
    </div>
  );
}

/** A save the server refused (422: the graph has errors); the work stays here and in the draft. */
function SaveRefused({ message }: { readonly message: string }) {
  const t = useT();
  return (
    <div className="banner danger" role="alert" data-testid="save.refused">
      <h3>
        <Icon name="error" size={14} /> {t('save.refusedTitle')}
      </h3>
      <p>{t('save.invalid', { message })}</p>
      <div className="actions">
        <button
          type="button"
          className="btn sm ghost"
          onClick={() => useEditor.setState({ saveError: null })}
          data-testid="save.refused.dismiss"
        >
          {t('save.conflict.dismiss')}
        </button>
      </div>
    </div>
  );
}
