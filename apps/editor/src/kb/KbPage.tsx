import { useCallback, useEffect } from 'react';
import { Icon } from '../icons/Icon.tsx';
import { useT } from '../i18n/useT.ts';
import type { MessageKey } from '../i18n/messages.ts';
import { navigate, routePath } from '../app/router.ts';
import { useServerEvents, type ServerEvent } from '../api/events.ts';
import { KB_KINDS, type KbKind } from '../api/studio.ts';
import { useKbFiles } from './kbFiles.ts';
import { useKbModel } from './kbModel.ts';
import { ConceptsTab } from './ConceptsTab.tsx';
import { InstancesTab } from './InstancesTab.tsx';
import { LocationsTab } from './LocationsTab.tsx';
import { RobotsTab } from './RobotsTab.tsx';
import { VocabularyTab } from './VocabularyTab.tsx';
import './kb.css';
import { keyed } from '../shell/keyed.ts';

const TAB_ICONS: Readonly<Record<KbKind, string>> = {
  concepts: 'scenario',
  instances: 'object',
  locations: 'map',
  robots: 'robot',
  vocabulary: 'voice',
};

/**
 * The knowledge base in the browser: concepts, instances, locations on the floor plan, robots with
 * their skills × locations, and the scenario's words — each a file of the scenario, edited here
 * with the same checks, versioned saves and comment-keeping writes as task files; what an edit
 * would break is shown before it is saved.
 */
export function KbPage({ tab }: { readonly tab: string | undefined }) {
  const t = useT();
  const kind: KbKind = (KB_KINDS as readonly string[]).includes(tab ?? '') ? (tab as KbKind) : 'concepts';
  const loadAll = useKbFiles((s) => s.loadAll);
  const files = useKbFiles((s) => s.files);
  useEffect(() => {
    void loadAll();
  }, [loadAll]);
  // Another page (or the disk) saved a KB file: take it where nothing is unsaved here.
  const onEvent = useCallback((e: ServerEvent) => {
    if (e.type === 'kb_file_changed') {
      const k = e['kind'] as KbKind;
      const f = useKbFiles.getState().files[k];
      if (f && !f.dirty && f.version !== e['version']) void useKbFiles.getState().reload(k, true);
      else if (!f) void useKbModel.getState().load(true);
    }
  }, []);
  useServerEvents(onEvent);
  const f = files[kind];
  return (
    <div className="kb-page" data-testid="view.kb" data-tab={kind}>
      <div className="kb-tabs" role="tablist">
        {KB_KINDS.map((k) => (
          <a
            key={k}
            role="tab"
            aria-selected={k === kind}
            className={k === kind ? 'active' : ''}
            href={routePath({ name: 'kb', tab: k })}
            onClick={(e) => {
              e.preventDefault();
              navigate({ name: 'kb', tab: k });
            }}
            data-testid={`kb.tab.${k}`}
          >
            <Icon name={TAB_ICONS[k]} size={14} />
            {t(`kb.tab.${k}` as MessageKey)}
            {files[k]?.dirty ? <span className="dot unsaved" title={t('status.unsaved')} /> : null}
          </a>
        ))}
        <span className="grow" />
      </div>
      <SaveBar kind={kind} />
      <div className="kb-body">
        {!f || f.status === 'loading' ? (
          <div className="centered muted">{t('app.loading')}</div>
        ) : f.status === 'failed' ? (
          <div className="centered">
            <div className="empty">{t('kb.loadFailed', { file: f.file, message: f.error ?? '' })}</div>
          </div>
        ) : kind === 'concepts' ? (
          <ConceptsTab />
        ) : kind === 'instances' ? (
          <InstancesTab />
        ) : kind === 'locations' ? (
          <LocationsTab />
        ) : kind === 'robots' ? (
          <RobotsTab />
        ) : (
          <VocabularyTab />
        )}
      </div>
    </div>
  );
}

/** The file of the tab: unsaved or not, what the edit breaks (page and server), save and revert, a conflict. */
function SaveBar({ kind }: { readonly kind: KbKind }) {
  const t = useT();
  const f = useKbFiles((s) => s.files[kind]);
  const local = useKbFiles((s) => s.local);
  const { save, revert, reload } = useKbFiles();
  if (!f) return null;
  const server = f.check.result;
  const serverIssues = server?.issues ?? [];
  const impact = server?.impact.tasks.filter((x) => x.issues.length) ?? [];
  const localErrors = local.issues.filter((i) => i.severity !== 'warning');
  return (
    <div
      className={`kb-savebar ${f.dirty ? 'dirty' : ''}`}
      data-testid="kb.savebar"
      data-dirty={f.dirty ? 'true' : 'false'}
    >
      <div className="kb-savebar-row">
        <span className="mono muted" title={f.file}>
          {f.file.split(/[\\/]/).slice(-2).join('/')}
        </span>
        {f.version ? (
          <span className="muted mono">{t('status.version', { version: f.version.slice(0, 10) })}</span>
        ) : null}
        {f.status === 'readonly' ? (
          <span className="badge warning" data-testid="kb.readonly">
            {t('kb.readonly')}
          </span>
        ) : f.dirty ? (
          <span className="badge warning" data-testid="kb.unsaved">
            {t('status.unsaved')}
          </span>
        ) : (
          <span className="badge success">{t('status.saved')}</span>
        )}
        {f.check.busy || local.busy ? <span className="muted">{t('status.validating')}</span> : null}
        <span className="grow" />
        {f.dirty ? (
          <button
            type="button"
            className="btn"
            onClick={() => revert(kind)}
            disabled={f.saving}
            data-testid="kb.revert"
          >
            <Icon name="undo" size={14} />
            {t('kb.revert')}
          </button>
        ) : null}
        <button
          type="button"
          className="btn primary"
          onClick={() => void save(kind)}
          disabled={!f.dirty || f.saving || f.status !== 'ready'}
          data-testid="kb.save"
        >
          <Icon name="save" size={14} />
          {f.saving ? t('toolbar.saving') : t('toolbar.save')}
        </button>
      </div>
      {f.conflict ? (
        <div className="kb-alert danger" data-testid="kb.conflict">
          <b>{t('kb.conflict.title', { file: f.file })}</b>
          <p>{t('kb.conflict.body', { version: f.conflict.version.slice(0, 10) })}</p>
          <div className="row">
            <button type="button" className="btn" onClick={() => void reload(kind)} data-testid="kb.conflict.reload">
              {t('save.conflict.reload')}
            </button>
          </div>
        </div>
      ) : null}
      {f.saveError ? (
        <div className="kb-alert danger" data-testid="kb.saveError">
          <b>{t('kb.saveRefused')}</b> {f.saveError.message}
          {f.saveError.issues.length ? (
            <ul>
              {keyed(f.saveError.issues.slice(0, 8), (i) => i.message).map(({ key, item: i }) => (
                <li key={key}>{i.message}</li>
              ))}
            </ul>
          ) : null}
        </div>
      ) : null}
      {f.dirty &&
      (localErrors.length || local.breaks.length || serverIssues.length || impact.length || f.check.error) ? (
        <div className="kb-alert warning" data-testid="kb.impact">
          <b>{t('kb.impact.title')}</b>
          <ul>
            {keyed(localErrors.slice(0, 6), (i) => `${i.file ?? ''}:${i.line ?? ''}:${i.message}`).map(
              ({ key, item: i }) => (
                <li key={`l:${key}`} data-testid="kb.impact.local">
                  {i.file ? (
                    <span className="mono">
                      {i.file.split('/').pop()}
                      {i.line ? `:${i.line}` : ''}{' '}
                    </span>
                  ) : null}
                  {i.message}
                </li>
              ),
            )}
            {keyed(serverIssues.slice(0, 6), (i) => i.message).map(({ key, item: i }) => (
              <li key={`s:${key}`} data-testid="kb.impact.server">
                {i.message}
              </li>
            ))}
            {impact.map((x) => (
              <li key={x.task} data-testid={`kb.impact.task.${x.task}`}>
                <span className="mono">{x.task}</span>: {x.issues.map((i) => i.message).join('; ')}
              </li>
            ))}
            {!server
              ? keyed(local.breaks.slice(0, 6), (i) => `${i.task}:${i.message}`).map(({ key, item: i }) => (
                  <li key={`b:${key}`} data-testid={`kb.impact.task.${i.task}`}>
                    <span className="mono">{i.task}</span>: {i.message}
                  </li>
                ))
              : null}
            {f.check.error ? <li>{t('kb.checkFailed', { message: f.check.error })}</li> : null}
          </ul>
        </div>
      ) : f.dirty && server && !f.check.busy ? (
        <div className="kb-alert ok" data-testid="kb.impact.none">
          <Icon name="check-circle" size={14} /> {t('kb.impact.none')}
        </div>
      ) : null}
    </div>
  );
}
