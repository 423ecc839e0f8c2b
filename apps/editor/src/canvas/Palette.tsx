import { useMemo, useState, type DragEvent } from 'react';
import { Icon } from '../icons/Icon.tsx';
import { useLang, useT } from '../i18n/useT.ts';
import type { MessageKey } from '../i18n/messages.ts';
import { NODE_CATEGORIES, NODE_KIND_LIST, say, skillCatalogue, type NodeKind } from '../model/registry.ts';
import { useScenario } from '../store/scenarioStore.ts';
import { DRAG_MIME, type PaletteDrop } from './TaskCanvas.tsx';

interface Entry {
  readonly key: string;
  readonly drop: PaletteDrop;
  readonly label: string;
  readonly help: string;
  readonly icon: string;
  readonly colour: string;
  readonly available: boolean;
  readonly note?: string;
}

/**
 * Every node kind of the registry by category, and in the robot category one entry per skill,
 * the skills the fleet offers first (with who offers them), the others dimmed. Entries are
 * dragged onto the canvas.
 */
export function Palette() {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const robots = useScenario((s) => s.robots);
  const instances = useScenario((s) => s.instances);
  const [query, setQuery] = useState('');
  const groups = useMemo(() => {
    const robotName = (id: string) => instances.find((i) => i.id === id)?.name ?? id;
    const entriesOf = (kind: NodeKind): Entry[] => {
      const base = { icon: kind.palette.icon, colour: kind.palette.colour };
      const needsSkill = kind.fields(kind.create('x' as never)).some((f) => f.type === 'skill');
      if (!needsSkill)
        return [
          {
            ...base,
            key: kind.type,
            drop: { type: kind.type },
            label: say(kind.palette.label, lang),
            help: say(kind.palette.help, lang),
            available: true,
          },
        ];
      return skillCatalogue()
        .map((s): Entry => {
          const by = robots.filter((r) => (r.skills[s.skill]?.length ?? 0) > 0).map((r) => robotName(r.id));
          return {
            ...base,
            key: `${kind.type}.${s.skill}`,
            drop: { type: kind.type, skill: s.skill },
            label: say(s.label, lang),
            help: say(s.help, lang),
            available: by.length > 0,
            note: by.length ? t('palette.offeredBy', { robots: by.join(', ') }) : t('palette.offeredByNone'),
          };
        })
        .sort((a, b) => Number(b.available) - Number(a.available));
    };
    const q = query.trim().toLowerCase();
    return NODE_CATEGORIES.map((category) => ({
      category,
      entries: NODE_KIND_LIST.filter((k) => k.palette.category === category)
        .flatMap(entriesOf)
        .filter((e) => !q || e.label.toLowerCase().includes(q) || e.key.toLowerCase().includes(q)),
    })).filter((g) => g.entries.length);
  }, [lang, robots, instances, query, t]);

  const onDragStart = (e: DragEvent, drop: PaletteDrop) => {
    e.dataTransfer.setData(DRAG_MIME, JSON.stringify(drop));
    e.dataTransfer.effectAllowed = 'copy';
  };

  return (
    <section className="panel-section" data-testid="palette">
      <div className="panel-head">
        <span className="grow">{t('palette.title')}</span>
      </div>
      <div className="panel-tools">
        <div className="search">
          <Icon name="search" size={14} />
          <input
            className="input"
            placeholder={t('palette.search')}
            value={query}
            onChange={(e) => setQuery(e.target.value)}
            aria-label={t('palette.search')}
            data-testid="palette.search"
          />
        </div>
      </div>
      <div className="scroll palette">
        {groups.map((g) => (
          <div className="palette-group" key={g.category}>
            <h3>{t(`palette.category.${g.category}` as MessageKey)}</h3>
            {g.entries.map((e) => (
              // biome-ignore lint/a11y/noStaticElementInteractions: a drag source: a node is added by dragging it onto the canvas; a keyboard way to add one is not built yet
              <div
                key={e.key}
                className={`palette-item ${e.available ? '' : 'unavailable'}`}
                style={{ '--kind-colour': e.colour } as React.CSSProperties}
                draggable
                onDragStart={(ev) => onDragStart(ev, e.drop)}
                title={`${e.help}${e.note ? `\n${e.note}` : ''}\n${t('palette.dragHint')}`}
                data-testid={`palette.${e.key}`}
              >
                <span className="icon">
                  <Icon name={e.icon} size={15} />
                </span>
                <span className="label">{e.label}</span>
                <Icon name="grip" size={14} />
              </div>
            ))}
          </div>
        ))}
      </div>
    </section>
  );
}
