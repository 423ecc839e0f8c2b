import { useMemo, useState } from 'react';
import { displayName } from '@skillflow/core';
import { Icon } from '../icons/Icon.tsx';
import { useLang, useT } from '../i18n/useT.ts';
import { dialogs } from '../shell/Dialogs.tsx';
import { useScenario } from '../store/scenarioStore.ts';
import { robotColour } from '../try/robotColours.ts';
import { nameOf } from './kbModel.ts';
import { useKbFiles, useShownKb, type KbData } from './kbFiles.ts';
import { patchEntry, withoutEntry } from './kbEntries.ts';
import { FloorPlan, type PlanLocation } from './FloorPlan.tsx';
import { ChipList, CommitInput, Field, NamesEditor, type Patch, FormHead } from './widgets.tsx';

type LocationEntry = {
  name?: string | Record<string, string>;
  number?: number;
  position?: [number, number];
  zones?: string[];
  synonyms?: string[] | Record<string, string[]>;
};

/** The places of the scenario on the floor plan (drag one to move it), with their names, numbers and zones. */
export function LocationsTab() {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const kb = useShownKb();
  const file = useKbFiles((s) => s.files.locations)!;
  const edit = useKbFiles((s) => s.edit);
  const robots = useScenario((s) => s.robots);
  const data = file.data as Readonly<Record<string, LocationEntry>>;
  const editable = file.status === 'ready';
  const [selected, setSelected] = useState<string | null>(null);
  const fleet = robots.map((r) => r.id);

  // The plan shows the working copy (so an edit moves the dot at once), named as the KB names them.
  const locations: PlanLocation[] = useMemo(
    () =>
      Object.entries(data).map(([id, l]) => {
        const known = kb?.getLocation(id);
        return {
          id,
          name: known ? displayName(known, lang) : typeof l.name === 'string' ? l.name : (l.name?.[lang] ?? id),
          number: l.number,
          position: l.position,
          zones: l.zones ?? [],
        };
      }),
    [data, kb, lang],
  );
  const move = (id: string, position: [number, number]) =>
    edit('locations', (d: KbData) => ({ ...d, [id]: { ...(d[id] as object), position } }));
  const create = async () => {
    const id = await dialogs.prompt({
      title: t('kb.location.new'),
      label: t('kb.location.newPrompt'),
      confirm: t('dialog.create'),
      validate: (v) =>
        !/^[A-Za-z_][A-Za-z0-9_]*$/.test(v)
          ? t('kb.concept.invalidId')
          : Object.hasOwn(data, v) || kb?.getInstance(v)
            ? t('kb.exists', { id: v })
            : null,
    });
    if (!id) return;
    const numbers = Object.values(data).map((l) => l.number ?? 0);
    edit('locations', (d) => ({
      ...d,
      [id]: { name: id, number: Math.max(0, ...numbers) + 1, position: [1, 1], zones: [] },
    }));
    setSelected(id);
  };

  return (
    <div className="kb-split wide-list">
      <section className="kb-list scroll">
        <div className="kb-list-tools">
          <span className="help grow">{editable ? t('kb.location.dragHint') : t('kb.location.planHelp')}</span>
          {editable ? (
            <button type="button" className="btn sm" onClick={() => void create()} data-testid="kb.location.add">
              <Icon name="plus" size={13} />
              {t('kb.location.new')}
            </button>
          ) : null}
        </div>
        <div className="pad-x">
          <FloorPlan
            locations={locations}
            robots={robots
              .filter((r) => typeof r.location === 'string')
              .map((r) => ({
                id: r.id,
                name: nameOf(kb, r.id, lang),
                location: r.location as string,
                colour: robotColour(r.id, fleet),
              }))}
            selected={selected}
            onSelect={setSelected}
            {...(editable ? { onMove: move } : {})}
          />
          <table className="grid kb-table" data-testid="kb.locations.table">
            <thead>
              <tr>
                <th>{t('scenario.number')}</th>
                <th>{t('scenario.name')}</th>
                <th>{t('scenario.zones')}</th>
                <th>{t('scenario.position')}</th>
              </tr>
            </thead>
            <tbody>
              {locations.map((l) => (
                <tr
                  key={l.id}
                  className={`clickable ${selected === l.id ? 'active' : ''}`}
                  onClick={() => setSelected(l.id)}
                  data-testid={`kb.location.${l.id}`}
                >
                  <td>{l.number !== undefined ? <span className="loc-chip">{l.number}</span> : null}</td>
                  <th>
                    {l.name} {l.name !== l.id ? <code className="muted">{l.id}</code> : null}
                  </th>
                  <td>{l.zones.join(', ')}</td>
                  <td className="mono">{l.position ? `${l.position[0]}, ${l.position[1]}` : '–'}</td>
                </tr>
              ))}
            </tbody>
          </table>
        </div>
      </section>
      <section className="kb-detail scroll">
        {selected && data[selected] ? (
          <LocationForm
            key={selected}
            id={selected}
            entry={data[selected]!}
            editable={editable}
            zones={[...new Set(locations.flatMap((l) => l.zones))]}
            onGone={() => setSelected(null)}
          />
        ) : (
          <div className="empty">{t('kb.location.pick')}</div>
        )}
      </section>
    </div>
  );
}

function LocationForm({
  id,
  entry: e,
  editable,
  zones,
  onGone,
}: {
  id: string;
  entry: LocationEntry;
  editable: boolean;
  zones: string[];
  onGone: () => void;
}) {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const kb = useShownKb();
  const edit = useKbFiles((s) => s.edit);
  const set = (patch: Patch<LocationEntry>) => edit('locations', (d) => patchEntry(d, id, patch));
  const remove = async () => {
    if (
      !(await dialogs.confirm({
        title: t('kb.location.delete'),
        body: t('kb.location.deleteConfirm', { name: nameOf(kb, id, lang) }),
        confirm: t('tasks.delete'),
        danger: true,
      }))
    )
      return;
    edit('locations', (d) => withoutEntry(d, id));
    onGone();
  };
  const num = (v: string) => (v.trim() === '' ? undefined : Number(v));
  return (
    <div className="kb-form" data-testid={`kb.locationDetail.${id}`}>
      <FormHead
        title={<h2>{nameOf(kb, id, lang)}</h2>}
        onDelete={editable ? () => void remove() : undefined}
        deleteTestid="kb.location.delete"
      >
        <code className="muted">{id}</code>
      </FormHead>
      <Field label={t('kb.names')} help={t('kb.namesHelp')}>
        <NamesEditor
          name={e.name}
          synonyms={e.synonyms}
          onChange={(name, synonyms) =>
            set({ name: name as LocationEntry['name'], synonyms: synonyms as LocationEntry['synonyms'] })
          }
          testid="kb.location.names"
          disabled={!editable}
        />
      </Field>
      <div className="row">
        <Field label={t('scenario.number')}>
          <CommitInput
            type="number"
            value={e.number !== undefined ? String(e.number) : ''}
            onCommit={(v) => set({ number: num(v) })}
            disabled={!editable}
            testid="kb.location.number"
          />
        </Field>
        <Field label="x (m)">
          <CommitInput
            type="number"
            value={e.position ? String(e.position[0]) : ''}
            onCommit={(v) => set({ position: [num(v) ?? 0, e.position?.[1] ?? 0] })}
            disabled={!editable}
            testid="kb.location.x"
          />
        </Field>
        <Field label="y (m)">
          <CommitInput
            type="number"
            value={e.position ? String(e.position[1]) : ''}
            onCommit={(v) => set({ position: [e.position?.[0] ?? 0, num(v) ?? 0] })}
            disabled={!editable}
            testid="kb.location.y"
          />
        </Field>
      </div>
      <Field label={t('scenario.zones')} help={t('kb.location.zonesHelp')}>
        <ChipList
          values={e.zones ?? []}
          onChange={(v) => set({ zones: v })}
          suggestions={zones}
          disabled={!editable}
          testid="kb.location.zones"
        />
      </Field>
    </div>
  );
}
