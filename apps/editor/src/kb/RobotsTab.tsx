import { useMemo, useState } from 'react';
import { CAPABILITIES, type KnowledgeBase } from '@skillflow/core';
import { Icon } from '../icons/Icon.tsx';
import { useLang, useT } from '../i18n/useT.ts';
import { dialogs } from '../shell/Dialogs.tsx';
import { useScenario } from '../store/scenarioStore.ts';
import { useCatalogue } from '../store/catalogue.ts';
import { robotColour } from '../try/robotColours.ts';
import { nameOf } from './kbModel.ts';
import { useKbFiles, useShownKb } from './kbFiles.ts';
import { patchEntry, withoutEntry } from './kbEntries.ts';
import { ChipList, CommitInput, Field, PropertyTable, type Patch, FormHead } from './widgets.tsx';

type RobotEntry = {
  concepts?: string[];
  name?: string;
  synonyms?: string[];
  location?: string;
  locations?: string[];
  skills?: Record<string, string[]>;
  properties?: Record<string, unknown>;
};

/** Robot concepts: everything below `Robot` in the TBox (MobiPick, Kuka, …). */
function robotConcepts(kb: KnowledgeBase | null): string[] {
  if (!kb) return [];
  return [...kb.tbox.getConcepts()]
    .filter((c) => c.id !== 'Robot' && kb.tbox.isSubconceptOf(c.id, 'Robot'))
    .map((c) => c.id as string)
    .sort();
}

/** Where-to-use words the file allows besides location ids: every location, every location of a zone. */
function placeWords(kb: KnowledgeBase | null): string[] {
  if (!kb) return ['*'];
  const locs = [...kb.getLocations()];
  return ['*', ...new Set(locs.flatMap((l) => l.zones.map((z) => `@${z}`))), ...locs.map((l) => l.id as string)];
}

/**
 * The fleet: the skill × location matrix of thesis Table 4 (from the KB as edited), and each
 * robot's entry — its model concepts, where it stands, where it can use its skills, its own
 * properties and action times. A new robot is offered to the very next plan once saved.
 */
export function RobotsTab() {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const kb = useShownKb();
  const file = useKbFiles((s) => s.files.robots)!;
  const live = useScenario((s) => s.robots);
  const names = useCatalogue();
  const data = file.data as Readonly<Record<string, RobotEntry>>;
  const editable = file.status === 'ready';
  const [selected, setSelected] = useState<string | null>(null);
  const ids = Object.keys(data);
  const fleet = [...new Set([...live.map((r) => r.id), ...ids])];
  const robots = kb ? [...kb.getRobots()] : [];
  const capabilities = useMemo(
    () =>
      CAPABILITIES.map((c) => c.capability as string).filter((c) =>
        robots.some((r) => [...r.skillset.values()].some((s) => s.capability === c)),
      ),
    [robots],
  );
  const locLabel = (id: string) => String(kb?.getLocation(id)?.number ?? nameOf(kb, id, lang));

  return (
    <div className="kb-split wide-list">
      <section className="kb-list scroll">
        <div className="kb-list-tools">
          <span className="help grow">{t('scenario.fleetHelp')}</span>
        </div>
        <div className="pad-x">
          <div className="table-wrap">
            <table className="grid kb-matrix" data-testid="kb.robots.matrix">
              <thead>
                <tr>
                  <th>{t('scenario.skill')}</th>
                  {robots.map((r) => (
                    <th
                      key={r.id}
                      className={`clickable ${selected === r.id ? 'active' : ''}`}
                      onClick={() => setSelected(r.id)}
                      data-testid={`kb.robot.${r.id}`}
                    >
                      <span className="swatch" style={{ background: robotColour(r.id, fleet) }} />{' '}
                      {nameOf(kb, r.id, lang)}
                    </th>
                  ))}
                </tr>
              </thead>
              <tbody>
                {capabilities.map((cap) => (
                  <tr key={cap} data-testid={`kb.matrix.${cap}`}>
                    <th>{names.skillLabel(cap)}</th>
                    {robots.map((r) => {
                      const at = [...r.skillset.values()].find((s) => s.capability === cap)?.locations;
                      return (
                        <td key={r.id} className={selected === r.id ? 'active' : ''}>
                          {at?.size ? (
                            <span className="loc-chips">
                              {[...at].map((l) => (
                                <span className="loc-chip" key={l} title={nameOf(kb, l, lang)}>
                                  {locLabel(l)}
                                </span>
                              ))}
                            </span>
                          ) : (
                            <span className="muted">–</span>
                          )}
                        </td>
                      );
                    })}
                  </tr>
                ))}
              </tbody>
            </table>
          </div>
          {editable ? <NewRobot kb={kb} taken={ids} onAdded={setSelected} /> : null}
        </div>
      </section>
      <section className="kb-detail scroll">
        {selected && data[selected] ? (
          <RobotForm
            key={selected}
            id={selected}
            entry={data[selected]!}
            editable={editable}
            onGone={() => setSelected(null)}
          />
        ) : (
          <div className="empty">{t('kb.robot.pick')}</div>
        )}
      </section>
    </div>
  );
}

function NewRobot({
  kb,
  taken,
  onAdded,
}: {
  kb: KnowledgeBase | null;
  taken: readonly string[];
  onAdded: (id: string) => void;
}) {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const edit = useKbFiles((s) => s.edit);
  const concepts = robotConcepts(kb);
  const locations = kb ? [...kb.getLocations()] : [];
  const [id, setId] = useState('');
  const [concept, setConcept] = useState('');
  const [location, setLocation] = useState('');
  const problem = !id
    ? null
    : !/^[A-Za-z_][A-Za-z0-9_]*$/.test(id)
      ? t('kb.concept.invalidId')
      : taken.includes(id) || kb?.getInstance(id)
        ? t('kb.exists', { id })
        : null;
  const add = () => {
    const c = concept || concepts[0];
    const l = location || (locations[0]?.id as string | undefined);
    if (!id || problem || !c || !l) return;
    edit('robots', (d) => ({ ...d, [id]: { concepts: [c], name: id, location: l, locations: [l] } }));
    onAdded(id);
    setId('');
  };
  return (
    <form
      className="kb-new"
      onSubmit={(e) => {
        e.preventDefault();
        add();
      }}
      data-testid="kb.robot.new"
    >
      <h3>{t('kb.robot.new')}</h3>
      <div className="row wrap">
        <label>
          {t('inspector.id')}
          <input
            className={`input ${problem ? 'invalid' : ''}`}
            value={id}
            onChange={(e) => setId(e.target.value)}
            placeholder="Kuka2"
            data-testid="kb.robot.new.id"
          />
        </label>
        <label>
          {t('kb.robot.model')}
          <select
            className="select"
            value={concept || concepts[0] || ''}
            onChange={(e) => setConcept(e.target.value)}
            data-testid="kb.robot.new.concept"
          >
            {concepts.map((c) => (
              <option key={c} value={c}>
                {c}
              </option>
            ))}
          </select>
        </label>
        <label>
          {t('kb.robot.standsAt')}
          <select
            className="select"
            value={location || (locations[0]?.id ?? '')}
            onChange={(e) => setLocation(e.target.value)}
            data-testid="kb.robot.new.location"
          >
            {locations.map((l) => (
              <option key={l.id} value={l.id}>
                {nameOf(kb, l.id, lang)}
              </option>
            ))}
          </select>
        </label>
        <button className="btn primary" type="submit" disabled={!id || !!problem} data-testid="kb.robot.new.add">
          <Icon name="plus" size={13} />
          {t('inspector.add')}
        </button>
      </div>
      {problem ? <div className="error-text">{problem}</div> : <div className="help">{t('kb.robot.newHelp')}</div>}
    </form>
  );
}

function RobotForm({
  id,
  entry: e,
  editable,
  onGone,
}: {
  id: string;
  entry: RobotEntry;
  editable: boolean;
  onGone: () => void;
}) {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const kb = useShownKb();
  const names = useCatalogue();
  const edit = useKbFiles((s) => s.edit);
  const set = (patch: Patch<RobotEntry>) =>
    edit('robots', (d) => patchEntry(d, id, patch, { dropEmpty: true, keepEmpty: ['concepts'] }));
  const remove = async () => {
    if (
      !(await dialogs.confirm({
        title: t('kb.robot.delete'),
        body: t('kb.robot.deleteConfirm', { name: nameOf(kb, id, lang) }),
        confirm: t('tasks.delete'),
        danger: true,
      }))
    )
      return;
    edit('robots', (d) => withoutEntry(d, id));
    onGone();
  };
  const caps = kb?.getRobot(id) ? [...new Set(kb.capabilitiesOf(id))] : [];
  const places = placeWords(kb);
  const { durations, ...otherProps } = (e.properties ?? {}) as Record<string, unknown>;
  const dur = (durations && typeof durations === 'object' ? durations : {}) as Record<string, unknown>;
  const setDurations = (v: Record<string, unknown>) =>
    set({ properties: { ...otherProps, ...(Object.keys(v).length ? { durations: v } : {}) } });
  return (
    <div className="kb-form" data-testid={`kb.robotDetail.${id}`}>
      <FormHead
        title={<h2>{nameOf(kb, id, lang)}</h2>}
        onDelete={editable ? () => void remove() : undefined}
        deleteTestid="kb.robot.delete"
      >
        <code className="muted">{id}</code>
      </FormHead>
      <Field label={t('kb.displayName')}>
        <CommitInput
          value={e.name ?? ''}
          onCommit={(v) => set({ name: v.trim() || undefined })}
          disabled={!editable}
          testid="kb.robot.name"
        />
      </Field>
      <Field label={t('kb.synonyms')}>
        <ChipList
          values={e.synonyms ?? []}
          onChange={(v) => set({ synonyms: v })}
          disabled={!editable}
          testid="kb.robot.synonyms"
          placeholder={t('kb.synonymsHint')}
        />
      </Field>
      <Field label={t('kb.robot.models')} help={t('kb.robot.modelsHelp')}>
        <ChipList
          values={e.concepts ?? []}
          onChange={(v) => set({ concepts: v })}
          suggestions={robotConcepts(kb)}
          disabled={!editable}
          testid="kb.robot.concepts"
        />
      </Field>
      <Field label={t('kb.robot.standsAt')}>
        <select
          className="select"
          value={e.location ?? ''}
          onChange={(ev) => set({ location: ev.target.value })}
          disabled={!editable}
          data-testid="kb.robot.location"
        >
          {(kb ? [...kb.getLocations()] : []).map((l) => (
            <option key={l.id} value={l.id}>
              {nameOf(kb, l.id, lang)}
            </option>
          ))}
        </select>
      </Field>
      <Field label={t('kb.robot.everywhere')} help={t('kb.robot.everywhereHelp')}>
        <ChipList
          values={e.locations ?? []}
          onChange={(v) => set({ locations: v })}
          suggestions={places}
          disabled={!editable}
          testid="kb.robot.locations"
        />
      </Field>
      {caps.length ? (
        <Field label={t('kb.robot.perSkill')} help={t('kb.robot.perSkillHelp')}>
          <table className="prop-table">
            <tbody>
              {caps.map((c) => (
                <tr key={c}>
                  <td>{names.skillLabel(c)}</td>
                  <td>
                    <ChipList
                      values={e.skills?.[c] ?? []}
                      onChange={(v) => set({ skills: { ...(e.skills ?? {}), [c]: v } })}
                      suggestions={places}
                      disabled={!editable}
                      testid={`kb.robot.skill.${c}`}
                      placeholder={t('kb.robot.sameAsAbove')}
                    />
                  </td>
                </tr>
              ))}
            </tbody>
          </table>
        </Field>
      ) : null}
      <Field label={t('kb.robot.durations')} help={t('kb.robot.durationsHelp')}>
        <PropertyTable value={dur} onChange={setDurations} disabled={!editable} testid="kb.robot.durations" />
      </Field>
      <Field label={t('kb.instance.own')}>
        <PropertyTable
          value={otherProps}
          onChange={(v) => set({ properties: { ...v, ...(durations !== undefined ? { durations } : {}) } })}
          disabled={!editable}
          testid="kb.robot.properties"
        />
      </Field>
    </div>
  );
}
