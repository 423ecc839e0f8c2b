import { useEffect, useMemo, useState } from 'react';
import { namesIn, type KnowledgeBase, type PropertyOrigin } from '@skillflow/core';
import { Icon } from '../icons/Icon.tsx';
import { useLang, useT } from '../i18n/useT.ts';
import { dialogs } from '../shell/Dialogs.tsx';
import { studio, type InstanceDetail } from '../api/studio.ts';
import { nameOf } from './kbModel.ts';
import { useKbFiles, useShownKb } from './kbFiles.ts';
import { patchEntry, withoutEntry } from './kbEntries.ts';
import { ChipList, Field, NamesEditor, PropertyTable, showValue, type Patch, FormHead } from './widgets.tsx';
import { keyed } from '../shell/keyed.ts';

type InstanceEntry = {
  concepts?: string[];
  properties?: Record<string, unknown>;
  name?: string | Record<string, string>;
  synonyms?: string[] | Record<string, string[]>;
};

/** The objects of the KB (robots and locations have tabs of their own): find one, see where each property comes from, edit it. */
export function InstancesTab() {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const kb = useShownKb();
  const file = useKbFiles((s) => s.files.instances)!;
  const edit = useKbFiles((s) => s.edit);
  const data = file.data as Readonly<Record<string, InstanceEntry>>;
  const [selected, setSelected] = useState<string | null>(null);
  const [query, setQuery] = useState('');
  const [concept, setConcept] = useState('');
  const editable = file.status === 'ready';

  const all = useMemo(() => {
    const fromKb = kb
      ? [...kb.getInstances()]
          .filter((i) => !kb.getRobot(i.id) && !kb.getLocation(i.id) && !i.id.startsWith('⟨'))
          .map((i) => i.id as string)
      : [];
    return [...new Set([...Object.keys(data), ...fromKb])].sort((a, b) =>
      nameOf(kb, a, lang).localeCompare(nameOf(kb, b, lang)),
    );
  }, [kb, data, lang]);
  const q = query.trim().toLowerCase();
  const shown = all.filter((id) => {
    if (concept && !(kb?.isA(id, concept) ?? false)) return false;
    if (!q) return true;
    const inst = kb?.getInstance(id);
    return (
      id.toLowerCase().includes(q) ||
      (inst ? namesIn(inst, lang).concat(inst.synonyms) : []).some((n) => n.toLowerCase().includes(q))
    );
  });
  const conceptOptions = useMemo(
    () =>
      kb
        ? [...kb.tbox.getConcepts()]
            .filter((c) => !c.builtin || kb.instancesOf(c.id).length)
            .map((c) => c.id as string)
            .sort()
        : [],
    [kb],
  );

  const create = async () => {
    const id = await dialogs.prompt({
      title: t('kb.instance.new'),
      label: t('kb.instance.newPrompt'),
      confirm: t('dialog.create'),
      validate: (v) =>
        !v.trim()
          ? t('kb.idEmpty')
          : all.includes(v.trim()) || kb?.getLocation(v.trim()) || kb?.getRobot(v.trim())
            ? t('kb.exists', { id: v.trim() })
            : null,
    });
    if (!id) return;
    edit('instances', (d) => ({ ...d, [id.trim()]: { concepts: [concept || 'Object'], properties: {} } }));
    setSelected(id.trim());
  };

  return (
    <div className="kb-split">
      <section className="kb-list">
        <div className="kb-list-tools">
          <div className="search">
            <Icon name="search" size={14} />
            <input
              className="input"
              placeholder={t('kb.instance.search')}
              value={query}
              onChange={(e) => setQuery(e.target.value)}
              data-testid="kb.instances.search"
            />
          </div>
          <select
            className="select"
            value={concept}
            onChange={(e) => setConcept(e.target.value)}
            aria-label={t('kb.instance.byConcept')}
            data-testid="kb.instances.concept"
          >
            <option value="">{t('kb.instance.allConcepts')}</option>
            {conceptOptions.map((c) => (
              <option key={c} value={c}>
                {c}
              </option>
            ))}
          </select>
          {editable ? (
            <button type="button" className="btn sm" onClick={() => void create()} data-testid="kb.instance.add">
              <Icon name="plus" size={13} />
              {t('kb.instance.new')}
            </button>
          ) : null}
        </div>
        <ul className="kb-items scroll" data-testid="kb.instances.list">
          {shown.map((id) => (
            <li key={id}>
              <button
                type="button"
                className={selected === id ? 'active' : ''}
                onClick={() => setSelected(id)}
                data-testid={`kb.instance.${id}`}
              >
                <span className="grow">{nameOf(kb, id, lang)}</span>
                <span className="muted mono">
                  {(kb?.getInstance(id)?.concepts ?? data[id]?.concepts ?? []).join(', ')}
                </span>
              </button>
            </li>
          ))}
          {shown.length === 0 ? <li className="muted pad">{t('kb.none')}</li> : null}
        </ul>
      </section>
      <section className="kb-detail scroll">
        {selected ? (
          <InstanceForm
            key={selected}
            id={selected}
            kb={kb}
            entry={data[selected]}
            editable={editable && Object.hasOwn(data, selected)}
            dirty={file.dirty}
            onGone={() => setSelected(null)}
          />
        ) : (
          <div className="empty">{t('kb.instance.pick')}</div>
        )}
      </section>
    </div>
  );
}

function InstanceForm({
  id,
  kb,
  entry,
  editable,
  dirty,
  onGone,
}: {
  id: string;
  kb: KnowledgeBase | null;
  entry: InstanceEntry | undefined;
  editable: boolean;
  dirty: boolean;
  onGone: () => void;
}) {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const edit = useKbFiles((s) => s.edit);
  const e = entry ?? {};
  const set = (patch: Patch<InstanceEntry>) => edit('instances', (d) => patchEntry(d, id, patch));
  const remove = async () => {
    if (
      !(await dialogs.confirm({
        title: t('kb.instance.delete'),
        body: t('kb.instance.deleteConfirm', { name: nameOf(kb, id, lang) }),
        confirm: t('tasks.delete'),
        danger: true,
      }))
    )
      return;
    edit('instances', (d) => withoutEntry(d, id));
    onGone();
  };
  const concepts = kb ? [...kb.tbox.getConcepts()].map((c) => c.id as string) : [];
  return (
    <div className="kb-form" data-testid={`kb.instanceDetail.${id}`}>
      <FormHead
        title={<h2>{nameOf(kb, id, lang)}</h2>}
        onDelete={editable ? () => void remove() : undefined}
        deleteTestid="kb.instance.delete"
      >
        {nameOf(kb, id, lang) !== id ? <code className="muted">{id}</code> : null}
      </FormHead>
      <Field label={t('kb.names')} help={t('kb.namesHelp')}>
        <NamesEditor
          name={e.name}
          synonyms={e.synonyms}
          onChange={(name, synonyms) =>
            set({ name: name as InstanceEntry['name'], synonyms: synonyms as InstanceEntry['synonyms'] })
          }
          testid="kb.instance.names"
          disabled={!editable}
        />
      </Field>
      <Field label={t('inspector.parameter.concepts')}>
        <ChipList
          values={e.concepts ?? []}
          onChange={(v) => set({ concepts: v })}
          suggestions={concepts}
          testid="kb.instance.concepts"
          disabled={!editable}
        />
      </Field>
      <Field label={t('kb.instance.own')} help={t('kb.instance.ownHelp')}>
        <PropertyTable
          value={e.properties ?? {}}
          onChange={(v) => set({ properties: v })}
          testid="kb.instance.properties"
          disabled={!editable}
        />
      </Field>
      <Resolved id={id} kb={kb} live={!dirty} />
    </div>
  );
}

interface ResolvedRow {
  readonly property: string;
  readonly value: unknown;
  readonly origins: readonly PropertyOrigin[];
}

/**
 * Every property the instance has, resolved as the planner sees it, with the value of each origin
 * and where it comes from (thesis §4.1). From the server's live KB when nothing is edited (so an
 * object moved by a run shows where it is now), else from the edited KB in the page.
 */
function Resolved({ id, kb, live }: { id: string; kb: KnowledgeBase | null; live: boolean }) {
  const t = useT();
  const [server, setServer] = useState<InstanceDetail | null>(null);
  useEffect(() => {
    if (!live) return;
    let on = true;
    studio.instance(id).then(
      (d) => on && setServer(d),
      () => on && setServer(null),
    );
    return () => {
      on = false;
    };
  }, [id, live]);
  let rows: ResolvedRow[];
  if (live && server)
    rows = Object.keys(server.properties).map((p) => ({
      property: p,
      value: server.properties[p],
      origins: Array.isArray(server.origins[p]) ? (server.origins[p] as PropertyOrigin[]) : [],
    }));
  else if (kb?.getInstance(id))
    rows = kb
      .getPropertyNames(id)
      .map((p) => ({ property: p, value: kb.getProperty(id, p), origins: kb.getPropertyOrigins(id, p) }));
  else rows = [];
  return (
    <Field
      label={t('kb.instance.resolved')}
      help={live && server ? t('kb.instance.resolvedLive') : t('kb.instance.resolvedEdited')}
    >
      <table className="prop-table readonly" data-testid="kb.instance.resolved">
        <thead>
          <tr>
            <th>{t('kb.property')}</th>
            <th>{t('kb.value')}</th>
            <th>{t('kb.origin')}</th>
          </tr>
        </thead>
        <tbody>
          {rows.map((r) => (
            <tr key={r.property} data-testid={`kb.resolved.${r.property}`}>
              <td className="mono">{r.property}</td>
              <td>{showValue(r.value) || <span className="muted">{t('kb.noValue')}</span>}</td>
              <td>
                {r.origins.length === 0 ? <span className="muted">–</span> : null}
                {keyed(r.origins, (o) => `${o.origin}:${showValue(o.value)}`).map(({ key, item: o, index: k }) => (
                  <div
                    key={key}
                    className={`origin ${k === r.origins.findIndex((x) => showValue(x.value) === showValue(r.value)) ? 'winner' : ''}`}
                  >
                    <span className="mono">{o.origin === 'instance' ? t('kb.origin.instance') : o.origin}</span>
                    <span className="muted">
                      {' '}
                      {o.source === 'override'
                        ? t('kb.origin.override', { by: o.by ?? '' })
                        : o.source === 'default'
                          ? t('kb.origin.default')
                          : t('kb.origin.own')}
                      {r.origins.length > 1 ? ` = ${showValue(o.value) || '∅'}` : ''}
                    </span>
                  </div>
                ))}
              </td>
            </tr>
          ))}
          {rows.length === 0 ? (
            <tr>
              <td colSpan={3} className="muted">
                {t('kb.none')}
              </td>
            </tr>
          ) : null}
        </tbody>
      </table>
    </Field>
  );
}
