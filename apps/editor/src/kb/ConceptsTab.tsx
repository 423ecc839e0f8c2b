import { useCallback, useMemo, useState, type ReactNode } from 'react';
import type { Concept, KnowledgeBase } from '@skillflow/core';
import { Icon } from '../icons/Icon.tsx';
import { useLang, useT } from '../i18n/useT.ts';
import { dialogs } from '../shell/Dialogs.tsx';
import { nameOf } from './kbModel.ts';
import { useKbFiles, useShownKb } from './kbFiles.ts';
import { patchEntry, withoutEntry } from './kbEntries.ts';
import { ChipList, CommitInput, Field, PropertyTable, showValue, type Patch, FormHead } from './widgets.tsx';

const CONCEPT_ID = /^[A-Za-z_][A-Za-z0-9_]*$/;
type ConceptEntry = {
  parents?: string[];
  properties?: Record<string, unknown>;
  override?: Record<string, unknown>;
  synonyms?: string[];
  description?: string;
} | null;

/** Concepts as a tree (a concept with several parents under each, its subtree under the first), and the selected one. */
export function ConceptsTab() {
  const t = useT();
  const kb = useShownKb();
  const file = useKbFiles((s) => s.files.concepts)!;
  const edit = useKbFiles((s) => s.edit);
  const [selected, setSelected] = useState<string | null>(null);
  const [query, setQuery] = useState('');
  const [builtins, setBuiltins] = useState(false);
  const data = file.data as Readonly<Record<string, ConceptEntry>>;
  const editable = file.status === 'ready';

  const concepts = useMemo(() => (kb ? [...kb.tbox.getConcepts()] : []), [kb]);
  const byId = useMemo(() => new Map(concepts.map((c) => [c.id as string, c])), [concepts]);
  // What to show: the scenario's concepts, and the built-ins above them (so the tree is connected).
  const visible = useMemo(() => {
    const out = new Set<string>();
    const add = (id: string) => {
      if (out.has(id)) return;
      out.add(id);
      for (const p of byId.get(id)?.parents ?? []) add(p);
    };
    for (const c of concepts) if (builtins || !c.builtin || Object.hasOwn(data, c.id)) add(c.id);
    for (const id of Object.keys(data)) out.add(id);
    return out;
  }, [concepts, byId, builtins, data]);
  const children = useMemo(() => {
    const m = new Map<string, string[]>();
    for (const c of concepts) for (const p of c.parents) if (visible.has(c.id)) m.set(p, [...(m.get(p) ?? []), c.id]);
    return m;
  }, [concepts, visible]);
  const roots = [...visible].filter((id) => !byId.get(id)?.parents.length).sort();
  const q = query.trim().toLowerCase();
  const matches = useCallback(
    (id: string) =>
      !q || id.toLowerCase().includes(q) || (byId.get(id)?.synonyms ?? []).some((s) => s.toLowerCase().includes(q)),
    [q, byId],
  );
  const shownIds = useMemo(() => {
    if (!q) return null;
    const out = new Set<string>();
    const up = (id: string) => {
      if (out.has(id)) return;
      out.add(id);
      for (const p of byId.get(id)?.parents ?? []) up(p);
    };
    for (const id of visible) if (matches(id)) up(id);
    return out;
  }, [q, visible, byId, matches]);

  const create = async () => {
    const id = await dialogs.prompt({
      title: t('kb.concept.new'),
      label: t('kb.concept.newPrompt'),
      confirm: t('dialog.create'),
      validate: (v) =>
        !CONCEPT_ID.test(v)
          ? t('kb.concept.invalidId')
          : byId.has(v) || Object.hasOwn(data, v)
            ? t('kb.exists', { id: v })
            : null,
    });
    if (!id) return;
    const parents = selected && byId.has(selected) ? [selected] : ['Object'];
    edit('concepts', (d) => ({ ...d, [id]: { parents } }));
    setSelected(id);
  };

  const rows: ReactNode[] = [];
  const placed = new Set<string>();
  const walk = (id: string, depth: number, under: string | null) => {
    if (shownIds && !shownIds.has(id)) return;
    const c = byId.get(id);
    const parents = c?.parents ?? (data[id]?.parents as string[] | undefined) ?? [];
    const first = !placed.has(id);
    placed.add(id);
    rows.push(
      <li key={`${under ?? ''}>${id}`}>
        <button
          type="button"
          className={`tree-row ${selected === id ? 'active' : ''} ${c?.builtin ? 'builtin' : ''} ${q && matches(id) ? 'match' : ''}`}
          style={{ paddingLeft: 8 + depth * 16 }}
          onClick={() => setSelected(id)}
          data-testid={`kb.concept.${id}`}
          data-under={under ?? ''}
        >
          <span className="mono">{id}</span>
          {parents.length > 1 ? (
            <span
              className="badge neutral"
              title={t('kb.concept.parents', { parents: parents.join(', ') })}
              data-testid={`kb.concept.${id}.multi`}
            >
              {t('kb.concept.nParents', { n: parents.length })}
            </span>
          ) : null}
          {c?.builtin ? <span className="muted tag">{t('kb.builtin')}</span> : null}
          {!first ? <span className="muted tag">{t('kb.concept.alsoHere')}</span> : null}
        </button>
      </li>,
    );
    if (!first) return;
    for (const k of (children.get(id) ?? []).sort()) walk(k, depth + 1, id);
  };
  for (const r of roots) walk(r, 0, null);
  // New concepts whose parents do not load yet still appear, at the top level.
  for (const id of Object.keys(data)) if (!placed.has(id)) walk(id, 0, null);

  return (
    <div className="kb-split">
      <section className="kb-list">
        <div className="kb-list-tools">
          <div className="search">
            <Icon name="search" size={14} />
            <input
              className="input"
              placeholder={t('kb.concept.search')}
              value={query}
              onChange={(e) => setQuery(e.target.value)}
              data-testid="kb.concepts.search"
            />
          </div>
          <label className="check sm-check">
            <input type="checkbox" checked={builtins} onChange={(e) => setBuiltins(e.target.checked)} />
            {t('kb.showBuiltins')}
          </label>
          {editable ? (
            <button type="button" className="btn sm" onClick={() => void create()} data-testid="kb.concept.add">
              <Icon name="plus" size={13} />
              {t('kb.concept.new')}
            </button>
          ) : null}
        </div>
        <ul className="tree scroll" data-testid="kb.concepts.tree">
          {rows}
        </ul>
      </section>
      <section className="kb-detail scroll">
        {selected ? (
          <ConceptDetail
            key={selected}
            id={selected}
            kb={kb}
            concept={byId.get(selected)}
            entry={data[selected]}
            declared={Object.hasOwn(data, selected)}
            editable={editable}
            onSelect={setSelected}
          />
        ) : (
          <div className="empty">{t('kb.concept.pick')}</div>
        )}
      </section>
    </div>
  );
}

function ConceptDetail({
  id,
  kb,
  concept,
  entry,
  declared,
  editable,
  onSelect,
}: {
  id: string;
  kb: KnowledgeBase | null;
  concept: Concept | undefined;
  entry: ConceptEntry | undefined;
  declared: boolean;
  editable: boolean;
  onSelect: (id: string) => void;
}) {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const edit = useKbFiles((s) => s.edit);
  const canEdit = editable && declared;
  const e = entry ?? {};
  const set = (patch: Patch<NonNullable<ConceptEntry>>) =>
    edit('concepts', (d) => patchEntry(d, id, patch, { dropEmpty: true, nullWhenEmpty: true }));
  const remove = async () => {
    const users = kb ? [...kb.tbox.getConcepts()].filter((c) => c.parents.includes(id as never)).map((c) => c.id) : [];
    const instances = kb ? kb.instancesOf(id).map((i) => i.id) : [];
    const ok = await dialogs.confirm({
      title: t('kb.concept.delete'),
      body:
        users.length || instances.length
          ? t('kb.concept.deleteUsed', { id, users: [...users, ...instances].slice(0, 8).join(', ') })
          : t('kb.concept.deleteConfirm', { id }),
      confirm: t('tasks.delete'),
      danger: true,
    });
    if (!ok) return;
    edit('concepts', (d) => withoutEntry(d, id));
    onSelect('');
  };
  const all = kb ? [...kb.tbox.getConcepts()].map((c) => c.id as string) : [];
  const subs = kb ? [...kb.tbox.getConcepts()].filter((c) => c.parents.includes(id as never)) : [];
  const direct = kb ? [...kb.getInstances()].filter((i) => i.concepts.includes(id as never)) : [];
  const inherited = kb && concept ? kb.tbox.linearize([concept.id]).slice(1) : [];
  return (
    <div className="kb-form" data-testid={`kb.conceptDetail.${id}`}>
      <FormHead
        title={<h2 className="mono">{id}</h2>}
        onDelete={canEdit ? () => void remove() : undefined}
        deleteTestid="kb.concept.delete"
      >
        {concept?.builtin ? <span className="badge neutral">{t('kb.builtin')}</span> : null}
      </FormHead>
      {concept?.builtin ? <p className="help">{t('kb.builtinHelp')}</p> : null}
      <Field label={t('kb.concept.parentsLabel')} help={t('kb.concept.parentsHelp')}>
        <ChipList
          values={(canEdit ? e.parents : concept?.parents) ?? []}
          onChange={(v) => set({ parents: v })}
          suggestions={all.filter((x) => x !== id)}
          testid="kb.concept.parents"
          disabled={!canEdit}
          placeholder={t('kb.concept.addParent')}
        />
      </Field>
      <Field label={t('inspector.description')}>
        {canEdit ? (
          <CommitInput
            value={e.description ?? ''}
            onCommit={(v) => set({ description: v || undefined })}
            testid="kb.concept.description"
          />
        ) : (
          <p>{concept?.description ?? '–'}</p>
        )}
      </Field>
      <Field label={t('kb.synonyms')} help={t('kb.concept.synonymsHelp')}>
        <ChipList
          values={(canEdit ? e.synonyms : concept?.synonyms) ?? []}
          onChange={(v) => set({ synonyms: v })}
          testid="kb.concept.synonyms"
          disabled={!canEdit}
          placeholder={t('kb.synonymsHint')}
        />
      </Field>
      <Field label={t('kb.concept.properties')} help={t('kb.concept.propertiesHelp')}>
        <PropertyTable
          value={(canEdit ? e.properties : concept?.properties) ?? {}}
          onChange={(v) => set({ properties: v })}
          testid="kb.concept.properties"
          disabled={!canEdit}
        />
      </Field>
      <Field label={t('kb.concept.override')} help={t('kb.concept.overrideHelp')}>
        <PropertyTable
          value={(canEdit ? e.override : concept?.overrides) ?? {}}
          onChange={(v) => set({ override: v })}
          testid="kb.concept.override"
          disabled={!canEdit}
        />
      </Field>
      {inherited.length ? (
        <Field label={t('kb.concept.inherited')} help={t('kb.concept.inheritedHelp')}>
          <table className="prop-table readonly">
            <tbody>
              {inherited.flatMap((a) => {
                const c = kb!.tbox.getConcept(a.concept);
                return Object.entries(c?.properties ?? {}).map(([p, v]) => (
                  <tr key={`${a.concept}.${p}`}>
                    <td className="mono">{p}</td>
                    <td>{showValue(v) || <span className="muted">{t('kb.noValue')}</span>}</td>
                    <td>
                      <button type="button" className="linklike mono" onClick={() => onSelect(a.concept)}>
                        {a.concept}
                      </button>
                    </td>
                  </tr>
                ));
              })}
            </tbody>
          </table>
        </Field>
      ) : null}
      <Field label={t('kb.concept.subconcepts', { n: subs.length })}>
        <div className="link-list">
          {subs.length ? (
            subs.map((c) => (
              <button type="button" key={c.id} className="linklike mono" onClick={() => onSelect(c.id)}>
                {c.id}
              </button>
            ))
          ) : (
            <span className="muted">–</span>
          )}
        </div>
      </Field>
      <Field label={t('kb.concept.instances', { n: direct.length })}>
        <div className="link-list">
          {direct.length ? (
            direct.map((i) => <span key={i.id}>{nameOf(kb, i.id, lang)}</span>)
          ) : (
            <span className="muted">–</span>
          )}
        </div>
      </Field>
    </div>
  );
}
